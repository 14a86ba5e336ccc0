// SLIC's footprints and spans against a brute-force per-pixel coverage count. The reference casts
// a ray through every pixel centre into every box, sharing no code with projection, hulls or scan
// conversion; pixels whose ray grazes a box within a tolerance may go either way.
#include "RandomCases.h"
#include "Rays.h"
#include "geometry/Projection.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"
#include "schedule/Schedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

using namespace slic;
using namespace slic::testing;

namespace
{
struct Tally
{
  int64_t definite = 0;
  int64_t ambiguous = 0;
  int64_t coveredPixels = 0;
  int64_t overlapSpans = 0;
  int64_t cases = 0;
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

BruteForceRows bruteForce(const RandomCase& c, Tally& tally)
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

void expectFootprintsMatch(const RandomCase& c, const std::vector<Footprint>& footprints,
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
      ASSERT_TRUE(holdsCertain && withinPossible)
        << what << ", rank " << rank << ", row " << y << ": footprint [" << row.x0 << "," << row.x1
        << ") certain [" << certain.x0 << "," << certain.x1 << ") possible [" << possible.x0 << ","
        << possible.x1 << ")";
    }
  }
}

// Every pixel's span cover set must be exactly the set of footprints holding it.
void expectSpansMatchFootprints(const RandomCase& c, const std::vector<Footprint>& footprints,
  const Schedule& schedule, const std::string& what, Tally& tally)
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
      ASSERT_GE(span.x0, x) << what << ": spans overlap or are unsorted on row " << y;
      ASSERT_LT(span.x0, span.x1) << what;
      ASSERT_LE(span.x1, c.width) << what;
      for (; x < span.x0; ++x)
      {
        ASSERT_EQ(counted[x], 0) << what << ": pixel (" << x << "," << y << ") covered but in no span";
      }
      const int32_t* cover = schedule.cover(span);
      ASSERT_TRUE(std::is_sorted(cover, cover + span.coverCount)) << what;
      ASSERT_TRUE(std::find(cover, cover + span.coverCount, span.compositor) != cover + span.coverCount) << what;
      for (uint32_t i = 0; i < span.coverCount; ++i)
      {
        const RowInterval row = footprints[cover[i]].row(y);
        ASSERT_TRUE(row.x0 <= span.x0 && span.x1 <= row.x1) << what << ": rank " << cover[i] << " does not cover its span";
      }
      for (; x < span.x1; ++x)
      {
        ASSERT_EQ(counted[x], int(span.coverCount)) << what << ": pixel (" << x << "," << y << ")";
      }
      tally.coveredPixels += span.length();
      tally.overlapSpans += span.coverCount >= 2;
    }
    for (; x < c.width; ++x)
    {
      ASSERT_EQ(counted[x], 0) << what << ": pixel (" << x << "," << y << ") covered but in no span";
    }
  }
  ASSERT_EQ(next, schedule.spans.size()) << what << ": spans outside the viewport";
}

// A rank that builds only its own spans, from footprints restricted to its own rows, must get the
// host's spans that it covers, identical to the pixel and the same compositor.
void expectLocalSchedulesAgree(const RandomCase& c, const Schedule& full, const std::string& what)
{
  const PaperAssignment policy;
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
      ASSERT_LT(next, local.spans.size()) << what << ": rank " << rank << " lacks a span";
      const Span& mine = local.spans[next++];
      ASSERT_TRUE(mine.y == span.y && mine.x0 == span.x0 && mine.x1 == span.x1 && mine.compositor == span.compositor &&
        mine.coverCount == span.coverCount)
        << what << ": rank " << rank << " span at row " << mine.y << " [" << mine.x0 << "," << mine.x1
        << ") differs from the host's [" << span.x0 << "," << span.x1 << ") on row " << span.y;
      ASSERT_TRUE(std::equal(full.cover(span), full.cover(span) + span.coverCount, local.cover(mine))) << what;
    }
    ASSERT_EQ(next, local.spans.size()) << what << ": rank " << rank << " has spans it does not cover";
  }
}

void checkCase(const RandomCase& c, int index, Tally& tally)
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
  expectFootprintsMatch(c, footprints, brute, what);
  if (::testing::Test::HasFatalFailure())
  {
    return;
  }
  Schedule full;
  ScheduleBuilder builder;
  builder.build(footprints, ScheduleBuilder::AllRanks, PaperAssignment(), full);
  expectSpansMatchFootprints(c, footprints, full, what, tally);
  if (::testing::Test::HasFatalFailure())
  {
    return;
  }
  expectLocalSchedulesAgree(c, full, what);
  ++tally.cases;
}
} // namespace

