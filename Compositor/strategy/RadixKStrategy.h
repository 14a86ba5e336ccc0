#pragma once
// Radix-k (Peterka, Goodell, Ross, Shen, Thakur, SC 2009). The rank count n is factored into
// rounds k_1 * k_2 * ... = n, each at most k where n allows (a prime factor above k is a round of
// its own). In round i, groups of k_i ranks, consecutive blocks of the visibility order, each
// split their current range into k_i parts and swap them directly, so all k = 2 is binary swap
// and one round of n is direct send with contiguous pieces.
#include "strategy/PartitionExchange.h"

namespace slic
{

// The round sizes for ranks ranks and largest round k: ranks' prime factors packed, largest
// first, into as few rounds of at most k as first-fit finds; their product is ranks.
std::vector<int> radixKFactors(int ranks, int k);

class RadixKStrategy final : public PartitionStrategy
{
public:
  RadixKStrategy(Communicator& communicator, const StrategyOptions& options);
  StrategySupport support() const override { return { "radix-k", true, true, true }; }
  const std::vector<int>& factors() const { return factors_; }

protected:
  void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;

private:
  std::vector<int> factors_;
  GroupRound round_;
  std::vector<Piece> owned_;
};

} // namespace slic
