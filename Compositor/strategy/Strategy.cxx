#include "strategy/Strategy.h"

#include "strategy/BinarySwapStrategy.h"
#include "strategy/DirectSendStrategy.h"
#include "strategy/RadixKStrategy.h"
#include "strategy/ReferenceStrategy.h"
#include "strategy/SLICStrategy.h"
#include "schedule/Checksum.h"

#include <cstring>
#include <stdexcept>

namespace slic
{
namespace
{
// Inside a catch block: what was thrown, in words.
std::string describeCurrentException()
{
  try
  {
    throw;
  }
  catch (const std::exception& error)
  {
    return error.what();
  }
  catch (...)
  {
    return "an exception that is not a std::exception";
  }
}
} // namespace

const Statistics& Strategy::composite(const FrameDescription& frame, const ConstImageView& local, const ImageView& result)
{
  const PreparedFrame& prepared = agree(frame, local, result);
  if (!prepared.verdict.isClean())
  {
    throw FrameError(support().name, prepared.verdict);
  }
  return compositeAgreed(prepared, local, result);
}

const PreparedFrame& Strategy::agree(
  const FrameDescription& frame, const ConstImageView& local, const ImageView& result, ProblemSet callerProblems)
{
  const double start = communicator_.now();
  const StrategySupport supported = support();
  const uint64_t strategy = checksum(agreedOptions_, supported.name, std::strlen(supported.name));
  agreeOnFrame(communicator_, frame, local, result, supported, strategy, callerProblems, prepared_);
  prepared_.agreementSeconds = communicator_.now() - start;
  return prepared_;
}

void Strategy::agreeOnOptions(std::initializer_list<int64_t> options)
{
  agreedOptions_ = checksum(ChecksumBasis, options.begin(), options.size() * sizeof(int64_t));
}

const Statistics& Strategy::compositeAgreed(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, ProblemSet tolerated)
{
  if (!frame.verdict.problems().isWithin(tolerated))
  {
    // Every rank holds the same verdict, so every rank refuses together.
    throw std::logic_error(
      "SLIC (" + std::string(support().name) + "): compositeAgreed with a frame it cannot composite");
  }
  statistics_ = {};
  communicator_.resetTraffic();
  const double start = communicator_.now();
  localFailure_.clear();
  frameCompression_ = compressionChoice_.forNextFrame();
  try
  {
    compositeFrame(frame, local, result, statistics_);
  }
  catch (...)
  {
    // Whatever it is, this rank finishes the exchange: were every rank to throw it together, every
    // rank would finish alike, and none would wait for ever.
    recoverFromLocalFailure(frame, local, result, describeCurrentException());
  }
  // What the communicator counted, plus what a strategy that talks MPI by other means reported.
  const TrafficCounters& counted = communicator_.traffic();
  statistics_.traffic.bytesSent += counted.bytesSent;
  statistics_.traffic.messagesSent += counted.messagesSent;
  statistics_.traffic.bytesReceived += counted.bytesReceived;
  statistics_.traffic.messagesReceived += counted.messagesReceived;
  statistics_.traffic.payloadBytesSent += counted.payloadBytesSent;
  statistics_.traffic.codecSeconds += counted.codecSeconds;
  statistics_.seconds.validate = frame.agreementSeconds;
  statistics_.seconds.total = communicator_.now() - start + statistics_.seconds.validate;
  statistics_.faults = ProblemSet::fromBits(statistics_.faults.bits() | frame.deferred.bits());
  summarize(communicator_, statistics_, frame.description.hostRank, summary_);
  compressionChoice_.learn(frameCompression_, summary_);
  if (!summary_.faults.isClean())
  {
    throw FrameError(support().name, summary_.faults, nullptr, localFailure_);
  }
  return statistics_;
}

void Strategy::recoverFromLocalFailure(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, const std::string& failure)
{
  localFailure_ = failure;
  statistics_.faults.report(Problem::LocalFailure);
  try
  {
    finishAfterFailure(frame, local, result, statistics_);
  }
  catch (...)
  {
    communicator_.abort("SLIC (" + std::string(support().name) + "): rank " + std::to_string(communicator_.rank()) +
      " failed (" + failure + ") and could not finish the frame's messages (" + describeCurrentException() +
      "); ending the job rather than leaving its peers waiting");
  }
}

std::unique_ptr<Strategy> createStrategy(Algorithm algorithm, Communicator& communicator, const StrategyOptions& options)
{
  switch (algorithm)
  {
    case Algorithm::SLIC: return std::make_unique<SLICStrategy>(communicator, options);
    case Algorithm::DirectSend: return std::make_unique<DirectSendStrategy>(communicator, options);
    case Algorithm::BinarySwap: return std::make_unique<BinarySwapStrategy>(communicator, options);
    case Algorithm::RadixK: return std::make_unique<RadixKStrategy>(communicator, options);
    case Algorithm::Reference: return std::make_unique<ReferenceStrategy>(communicator);
  }
  throw std::invalid_argument("SLIC: no such compositing algorithm");
}

const char* nameOf(Algorithm algorithm)
{
  switch (algorithm)
  {
    case Algorithm::SLIC: return "slic";
    case Algorithm::DirectSend: return "direct-send";
    case Algorithm::BinarySwap: return "binary-swap";
    case Algorithm::RadixK: return "radix-k";
    case Algorithm::Reference: return "reference";
  }
  return "";
}

Algorithm algorithmNamed(const std::string& name)
{
  for (const Algorithm algorithm :
    { Algorithm::SLIC, Algorithm::DirectSend, Algorithm::BinarySwap, Algorithm::RadixK, Algorithm::Reference })
  {
    if (name == nameOf(algorithm))
    {
      return algorithm;
    }
  }
  throw std::invalid_argument("SLIC: no compositing algorithm is called '" + name + "'");
}

std::unique_ptr<Strategy> createStrategy(
  const std::string& name, Communicator& communicator, const StrategyOptions& options)
{
  return createStrategy(algorithmNamed(name), communicator, options);
}

} // namespace slic