TEST(Schedule, FootprintsAndSpansEqualBruteForceCoverageOnTenThousandRandomCases)
{
  RandomCaseGenerator generator(20031020);
  Tally tally;
  for (int index = 0; index < 10000 && !HasFatalFailure(); ++index)
  {
    checkCase(generator.next(160 * 160), index, tally);
  }
  EXPECT_EQ(tally.cases, 10000);
  // The tolerance band must stay a thin boundary, or the comparison would prove nothing.
  EXPECT_LT(double(tally.ambiguous), 0.002 * double(tally.definite));
  EXPECT_GT(tally.coveredPixels, 1000000);
  EXPECT_GT(tally.overlapSpans, 100000);
  std::printf("%lld pixel-box tests, %lld within the tolerance band; %lld covered pixels, %lld overlap spans\n",
    (long long)tally.definite, (long long)tally.ambiguous, (long long)tally.coveredPixels,
    (long long)tally.overlapSpans);
}

TEST(Schedule, LargeAndDegenerateViewports)
{
  RandomCaseGenerator generator(1234);
  Tally tally;
  const int sizes[][2] = { { 1, 1 }, { 997, 1 }, { 1, 997 }, { 2048, 2048 }, { 2048, 2048 }, { 1024, 1024 } };
  int index = 0;
  for (const auto& size : sizes)
  {
    for (int repeat = 0; repeat < (size[0] * size[1] > 1000000 ? 1 : 40) && !HasFatalFailure(); ++repeat)
    {
      RandomCase c = generator.next(1);
      c.width = size[0];
      c.height = size[1];
      if (c.width * c.height > 1000000 && c.boxes.size() > 12)
      {
        c.boxes.resize(12); // keep the brute force affordable; missing boxes are just fewer ranks
      }
      // The camera was drawn for a 1x1 viewport; redraw it for this aspect ratio.
      std::vector<Box> nonEmpty;
      for (const Box& box : c.boxes)
      {
        if (!box.isEmpty())
        {
          nonEmpty.push_back(box);
        }
      }
      if (nonEmpty.empty())
      {
        continue;
      }
      Box domain = nonEmpty.front();
      for (const Box& box : nonEmpty)
      {
        domain.min = domain.min.cwiseMin(box.min);
        domain.max = domain.max.cwiseMax(box.max);
      }
      c.viewProjection = generator.randomCamera(nonEmpty, domain, c.width, c.height, c.camera);
      checkCase(c, index++, tally);
    }
  }
  EXPECT_LT(double(tally.ambiguous), 0.002 * double(tally.definite));
}

TEST(Schedule, PaperRuleAssignsWithinTheCoverSet)
{
  const PaperAssignment policy;
  const int32_t cover[] = { 3, 7, 9 };
  Span span;
  span.coverCount = 3;
  for (span.y = 0; span.y < 50; ++span.y)
  {
    for (span.x0 = 0; span.x0 < 50; ++span.x0)
    {
      const int32_t expected = cover[((uint64_t(span.x0) + span.y) * 1000003u) % 3];
      ASSERT_EQ(policy.assign(span, cover), expected);
    }
  }
}

// The host-aware rule against the byte counts it is defined by: with the host among k covers,
// blending on the host costs k - 1 pieces into it and k - 1 in total; elsewhere one result into
// it and k in total. It must pick the host exactly when that lowers the total without raising
// the host's ingress, and otherwise a cover the paper's rule could pick.
TEST(Schedule, HostAwareRuleLowersTotalBytesOnlyWithoutRaisingHostIngress)
{
  const int32_t host = 4;
  const HostAwareAssignment policy(host);
  const PaperAssignment paper;
  const std::vector<std::vector<int32_t>> covers = { { 1, 4 }, { 4, 9 }, { 2, 3 }, { 0, 4, 5 }, { 1, 2, 4, 8 },
    { 3, 5, 7 }, { 4, 5, 6, 7, 8, 9, 10 } };
  int hostChoices = 0;
  for (const auto& cover : covers)
  {
    Span span;
    span.coverCount = uint32_t(cover.size());
    const bool hostCovers = std::find(cover.begin(), cover.end(), host) != cover.end();
    for (span.y = 0; span.y < 40; ++span.y)
    {
      for (span.x0 = 0; span.x0 < 40; span.x0 += 3)
      {
        const int32_t chosen = policy.assign(span, cover.data());
        ASSERT_NE(std::find(cover.begin(), cover.end(), chosen), cover.end());
        const uint64_t k = cover.size();
        const uint64_t hostIngressThere = k - 1, hostIngressElsewhere = 1;
        const bool hostIsBetter = hostCovers && k - 1 < k && hostIngressThere <= hostIngressElsewhere;
        EXPECT_EQ(chosen == host, hostIsBetter) << "k = " << k;
        if (!hostCovers)
        {
          EXPECT_EQ(chosen, paper.assign(span, cover.data()));
        }
        hostChoices += chosen == host;
      }
    }
  }
  EXPECT_GT(hostChoices, 0);
}
