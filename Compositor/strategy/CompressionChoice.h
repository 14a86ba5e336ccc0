#pragma once
// Which codec a frame's messages use. A fixed option is used as it is. Auto compresses when it pays
// on the link the frames actually ran on: from the summaries of earlier frames, which are the same
// on every rank, it estimates each codec's frame time as
//     link seconds per wire byte x (the codec's wire bytes per payload byte) x payload bytes
//   + the codec's seconds per payload byte x payload bytes
// and takes the smallest, so every rank makes the same choice with no message of its own.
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
    double wirePerPayload = 1.0;     // bytes on the wire per payload byte
    double secondsPerPayload = 0.0;  // the codec's time per payload byte, on the slowest rank
  };
  static int indexOf(Compression codec) { return int(codec); }
  double estimatedSeconds(Compression codec) const;

  Compression option_;
  std::array<Measured, 3> measured_{}; // Off, LZ4, Zstd
  double linkSecondsPerByte_ = 0.0;    // from the last frame: transfer time per wire byte
  double payloadBytes_ = 0.0;          // the last frame's, over every rank
  int frames_ = 0;
};

} // namespace slic
