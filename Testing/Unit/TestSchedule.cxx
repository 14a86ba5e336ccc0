// SLIC's footprints and spans against a brute-force per-pixel coverage count (ScheduleCheck.h),
// and the assignment rules.
#include "ScheduleCheck.h"
#include "geometry/Projection.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/ScheduleBuilder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>


using namespace slic;
using namespace slic::testing;

namespace
{
// Every rank's schedule and the host's, from one fast builder reused throughout (as in a run),
// against the readable sweep's, under both policies.
void expectFastSweepMatchesReadable(const std::vector<Footprint>& footprints, ScheduleBuilder& builder,
  const std::string& what)
{
  ScheduleBuilder readable(ScheduleBuilder::Sweep::Readable);
  const AssignmentPolicy paper = AssignmentPolicy::paper();
  const AssignmentPolicy hostAware = AssignmentPolicy::hostAware(int32_t(footprints.size()) / 2);
  Schedule expected, actual;
  for (const AssignmentPolicy& policy : { paper, hostAware })
  {
    for (int32_t rank = ScheduleBuilder::AllRanks; rank < int32_t(footprints.size()); ++rank)
    {
      readable.build(footprints, rank, policy, expected);
      builder.build(footprints, rank, policy, actual);
      ASSERT_EQ(sameSchedule(expected, actual), "") << what << ", rank " << rank;
    }
  }
}
} // namespace

TEST(Schedule, FastSweepEqualsTheReadableSweepOnRandomCases)
{
  RandomCaseGenerator generator(6);
  ScheduleBuilder builder;
  for (int index = 0; index < 1500 && !HasFatalFailure(); ++index)
  {
    const RandomCase c = generator.next(120 * 120);
    std::vector<Footprint> footprints(c.boxes.size());
    for (size_t rank = 0; rank < c.boxes.size(); ++rank)
    {
      footprints[rank].rasterize(projectBox(c.boxes[rank], c.viewProjection, c.width, c.height), c.width,
        c.height, c.margin, { 0, c.height });
    }
    expectFastSweepMatchesReadable(footprints, builder, "case " + std::to_string(index) + " (" + c.camera + ")");
  }
}

// Many ranks (several bit words, cover sets past the fixed-size path), crossing edges (events that
// reorder from row to row) and gaps (footprints with empty rows inside their range).
TEST(Schedule, FastSweepEqualsTheReadableSweepWithManyOverlappingRanks)
{
  std::mt19937 random(9);
  ScheduleBuilder builder;
  for (int trial = 0; trial < 40 && !HasFatalFailure(); ++trial)
  {
    const int ranks = 1 + trial * 5, width = 90, height = 70;
    std::uniform_real_distribution<double> x(-20.0, width + 20.0), y(-20.0, height + 20.0);
    std::vector<Footprint> footprints(ranks);
    for (int rank = 0; rank < ranks; ++rank)
    {
      std::vector<Point2> points(3 + rank % 4);
      for (Point2& p : points)
      {
        p = { x(random), y(random) };
      }
      if (rank % 6 == 0)
      {
        points = { { x(random), 10.0 }, { x(random), 60.0 }, { points[0].x() + 0.3, 35.0 } }; // slivers
      }
      footprints[rank].rasterize(convexHull(points), width, height, trial % 3 == 0 ? 1 : 0, { 0, height });
    }
    expectFastSweepMatchesReadable(footprints, builder, "trial " + std::to_string(trial));
  }
}

