#include "strategy/Statistics.h"

#include <algorithm>
#include <type_traits>

namespace slic
{
namespace
{
static_assert(std::is_trivially_copyable<RankFigures>::value, "figures travel as bytes");

PhaseSeconds maxima(const PhaseSeconds& a, const PhaseSeconds& b)
{
  return { std::max(a.validate, b.validate), std::max(a.schedule, b.schedule), std::max(a.exchange, b.exchange),
    std::max(a.blend, b.blend), std::max(a.collect, b.collect), std::max(a.total, b.total) };
}
} // namespace

// Gathering, rather than reducing, keeps it to one collective for sums, maxima, the faults and
// the per-rank phase times alike; the records are 136 bytes a rank.
void summarize(Communicator& communicator, const Statistics& local, int hostRank, FrameSummary& summary)
{
  const RankFigures mine{ local.seconds, local.traffic.bytesSent, local.traffic.messagesSent,
    local.traffic.bytesReceived, local.spans, local.blendedPixels, local.invalidInput.invalidPixels,
    local.invalidInput.alphaAtFarDepth, local.pixelsOutsideFootprint, local.faults.bits(),
    local.traffic.payloadBytesSent, local.traffic.codecSeconds };
  std::vector<RankFigures> all = std::move(summary.perRank); // keeps its capacity from frame to frame
  all.resize(size_t(communicator.size()));
  communicator.allGather(&mine, sizeof(mine), all.data());

  summary = FrameSummary{};
  for (int rank = 0; rank < int(all.size()); ++rank)
  {
    const RankFigures& r = all[rank];
    summary.maxSeconds = maxima(summary.maxSeconds, r.seconds);
    summary.bytesSentTotal += r.bytesSent;
    summary.bytesSentMaxRank = std::max(summary.bytesSentMaxRank, r.bytesSent);
    summary.messagesTotal += r.messagesSent;
    summary.messagesMaxRank = std::max(summary.messagesMaxRank, r.messagesSent);
    summary.spansMaxRank = std::max(summary.spansMaxRank, r.spans);
    summary.blendedPixelsMaxRank = std::max(summary.blendedPixelsMaxRank, r.blendedPixels);
    summary.invalidPixelsTotal += r.invalidPixels;
    summary.alphaAtFarDepthTotal += r.alphaAtFarDepth;
    summary.pixelsOutsideFootprintTotal += r.outsideFootprint;
    summary.faults.add(ProblemSet::fromBits(r.faults), rank);
    summary.payloadBytesSentTotal += r.payloadBytesSent;
    summary.bytesReceivedMaxRank = std::max(summary.bytesReceivedMaxRank, r.bytesReceived);
    summary.codecSecondsMaxRank = std::max(summary.codecSecondsMaxRank, r.codecSeconds);
    if (rank == hostRank)
    {
      summary.bytesIntoHost = r.bytesReceived;
      summary.spansTotal = r.spans;
    }
  }
  summary.perRank = std::move(all);
}

} // namespace slic
