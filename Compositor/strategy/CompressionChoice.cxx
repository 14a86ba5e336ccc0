#include "strategy/CompressionChoice.h"

#include <algorithm>

namespace slic
{
namespace
{
constexpr Compression Codecs[] = { Compression::Off, Compression::LZ4, Compression::Zstd };
// A codec replaces the current best only when it is estimated this much faster, so that timing
// noise does not flip the choice from frame to frame.
constexpr double Hysteresis = 0.9;
} // namespace

Compression CompressionChoice::forNextFrame() const
{
  if (option_ != Compression::Auto)
  {
    return option_;
  }
  // Measure every codec first, and one of them again every RemeasureEvery frames.
  for (const Compression codec : Codecs)
  {
    if (!measured_[indexOf(codec)].seen)
    {
      return codec;
    }
  }
  if (frames_ % RemeasureEvery < 3)
  {
    return Codecs[frames_ % RemeasureEvery];
  }
  Compression best = Compression::Off;
  for (const Compression codec : Codecs)
  {
    if (estimatedSeconds(codec) < Hysteresis * estimatedSeconds(best))
    {
      best = codec;
    }
  }
  return best;
}

double CompressionChoice::estimatedSeconds(Compression codec) const
{
  const Measured& m = measured_[indexOf(codec)];
  return payloadBytes_ * (linkSecondsPerByte_ * m.wirePerPayload + m.secondsPerPayload);
}

void CompressionChoice::learn(Compression used, const FrameSummary& summary)
{
  ++frames_;
  if (option_ != Compression::Auto || summary.payloadBytesSentTotal == 0 || summary.bytesSentTotal == 0)
  {
    return;
  }
  const double payload = double(summary.payloadBytesSentTotal);
  const double wire = double(summary.bytesSentTotal);
  // The slowest rank's time on the wire: its exchange and collect, less its codec's share.
  const double moving = summary.maxSeconds.exchange + summary.maxSeconds.collect;
  const double onTheWire = std::max(moving - summary.codecSecondsMaxRank, 0.0);
  Measured& m = measured_[indexOf(used)];
  m.seen = true;
  m.wirePerPayload = wire / payload;
  m.secondsPerPayload = summary.codecSecondsMaxRank / payload;
  linkSecondsPerByte_ = onTheWire / wire;
  payloadBytes_ = payload;
}

} // namespace slic
