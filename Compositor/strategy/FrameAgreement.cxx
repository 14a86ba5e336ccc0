#include "strategy/FrameAgreement.h"

#include "geometry/Projection.h"
#include "geometry/Viewpoint.h"
#include "image/DrawnRegion.h"
#include "schedule/Checksum.h"
#include "schedule/VisibilityOrder.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <string>
#include <type_traits>

namespace slic
{
namespace
{
static_assert(std::is_trivially_copyable<AgreementRecord>::value, "records travel as bytes");

uint64_t sharedHash(const FrameDescription& frame, PixelFormat format)
{
  const int32_t scalars[7] = { frame.width, frame.height, static_cast<int32_t>(frame.mode), frame.hostRank,
    frame.marginPixels, static_cast<int32_t>(format), static_cast<int32_t>(frame.boundsScope) };
  return checksum(ChecksumBasis, scalars, sizeof(scalars));
}

uint64_t boundsHash(const std::vector<Box>& bounds)
{
  uint64_t hash = ChecksumBasis;
  for (const Box& box : bounds)
  {
    hash = checksum(hash, box.min.data(), 3 * sizeof(double));
    hash = checksum(hash, box.max.data(), 3 * sizeof(double));
  }
  return hash;
}

bool bufferHolds(const ImageView& image, int64_t pixels, PixelFormat format, bool depth)
{
  return image.color && image.colorBytes >= size_t(pixels) * colorBytesPerPixel(format) &&
    (!depth || (image.depth && image.depthCount >= size_t(pixels)));
}

// Whether every vertex of the box beyond nearPlane lies in front of the matrix's eye (w > 0).
bool inFrontOfTheEye(const Box& box, const Eigen::Vector4d& nearPlane, const Eigen::Matrix4d& viewProjection,
  std::vector<Eigen::Vector4d>& scratch)
{
  clipBox(box, nearPlane, viewProjection, scratch);
  return std::all_of(scratch.begin(), scratch.end(), [](const Eigen::Vector4d& vertex) { return vertex.w() > 0.0; });
}

void checkImages(const FrameDescription& frame, const ConstImageView& local, const ImageView& result,
  const StrategySupport& support, bool isHost, ProblemSet& problems)
{
  const bool zbuffer = frame.mode == CompositeMode::ZBuffer;
  if (frame.width <= 0 || frame.height <= 0)
  {
    problems.report(Problem::BadSize);
    return;
  }
  const int64_t pixels = int64_t{ frame.width } * frame.height;
  // Byte counts are size_t products of pixels and at most 20 bytes per pixel.
  if (uint64_t(pixels) > std::numeric_limits<size_t>::max() / 32)
  {
    problems.report(Problem::TooLarge);
    return;
  }
  if (local.width != frame.width || local.height != frame.height)
  {
    problems.report(Problem::ImageSizeMismatch);
  }
  if (!local.color || local.colorBytes < size_t(pixels) * colorBytesPerPixel(local.format))
  {
    problems.report(Problem::ShortColorBuffer);
  }
  if (zbuffer && (!local.depth || local.depthCount < size_t(pixels)))
  {
    problems.report(Problem::MissingDepthBuffer);
  }
  const bool formatSupported = (local.format == PixelFormat::RGBA8 && support.rgba8) ||
    (local.format == PixelFormat::RGBA32F && support.rgba32f);
  const bool modeSupported = frame.mode == CompositeMode::Over || (zbuffer && support.zbuffer);
  if (!formatSupported || !modeSupported)
  {
    problems.report(Problem::UnsupportedFormat);
  }
  if (isHost &&
    (result.width != frame.width || result.height != frame.height || result.format != local.format ||
      !bufferHolds(result, pixels, local.format, zbuffer)))
  {
    problems.report(Problem::BadResultBuffer);
  }
}

// What this rank alone can see of its own description.
void checkOwnDescription(const FrameDescription& frame, int ranks, ProblemSet& problems)
{
  if (!frame.viewProjection.allFinite())
  {
    problems.report(Problem::NonFiniteMatrix);
  }
  else if (frame.viewProjection.determinant() == 0.0)
  {
    problems.report(Problem::SingularMatrix);
  }
  const size_t expected = frame.boundsScope == FrameDescription::BoundsScope::ThisRank ? 1 : size_t(ranks);
  if (frame.bounds.size() != expected)
  {
    problems.report(Problem::BoundsCountMismatch);
  }
  if (frame.hostRank < 0 || frame.hostRank >= ranks)
  {
    problems.report(Problem::HostOutOfRange);
  }
  // The footprints dilate in int32 coordinates: the image's side plus twice the margin must fit.
  const int64_t widest = int64_t{ std::max(frame.width, frame.height) } + 2 * int64_t{ frame.marginPixels } + 2;
  if (frame.marginPixels < 0 || widest > std::numeric_limits<int32_t>::max())
  {
    problems.report(Problem::MarginOutOfRange);
  }
}

AgreementRecord recordOf(
  const FrameDescription& frame, PixelFormat format, uint64_t strategyChecksum, int rank, ProblemSet problems)
{
  AgreementRecord record;
  record.problems = problems.bits();
  record.sharedHash = checksum(sharedHash(frame, format), &strategyChecksum, sizeof(strategyChecksum));
  const bool everyRank = frame.boundsScope == FrameDescription::BoundsScope::EveryRank;
  record.boundsHash = everyRank ? boundsHash(frame.bounds) : 0;
  std::memcpy(record.viewProjection, frame.viewProjection.data(), sizeof(record.viewProjection));
  const size_t own = everyRank ? size_t(rank) : 0;
  const Box box = own < frame.bounds.size() ? frame.bounds[own] : Box{};
  const double bounds[6] = { box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z() };
  std::memcpy(record.box, bounds, sizeof(bounds));
  return record;
}

// This rank's drawn region into its record, where its own box and camera can be projected and
// its images passed their checks.
void measureDrawnRegion(const FrameDescription& frame, const ConstImageView& local, int rank, ProblemSet problems,
  Footprint& scanned, std::vector<Eigen::Vector4d>& clipped, AgreementRecord& record)
{
  const size_t own = frame.boundsScope == FrameDescription::BoundsScope::EveryRank ? size_t(rank) : 0;
  if (!problems.isEmpty() || own >= frame.bounds.size() || !frame.bounds[own].isFinite() ||
    !inFrontOfTheEye(frame.bounds[own], nearPlaneOf(frame.viewProjection), frame.viewProjection, clipped))
  {
    return;
  }
  drawnRegionScan(frame.bounds[own], frame.viewProjection, frame.width, frame.height, frame.marginPixels, scanned);
  const PixelRect region = drawnRegion(local, { local.format, frame.mode }, scanned);
  const int32_t corners[4] = { region.x0, region.y0, region.x1, region.y1 };
  std::memcpy(record.drawn, corners, sizeof(corners));
  record.drawnMeasured = 1;
}

// A rank's drawn region as its record has it: the whole image where it did not measure one.
PixelRect drawnRegionOf(const AgreementRecord& record, const FrameDescription& frame)
{
  const PixelRect whole{ 0, 0, frame.width, frame.height };
  return record.drawnMeasured ? PixelRect{ record.drawn[0], record.drawn[1], record.drawn[2], record.drawn[3] } : whole;
}

Eigen::Matrix4d matrixOf(const AgreementRecord& record)
{
  Eigen::Matrix4d matrix;
  std::memcpy(matrix.data(), record.viewProjection, sizeof(record.viewProjection));
  return matrix;
}

// Everything below reads only the gathered records, so every rank reaches the same conclusions.
// Returns whether the frame's camera and bounds were agreed, problems or not: false where they
// could not be (the description or the bounds disagree, or cannot be projected).
bool agreeOnRecords(const std::vector<AgreementRecord>& records, const FrameDescription& frame, PreparedFrame& prepared)
{
  const int ranks = int(records.size());
  Verdict& verdict = prepared.verdict;
  for (int rank = 0; rank < ranks; ++rank)
  {
    verdict.add(ProblemSet::fromBits(records[rank].problems), rank);
    if (records[rank].sharedHash != records[0].sharedHash)
    {
      verdict.add(Problem::DescriptionDisagreement, rank);
    }
  }
  FrameDescription& agreed = prepared.description;
  agreed.bounds.resize(size_t(ranks));
  for (int rank = 0; rank < ranks; ++rank)
  {
    agreed.bounds[rank] = Box::fromBounds(records[rank].box);
    if (!agreed.bounds[rank].isFinite())
    {
      verdict.add(Problem::NonFiniteBounds, rank);
    }
  }
  if (verdict.has(Problem::DescriptionDisagreement) || verdict.has(Problem::HostOutOfRange) ||
    verdict.has(Problem::BoundsCountMismatch))
  {
    return false;
  }
  if (frame.boundsScope == FrameDescription::BoundsScope::EveryRank)
  {
    const uint64_t gathered = boundsHash(agreed.bounds);
    for (int rank = 0; rank < ranks; ++rank)
    {
      if (records[rank].boundsHash != gathered)
      {
        verdict.add(Problem::BoundsDisagreement, rank);
      }
    }
  }
  const int host = frame.hostRank;
  agreed.viewProjection = matrixOf(records[host]);
  if (verdict.has(Problem::NonFiniteBounds) || !agreed.viewProjection.allFinite() ||
    agreed.viewProjection.determinant() == 0.0)
  {
    return false; // the host reported its matrix; nothing can be projected
  }
  // Each box as its owner rendered it, beyond its own near plane, must lie in front of the eye. Where
  // it does under the owner's own camera, the two cameras are different views.
  std::vector<Eigen::Vector4d>& clipped = prepared.clipped;
  for (int rank = 0; rank < ranks; ++rank)
  {
    const Box& box = agreed.bounds[rank];
    const Eigen::Vector4d& nearPlane = prepared.clipping.nearPlanes[rank];
    if (!inFrontOfTheEye(box, nearPlane, agreed.viewProjection, clipped))
    {
      const bool ownCameraSeesIt = rank != host && inFrontOfTheEye(box, nearPlane, matrixOf(records[rank]), clipped);
      verdict.add(ownCameraSeesIt ? Problem::CameraDisagreement : Problem::NearPlaneBehindEye, rank);
    }
  }
  if (frame.mode == CompositeMode::Over &&
    !visibilityOrder(agreed.bounds, viewpointOf(agreed.viewProjection, agreed.bounds), prepared.visibilityOrder))
  {
    verdict.add(Problem::OverlappingBounds, host);
  }
  if (frame.mode == CompositeMode::ZBuffer)
  {
    for (int rank = 0; rank < ranks; ++rank)
    {
      prepared.visibilityOrder.push_back(rank);
    }
  }
  return true;
}

// The corners of the part of each box beyond either matrix's near plane, and the crossings of its
// edges with it, as world points (clipBox through the identity): a rank's renderer clips at its
// own near plane, the footprints at each owner's, so what lies beyond either must agree.
void visiblePoints(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const std::vector<Box>& bounds,
  std::vector<Eigen::Vector4d>& points)
{
  std::vector<Eigen::Vector4d> clipped;
  for (const Box& box : bounds)
  {
    for (const Eigen::Matrix4d* matrix : { &a, &b })
    {
      clipBox(box, nearPlaneOf(*matrix), Eigen::Matrix4d::Identity(), clipped);
      points.insert(points.end(), clipped.begin(), clipped.end());
    }
  }
}

// The largest difference, less 1e-9 of the values' size (rounding in huge coordinates), between
// what the two matrices make of each visible point; infinite where one puts a point behind the eye.
template <typename Measure>
double largestDifference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const std::vector<Box>& bounds,
  Measure measure)
{
  std::vector<Eigen::Vector4d> points;
  visiblePoints(a, b, bounds, points);
  double deviation = 0.0;
  for (const Eigen::Vector4d& point : points)
  {
    const Eigen::Vector4d pa = a * point;
    const Eigen::Vector4d pb = b * point;
    if (!(pa.w() > 0.0) || !(pb.w() > 0.0))
    {
      return std::numeric_limits<double>::infinity();
    }
    const auto xa = measure(pa), xb = measure(pb); // fixed-size arrays
    const auto excess = ((xa - xb).abs() - 1e-9 * xa.abs().max(xb.abs())).eval();
    deviation = std::max(deviation, excess.maxCoeff());
    if (!(deviation == deviation))
    {
      return std::numeric_limits<double>::infinity();
    }
  }
  return deviation;
}
} // namespace

