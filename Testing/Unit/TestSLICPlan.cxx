// SLIC's exchange plan, without MPI: on random problems, every rank's plan is built from its own
// schedule alone, as in a frame, and the plans must fit together as messages would: what a rank
// packs for a peer is what that peer expects, span for span in the same order; every overlap span
// is blended once, by its compositor, from pieces in visibility order; the host assembles every
// span once; and the bytes planned are those the host's schedule predicts. Under the host-aware
// rule the host finishes the spans where its piece is the fold's last, worked out here from the
// covers and the order alone.
#include "RandomCases.h"
#include "ScheduleCheck.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"
#include "strategy/SLICPlan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <tuple>

using namespace slic;
using namespace slic::testing;

namespace
{
struct Frame
{
  std::vector<FrameScheduler> schedulers;
  std::vector<SLICPlan> plans;
  std::vector<int> orderPosition;
  int host = 0;
  AssignmentRule rule = AssignmentRule::Paper;
  bool orderFree = false; // z-buffer mode
};

void planEveryRank(const RandomCase& c, int host, bool hostAware, const RangeCodec& codec, std::mt19937_64& random,
  Frame& frame)
{
  const int ranks = int(c.boxes.size());
  const ViewGeometry view{ c.width, c.height, c.viewProjection, c.margin };
  const AssignmentPolicy paper = AssignmentPolicy::paper();
  const AssignmentPolicy aware = AssignmentPolicy::hostAware(host);
  frame.host = host;
  frame.rule = hostAware ? AssignmentRule::HostAware : AssignmentRule::Paper;
  frame.orderFree = codec.layout().hasDepth();
  frame.orderPosition.resize(size_t(ranks));
  std::iota(frame.orderPosition.begin(), frame.orderPosition.end(), 0);
  std::shuffle(frame.orderPosition.begin(), frame.orderPosition.end(), random); // any order will do
  frame.schedulers.resize(size_t(ranks));
  frame.plans.resize(size_t(ranks));
  for (int rank = 0; rank < ranks; ++rank)
  {
    frame.schedulers[rank].compute(c.boxes, view, rank, rank == host,
      hostAware ? aware : paper);
    planSLICExchange(frame.schedulers[rank].schedule(), rank, host, ranks, frame.rule, codec, frame.orderPosition,
      frame.plans[rank]);
  }
}

// The pixel counts of the spans a rank packs for a peer, in packing order.
std::vector<uint32_t> packedLengths(const Frame& frame, int from, int to)
{
  std::vector<uint32_t> lengths;
  for (const SLICPlan::OwnSpan& own : frame.plans[from].ownSpans)
  {
    if (own.sendTo == to)
    {
      lengths.push_back(uint32_t(frame.schedulers[from].schedule().spans[own.span].length()));
    }
  }
  return lengths;
}

std::vector<uint32_t> slotLengths(const std::vector<SLICPlan::Slot>& slots)
{
  std::vector<uint32_t> lengths;
  for (const SLICPlan::Slot& slot : slots)
  {
    lengths.push_back(slot.pixels);
  }
  return lengths;
}

std::vector<uint32_t> resultLengths(const Frame& frame, int from)
{
  std::vector<uint32_t> lengths;
  for (const SLICPlan::BlendJob& job : frame.plans[from].blendJobs)
  {
    if (job.sendsResult)
    {
      lengths.push_back(uint32_t(frame.schedulers[from].schedule().spans[job.span].length()));
    }
  }
  return lengths;
}

void expectMessagesFit(const Frame& frame, const RangeCodec& codec, const std::string& what)
{
  const int ranks = int(frame.plans.size());
  for (int a = 0; a < ranks; ++a)
  {
    for (int b = 0; b < ranks; ++b)
    {
      if (a == b)
      {
        continue;
      }
      const std::vector<uint32_t> packed = packedLengths(frame, a, b);
      EXPECT_EQ(packed, slotLengths(frame.plans[b].pieceSlots[a])) << what << ": pieces " << a << " -> " << b;
      size_t bytes = 0;
      for (const uint32_t pixels : packed)
      {
        bytes += codec.capacity(pixels);
      }
      EXPECT_EQ(frame.plans[a].pieceSendCapacity[b], bytes) << what;
      EXPECT_EQ(frame.plans[a].pieceSendCapacity[b], frame.plans[b].pieceReceiveCapacity[a]) << what;
    }
    if (a != frame.host)
    {
      const SLICPlan& host = frame.plans[frame.host];
      EXPECT_EQ(resultLengths(frame, a), slotLengths(host.resultSlots[a])) << what << ": results from " << a;
      EXPECT_EQ(frame.plans[a].resultSendCapacity, host.resultReceiveCapacity[a]) << what;
    }
  }
}

// Against the host's schedule, which holds every span: who blends, who assembles, and the bytes.
// Returns how many spans the host finished.
size_t expectTheHostsScheduleIsHonoured(const Frame& frame, const RangeCodec& codec, const std::string& what)
{
  const Schedule& all = frame.schedulers[frame.host].schedule();
  const SLICPlan& host = frame.plans[frame.host];
  std::vector<int> assembled(all.spans.size(), 0), blendedOnHost(all.spans.size(), 0);
  std::vector<bool> finishedOnHost(all.spans.size(), false);
  for (const SLICPlan::AssemblyJob& job : host.assemblyJobs)
  {
    ++assembled[job.span];
    finishedOnHost[job.span] = job.ownPieceBehind;
  }
  for (const SLICPlan::BlendJob& job : host.blendJobs)
  {
    ++blendedOnHost[job.span];
  }
  size_t predicted = 0, blends = 0, finished = 0;
  std::vector<uint32_t> expectedPieces(all.spans.size(), 0);
  for (size_t s = 0; s < all.spans.size(); ++s)
  {
    const Span& span = all.spans[s];
    const size_t bytes = codec.capacity(span.length());
    const bool hostBlends = span.coverCount >= 2 && span.compositor == frame.host;
    const bool hostFinishes = hostFinishesSpan(
      all, span, frame.host, frame.rule == AssignmentRule::HostAware, frame.orderFree, frame.orderPosition);
    EXPECT_EQ(assembled[s] + blendedOnHost[s], 1) << what << ": span " << s << " reaches the final image once";
    EXPECT_EQ(blendedOnHost[s], hostBlends ? 1 : 0) << what;
    EXPECT_EQ(finishedOnHost[s], hostFinishes) << what << ": span " << s << " finished on the host";
    const bool hostOwnsIt = span.coverCount == 1 && all.cover(span)[0] == frame.host;
    // An overlap span: its pieces but the compositor's travel, less the host's where the host
    // finishes it, and a result unless the host blends it.
    const size_t transfers = span.coverCount - 1 - (hostFinishes ? 1 : 0) + (hostBlends ? 0 : 1);
    predicted += span.coverCount == 1 ? (hostOwnsIt ? 0 : bytes) : transfers * bytes;
    blends += span.coverCount >= 2 ? 1 : 0;
    finished += hostFinishes ? 1 : 0;
    expectedPieces[s] = span.coverCount - (hostFinishes ? 1 : 0);
  }
  size_t planned = 0, planBlends = 0;
  for (int rank = 0; rank < int(frame.plans.size()); ++rank)
  {
    const SLICPlan& plan = frame.plans[rank];
    planned += std::accumulate(plan.pieceSendCapacity.begin(), plan.pieceSendCapacity.end(), size_t{ 0 }) +
      plan.resultSendCapacity;
    planBlends += plan.blendJobs.size();
    for (const SLICPlan::BlendJob& job : plan.blendJobs)
    {
      const Span& span = frame.schedulers[rank].schedule().spans[job.span];
      EXPECT_EQ(span.compositor, rank) << what;
      const auto hostSpan = std::lower_bound(all.spans.begin(), all.spans.end(), span,
        [](const Span& a, const Span& b) { return std::tie(a.y, a.x0) < std::tie(b.y, b.x0); });
      const bool found = hostSpan != all.spans.end() && hostSpan->y == span.y && hostSpan->x0 == span.x0;
      EXPECT_TRUE(found) << what << ": a blended span the host does not schedule";
      EXPECT_EQ(job.pieceCount, found ? expectedPieces[size_t(hostSpan - all.spans.begin())] : 0) << what;
      for (uint32_t i = 0; i < job.pieceCount; ++i)
      {
        EXPECT_TRUE(job.pieceCount == span.coverCount || plan.pieces[job.firstPiece + i] == SLICPlan::LocalImage ||
          plan.sliceSender[plan.pieces[job.firstPiece + i]] != frame.host)
          << what << ": a span the host finishes holds no piece of the host's";
      }
      for (uint32_t i = 1; i < job.pieceCount; ++i)
      {
        const auto rankOf = [&](uint32_t piece) {
          // A received slice comes from the peer whose slots hold it.
          if (piece == SLICPlan::LocalImage)
          {
            return rank;
          }
          for (int peer = 0; peer < int(plan.pieceSlots.size()); ++peer)
          {
            for (const SLICPlan::Slot& slot : plan.pieceSlots[peer])
            {
              if (slot.slice == piece)
              {
                return peer;
              }
            }
          }
          return -1;
        };
        EXPECT_LT(frame.orderPosition[rankOf(plan.pieces[job.firstPiece + i - 1])],
          frame.orderPosition[rankOf(plan.pieces[job.firstPiece + i])])
          << what << ": pieces front to back";
      }
    }
  }
  EXPECT_EQ(planned, predicted) << what << ": bytes planned against the host's schedule";
  EXPECT_EQ(planBlends, blends) << what << ": every overlap span blended once";
  return finished;
}
} // namespace

TEST(SLICPlan, EveryRanksPlanFitsItsPeersAndTheHostsSchedule)
{
  RandomCaseGenerator generator(2003);
  std::mt19937_64 random(17);
  Frame frame;
  size_t finished = 0;
  for (int index = 0; index < 400 && !HasFatalFailure(); ++index)
  {
    const RandomCase c = generator.next(90 * 90);
    const int ranks = int(c.boxes.size());
    const int host = int(random() % uint64_t(ranks));
    const bool encoded = index % 2 == 1;
    const PixelLayout layout{ index % 3 ? PixelFormat::RGBA8 : PixelFormat::RGBA32F,
      index % 4 == 3 ? CompositeMode::ZBuffer : CompositeMode::Over };
    const RangeCodec codec(layout, encoded);
    planEveryRank(c, host, index % 5 != 0, codec, random, frame);
    const std::string what = "case " + std::to_string(index) + " (" + c.camera + ", " + std::to_string(ranks) +
      " ranks, host " + std::to_string(host) + (encoded ? ", encoded)" : ")");
    expectMessagesFit(frame, codec, what);
    finished += expectTheHostsScheduleIsHonoured(frame, codec, what);
  }
  EXPECT_GT(finished, 500u) << "the host finished too few spans to test it";
}
