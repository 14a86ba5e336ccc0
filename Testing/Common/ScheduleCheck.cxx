#include "ScheduleCheck.h"

#include "Rays.h"
#include "geometry/Projection.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"
#include "schedule/ScheduleBuilder.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// Per rank and row: the columns certainly covered and the columns possibly covered.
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

// The pixels within margin (in the maximum norm) of the given pixels, as whole-pixel steps: each
// lies within margin of a pixel centre that the hull holds, so the footprint must hold them all.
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

// Whether the square of half-side r around p meets the closed convex polygon: whether no axis
// separates them, among the square's two and the polygon's edge normals.
bool squareMeetsPolygon(const Point2& p, double r, const Polygon& hull)
{
  const auto separates = [&](const Point2& axis) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const Point2& vertex : hull)
    {
      low = std::min(low, axis.dot(vertex));
      high = std::max(high, axis.dot(vertex));
    }
    const double centre = axis.dot(p), half = r * (std::abs(axis.x()) + std::abs(axis.y()));
    return high < centre - half || low > centre + half;
  };
  if (hull.empty() || separates(Point2(1.0, 0.0)) || separates(Point2(0.0, 1.0)))
  {
    return false;
  }
  for (size_t i = 0; i < hull.size(); ++i)
  {
    const Point2 edge = hull[(i + 1) % hull.size()] - hull[i];
    const double length = edge.norm();
    if (length > 0.0 && separates(Point2(-edge.y(), edge.x()) / length))
    {
      return false;
    }
  }
  return true;
}

// The footprint's definition for a margin, pixel by pixel: the centres within margin +
// MarginSlackPixels of the hull, less (certain) or more (possible) a rounding tolerance.
BruteForceRows dilatedHull(const RandomCase& c, const std::vector<Polygon>& hulls)
{
  BruteForceRows result;
  result.certain.resize(hulls.size() * c.height);
  result.possible.resize(hulls.size() * c.height);
  const double reach = c.margin + MarginSlackPixels;
  for (size_t rank = 0; rank < hulls.size(); ++rank)
  {
    double largest = 1.0;
    for (const Point2& vertex : hulls[rank])
    {
      largest = std::max(largest, vertex.cwiseAbs().maxCoeff());
    }
    const double tolerance = 1e-9 * largest;
    for (int y = 0; y < c.height; ++y)
    {
      for (int x = 0; x < c.width; ++x)
      {
        const Point2 centre(x + 0.5, y + 0.5);
        const size_t index = rank * c.height + y;
        if (squareMeetsPolygon(centre, reach - tolerance, hulls[rank]))
        {
          result.certain[index] = extend(result.certain[index], x);
        }
        if (squareMeetsPolygon(centre, reach + tolerance, hulls[rank]))
        {
          result.possible[index] = extend(result.possible[index], x);
        }
      }
    }
  }
  return result;
}

// The ray cast through every pixel centre within margin of the viewport: the covered pixels
// before any margin (rows -margin .. height + margin of each rank, in that order).
BruteForceRows castRays(const RandomCase& c, ScheduleTally& tally)
{
  const int ranks = int(c.boxes.size());
  const PixelRays rays(c.viewProjection, c.width, c.height);
  const double eps = 1e-9 * c.scale;
  const int margin = c.margin;
  const int rows = c.height + 2 * margin;
  BruteForceRows result;
  result.certain.resize(size_t(ranks) * rows);
  result.possible.resize(result.certain.size());
  for (int y = -margin; y < c.height + margin; ++y)
  {
    for (int x = -margin; x < c.width + margin; ++x)
    {
      const Ray ray = rays.throughCentre(x, y);
      for (int rank = 0; rank < ranks; ++rank)
      {
        const Coverage cover = coverage(ray, c.boxes[rank], eps);
        const size_t index = size_t(rank) * rows + (y + margin);
        if (cover != Coverage::Outside)
        {
          result.possible[index] = extend(result.possible[index], x);
        }
        if (cover == Coverage::Inside)
        {
          result.certain[index] = extend(result.certain[index], x);
        }
        const bool inViewport = x >= 0 && y >= 0 && x < c.width && y < c.height;
        tally.ambiguous += inViewport && cover == Coverage::Ambiguous;
        tally.definite += inViewport && cover != Coverage::Ambiguous;
      }
    }
  }
  return result;
}

