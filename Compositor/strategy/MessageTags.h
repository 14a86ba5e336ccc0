#pragma once
// Every message tag of every strategy, in one place. A strategy's rounds take consecutive tags
// from its first; MaxRounds covers any rank count (binary swap and radix-k need at most
// log2(ranks) rounds, so 31 for 2^31 ranks), so no two strategies' ranges meet, whatever runs
// after what on the same communicator.
namespace slic::tags
{

constexpr int MaxRounds = 32;

constexpr int SLICPieces = 101;
constexpr int SLICResults = 102;
constexpr int ReferenceColor = 201;
constexpr int ReferenceDepth = 202;
constexpr int DirectSendRound = 300;
constexpr int Collect = 399; // every image-partition strategy's pieces to the host
constexpr int BinarySwapFold = 400;
constexpr int BinarySwapFirstRound = 401;
constexpr int RadixKFirstRound = BinarySwapFirstRound + MaxRounds;

static_assert(RadixKFirstRound + MaxRounds < 32767, "MPI guarantees tags up to 32767 only");

} // namespace slic::tags