double cameraDeviation(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const std::vector<Box>& bounds,
  int width, int height)
{
  const Eigen::Array2d pixels(0.5 * width, 0.5 * height);
  return largestDifference(a, b, bounds,
    [&](const Eigen::Vector4d& clip) -> Eigen::Array2d { return clip.head<2>().array() / clip.w() * pixels; });
}

double depthDeviation(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const std::vector<Box>& bounds)
{
  using Depth = Eigen::Array<double, 1, 1>;
  return largestDifference(
    a, b, bounds, [](const Eigen::Vector4d& clip) { return Depth(0.5 * clip.z() / clip.w() + 0.5); });
}

void drawnRegionScan(const Box& box, const Eigen::Matrix4d& ownCamera, int width, int height, int margin,
  Footprint& scanned)
{
  std::vector<Point2> corners;
  for (const Point2& vertex : projectBox(box, ownCamera, width, height))
  {
    // The tolerance, and the rounding cameraDeviation forgives in huge off-screen coordinates.
    const double grown = 2.0 * (CameraTolerancePixels + 1e-9 * vertex.cwiseAbs().maxCoeff());
    for (const double dx : { -grown, grown })
    {
      for (const double dy : { -grown, grown })
      {
        corners.push_back(vertex + Point2(dx, dy));
      }
    }
  }
  // The whole margin, however wide: a hull far off the image reaches into it through the margin.
  // The frame's checks (MarginOutOfRange) keep it within the footprints' int32 coordinates.
  scanned.rasterize(convexHull(corners), width, height, margin, { 0, height });
}

