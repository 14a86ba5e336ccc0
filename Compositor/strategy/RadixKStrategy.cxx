#include "strategy/RadixKStrategy.h"
#include "strategy/MessageTags.h"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>

namespace slic
{
namespace
{

std::vector<int> primeFactors(int n)
{
  std::vector<int> primes;
  for (int p = 2; p * p <= n; ++p)
  {
    for (; n % p == 0; n /= p)
    {
      primes.push_back(p);
    }
  }
  if (n > 1)
  {
    primes.push_back(n);
  }
  return primes;
}
} // namespace

std::vector<int> radixKFactors(int ranks, int k)
{
  if (k < 2)
  {
    throw std::invalid_argument("radix-k needs k of at least 2, not " + std::to_string(k));
  }
  std::vector<int> primes = primeFactors(ranks);
  std::sort(primes.begin(), primes.end(), std::greater<int>());
  std::vector<int> rounds;
  for (const int prime : primes)
  {
    const auto fits = std::find_if(rounds.begin(), rounds.end(), [&](int round) { return round * prime <= k; });
    if (fits != rounds.end())
    {
      *fits *= prime;
    }
    else
    {
      rounds.push_back(prime);
    }
  }
  return rounds;
}

RadixKStrategy::RadixKStrategy(Communicator& communicator, const StrategyOptions& options)
  : PartitionStrategy(communicator, options)
  , factors_(radixKFactors(communicator.size(), options.radixK))
{
  agreeOnOptions({ options.activePixels, int64_t(options.compression), options.radixK });
}

void RadixKStrategy::compositeFrame(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  const PixelRange whole{ 0, local.pixelCount() };
  exchange_.begin(frame, local, activePixels_, frameCompression());
  exchangeRadixRounds(exchange_, frame.visibilityOrder, factors_, whole, tags::RadixKFirstRound, round_, statistics);
  owned_.resize(frame.visibilityOrder.size());
  for (size_t v = 0; v < owned_.size(); ++v)
  {
    owned_[size_t(frame.visibilityOrder[v])].assign(1, radixPiece(whole, factors_, int(v)));
  }
  exchange_.collect(owned_, result, statistics);
}

} // namespace slic
