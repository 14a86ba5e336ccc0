// SLIC's footprints and spans against a brute-force per-pixel coverage count (ScheduleCheck.h),
// and the assignment rules.
#include "ScheduleCheck.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/Schedule.h"

#include <gtest/gtest.h>

#include <algorithm>


using namespace slic;
using namespace slic::testing;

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