namespace
{
// What every rank concludes from the gathered records, and this rank's own camera checks.
void agreeOnGathered(const FrameDescription& frame, const ConstImageView& local, const StrategySupport& support,
  const AgreementRecord& mine, PreparedFrame& prepared)
{
  FootprintClipping& clipping = prepared.clipping;
  clipping.nearPlanes.clear();
  clipping.drawn.clear();
  for (const AgreementRecord& record : prepared.records)
  {
    clipping.nearPlanes.push_back(nearPlaneOf(matrixOf(record)));
    if (support.measuresDrawnRegion)
    {
      clipping.drawn.push_back(drawnRegionOf(record, frame));
    }
  }

  prepared.description = frame;
  prepared.layout = { local.format, frame.mode };
  prepared.visibilityOrder.clear();
  prepared.orderPosition.clear();
  prepared.verdict = Verdict();
  prepared.deferred = ProblemSet();
  // A frame with problems still gets its camera checks and order positions: a caller may
  // composite it through a strategy that tolerates them (the VTK layer's fallback to the
  // reference), and a rank rendered for another view must fail that frame too.
  if (!agreeOnRecords(prepared.records, frame, prepared))
  {
    return;
  }
  const FrameDescription& agreed = prepared.description;
  if (std::memcmp(mine.viewProjection, prepared.records[frame.hostRank].viewProjection, sizeof(mine.viewProjection)))
  {
    if (!(cameraDeviation(agreed.viewProjection, frame.viewProjection, agreed.bounds, frame.width, frame.height) <=
          CameraTolerancePixels))
    {
      prepared.deferred.report(Problem::CameraDisagreement);
    }
    if (frame.mode == CompositeMode::ZBuffer &&
      !(depthDeviation(agreed.viewProjection, frame.viewProjection, agreed.bounds) <= DepthTolerance))
    {
      prepared.deferred.report(Problem::DepthRangeDisagreement);
    }
  }
  if (prepared.visibilityOrder.size() != prepared.records.size())
  {
    return; // no order (the bounds overlap): nothing has a place in it
  }
  prepared.orderPosition.assign(prepared.visibilityOrder.size(), 0);
  for (size_t position = 0; position < prepared.visibilityOrder.size(); ++position)
  {
    prepared.orderPosition[prepared.visibilityOrder[position]] = static_cast<int>(position);
  }
}
} // namespace

