#pragma once
// One verdict for everything that can be wrong with a frame on any rank. Each rank sets a bit for
// each problem it saw; a collective the frame makes anyway (the agreement before the exchange, the
// statistics after it) carries every rank's bits; every rank then holds the same verdict and
// raises the same error. Frame validation, the VTK layer's checks and faults found during the
// exchange all go through it.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace slic
{

enum class Problem : uint8_t
{
  // The frame itself is wrong: no strategy can composite it.
  BadSize,
  TooLarge,
  ImageSizeMismatch,
  ShortColorBuffer,
  MissingDepthBuffer,
  NonFiniteMatrix,
  SingularMatrix,
  BoundsCountMismatch,
  NonFiniteBounds,
  HostOutOfRange,
  MarginOutOfRange,
  NearPlaneBehindEye,
  OverlappingBounds,
  BadResultBuffer,
  DescriptionDisagreement,
  BoundsDisagreement,
  CameraDisagreement,
  DepthRangeDisagreement,
  // This strategy could not composite the frame; the reference strategy can (not always after a
  // local failure: see problemsAnotherStrategyAvoids).
  UnsupportedFormat,
  DecodeFailure,
  LocalFailure,
  GeometryDisagreement,
  CoreCount,
  // A caller's own problems (the VTK layer's), which it describes itself.
  FirstCaller = 40,
  Capacity = 64
};

constexpr Problem callerProblem(int index)
{
  return Problem(int(Problem::FirstCaller) + index);
}

// The problems one rank saw.
class ProblemSet
{
public:
  ProblemSet() = default;
  static ProblemSet fromBits(uint64_t bits)
  {
    ProblemSet set;
    set.bits_ = bits;
    return set;
  }
  void report(Problem problem) { bits_ |= bit(problem); }
  bool has(Problem problem) const { return (bits_ & bit(problem)) != 0; }
  bool isEmpty() const { return bits_ == 0; }
  uint64_t bits() const { return bits_; }
  bool isWithin(ProblemSet allowed) const { return (bits_ & ~allowed.bits_) == 0; }

private:
  static uint64_t bit(Problem problem) { return uint64_t{ 1 } << unsigned(problem); }
  uint64_t bits_ = 0;
};

// The problems the frame can recover from by compositing with the reference strategy, which
// supports every format and mode and decodes nothing. Not a local failure: mostly memory, of which
// the reference needs more (every image whole on the host).
ProblemSet problemsAnotherStrategyAvoids();

// A caller's text for its own problems (from Problem::FirstCaller on); null for one it does not know.
using ProblemDescriber = const char* (*)(Problem problem);

// Every rank's problems, the same on every rank once every rank has added the same sets.
class Verdict
{
public:
  Verdict() { firstRank_.fill(-1); }
  void add(ProblemSet problems, int rank);
  void add(Problem problem, int rank);
  bool isClean() const { return seen_.isEmpty(); }
  bool has(Problem problem) const { return seen_.has(problem); }
  ProblemSet problems() const { return seen_; }
  int firstRank(Problem problem) const { return firstRank_[size_t(problem)]; }
  // "problem (first on rank r); ..." in the order of Problem.
  std::string describe(ProblemDescriber caller = nullptr) const;

private:
  ProblemSet seen_;
  std::array<int32_t, size_t(Problem::Capacity)> firstRank_;
};

class FrameError : public std::runtime_error
{
public:
  // detail: what this rank itself saw, when it has more to say than the verdict; kept apart, so
  // that what() is the same text on every rank.
  FrameError(const std::string& strategy, const Verdict& verdict, ProblemDescriber caller = nullptr,
    std::string detail = {});
  const Verdict& verdict() const { return verdict_; }
  const std::string& detail() const { return detail_; }

private:
  Verdict verdict_;
  std::string detail_;
};

} // namespace slic
