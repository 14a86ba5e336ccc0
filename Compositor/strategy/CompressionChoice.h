#pragma once
// Which codec a frame's messages use. A fixed option is used as it is. Auto compresses when it pays
// on the link the frames actually ran on: from the summaries of earlier frames, which are the same
// on every rank, it knows what each codec's frames took to move their bytes (the slowest rank's
// exchange and collect, codec time and every wait included) per payload byte, estimates the next
// frame's time with each codec as that times the last frame's payload, and takes the smallest, so
// every rank makes the same choice with no message of its own.
#include "image/MessageCompression.h"
#include "strategy/Statistics.h"

#include <array>

namespace slic
{

class CompressionChoice
{
public:
  explicit CompressionChoice(Compression option = Compression::Off) : option_(option) {}

  // Off, LZ4 or Zstd.
  Compression forNextFrame() const;
  // What a frame that used codec cost, from its summary.
  void learn(Compression used, const FrameSummary& summary);

  // Auto measures each codec once before choosing, and again every this many frames, so that a
  // link that changes speed is noticed.
  static constexpr int RemeasureEvery = 64;

private:
  struct Measured
  {
    bool seen = false;
    double secondsPerPayload = 0.0; // moving a frame's messages, per payload byte
  };
  static int indexOf(Compression codec) { return int(codec); }
  double estimatedSeconds(Compression codec) const;

  Compression option_;
  std::array<Measured, 3> measured_{}; // Off, LZ4, Zstd
  double payloadBytes_ = 0.0;          // the last frame's, over every rank
  int frames_ = 0;
};

} // namespace slic
