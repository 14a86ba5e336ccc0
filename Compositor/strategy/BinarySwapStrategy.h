#pragma once
// Binary swap (Ma, Painter, Hansen, Krogh 1994). Partners are paired in visibility order, so each
// round's blend is an in-order merge: in round t the participant at position j swaps halves of
// its current range with the one at j xor 2^t, keeping the lower half when bit t of j is clear.
// For n ranks that are not a power of two, folding first (IceT's BSWAP_FOLDING): with p the
// largest power of two below n, the first n - p adjacent pairs in visibility order fold, the back
// one sending its whole image to the front one, and p ranks swap. The host collects p pieces.
#include "strategy/PartitionExchange.h"

namespace slic
{

class BinarySwapStrategy final : public PartitionStrategy
{
public:
  BinarySwapStrategy(Communicator& communicator, const StrategyOptions& options);
  StrategySupport support() const override { return { "binary-swap", true, true, true }; }

protected:
  void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;

private:
  void fold(const PreparedFrame& frame, PixelRange whole, Statistics& statistics);

  GroupRound round_;
  std::vector<int32_t> participants_;
  std::vector<int> halvings_; // one 2 per round
  std::vector<Piece> owned_;
};

} // namespace slic
