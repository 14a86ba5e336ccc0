#include "strategy/SLICPlan.h"

#include <algorithm>

namespace slic
{
namespace
{
// What rank me does with one span of its schedule.
struct SpanRole
{
  int32_t sendTo = -1;     // sends its piece there: the compositor, or the host when k = 1
  bool blends = false;     // composites the span
  int32_t hostSource = -1; // host only: whose bytes fill the span in the final image
  bool hostSourceSendsResult = false; // ... a blended result rather than its own piece
  bool hostFinishes = false; // the host keeps its piece, to blend it behind the compositor's result
};

// Non-host ranks schedule only the spans they cover; the host schedules every span.
SpanRole roleOf(const Schedule& schedule, const Span& span, int32_t me, int32_t host, bool hostFinishes)
{
  SpanRole role;
  role.hostFinishes = hostFinishes;
  const bool mine = me != host || schedule.covers(span, me);
  if (mine && span.coverCount == 1)
  {
    role.sendTo = me == host ? -1 : host;
  }
  else if (mine)
  {
    const bool keepsPiece = span.compositor == me || (me == host && hostFinishes);
    role.sendTo = keepsPiece ? -1 : span.compositor;
    role.blends = span.compositor == me;
  }
  if (me == host && span.coverCount == 1)
  {
    role.hostSource = schedule.cover(span)[0];
  }
  else if (me == host && span.compositor != host)
  {
    role.hostSource = span.compositor;
    role.hostSourceSendsResult = true;
  }
  return role;
}

void clearAll(std::vector<std::vector<SLICPlan::Slot>>& lists, size_t ranks)
{
  lists.resize(ranks);
  for (auto& list : lists)
  {
    list.clear();
  }
}

uint32_t expectSlice(SLICPlan& plan, int32_t sender, std::vector<SLICPlan::Slot>& slots, const Span& span)
{
  slots.push_back({ plan.sliceCount, uint32_t(span.length()) });
  plan.sliceSender.push_back(sender);
  return plan.sliceCount++;
}

// The pieces of an overlap span in visibility order: this rank's own, or a slice from each peer;
// not the host's where the host finishes the span.
void addBlendJob(SLICPlan& plan, const Schedule& schedule, uint32_t index, int me, int host, bool hostFinishes,
  const RangeCodec& codec, const std::vector<int>& orderPosition, std::vector<int32_t>& orderedCover)
{
  const Span& span = schedule.spans[index];
  const int32_t* cover = schedule.cover(span);
  orderedCover.assign(cover, cover + span.coverCount);
  if (hostFinishes)
  {
    orderedCover.erase(std::find(orderedCover.begin(), orderedCover.end(), host));
  }
  std::sort(orderedCover.begin(), orderedCover.end(),
    [&](int32_t a, int32_t b) { return orderPosition[size_t(a)] < orderPosition[size_t(b)]; });
  const size_t bytes = codec.capacity(span.length());
  SLICPlan::BlendJob job{ index, uint32_t(plan.pieces.size()), uint32_t(orderedCover.size()), me != host,
    plan.resultBlendBytes };
  for (const int32_t rank : orderedCover)
  {
    plan.pieceReceiveCapacity[size_t(rank)] += rank == me ? 0 : bytes;
    plan.pieces.push_back(
      rank == me ? SLICPlan::LocalImage : expectSlice(plan, rank, plan.pieceSlots[size_t(rank)], span));
  }
  if (job.sendsResult)
  {
    plan.resultSendCapacity += bytes;
    plan.resultBlendBytes += size_t(span.length()) * codec.layout().wireBytes();
  }
  plan.blendJobs.push_back(job);
}
} // namespace

bool hostFinishes(const Schedule& schedule, const Span& span, int host, AssignmentRule rule, bool orderFree,
  const std::vector<int>& orderPosition)
{
  if (rule != AssignmentRule::HostAware || span.coverCount < 2 || span.compositor == host ||
    !schedule.covers(span, host))
  {
    return false;
  }
  const int32_t* cover = schedule.cover(span);
  return orderFree || std::all_of(cover, cover + span.coverCount,
                        [&](int32_t rank) { return orderPosition[size_t(rank)] <= orderPosition[size_t(host)]; });
}

void planSLICExchange(const Schedule& schedule, int me, int host, int ranks, AssignmentRule rule,
  const RangeCodec& codec, const std::vector<int>& orderPosition, SLICPlan& plan)
{
  const bool orderFree = codec.layout().hasDepth(); // z-buffer's merge is commutative and associative
  const size_t peers = size_t(ranks);
  plan.pieceSendCapacity.assign(peers, 0);
  plan.pieceReceiveCapacity.assign(peers, 0);
  plan.resultReceiveCapacity.assign(peers, 0);
  plan.resultSendCapacity = 0;
  plan.resultBlendBytes = 0;
  clearAll(plan.pieceSlots, peers);
  clearAll(plan.resultSlots, peers);
  plan.ownSpans.clear();
  plan.sliceCount = 0;
  plan.sliceSender.clear();
  plan.pieces.clear();
  plan.blendJobs.clear();
  plan.assemblyJobs.clear();
  std::vector<int32_t> orderedCover;
  for (uint32_t index = 0; index < schedule.spans.size(); ++index)
  {
    const Span& span = schedule.spans[index];
    const SpanRole role =
      roleOf(schedule, span, me, host, hostFinishes(schedule, span, host, rule, orderFree, orderPosition));
    if (role.sendTo >= 0 || role.blends || role.hostSource == host || (me == host && role.hostFinishes))
    {
      plan.ownSpans.push_back({ index, role.sendTo });
    }
    if (role.sendTo >= 0)
    {
      plan.pieceSendCapacity[size_t(role.sendTo)] += codec.capacity(span.length());
    }
    if (role.blends)
    {
      addBlendJob(plan, schedule, index, me, host, role.hostFinishes, codec, orderPosition, orderedCover);
    }
    if (role.hostSource == host)
    {
      plan.assemblyJobs.push_back({ index, SLICPlan::LocalImage, false });
    }
    else if (role.hostSource >= 0)
    {
      const size_t source = size_t(role.hostSource);
      auto& slots = role.hostSourceSendsResult ? plan.resultSlots[source] : plan.pieceSlots[source];
      (role.hostSourceSendsResult ? plan.resultReceiveCapacity : plan.pieceReceiveCapacity)[source] +=
        codec.capacity(span.length());
      plan.assemblyJobs.push_back({ index, expectSlice(plan, role.hostSource, slots, span), role.hostFinishes });
    }
  }
}

} // namespace slic
