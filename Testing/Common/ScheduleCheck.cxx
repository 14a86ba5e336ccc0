#include "ScheduleCheck.h"

#include "Rays.h"
#include "geometry/Projection.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"
#include "schedule/ScheduleBuilder.h"

#include <algorithm>
#include <sstream>

namespace slic::testing
{
namespace
{
// A failure message built with <<.
class Problem
{
public:
  template <typename T>
  Problem& operator<<(const T& value)
  {
    text_ << value;
    return *this;
  }
  operator std::string() const { return text_.str(); }

private:
  std::ostringstream text_;
};

// Per rank and row: the columns certainly covered and the columns possibly covered, after the
// footprint's dilation rule.
struct BruteForceRows
{
  std::vector<RowInterval> certain;  // [rank * height + y]
  std::vector<RowInterval> possible;
};

RowInterval extend(RowInterval row, int32_t x)
{
  if (row.isEmpty())
  {
    return { x, x + 1 };
  }
  return { std::min(row.x0, x), std::max(row.x1, x + 1) };
}

std::vector<RowInterval> dilate(const std::vector<RowInterval>& rows, int height, int width, int margin)
{
  std::vector<RowInterval> out(rows.size());
  for (int y = 0; y < height; ++y)
  {
    RowInterval merged;
    for (int source = std::max(0, y - margin); source <= std::min(height - 1, y + margin); ++source)
    {
      const RowInterval& row = rows[source];
      if (!row.isEmpty())
      {
        merged = merged.isEmpty() ? row : RowInterval{ std::min(merged.x0, row.x0), std::max(merged.x1, row.x1) };
      }
    }
    if (!merged.isEmpty())
    {
      out[y] = { std::max(0, merged.x0 - margin), std::min(width, merged.x1 + margin) };
    }
  }
  return out;
}

BruteForceRows bruteForce(const RandomCase& c, ScheduleTally& tally)
{
  const int ranks = int(c.boxes.size());
  const PixelRays rays(c.viewProjection, c.width, c.height);
  const double eps = 1e-9 * c.scale;
  BruteForceRows result;
  result.certain.resize(size_t(ranks) * c.height);
  result.possible.resize(size_t(ranks) * c.height);
  // Rows outside the viewport can reach into it through the margin, so cast them too.
  const int margin = c.margin;
  std::vector<RowInterval> certain(size_t(ranks) * (c.height + 2 * margin));
  std::vector<RowInterval> possible(certain.size());
  for (int y = -margin; y < c.height + margin; ++y)
  {
    for (int x = -margin; x < c.width + margin; ++x)
    {
      const Ray ray = rays.throughCentre(x, y);
      for (int rank = 0; rank < ranks; ++rank)
      {
        const Coverage cover = coverage(ray, c.boxes[rank], eps);
        const size_t index = size_t(rank) * (c.height + 2 * margin) + (y + margin);
        if (cover != Coverage::Outside)
        {
          possible[index] = extend(possible[index], x);
        }
        if (cover == Coverage::Inside)
        {
          certain[index] = extend(certain[index], x);
        }
        const bool inViewport = x >= 0 && y >= 0 && x < c.width && y < c.height;
        tally.ambiguous += inViewport && cover == Coverage::Ambiguous;
        tally.definite += inViewport && cover != Coverage::Ambiguous;
      }
    }
  }
  for (int rank = 0; rank < ranks; ++rank)
  {
    const auto first = size_t(rank) * (c.height + 2 * margin);
    std::vector<RowInterval> rowsCertain(certain.begin() + first, certain.begin() + first + c.height + 2 * margin);
    std::vector<RowInterval> rowsPossible(possible.begin() + first, possible.begin() + first + c.height + 2 * margin);
    const auto dilatedCertain = dilate(rowsCertain, c.height + 2 * margin, c.width, margin);
    const auto dilatedPossible = dilate(rowsPossible, c.height + 2 * margin, c.width, margin);
    for (int y = 0; y < c.height; ++y)
    {
      result.certain[size_t(rank) * c.height + y] = dilatedCertain[y + margin];
      result.possible[size_t(rank) * c.height + y] = dilatedPossible[y + margin];
    }
  }
  return result;
}

std::string describe(const RandomCase& c, int index)
{
  std::ostringstream out;
  out << "case " << index << ": " << c.width << "x" << c.height << ", " << c.boxes.size() << " boxes, "
      << c.camera << ", margin " << c.margin;
  return out.str();
}

std::string footprintsMatch(const RandomCase& c, const std::vector<Footprint>& footprints,
  const BruteForceRows& brute, const std::string& what)
{
  for (size_t rank = 0; rank < c.boxes.size(); ++rank)
  {
    for (int y = 0; y < c.height; ++y)
    {
      const RowInterval row = footprints[rank].row(y);
      const RowInterval certain = brute.certain[rank * c.height + y];
      const RowInterval possible = brute.possible[rank * c.height + y];
      const bool holdsCertain = certain.isEmpty() || (row.x0 <= certain.x0 && row.x1 >= certain.x1);
      const bool withinPossible = row.isEmpty() || (row.x0 >= possible.x0 && row.x1 <= possible.x1);
      if (!(holdsCertain && withinPossible))
      {
        return Problem() << what << ", rank " << rank << ", row " << y << ": footprint [" << row.x0 << "," << row.x1
        << ") certain [" << certain.x0 << "," << certain.x1 << ") possible [" << possible.x0 << ","
        << possible.x1 << ")";
      }
    }
  }
  return "";
}

// Every pixel's span cover set must be exactly the set of footprints holding it.
std::string spansMatchFootprints(const RandomCase& c, const std::vector<Footprint>& footprints,
  const Schedule& schedule, const std::string& what, ScheduleTally& tally)
{
  std::vector<int> counted(c.width);
  size_t next = 0;
  for (int y = 0; y < c.height; ++y)
  {
    std::fill(counted.begin(), counted.end(), 0);
    for (const Footprint& footprint : footprints)
    {
      const RowInterval row = footprint.row(y);
      for (int x = row.x0; x < row.x1; ++x)
      {
        ++counted[x];
      }
    }
    int32_t x = 0;
    for (; next < schedule.spans.size() && schedule.spans[next].y == y; ++next)
    {
      const Span& span = schedule.spans[next];
      if (!((span.x0) >= (x)))
      {
        return Problem() << what << ": spans overlap or are unsorted on row " << y;
      }
      if (!((span.x0) < (span.x1)))
      {
        return Problem() << what;
      }
      if (!((span.x1) <= (c.width)))
      {
        return Problem() << what;
      }
      for (; x < span.x0; ++x)
      {
        if (!((counted[x]) == (0)))
      {
        return Problem() << what << ": pixel (" << x << "," << y << ") covered but in no span";
      }
      }
      const int32_t* cover = schedule.cover(span);
      if (!(std::is_sorted(cover, cover + span.coverCount)))
      {
        return Problem() << what;
      }
      if (!(std::find(cover, cover + span.coverCount, span.compositor) != cover + span.coverCount))
      {
        return Problem() << what;
      }
      for (uint32_t i = 0; i < span.coverCount; ++i)
      {
        const RowInterval row = footprints[cover[i]].row(y);
        if (!(row.x0 <= span.x0 && span.x1 <= row.x1))
      {
        return Problem() << what << ": rank " << cover[i] << " does not cover its span";
      }
      }
      for (; x < span.x1; ++x)
      {
        if (!((counted[x]) == (int(span.coverCount))))
      {
        return Problem() << what << ": pixel (" << x << "," << y << ")";
      }
      }
      tally.coveredPixels += span.length();
      tally.overlapSpans += span.coverCount >= 2;
    }
    for (; x < c.width; ++x)
    {
      if (!((counted[x]) == (0)))
      {
        return Problem() << what << ": pixel (" << x << "," << y << ") covered but in no span";
      }
    }
  }
  if (!((next) == (schedule.spans.size())))
      {
        return Problem() << what << ": spans outside the viewport";
      }
  return "";
}

// A rank that builds only its own spans, from footprints restricted to its own rows, must get the
// host's spans that it covers, identical to the pixel and the same compositor.
std::string localSchedulesAgree(const RandomCase& c, const Schedule& full, const std::string& what)
{
  const AssignmentPolicy policy = AssignmentPolicy::paper();
  FrameScheduler scheduler;
  const ViewGeometry view{ c.width, c.height, c.viewProjection, c.margin };
  for (int32_t rank = 0; rank < int32_t(c.boxes.size()); ++rank)
  {
    scheduler.compute(c.boxes, view, rank, false, policy);
    const Schedule& local = scheduler.schedule();
    size_t next = 0;
    for (const Span& span : full.spans)
    {
      if (!full.covers(span, rank))
      {
        continue;
      }
      if (!((next) < (local.spans.size())))
      {
        return Problem() << what << ": rank " << rank << " lacks a span";
      }
      const Span& mine = local.spans[next++];
      if (!(mine.y == span.y && mine.x0 == span.x0 && mine.x1 == span.x1 && mine.compositor == span.compositor &&
        mine.coverCount == span.coverCount))
      {
        return Problem() << what << ": rank " << rank << " span at row " << mine.y << " [" << mine.x0 << "," << mine.x1
        << ") differs from the host's [" << span.x0 << "," << span.x1 << ") on row " << span.y;
      }
      if (!(std::equal(full.cover(span), full.cover(span) + span.coverCount, local.cover(mine))))
      {
        return Problem() << what;
      }
    }
    if (!((next) == (local.spans.size())))
      {
        return Problem() << what << ": rank " << rank << " has spans it does not cover";
      }
  }
  return "";
}

} // namespace

std::string sameSchedule(const Schedule& expected, const Schedule& actual)
{
  if (expected.spans.size() != actual.spans.size())
  {
    return "span counts differ";
  }
  // Cover sets are compared by their ranks: where a span's set is stored is the builder's choice.
  for (size_t i = 0; i < expected.spans.size(); ++i)
  {
    const Span& a = expected.spans[i];
    const Span& b = actual.spans[i];
    if (a.y != b.y || a.x0 != b.x0 || a.x1 != b.x1 || a.coverCount != b.coverCount || a.compositor != b.compositor ||
      !std::equal(expected.cover(a), expected.cover(a) + a.coverCount, actual.cover(b)))
    {
      return "span " + std::to_string(i) + " on row " + std::to_string(a.y) + " differs";
    }
  }
  return "";
}

std::string checkScheduleCase(const RandomCase& c, int index, ScheduleTally& tally)
{
  const std::string what = describe(c, index);
  std::vector<Polygon> hulls;
  std::vector<Footprint> footprints(c.boxes.size());
  for (size_t rank = 0; rank < c.boxes.size(); ++rank)
  {
    hulls.push_back(projectBox(c.boxes[rank], c.viewProjection, c.width, c.height));
    footprints[rank].rasterize(hulls[rank], c.width, c.height, c.margin, { 0, c.height });
  }
  const BruteForceRows brute = bruteForce(c, tally);
  std::string problem = footprintsMatch(c, footprints, brute, what);
  if (!problem.empty())
  {
    return problem;
  }
  Schedule full;
  ScheduleBuilder builder;
  builder.build(footprints, ScheduleBuilder::AllRanks, AssignmentPolicy::paper(), full);
  problem = spansMatchFootprints(c, footprints, full, what, tally);
  if (!problem.empty())
  {
    return problem;
  }
  Schedule readable;
  ScheduleBuilder(ScheduleBuilder::Sweep::Readable)
    .build(footprints, ScheduleBuilder::AllRanks, AssignmentPolicy::paper(), readable);
  problem = sameSchedule(readable, full);
  if (!problem.empty())
  {
    return what + ": the readable and fast sweeps differ: " + problem;
  }
  problem = localSchedulesAgree(c, full, what);
  tally.cases += problem.empty();
  return problem;
}

bool hostFinishesSpan(const Schedule& schedule, const Span& span, int host, bool hostAware, bool orderFree,
  const std::vector<int>& orderPosition)
{
  if (!hostAware || span.coverCount < 2 || span.compositor == host)
  {
    return false;
  }
  bool covered = false, farthest = true;
  for (uint32_t i = 0; i < span.coverCount; ++i)
  {
    const int rank = schedule.cover(span)[i];
    covered = covered || rank == host;
    farthest = farthest && orderPosition[size_t(rank)] <= orderPosition[size_t(host)];
  }
  return covered && (farthest || orderFree);
}

} // namespace slic::testing