void agreeOnFrame(Communicator& communicator, const FrameDescription& frame, const ConstImageView& local,
  const ImageView& result, const StrategySupport& support, uint64_t strategyChecksum, ProblemSet callerProblems,
  PreparedFrame& prepared)
{
  const int rank = communicator.rank();
  ProblemSet problems = callerProblems;
  checkImages(frame, local, result, support, rank == frame.hostRank, problems);
  checkOwnDescription(frame, communicator.size(), problems);

  try
  {
    prepared.records.resize(size_t(communicator.size()));
  }
  catch (const std::bad_alloc&)
  {
    // Without room for the records this rank cannot join the agreement its peers wait in.
    communicator.abort("SLIC: rank " + std::to_string(rank) + " cannot allocate the frame's agreement records");
  }
  AgreementRecord mine = recordOf(frame, local.format, strategyChecksum, rank, problems);
  if (support.measuresDrawnRegion)
  {
    try
    {
      measureDrawnRegion(frame, local, rank, problems, prepared.scanned, prepared.clipped, mine);
    }
    catch (const std::exception&)
    {
      mine.drawnMeasured = 0; // the whole image: clipping only saves work, and the frame goes on
    }
  }
  communicator.allGather(&mine, sizeof(mine), prepared.records.data());
  try
  {
    agreeOnGathered(frame, local, support, mine, prepared);
  }
  catch (const std::exception& error)
  {
    // Its peers go on into the frame's exchange; this rank, short of memory for a few small
    // vectors, could not follow them.
    communicator.abort("SLIC: rank " + std::to_string(rank) + " could not agree on the frame it gathered (" +
      error.what() + ")");
  }
}

} // namespace slic
