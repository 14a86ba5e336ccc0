#include "strategy/FrameValidation.h"

#include "geometry/Projection.h"
#include "geometry/Viewpoint.h"
#include "schedule/VisibilityOrder.h"

#include <Eigen/LU>

#include <array>
#include <cstring>
#include <limits>

namespace slic
{
namespace
{
enum Problem
{
  BadSize,
  TooLarge,
  ImageSizeMismatch,
  ShortColorBuffer,
  MissingDepthBuffer,
  UnsupportedFormat,
  NonFiniteMatrix,
  SingularMatrix,
  BoundsCountMismatch,
  NonFiniteBounds,
  HostOutOfRange,
  NegativeMargin,
  NearPlaneBehindEye,
  OverlappingBounds,
  BadResultBuffer,
  ProblemCount
};

const char* describe(Problem problem)
{
  switch (problem)
  {
    case BadSize: return "the frame's width and height must be positive";
    case TooLarge: return "the frame has more pixels than this machine can address";
    case ImageSizeMismatch: return "a rank's image size differs from the frame's size";
    case ShortColorBuffer: return "a rank's colour buffer is null or smaller than width x height pixels";
    case MissingDepthBuffer: return "z-buffer mode needs a depth buffer of width x height floats on every rank";
    case UnsupportedFormat: return "this strategy does not support the image's pixel format or the frame's mode";
    case NonFiniteMatrix: return "the view-projection matrix has a NaN or infinite entry";
    case SingularMatrix: return "the view-projection matrix is singular";
    case BoundsCountMismatch: return "the frame must hold one box per rank";
    case NonFiniteBounds: return "a rank's bounds have a NaN or infinite value";
    case HostOutOfRange: return "the host rank is outside the communicator";
    case NegativeMargin: return "the footprint margin must not be negative";
    case NearPlaneBehindEye: return "the camera's near plane is not in front of the eye (w <= 0 beyond it)";
    case OverlappingBounds: return "ranks' bounds overlap, so no visibility order exists for ordered compositing";
    case BadResultBuffer: return "the host's result image must match the frame's size and the images' format, with depth in z-buffer mode";
    case ProblemCount: break;
  }
  return "unknown problem";
}

uint64_t fnv1a(uint64_t hash, const void* data, size_t bytes)
{
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i)
  {
    hash = (hash ^ p[i]) * 1099511628211ull;
  }
  return hash;
}

// The description every rank must share, as one number.
uint64_t checksum(const FrameDescription& frame, PixelFormat format)
{
  uint64_t hash = 14695981039346656037ull;
  const int32_t scalars[5] = { frame.width, frame.height, static_cast<int32_t>(frame.mode), frame.hostRank,
    frame.marginPixels };
  hash = fnv1a(hash, scalars, sizeof(scalars));
  hash = fnv1a(hash, &format, sizeof(format));
  hash = fnv1a(hash, frame.viewProjection.data(), 16 * sizeof(double));
  for (const Box& box : frame.bounds)
  {
    hash = fnv1a(hash, box.min.data(), 3 * sizeof(double));
    hash = fnv1a(hash, box.max.data(), 3 * sizeof(double));
  }
  return hash;
}

bool bufferHolds(const ImageView& image, int64_t pixels, PixelFormat format, bool depth)
{
  return image.color && image.colorBytes >= size_t(pixels) * colorBytesPerPixel(format) &&
    (!depth || (image.depth && image.depthCount >= size_t(pixels)));
}

bool nearPlaneInFront(const FrameDescription& frame)
{
  for (const Box& box : frame.bounds)
  {
    for (const Eigen::Vector4d& vertex : clipBoxToNearPlane(box, frame.viewProjection))
    {
      if (!(vertex.w() > 0.0))
      {
        return false;
      }
    }
  }
  return true;
}

class LocalVerdict
{
public:
  explicit LocalVerdict(int rank) : mark_(std::numeric_limits<uint64_t>::max() - uint64_t(rank)) {}
  void report(Problem problem) { values_[problem] = mark_; }
  bool found(Problem problem) const { return values_[problem] != 0; }
  std::array<uint64_t, ProblemCount + 2>& values() { return values_; }

private:
  uint64_t mark_; // the max over ranks then names the lowest rank that saw the problem
  std::array<uint64_t, ProblemCount + 2> values_{};
};

void checkImages(const FrameDescription& frame, const ConstImageView& local, const ImageView& result,
  const StrategySupport& support, bool isHost, LocalVerdict& verdict)
{
  const bool zbuffer = frame.mode == CompositeMode::ZBuffer;
  if (frame.width <= 0 || frame.height <= 0)
  {
    verdict.report(BadSize);
    return;
  }
  const int64_t pixels = int64_t{ frame.width } * frame.height;
  // Byte counts are size_t products of pixels and at most 20 bytes per pixel.
  if (uint64_t(pixels) > std::numeric_limits<size_t>::max() / 32)
  {
    verdict.report(TooLarge);
    return;
  }
  if (local.width != frame.width || local.height != frame.height)
  {
    verdict.report(ImageSizeMismatch);
  }
  if (!local.color || local.colorBytes < size_t(pixels) * colorBytesPerPixel(local.format))
  {
    verdict.report(ShortColorBuffer);
  }
  if (zbuffer && (!local.depth || local.depthCount < size_t(pixels)))
  {
    verdict.report(MissingDepthBuffer);
  }
  const bool formatSupported = (local.format == PixelFormat::RGBA8 && support.rgba8) ||
    (local.format == PixelFormat::RGBA32F && support.rgba32f);
  const bool modeSupported = frame.mode == CompositeMode::Over || (zbuffer && support.zbuffer);
  if (!formatSupported || !modeSupported)
  {
    verdict.report(UnsupportedFormat);
  }
  if (isHost &&
    (result.width != frame.width || result.height != frame.height || result.format != local.format ||
      !bufferHolds(result, pixels, local.format, zbuffer)))
  {
    verdict.report(BadResultBuffer);
  }
}

void checkGeometry(const FrameDescription& frame, int ranks, LocalVerdict& verdict)
{
  if (!frame.viewProjection.allFinite())
  {
    verdict.report(NonFiniteMatrix);
  }
  else if (frame.viewProjection.determinant() == 0.0)
  {
    verdict.report(SingularMatrix);
  }
  if (frame.bounds.size() != size_t(ranks))
  {
    verdict.report(BoundsCountMismatch);
  }
  for (const Box& box : frame.bounds)
  {
    if (!box.isFinite())
    {
      verdict.report(NonFiniteBounds);
    }
  }
  if (frame.hostRank < 0 || frame.hostRank >= ranks)
  {
    verdict.report(HostOutOfRange);
  }
  if (frame.marginPixels < 0)
  {
    verdict.report(NegativeMargin);
  }
  if (!verdict.found(NonFiniteMatrix) && !verdict.found(SingularMatrix) && !verdict.found(NonFiniteBounds) &&
    !nearPlaneInFront(frame))
  {
    verdict.report(NearPlaneBehindEye);
  }
}

std::string combinedMessage(const std::array<uint64_t, ProblemCount + 2>& values)
{
  std::string message;
  for (int problem = 0; problem < ProblemCount; ++problem)
  {
    if (values[problem] != 0)
    {
      const uint64_t rank = std::numeric_limits<uint64_t>::max() - values[problem];
      message += message.empty() ? "" : "; ";
      message += describe(static_cast<Problem>(problem));
      message += " (first on rank " + std::to_string(rank) + ")";
    }
  }
  const uint64_t highest = values[ProblemCount];
  const uint64_t lowest = ~values[ProblemCount + 1];
  if (highest != lowest)
  {
    message += message.empty() ? "" : "; ";
    message += "ranks disagree about the frame description (size, camera, bounds, mode, host, margin or format)";
  }
  return message;
}
} // namespace

