#pragma once
// Direct send, the paper's first baseline. The image is cut into n pieces by interleaved rows
// (row y belongs to the rank at position y mod n of the visibility order); every rank sends every
// other rank the part of its image in that rank's piece, one message per pair; each rank blends
// its piece in visibility order and sends it to the host.
#include "strategy/PartitionExchange.h"

namespace slic
{

class DirectSendStrategy final : public PartitionStrategy
{
public:
  DirectSendStrategy(Communicator& communicator, const StrategyOptions& options);
  StrategySupport support() const override { return { "direct-send", true, true, true }; }

protected:
  void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;

private:
  GroupRound round_;
  std::vector<Piece> owned_;
};

} // namespace slic
