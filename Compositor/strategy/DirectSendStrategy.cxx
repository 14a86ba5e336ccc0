#include "strategy/DirectSendStrategy.h"
#include "strategy/MessageTags.h"

namespace slic
{
DirectSendStrategy::DirectSendStrategy(Communicator& communicator, const StrategyOptions& options)
  : PartitionStrategy(communicator, options)
{
}

void DirectSendStrategy::compositeFrame(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  const int ranks = communicator().size();
  round_.members.assign(frame.visibilityOrder.begin(), frame.visibilityOrder.end());
  round_.pieces.resize(size_t(ranks));
  owned_.resize(size_t(ranks));
  for (int m = 0; m < ranks; ++m)
  {
    Piece& piece = round_.pieces[size_t(m)];
    piece.clear();
    for (int32_t y = m; y < local.height; y += ranks)
    {
      piece.push_back(rowSegment(local, y, 0, local.width));
    }
    owned_[size_t(round_.members[size_t(m)])] = piece;
  }
  exchange_.begin(frame, local, activePixels_, frameCompression());
  exchange_.exchange(round_, tags::DirectSendRound, statistics);
  exchange_.collect(owned_, result, statistics);
}

} // namespace slic