// castRays' rows dilated by margin, clipped to the viewport: rows 0 .. height of each rank.
std::vector<RowInterval> viewportRows(const RandomCase& c, const std::vector<RowInterval>& cast, int margin)
{
  const int rows = c.height + 2 * c.margin;
  std::vector<RowInterval> out(c.boxes.size() * c.height);
  for (size_t rank = 0; rank < c.boxes.size(); ++rank)
  {
    const std::vector<RowInterval> own(cast.begin() + rank * rows, cast.begin() + (rank + 1) * rows);
    const std::vector<RowInterval> dilated = dilate(own, rows, c.width, margin);
    std::copy(dilated.begin() + c.margin, dilated.begin() + c.margin + c.height, out.begin() + rank * c.height);
  }
  return out;
}

std::string describe(const RandomCase& c, int index)
{
  std::ostringstream out;
  out << "case " << index << ": " << c.width << "x" << c.height << ", " << c.boxes.size() << " boxes, "
      << c.camera << ", margin " << c.margin;
  return out.str();
}

// "" when every rank's footprint holds the certain columns of each row and lies within the
// possible ones.
std::string footprintsWithin(const RandomCase& c, const std::vector<Footprint>& footprints,
  const std::vector<RowInterval>& certain, const std::vector<RowInterval>& possible, const std::string& what)
{
  for (size_t rank = 0; rank < footprints.size(); ++rank)
  {
    for (int y = 0; y < c.height; ++y)
    {
      const RowInterval row = footprints[rank].row(y);
      const RowInterval least = certain[rank * c.height + y];
      const RowInterval most = possible[rank * c.height + y];
      const bool holdsCertain = least.isEmpty() || (row.x0 <= least.x0 && row.x1 >= least.x1);
      const bool withinPossible = row.isEmpty() || (row.x0 >= most.x0 && row.x1 <= most.x1);
      if (!(holdsCertain && withinPossible))
      {
        return Problem() << what << ", rank " << rank << ", row " << y << ": footprint [" << row.x0 << "," << row.x1
                         << ") certain [" << least.x0 << "," << least.x1 << ") possible [" << most.x0 << ","
                         << most.x1 << ")";
      }
    }
  }
  return "";
}

// The hulls' footprints without a margin against the ray cast, which shares no code with
// projection or hulls; with the margin, against the dilation of the cast's covered pixels (which
// the footprint must hold) and the margin's definition on the hulls (pixel by pixel).
std::string footprintsMatch(const RandomCase& c, const std::vector<Polygon>& hulls,
  const std::vector<Footprint>& footprints, ScheduleTally& tally, const std::string& what)
{
  const BruteForceRows cast = castRays(c, tally);
  std::vector<Footprint> undilated(hulls.size());
  for (size_t rank = 0; rank < hulls.size(); ++rank)
  {
    undilated[rank].rasterize(hulls[rank], c.width, c.height, 0, { 0, c.height });
  }
  std::string problem = footprintsWithin(
    c, undilated, viewportRows(c, cast.certain, 0), viewportRows(c, cast.possible, 0), what + " (no margin)");
  if (!problem.empty() || c.margin == 0)
  {
    return problem;
  }
  const BruteForceRows dilated = dilatedHull(c, hulls);
  problem = footprintsWithin(c, footprints, viewportRows(c, cast.certain, c.margin), dilated.possible, what);
  return problem.empty() ? footprintsWithin(c, footprints, dilated.certain, dilated.possible, what) : problem;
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
  std::string problem = footprintsMatch(c, hulls, footprints, tally, what);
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
