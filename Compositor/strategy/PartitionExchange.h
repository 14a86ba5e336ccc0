#pragma once
// What direct send, binary swap and radix-k share. A piece of the image is a list of pixel ranges.
// In a round, a group of ranks listed front to back swaps pieces: each member sends every other
// member the part of its current image that lies in that member's piece, then blends what it got
// for its own piece in the group's order. At the end every rank sends the host the piece it
// owns. Every message goes straight from the rank that has the pixels to the rank that needs them.
#include "image/RangeCodec.h"
#include "strategy/Strategy.h"

#include <functional>
#include <vector>

namespace slic
{

using Piece = std::vector<PixelRange>;

int64_t pixelCount(const Piece& piece);

// Part index of parts near-equal contiguous parts of range (the first range.count() % parts
// parts have one pixel more).
PixelRange partOf(PixelRange range, int parts, int index);

// One group's round: after it, members[m] owns the group's blend over pieces[m].
struct GroupRound
{
  std::vector<int32_t> members; // ranks, front to back (any fixed order in z-buffer mode)
  std::vector<Piece> pieces;
};

class PartitionExchange
{
public:
  explicit PartitionExchange(Communicator& communicator) : communicator_(communicator) {}
  int rank() const { return communicator_.rank(); }

  // Starts a frame: every rank owns its whole local image. All of it travels, and each pixel is
  // audited where the first round (or, with no round, the collect) reads it.
  void begin(const PreparedFrame& frame, const ConstImageView& local, bool activePixels, Compression compression);
  // Collective over round.members, which holds this rank; tag is the round's own.
  void exchange(const GroupRound& round, int tag, Statistics& statistics);
  // Collective. owned[r] is the piece rank r owns now; together the pieces tile the image.
  void collect(const std::vector<Piece>& owned, const ImageView& result, Statistics& statistics);

  // After this rank failed part-way through a frame: runs the strategy's frame again, in which
  // the exchange skips the steps (rounds and the collect) already completed, finishes the one in
  // flight and sends empty pieces in the rest, blending nothing.
  void finishAfterFailure(const std::function<void()>& runFrameAgain);

private:
  // How far this frame got: steps completed, and in the step in flight, the members posted to.
  struct Progress
  {
    int stepsDone = 0;
    size_t receivesPosted = 0;
    size_t sendsPosted = 0;
  };
  bool skipsCompletedStep();
  void completeStep();
  void finishRound(const GroupRound& round, int tag, size_t mine, size_t receiveCapacity);
  void sendOwnPiece(const Piece& piece, Statistics& statistics);
  void discardUnposted(int tag);

  // The image this rank's current piece lives in: its own until the first round has blended.
  ConstImageView current() const;
  size_t capacity(const Piece& piece) const;
  // Audits the piece's pixels where they are read from this rank's own image (the first round, or
  // the collect when no round ran), so that each of its pixels is audited once, on the pass that
  // ships or blends it.
  void auditOwnPixels(const Piece& piece, Statistics& statistics) const;
  uint8_t* pack(const ConstImageView& image, const Piece& piece, uint8_t* out) const;
  void accumulateImage(const ConstImageView& from, const Piece& piece, const ImageView& to, bool first,
    Statistics& statistics) const;
  void accumulateWire(const RangeCodec& codec, const uint8_t* wire, const uint8_t* end, const Piece& piece,
    const ImageView& to, bool first, Statistics& statistics) const;

  Communicator& communicator_;
  const PreparedFrame* frame_ = nullptr;
  ConstImageView local_;
  RangeCodec codec_;
  MessageCompressor compressor_; // this frame's codec for every message
  Image working_; // the blended pieces this rank owns, at their places in the image
  bool inWorking_ = false;
  bool finishing_ = false; // in finishAfterFailure: post and complete, pack and blend nothing
  Progress progress_;
  int step_ = 0; // steps entered in this run of the frame
  std::vector<uint8_t> sendBuffer_, receiveBuffer_, ownPiece_;
  std::vector<size_t> sendOffset_, receiveOffset_, received_;
  std::vector<uint8_t> arrived_;        // per member of the round: its piece is in
  std::vector<size_t> memberOfMessage_; // per receive message of the round: its member
  RequestSet receives_, sends_;
};

// What direct send, binary swap and radix-k share as strategies: the options they read and the
// exchange; a rank that failed finishes by running the frame again with the exchange finishing.
class PartitionStrategy : public Strategy
{
protected:
  PartitionStrategy(Communicator& communicator, const StrategyOptions& options)
    : Strategy(communicator, options.compression)
    , activePixels_(options.activePixels)
    , exchange_(communicator)
  {
    agreeOnOptions({ options.activePixels, int64_t(options.compression) });
  }
  void finishAfterFailure(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result,
    Statistics& statistics) final
  {
    exchange_.finishAfterFailure([&] { compositeFrame(frame, local, result, statistics); });
  }

  bool activePixels_;
  PartitionExchange exchange_;
};

// Radix-k rounds over participants, ranks listed front to back: round i groups the participants
// whose indices differ only in mixed-radix digit i (factors[0] varies fastest), so each group is
// a run of consecutive blocks in visibility order and each blend an in-order merge. Collective
// over participants; a rank outside them returns at once.
void exchangeRadixRounds(PartitionExchange& exchange, const std::vector<int32_t>& participants,
  const std::vector<int>& factors, PixelRange whole, int firstTag, GroupRound& scratch, Statistics& statistics);

// The range participant index owns after those rounds.
PixelRange radixPiece(PixelRange whole, const std::vector<int>& factors, int index);

} // namespace slic
