#include "strategy/BinarySwapStrategy.h"
#include "strategy/MessageTags.h"

namespace slic
{
namespace
{
int largestPowerOfTwoUpTo(int n)
{
  int power = 1;
  while (power * 2 <= n)
  {
    power *= 2;
  }
  return power;
}
} // namespace

BinarySwapStrategy::BinarySwapStrategy(Communicator& communicator, const StrategyOptions& options)
  : PartitionStrategy(communicator, options)
{
}

void BinarySwapStrategy::compositeFrame(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  const PixelRange whole{ 0, local.pixelCount() };
  const int ranks = communicator().size();
  const int swapping = largestPowerOfTwoUpTo(ranks);
  const int folds = ranks - swapping;
  const std::vector<int>& order = frame.visibilityOrder;
  participants_.clear();
  for (int v = 0; v < ranks; ++v)
  {
    if (v >= 2 * folds || v % 2 == 0)
    {
      participants_.push_back(order[size_t(v)]);
    }
  }
  halvings_.clear();
  for (int p = 1; p < swapping; p *= 2)
  {
    halvings_.push_back(2);
  }

  exchange_.begin(frame, local, activePixels_, frameCompression());
  fold(frame, whole, statistics);
  exchangeRadixRounds(exchange_, participants_, halvings_, whole, tags::BinarySwapFirstRound, round_, statistics);
  owned_.resize(size_t(ranks));
  for (Piece& piece : owned_)
  {
    piece.clear(); // folded ranks own nothing; clearing keeps the capacity for the next frame
  }
  for (size_t j = 0; j < participants_.size(); ++j)
  {
    owned_[size_t(participants_[j])].assign(1, radixPiece(whole, halvings_, int(j)));
  }
  exchange_.collect(owned_, result, statistics);
}

void BinarySwapStrategy::fold(const PreparedFrame& frame, PixelRange whole, Statistics& statistics)
{
  const int ranks = communicator().size();
  const int folds = ranks - largestPowerOfTwoUpTo(ranks);
  const int position = frame.orderPosition[size_t(communicator().rank())];
  if (position >= 2 * folds)
  {
    return;
  }
  const int front = position - position % 2;
  round_.members = { frame.visibilityOrder[size_t(front)], frame.visibilityOrder[size_t(front + 1)] };
  round_.pieces.resize(2);
  round_.pieces[0].assign(1, whole);
  round_.pieces[1].clear();
  exchange_.exchange(round_, tags::BinarySwapFold, statistics);
}

} // namespace slic
