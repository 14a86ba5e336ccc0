#include "strategy/Statistics.h"

namespace slic
{

FrameSummary summarize(Communicator& communicator, const Statistics& local, int hostRank)
{
  const bool isHost = communicator.rank() == hostRank;
  uint64_t sums[3] = { local.traffic.bytesSent, local.traffic.messagesSent, local.invalidInput.invalidPixels };
  communicator.allReduceSum(sums, 3);
  uint64_t maxima[6] = { local.traffic.bytesSent, local.traffic.messagesSent,
    isHost ? local.traffic.bytesReceived : 0, isHost ? local.spans : 0, local.spans, local.blendedPixels };
  communicator.allReduceMax(maxima, 6);
  const PhaseSeconds& s = local.seconds;
  double seconds[6] = { s.validate, s.schedule, s.exchange, s.blend, s.collect, s.total };
  communicator.allReduceMax(seconds, 6);

  FrameSummary summary;
  summary.bytesSentTotal = sums[0];
  summary.messagesTotal = sums[1];
  summary.invalidPixelsTotal = sums[2];
  summary.bytesSentMaxRank = maxima[0];
  summary.messagesMaxRank = maxima[1];
  summary.bytesIntoHost = maxima[2];
  summary.spansTotal = maxima[3];
  summary.spansMaxRank = maxima[4];
  summary.blendedPixelsMaxRank = maxima[5];
  summary.maxSeconds = { seconds[0], seconds[1], seconds[2], seconds[3], seconds[4], seconds[5] };
  return summary;
}

} // namespace slic