TEST(Schedule, PaperRuleMatchesItsFormulaForEveryCoverCountAndKey)
{
  std::mt19937_64 random(5);
  std::uniform_int_distribution<int32_t> anyInt(std::numeric_limits<int32_t>::min(),
    std::numeric_limits<int32_t>::max());
  std::uniform_int_distribution<int32_t> pixel(0, 1 << 16);
  std::vector<int32_t> cover(40);
  for (size_t i = 0; i < cover.size(); ++i)
  {
    cover[i] = int32_t(3 * i + 1);
  }
  const AssignmentPolicy policy = AssignmentPolicy::paper();
  for (int trial = 0; trial < 200000; ++trial)
  {
    Span span;
    span.coverCount = 2 + trial % 38;
    span.x0 = trial % 4 == 0 ? anyInt(random) : pixel(random);
    span.y = trial % 4 == 0 ? anyInt(random) : pixel(random);
    const uint64_t key = uint64_t(span.x0) + uint64_t(span.y);
    const int32_t expected = cover[(key * AssignmentPolicy::Prime) % span.coverCount];
    ASSERT_EQ(policy.assign(span, cover.data()), expected) << span.x0 << " " << span.y << " " << span.coverCount;
  }
}

// assignSpans, the rules' fast path over a schedule, against assign() span by span (the owner for
// k = 1): random sorted cover sets of 1 to 12 ranks out of 16, with and without the host, for a
// host at either end of the ranks and inside them, at pixel keys and at keys that wrap.
TEST(Schedule, AssignSpansEqualsAssignSpanBySpan)
{
  std::mt19937_64 random(11);
  std::uniform_int_distribution<int32_t> anyInt(std::numeric_limits<int32_t>::min(),
    std::numeric_limits<int32_t>::max());
  std::uniform_int_distribution<int32_t> pixel(0, 1 << 12);
  const int32_t ranks = 16;
  std::vector<int32_t> all(ranks);
  for (int32_t rank = 0; rank < ranks; ++rank)
  {
    all[size_t(rank)] = rank;
  }
  for (const int32_t host : { 0, 7, ranks - 1 })
  {
    Schedule schedule;
    int hostCovers = 0;
    for (int i = 0; i < 20000; ++i)
    {
      Span span;
      span.coverCount = 1 + uint32_t(i % 12);
      span.x0 = i % 5 == 0 ? anyInt(random) : pixel(random);
      span.y = i % 5 == 0 ? anyInt(random) : pixel(random);
      span.coverBegin = uint32_t(schedule.coverRanks.size());
      std::shuffle(all.begin(), all.end(), random);
      std::vector<int32_t> cover(all.begin(), all.begin() + span.coverCount);
      std::sort(cover.begin(), cover.end());
      hostCovers += std::binary_search(cover.begin(), cover.end(), host);
      schedule.coverRanks.insert(schedule.coverRanks.end(), cover.begin(), cover.end());
      schedule.spans.push_back(span);
    }
    ASSERT_GT(hostCovers, 1000); // the spans the host covers, where the rules differ
    for (const AssignmentPolicy& policy : { AssignmentPolicy::paper(), AssignmentPolicy::hostAware(host) })
    {
      policy.assignSpans(schedule, 0);
      for (const Span& span : schedule.spans)
      {
        const int32_t* cover = schedule.cover(span);
        const int32_t expected = span.coverCount == 1 ? cover[0] : policy.assign(span, cover);
        ASSERT_EQ(span.compositor, expected) << "host " << host << ", k = " << span.coverCount << ", x0 "
                                             << span.x0 << ", y " << span.y;
      }
    }
  }
}

TEST(Schedule, FootprintsAndSpansEqualBruteForceCoverageOnTenThousandRandomCases)
{
  RandomCaseGenerator generator(20031020);
  ScheduleTally tally;
  for (int index = 0; index < 10000 && !HasFatalFailure(); ++index)
  {
    ASSERT_EQ(checkScheduleCase(generator.next(160 * 160), index, tally), "");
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
  ScheduleTally tally;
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
      if (!generator.redrawCamera(c))
      {
        continue;
      }
      ASSERT_EQ(checkScheduleCase(c, index++, tally), "");
    }
  }
  EXPECT_LT(double(tally.ambiguous), 0.002 * double(tally.definite));
}

TEST(Schedule, PaperRuleAssignsWithinTheCoverSet)
{
  const AssignmentPolicy policy = AssignmentPolicy::paper();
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
  const AssignmentPolicy policy = AssignmentPolicy::hostAware(host);
  const AssignmentPolicy paper = AssignmentPolicy::paper();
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
