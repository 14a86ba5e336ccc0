#include "strategy/CompressionChoice.h"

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
  return payloadBytes_ * measured_[indexOf(codec)].secondsPerPayload;
}

void CompressionChoice::learn(Compression used, const FrameSummary& summary)
{
  ++frames_;
  if (option_ != Compression::Auto || summary.payloadBytesSentTotal == 0 || summary.bytesSentTotal == 0)
  {
    return;
  }
  // The whole of it, waits included: a model that took the wait for slower peers as wire time
  // (seconds per wire byte, applied to each codec's ratio) chose LZ4 on shared memory, where it
  // does not pay (Benchmarks.md, "Message compression").
  const double payload = double(summary.payloadBytesSentTotal);
  const double moving = summary.maxSeconds.exchange + summary.maxSeconds.collect;
  Measured& m = measured_[indexOf(used)];
  m.seen = true;
  m.secondsPerPayload = moving / payload;
  payloadBytes_ = payload;
}

} // namespace slic