void prepareFrame(Communicator& communicator, const FrameDescription& frame, const ConstImageView& local,
  const ImageView& result, const StrategySupport& support, PreparedFrame& prepared)
{
  LocalVerdict verdict(communicator.rank());
  checkImages(frame, local, result, support, communicator.rank() == frame.hostRank, verdict);
  checkGeometry(frame, communicator.size(), verdict);

  prepared.description = &frame;
  prepared.layout = { local.format, frame.mode };
  prepared.visibilityOrder.clear();
  const bool geometryUsable = !verdict.found(NonFiniteMatrix) && !verdict.found(SingularMatrix) &&
    !verdict.found(NonFiniteBounds) && !verdict.found(BoundsCountMismatch);
  if (geometryUsable)
  {
    if (frame.mode == CompositeMode::Over)
    {
      if (!visibilityOrder(frame.bounds, viewpointOf(frame.viewProjection), prepared.visibilityOrder))
      {
        verdict.report(OverlappingBounds);
      }
    }
    else
    {
      for (int rank = 0; rank < communicator.size(); ++rank)
      {
        prepared.visibilityOrder.push_back(rank);
      }
    }
  }

  auto& values = verdict.values();
  const uint64_t sum = checksum(frame, local.format);
  values[ProblemCount] = sum;
  values[ProblemCount + 1] = ~sum;
  communicator.allReduceMax(values.data(), static_cast<int>(values.size()));
  const std::string message = combinedMessage(values);
  if (!message.empty())
  {
    throw FrameError(std::string("SLIC (") + support.name + "): invalid frame: " + message);
  }
  prepared.orderPosition.assign(prepared.visibilityOrder.size(), 0);
  for (size_t position = 0; position < prepared.visibilityOrder.size(); ++position)
  {
    prepared.orderPosition[prepared.visibilityOrder[position]] = static_cast<int>(position);
  }
}

} // namespace slic
