#include "strategy/CompressionChoice.h"

#include <algorithm>

namespace slic
{
namespace
{
constexpr Compression Codecs[] = { Compression::Off, Compression::LZ4, Compression::Zstd };
// Another codec replaces the one in use only when it is estimated this much faster, so that timing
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
    if (measured_[indexOf(codec)].count == 0)
    {
      return codec;
    }
  }
  if (frames_ % RemeasureEvery < 3)
  {
    return Codecs[frames_ % RemeasureEvery];
  }
  return frames_ == recheckAt_ ? recheck_ : chosen_;
}

Compression CompressionChoice::fastestEstimated() const
{
  Compression fastest = Compression::Off;
  for (const Compression codec : Codecs)
  {
    if (estimatedSeconds(codec) < estimatedSeconds(fastest))
    {
      fastest = codec;
    }
  }
  return fastest;
}

double CompressionChoice::estimatedSeconds(Compression codec) const
{
  return payloadBytes_ * measured_[indexOf(codec)].median();
}

void CompressionChoice::Measured::add(double value)
{
  secondsPerPayload[next] = value;
  next = (next + 1) % Frames;
  count = std::min(count + 1, Frames);
}

double CompressionChoice::Measured::median() const
{
  const double a = secondsPerPayload[0], b = secondsPerPayload[1], c = secondsPerPayload[2];
  if (count < 3)
  {
    return count == 1 ? a : 0.5 * (a + b);
  }
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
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
  if (used != lastUsed_)
  {
    m.restart();
  }
  lastUsed_ = used;
  m.add(moving / payload);
  payloadBytes_ = payload;
  updateChoice();
}

// The first choice is the fastest estimate; after it, the hysteresis is against the codec in use.
// Chosen in a fixed order instead (off, then LZ4, then zstd, each having to beat the one before by
// 10%), auto took LZ4 on links where zstd was 5% to 10% faster (Benchmarks.md, "Auto's choice").
void CompressionChoice::updateChoice()
{
  for (const Measured& m : measured_)
  {
    if (m.count == 0)
    {
      return;
    }
  }
  const Compression fastest = fastestEstimated();
  if (!choiceMade_ || estimatedSeconds(fastest) < Hysteresis * estimatedSeconds(chosen_))
  {
    // The codec left may have looked slow only through frames that stalled: running it again
    // soon bounds a wrong switch to a few frames (Benchmarks.md, "Auto's choice").
    if (choiceMade_ && fastest != chosen_)
    {
      recheck_ = chosen_;
      recheckAt_ = frames_ + RecheckAfter - 1;
    }
    chosen_ = fastest;
    choiceMade_ = true;
  }
}

} // namespace slic
