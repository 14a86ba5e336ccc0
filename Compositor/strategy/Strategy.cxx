#include "strategy/Strategy.h"

#include "strategy/ReferenceStrategy.h"
#include "strategy/SLICStrategy.h"

#include <algorithm>
#include <cstring>

namespace slic
{

const Statistics& Strategy::composite(const FrameDescription& frame, const ConstImageView& local, const ImageView& result)
{
  statistics_ = {};
  communicator_.resetTraffic();
  const double start = communicator_.now();
  prepareFrame(communicator_, frame, local, result, support(), prepared_);
  const double validated = communicator_.now();
  statistics_.seconds.validate = validated - start;
  compositeFrame(prepared_, local, result, statistics_);
  statistics_.traffic = communicator_.traffic();
  statistics_.seconds.total = communicator_.now() - start;
  return statistics_;
}

std::unique_ptr<Strategy> createStrategy(const std::string& name, Communicator& communicator, const StrategyOptions& options)
{
  if (name == "slic")
  {
    return std::make_unique<SLICStrategy>(communicator, options);
  }
  if (name == "reference")
  {
    return std::make_unique<ReferenceStrategy>(communicator);
  }
  return nullptr;
}

std::vector<std::string> strategyNames()
{
  return { "slic", "reference" };
}

void clearToBackground(const ImageView& result, CompositeMode mode)
{
  const size_t pixels = size_t(result.pixelCount());
  std::memset(result.color, 0, pixels * colorBytesPerPixel(result.format));
  if (mode == CompositeMode::ZBuffer)
  {
    std::fill(result.depth, result.depth + pixels, 1.0f);
  }
}

FrameSummary summarize(Communicator& communicator, const Statistics& local, int hostRank)
{
  const bool isHost = communicator.rank() == hostRank;
  uint64_t sums[2] = { local.traffic.bytesSent, local.traffic.messagesSent };
  communicator.allReduceSum(sums, 2);
  uint64_t maxima[6] = { local.traffic.bytesSent, local.traffic.messagesSent,
    isHost ? local.traffic.bytesReceived : 0, isHost ? local.spans : 0, local.spans, local.blendedPixels };
  communicator.allReduceMax(maxima, 6);
  const PhaseSeconds& s = local.seconds;
  double seconds[6] = { s.validate, s.schedule, s.exchange, s.blend, s.collect, s.total };
  communicator.allReduceMax(seconds, 6);

  FrameSummary summary;
  summary.bytesSentTotal = sums[0];
  summary.messagesTotal = sums[1];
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
