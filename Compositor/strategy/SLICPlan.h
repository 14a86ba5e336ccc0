#pragma once
// What one rank does in one frame of SLIC's exchange, computed from its schedule before any message
// moves (as IceT's radix-k computes its radixkInfo): the paper's compositing step as data.
//
// Every span of this rank's schedule has a role. A no-overlap span (k = 1) goes from its one rank
// straight to the host. An overlap span (k >= 2) is blended, front to back, by its compositor from
// the pieces of its cover set, and the result goes to the host. Under the host-aware rule the host
// finishes an overlap span that another rank composites where its own piece is the last the fold
// takes (it is the farthest cover, or the merge is z-buffer's, which ignores order): the compositor
// blends the other pieces, and the host blends its own behind their result, so that its piece
// never travels and the bits are the fold's. The plan lists, per peer, what this rank packs for it
// and what it expects from it, in the same order on both sides, so that no span header travels;
// the blends and, on the host, where every span of the final image comes from. A pure value: no
// image, no message, so it is tested without MPI against the schedule.
#include "image/RangeCodec.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/Schedule.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace slic
{

struct SLICPlan
{
  // A piece or an assembly source that is this rank's own image rather than a received slice.
  static constexpr uint32_t LocalImage = std::numeric_limits<uint32_t>::max();

  // A slice expected in a peer's message: its index among the frame's slices and its pixels.
  struct Slot
  {
    uint32_t slice;
    uint32_t pixels;
  };
  // An overlap span this rank blends: its pieces (pieces[firstPiece, + pieceCount)) in visibility
  // order, and, when the host is elsewhere, where its result lies among the results sent. The
  // pieces are the span's covers, less the host where the host finishes the span.
  struct BlendJob
  {
    uint32_t span;
    uint32_t firstPiece;
    uint32_t pieceCount;
    bool sendsResult;
    size_t resultOffset; // dense bytes into the results, when sendsResult
  };
  // A span whose pixels of this rank's image are used, and the peer they are packed for (-1: they
  // stay here, for a blend or the host's own assembly).
  struct OwnSpan
  {
    uint32_t span;
    int32_t sendTo;
  };
  // A span the host writes into the final image, from a slice or its own image; where the host
  // finishes the span, the slice is a result, and the host's own piece is blended behind it.
  struct AssemblyJob
  {
    uint32_t span;
    uint32_t source;
    bool ownPieceBehind;
  };

  // Per peer, in bytes: the most each message can hold (encoded messages are bounded, not exact).
  std::vector<size_t> pieceSendCapacity, pieceReceiveCapacity, resultReceiveCapacity;
  size_t resultSendCapacity = 0; // the one result message, to the host
  size_t resultBlendBytes = 0;   // the results, dense, before any encoding

  // In span order, so each peer's spans come in the order its own plan expects them.
  std::vector<OwnSpan> ownSpans;
  std::vector<std::vector<Slot>> pieceSlots;  // per peer: the slices its piece message holds
  std::vector<std::vector<Slot>> resultSlots; // per peer (host only): the slices its results hold
  uint32_t sliceCount = 0;
  std::vector<int32_t> sliceSender; // per slice: the peer whose message holds it
  std::vector<uint32_t> pieces; // every blend job's contributors: a slice, or LocalImage
  std::vector<BlendJob> blendJobs;
  std::vector<AssemblyJob> assemblyJobs; // host only
};

// Fills plan (its vectors keep their capacity from frame to frame) for rank me of ranks, host
// host, from me's schedule, whose spans rule assigned; orderPosition[r] is rank r's place in the
// visibility order.
void planSLICExchange(const Schedule& schedule, int me, int host, int ranks, AssignmentRule rule,
  const RangeCodec& codec, const std::vector<int>& orderPosition, SLICPlan& plan);

// Whether the host finishes this overlap span (see above): the host-aware rule, a compositor other
// than the host, the host among the covers, and its piece the fold's last. Every rank computes it
// alike from its schedule and the visibility order.
bool hostFinishes(const Schedule& schedule, const Span& span, int host, AssignmentRule rule, bool orderFree,
  const std::vector<int>& orderPosition);

} // namespace slic
