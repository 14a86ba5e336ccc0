#pragma once
// The one interface every compositing algorithm implements, after IceT's single-image strategies:
// given the frame description and this rank's image, leave the final image on the host and
// report what it cost. Strategies keep their scratch buffers across frames.
#include "image/RangeCodec.h"
#include "schedule/AssignmentPolicy.h"
#include "strategy/CompressionChoice.h"
#include "strategy/FrameAgreement.h"
#include "strategy/Statistics.h"

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace slic
{

struct StrategyOptions
{
  // slic. Host-aware by default: never more bytes into the host than the paper's rule, which it
  // trades for a fraction of a percent more in total (Benchmarks.md); the paper's rule stays for
  // the study.
  AssignmentRule assignment = AssignmentRule::HostAware;
  bool activePixels = false; // send only non-background pixels (run-length encoded)
  // slic, dense spans: leave out the background at each span's two ends, found by scanning in
  // from them, so that a footprint's empty margins stay home at almost no cost. Only in frames
  // that go uncompressed (spanEncoding). Off is the paper's dense spans.
  bool trimSpanEnds = false;
  int radixK = 8;            // radix-k's largest round; at least 2
  // Count the non-background pixels of each rank's image outside its footprint (slic), which
  // SLIC would not send: a full-image pass that proves the bounds hold what was rendered.
  bool checkFootprints = false;
  // Before the exchange, one collective more: every rank's hulls, whole footprints and visibility
  // order must hash alike (slic), so that arithmetic that differs between ranks (another
  // compiler, CPU or libm) is an error rather than a schedule that does not match.
  bool checkAgreement = false;
  // Clip each rank's footprint to the rectangle around what it drew (slic), gathered in the
  // frame's agreement: where a block's projection holds no data, no span is made, so a rank
  // that drew nothing there neither sends nor composites it. Costs a scan of the background
  // inside each rank's own footprint.
  bool clipToDrawnRegion = false;
  // Keep the schedule while the camera, bounds, size, margin and host are those it was made for
  // (slic): a time series played with a fixed camera schedules once.
  bool reuseSchedule = true;
  // Lossless compression of every message after packing (slic and the partition strategies).
  Compression compression = Compression::Off;
};

// How slic's spans travel under these options in a frame that frameCompression compresses:
// encoding wins over trimming, and a compressed frame's spans are not trimmed. The codec squeezes
// the background at a span's ends to a few bytes, while the records' headers compress worse
// than those zeros: trimmed, compressed frames sent more and took longer (Benchmarks.md,
// "Trimmed ends under compression").
inline RangeEncoding spanEncoding(const StrategyOptions& options, Compression frameCompression)
{
  if (options.activePixels)
  {
    return RangeEncoding::ActivePixels;
  }
  const bool trim = options.trimSpanEnds && frameCompression == Compression::Off;
  return trim ? RangeEncoding::TrimmedEnds : RangeEncoding::Dense;
}

class Strategy
{
public:
  // compression: the option for this strategy's messages (Auto chooses per frame).
  explicit Strategy(Communicator& communicator, Compression compression = Compression::Off)
    : communicator_(communicator)
    , compressionChoice_(compression)
  {
  }
  virtual ~Strategy() = default;
  Strategy(const Strategy&) = delete;
  Strategy& operator=(const Strategy&) = delete;

  virtual StrategySupport support() const = 0;

  // Collective. On the host rank, result receives the final image (background is transparent
  // black, far depth); elsewhere result is not touched and may be empty. Throws FrameError on
  // every rank together when the frame is invalid (before anything is sent) or when the exchange
  // failed on some rank (after every message has completed; the host's result is then not an image).
  const Statistics& composite(const FrameDescription& frame, const ConstImageView& local, const ImageView& result);

  // The same in two steps, for a caller that adds problems of its own to the agreement or falls
  // back to another strategy. agree never throws: the verdict tells. compositeAgreed composites a
  // frame whose verdict holds only tolerated problems (a fallback to the reference tolerates what
  // the chosen strategy could not do); frame may come from another strategy's agree.
  const PreparedFrame& agree(const FrameDescription& frame, const ConstImageView& local, const ImageView& result,
    ProblemSet callerProblems = {});
  const Statistics& compositeAgreed(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, ProblemSet tolerated = {});

  const Statistics& statistics() const { return statistics_; }
  // The last frame's figures over every rank, the same on every rank.
  const FrameSummary& summary() const { return summary_; }
  Communicator& communicator() const { return communicator_; }

  // The codec this frame's messages use (after the frame, the last frame's): the option, or what
  // auto chose from earlier frames.
  Compression frameCompression() const { return frameCompression_; }

protected:
  // The options that shape this strategy's messages (its encoding, codec, rounds, assignment and
  // checks), which every rank's agreement must match: a rank whose options differ would post other
  // messages, or other collectives, than its peers wait for. Called by the constructors.
  void agreeOnOptions(std::initializer_list<int64_t> options);

  // Decisions every rank makes together (the geometry check) are recorded in the statistics, not
  // thrown: anything it throws is taken as this rank's alone, and finishAfterFailure follows.
  virtual void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) = 0;

  // After compositeFrame threw on this rank: post every message the peers still wait for (empty
  // where its contents are lost) and complete every request this frame posted, so that no rank
  // hangs and no request outlives its buffer. Cancelling sends is unreliable in Open MPI, so every
  // send completes. The statistics then tell every rank that this one failed.
  virtual void finishAfterFailure(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) = 0;

private:
  void recoverFromLocalFailure(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, const std::string& failure);

  Communicator& communicator_;
  PreparedFrame prepared_;
  Statistics statistics_;
  FrameSummary summary_;
  std::string localFailure_; // what this rank's compositeFrame threw, this frame
  CompressionChoice compressionChoice_;
  Compression frameCompression_ = Compression::Off;
  uint64_t agreedOptions_ = 0; // agreeOnOptions's checksum
};

enum class Algorithm
{
  SLIC,
  DirectSend,
  BinarySwap,
  RadixK,
  Reference
};

// Throws std::invalid_argument for options the algorithm cannot honour.
std::unique_ptr<Strategy> createStrategy(
  Algorithm algorithm, Communicator& communicator, const StrategyOptions& options = {});

// Names, for the edges (slic-bench's options, Python, tests): "slic", "direct-send",
// "binary-swap", "radix-k", "reference". algorithmNamed throws std::invalid_argument for any other.
const char* nameOf(Algorithm algorithm);
Algorithm algorithmNamed(const std::string& name);
std::unique_ptr<Strategy> createStrategy(
  const std::string& name, Communicator& communicator, const StrategyOptions& options = {});

} // namespace slic
