#pragma once
// Which codec a frame's messages use. A fixed option is used as it is. Auto compresses when it pays
// on the link the frames actually ran on: from the summaries of earlier frames, which are the same
// on every rank, it knows what each codec's frames took to move their bytes (the slowest rank's
// exchange and collect, codec time and every wait included) per payload byte, estimates the next
// frame's time with each codec as that times the last frame's payload, and takes the smallest, so
// every rank makes the same choice with no message of its own. Once chosen, a codec is left only
// for one estimated 10% faster, and the codec left runs once more a few frames later, so that a
// stall that made it look slow does not hold the choice until the next measuring frames.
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
  // The codec just left runs again this many frames after the switch.
  static constexpr int RecheckAfter = 4;

private:
  // Seconds per payload byte of a codec's latest frames in a row: a probe starts afresh, so that no
  // figure outlives a change of link, and the estimate is their median, so that one slow frame of
  // the codec in use does not make auto leave it for a codec measured only once.
  struct Measured
  {
    static constexpr int Frames = 3;
    std::array<double, Frames> secondsPerPayload{};
    int count = 0;
    int next = 0;
    void restart() { count = next = 0; }
    void add(double value);
    double median() const; // of count >= 1 figures
  };
  static int indexOf(Compression codec) { return int(codec); }
  double estimatedSeconds(Compression codec) const;
  Compression fastestEstimated() const;
  void updateChoice();

  Compression option_;
  std::array<Measured, 3> measured_{}; // Off, LZ4, Zstd
  double payloadBytes_ = 0.0;          // the last frame's, over every rank
  int frames_ = 0;
  Compression lastUsed_ = Compression::Off;
  Compression chosen_ = Compression::Off; // once every codec is measured
  bool choiceMade_ = false;
  Compression recheck_ = Compression::Off; // the codec last left, and the frame it runs again
  int recheckAt_ = -1;
};

} // namespace slic
