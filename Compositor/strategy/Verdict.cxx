#include "strategy/Verdict.h"

#include <utility>

namespace slic
{
namespace
{
const char* describeCore(Problem problem)
{
  switch (problem)
  {
    case Problem::BadSize: return "the frame's width and height must be positive";
    case Problem::TooLarge: return "the frame has more pixels than this machine can address";
    case Problem::ImageSizeMismatch: return "a rank's image size differs from the frame's size";
    case Problem::ShortColorBuffer: return "a rank's colour buffer is null or smaller than width x height pixels";
    case Problem::MissingDepthBuffer:
      return "z-buffer mode needs a depth buffer of width x height floats on every rank";
    case Problem::NonFiniteMatrix: return "the view-projection matrix has a NaN or infinite entry";
    case Problem::SingularMatrix: return "the view-projection matrix is singular";
    case Problem::BoundsCountMismatch:
      return "the frame must hold one box per rank (or, with BoundsScope::ThisRank, this rank's box alone)";
    case Problem::NonFiniteBounds: return "a rank's bounds have a NaN or infinite value";
    case Problem::HostOutOfRange: return "the host rank is outside the communicator";
    case Problem::MarginOutOfRange:
      return "the footprint margin must be at least 0 and at most (2^31 - 3 - the image's larger side) / 2 pixels";
    case Problem::NearPlaneBehindEye:
      return "the camera's near plane is not in front of the eye: a rank's block beyond its near plane reaches "
             "behind the host camera's eye (w <= 0)";
    case Problem::OverlappingBounds:
      return "ranks' bounds overlap, or occlude one another in a cycle from this viewpoint, so no visibility "
             "order exists for ordered compositing";
    case Problem::BadResultBuffer:
      return "the host's result image must match the frame's size and the images' format, with depth in "
             "z-buffer mode";
    case Problem::DescriptionDisagreement:
      return "ranks disagree about the frame description (size, mode, host, margin or format) or about the "
             "strategy and its options";
    case Problem::BoundsDisagreement: return "ranks disagree about the ranks' bounds";
    case Problem::CameraDisagreement:
      return "a rank's camera differs from the host's by more than 0.01 pixel on the blocks' corners, so its "
             "image was rendered for another view";
    case Problem::DepthRangeDisagreement:
      return "a rank's camera maps depth to other near and far planes than the host's (its clipping range was "
             "reset apart), so its depths cannot be compared with the others' in z-buffer mode";
    case Problem::UnsupportedFormat:
      return "this strategy does not support the image's pixel format or the frame's mode";
    case Problem::DecodeFailure: return "a received message does not hold the spans its schedule says";
    case Problem::LocalFailure: return "a rank failed during the exchange (out of memory or an internal error)";
    case Problem::GeometryDisagreement:
      return "ranks computed different hulls, footprints or visibility orders from the same frame (their "
             "floating-point arithmetic differs)";
    default: return nullptr;
  }
}
} // namespace

ProblemSet problemsAnotherStrategyAvoids()
{
  ProblemSet set;
  set.report(Problem::UnsupportedFormat);
  set.report(Problem::DecodeFailure);
  set.report(Problem::GeometryDisagreement);
  return set;
}

void Verdict::add(ProblemSet problems, int rank)
{
  for (int p = 0; p < int(Problem::Capacity); ++p)
  {
    if (problems.has(Problem(p)))
    {
      add(Problem(p), rank);
    }
  }
}

void Verdict::add(Problem problem, int rank)
{
  int32_t& first = firstRank_[size_t(problem)];
  first = seen_.has(problem) && first <= rank ? first : rank;
  seen_.report(problem);
}

std::string Verdict::describe(ProblemDescriber caller) const
{
  std::string message;
  for (int p = 0; p < int(Problem::Capacity); ++p)
  {
    const Problem problem = Problem(p);
    if (!seen_.has(problem))
    {
      continue;
    }
    const char* text = p >= int(Problem::FirstCaller) && caller ? caller(problem) : describeCore(problem);
    message += message.empty() ? "" : "; ";
    message += text ? text : "problem " + std::to_string(p);
    message += " (first on rank " + std::to_string(firstRank(problem)) + ")";
  }
  return message;
}

FrameError::FrameError(const std::string& strategy, const Verdict& verdict, ProblemDescriber caller, std::string detail)
  : std::runtime_error("SLIC (" + strategy + "): invalid frame: " + verdict.describe(caller))
  , verdict_(verdict)
  , detail_(std::move(detail))
{
}

} // namespace slic
