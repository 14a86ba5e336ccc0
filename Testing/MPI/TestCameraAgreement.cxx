// One camera for every rank. Renderers hand ranks cameras that agree only to rounding (ParaView's
// after vtkCamera::Elevation); every rank schedules with the host's, so such frames composite
// exactly as the host's camera says. A camera that is really another view is an error on every
// rank, found without a collective of its own.
#include "MPICase.h"
#include "RandomCases.h"
#include "geometry/Camera.h"
#include "geometry/Projection.h"
#include "schedule/FrameScheduler.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace slic;
using namespace slic::testing;

namespace
{
// Each entry moved by steps units in the last place, alternating in sign.
Eigen::Matrix4d nudged(Eigen::Matrix4d matrix, int steps)
{
  for (int i = 0; i < 16; ++i)
  {
    double& entry = matrix.data()[i];
    for (int step = 0; step < steps; ++step)
    {
      entry = std::nextafter(entry, (i % 2 ? 1.0 : -1.0) * HUGE_VAL);
    }
  }
  return matrix;
}

// The matrix rotated about the view axis by angle radians: another view of the same scene.
Eigen::Matrix4d rolled(const Eigen::Matrix4d& matrix, double angle)
{
  Eigen::Matrix4d roll = Eigen::Matrix4d::Identity();
  roll(0, 0) = roll(1, 1) = std::cos(angle);
  roll(0, 1) = -std::sin(angle);
  roll(1, 0) = std::sin(angle);
  return roll * matrix;
}

// The matrix with its near and far planes where its own z / w is nearZ and farZ (nearZ < farZ, at
// points in front of the eye): row 2 becomes a combination of rows 2 and 3, so rows 0, 1 and 3,
// and so every pixel position, stay, as a clipping range set apart from the host's leaves them.
Eigen::Matrix4d withDepthRange(const Eigen::Matrix4d& matrix, double nearZ, double farZ)
{
  const double scale = 2.0 / (farZ - nearZ);
  Eigen::Matrix4d moved = matrix;
  moved.row(2) = scale * matrix.row(2) + (-1.0 - scale * nearZ) * matrix.row(3);
  return moved;
}

// The matrix with its clipping range reset to the box, as vtkRenderer::ResetCameraClippingRange
// with a rank's own bounds does: the near plane padding (a fraction) of the box's depth range in
// front of its nearest corner, the far plane at its farthest (padded, it could pass infinity).
// Where a corner is at or behind the eye the near plane stays.
Eigen::Matrix4d clippingRangeResetTo(const Eigen::Matrix4d& matrix, const Box& box, double padding)
{
  double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
  bool allInFront = true;
  for (int i = 0; i < 8 && !box.isEmpty(); ++i)
  {
    const Eigen::Vector4d clip = matrix * box.corner(i).homogeneous();
    allInFront = allInFront && clip.w() > 0.0;
    if (clip.w() > 0.0)
    {
      nearest = std::min(nearest, clip.z() / clip.w());
      farthest = std::max(farthest, clip.z() / clip.w());
    }
  }
  nearest = allInFront ? nearest : -1.0;
  if (!(farthest > nearest) || !std::isfinite(farthest))
  {
    return matrix;
  }
  // z / w grows with depth in front of the eye.
  nearest -= allInFront ? padding * (farthest - nearest) : 0.0;
  return withDepthRange(matrix, nearest, farthest);
}

// The matrix with its near plane through point (in front of the eye and the far plane), as a
// clipping range that cuts into the data leaves it.
Eigen::Matrix4d nearPlaneThrough(const Eigen::Matrix4d& matrix, const Eigen::Vector3d& point)
{
  const Eigen::Vector4d clip = matrix * point.homogeneous();
  return withDepthRange(matrix, clip.z() / clip.w(), 1.0);
}

// Every SLIC configuration of the strategy tests.
std::vector<Candidate> slicCandidates(Communicator& comm)
{
  std::vector<Candidate> candidates;
  for (Candidate& candidate : makeCandidates(comm))
  {
    if (candidate.config.name == "slic")
    {
      candidates.push_back(std::move(candidate));
    }
  }
  return candidates;
}

// Drawn pixels of image outside the footprint of box under camera (its own near plane).
int64_t drawnOutside(const ConstImageView& image, const Box& box, const Eigen::Matrix4d& camera, int margin)
{
  Footprint footprint;
  footprint.rasterize(projectBox(box, camera, image.width, image.height), image.width, image.height, margin,
    { 0, image.height });
  int64_t outside = 0;
  for (int32_t y = 0; y < image.height; ++y)
  {
    for (int32_t x = 0; x < image.width; ++x)
    {
      const RowInterval row = footprint.row(y);
      const uint8_t* pixel = image.colorAt(x, y);
      const bool drawn = std::any_of(pixel, pixel + colorBytesPerPixel(image.format), [](uint8_t b) { return b != 0; });
      outside += drawn && (x < row.x0 || x >= row.x1) ? 1 : 0;
    }
  }
  return outside;
}
} // namespace

TEST(CameraAgreement, CamerasThatDifferByRoundingGiveTheHostsImageBitForBit)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  for (const PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
  {
    for (int view = 0; view < 7; ++view)
    {
      const int host = view % comm.size();
      // Views 2, 3 and 6 in z-buffer mode, with either perturbation: depths within rounding of the
      // host's are still comparable.
      const CompositeMode mode = (view / 2) % 2 ? CompositeMode::ZBuffer : CompositeMode::Over;
      SceneFrame scene(comm, 93, 71, format, view, 0, host, mode);
      FrameDescription perturbed = scene.frame;
      // Every other rank's camera is off by rank ulps, or by a relative 1e-13 on odd views.
      if (comm.rank() != host)
      {
        perturbed.viewProjection = view % 2 ? scene.frame.viewProjection * (1.0 + 1e-13 * comm.rank())
                                            : nudged(scene.frame.viewProjection, comm.rank());
      }
      for (Candidate& candidate : candidates)
      {
        Image exact = scene.result;
        candidate.strategy->composite(scene.frame, scene.local.view(), exact.view());
        ASSERT_NO_THROW(candidate.strategy->composite(perturbed, scene.local.view(), scene.result.view()))
          << candidate.config.label() << ", view " << view;
        if (comm.rank() == host)
        {
          EXPECT_TRUE(sameColor(exact.view(), scene.result.view()))
            << candidate.config.label() << ", " << scene.describe() << ", view " << view;
          EXPECT_TRUE(mode == CompositeMode::Over || sameDepth(exact.view(), scene.result.view()))
            << candidate.config.label() << ", " << scene.describe() << ", view " << view;
        }
      }
    }
  }
}

// With the host's camera the one off by rounding, footprints may move by a pixel; the margin the
// VTK layer uses keeps every drawn pixel inside them, and blending with background is exact.
TEST(CameraAgreement, AHostCameraOffByRoundingStillCoversEveryDrawnPixel)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  for (int view = 0; view < 7; ++view)
  {
    const int host = (view + 1) % comm.size();
    SceneFrame scene(comm, 101, 67, PixelFormat::RGBA32F, view, 0, host);
    scene.frame.marginPixels = 1;
    FrameDescription perturbed = scene.frame;
    if (comm.rank() == host)
    {
      perturbed.viewProjection = nudged(scene.frame.viewProjection, 3);
    }
    for (Candidate& candidate : candidates)
    {
      Image expected = scene.result;
      candidate.strategy->composite(scene.frame, scene.local.view(), expected.view());
      candidate.strategy->composite(perturbed, scene.local.view(), scene.result.view());
      EXPECT_EQ(candidate.strategy->summary().pixelsOutsideFootprintTotal, 0u) << candidate.config.label();
      if (comm.rank() == host)
      {
        EXPECT_TRUE(sameColor(expected.view(), scene.result.view())) << candidate.config.label() << ", view " << view;
      }
    }
  }
}

TEST(CameraAgreement, AStaleCameraOnOneRankIsTheSameErrorEverywhereAndTheNextFrameWorks)
{
  Communicator comm(MPI_COMM_WORLD);
  if (comm.size() < 2)
  {
    GTEST_SKIP() << "needs a rank besides the host";
  }
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  SceneFrame scene(comm, 64, 48, PixelFormat::RGBA8, 2, 0, 0);
  FrameDescription stale = scene.frame;
  const int staleRank = comm.size() - 1;
  if (comm.rank() == staleRank)
  {
    stale.viewProjection = rolled(scene.frame.viewProjection, 0.02); // about a degree
  }
  for (Candidate& candidate : candidates)
  {
    Image expected = scene.result;
    candidate.strategy->composite(scene.frame, scene.local.view(), expected.view());
    const std::string message = frameErrorOf(*candidate.strategy, stale, scene.local.view(), scene.result.view());
    const std::string text = "camera differs from the host's by more than 0.01 pixel on the blocks' corners, so "
                                 "its image was rendered for another view (first on rank " +
      std::to_string(staleRank) + ")";
    EXPECT_NE(message.find(text), std::string::npos)
      << candidate.config.label() << ", rank " << comm.rank() << ": '" << message << "'";
    EXPECT_EQ(ranksWithError(comm, message), uint64_t(comm.size())) << candidate.config.label();

    candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
    if (comm.rank() == 0)
    {
      EXPECT_TRUE(sameColor(expected.view(), scene.result.view())) << candidate.config.label() << " after the error";
    }
  }
}

// A frame whose verdict holds only problems its caller tolerates (the VTK layer's fallback to the
// reference tolerates a prop drawn outside its bounds) is still composited in visibility order,
// from its first frame on, and still fails where a rank rendered another view.
TEST(CameraAgreement, AFrameWithToleratedProblemsKeepsItsOrderAndItsCameraCheck)
{
  Communicator comm(MPI_COMM_WORLD);
  if (comm.size() < 2)
  {
    GTEST_SKIP() << "needs a rank besides the host";
  }
  ProblemSet tolerated;
  tolerated.report(callerProblem(0));
  const ProblemSet reported = comm.rank() == comm.size() - 1 ? tolerated : ProblemSet();
  SceneFrame scene(comm, 64, 48, PixelFormat::RGBA8, 4, 0, 0);
  FrameDescription stale = scene.frame;
  if (comm.rank() == comm.size() - 1)
  {
    stale.viewProjection = rolled(scene.frame.viewProjection, 0.02); // about a degree
  }
  std::vector<Candidate> fresh = makeCandidates(comm, WithReference);
  std::vector<Candidate> clean = makeCandidates(comm, WithReference);
  for (size_t i = 0; i < fresh.size(); ++i)
  {
    Strategy& strategy = *fresh[i].strategy;
    const std::string label = fresh[i].config.label();
    Image expected = scene.result;
    clean[i].strategy->composite(scene.frame, scene.local.view(), expected.view());
    // The tolerated frame first, so that nothing is left from an earlier clean one.
    Image tolerant = scene.result;
    const PreparedFrame& prepared = strategy.agree(scene.frame, scene.local.view(), tolerant.view(), reported);
    ASSERT_FALSE(prepared.verdict.isClean()) << label;
    ASSERT_NO_THROW(strategy.compositeAgreed(prepared, scene.local.view(), tolerant.view(), tolerated)) << label;
    if (comm.rank() == 0)
    {
      EXPECT_TRUE(sameColor(expected.view(), tolerant.view())) << label << ": not the clean frame's image";
    }
    std::string message;
    try
    {
      const PreparedFrame& staleFrame = strategy.agree(stale, scene.local.view(), tolerant.view(), reported);
      strategy.compositeAgreed(staleFrame, scene.local.view(), tolerant.view(), tolerated);
    }
    catch (const FrameError& error)
    {
      message = error.what();
    }
    EXPECT_NE(message.find("rendered for another view (first on rank " + std::to_string(comm.size() - 1) + ")"),
      std::string::npos)
      << label << ", rank " << comm.rank() << ": '" << message << "'";
    EXPECT_EQ(ranksWithError(comm, message), uint64_t(comm.size())) << label;
  }
}

TEST(CameraAgreement, DeviationIsMeasuredInPixelsOnTheVisibleCorners)
{
  Box cube;
  cube.min = Eigen::Vector3d::Zero();
  cube.max = Eigen::Vector3d::Ones();
  const Eigen::Matrix4d camera = orbitCamera(cube, sphereDirections(7)[1], 200, 100);
  const std::vector<Box> bounds{ cube };
  EXPECT_EQ(cameraDeviation(camera, camera, bounds, 200, 100), 0.0);
  EXPECT_LT(cameraDeviation(camera, nudged(camera, 4), bounds, 200, 100), 1e-9);
  // A shift of clip x by 0.01 w moves every point by 0.01 * 200 / 2 = 1 pixel.
  Eigen::Matrix4d shifted = camera;
  shifted.row(0) += 0.01 * camera.row(3);
  EXPECT_NEAR(cameraDeviation(camera, shifted, bounds, 200, 100), 1.0, 1e-6);
  // A camera that puts a corner behind the eye is infinitely far off.
  Eigen::Matrix4d behind = camera;
  behind.row(3) = -camera.row(3);
  EXPECT_EQ(cameraDeviation(camera, behind, bounds, 200, 100), HUGE_VAL);
  // Empty boxes have no corners.
  EXPECT_EQ(cameraDeviation(camera, behind, { Box{} }, 200, 100), 0.0);
  // Corners beyond either camera's near plane count: with a's plane through the cube's centre, a
  // constant shift of clip x moves b's nearer corners (smaller w) farther than any a sees.
  const Eigen::Matrix4d cut = nearPlaneThrough(camera, Eigen::Vector3d::Constant(0.5));
  Eigen::Matrix4d moved = camera;
  moved.row(0) += 0.001 * Eigen::RowVector4d(0, 0, 0, 1);
  const double both = cameraDeviation(cut, moved, bounds, 200, 100);
  EXPECT_EQ(cameraDeviation(moved, cut, bounds, 200, 100), both);
  Eigen::Matrix4d movedAndCut = moved;
  movedAndCut.row(2) = cut.row(2);
  EXPECT_GT(both, 1.01 * cameraDeviation(cut, movedAndCut, bounds, 200, 100));
}

namespace
{
// Whether every pixel of the host camera's footprint of box (clipped at own's near plane, as the
// schedule clips it) lies in the region a rank with camera own scans for its drawn region.
bool scanHoldsTheHostFootprint(const Box& box, const Eigen::Matrix4d& host, const Eigen::Matrix4d& own, int width,
  int height, int margin, std::string& missed)
{
  Footprint hostFootprint, scanned;
  ProjectionScratch scratch;
  Polygon hull;
  projectBox(box, host, nearPlaneOf(own), width, height, scratch, hull);
  hostFootprint.rasterize(hull, width, height, margin, { 0, height });
  drawnRegionScan(box, own, width, height, margin, scanned);
  for (int32_t y = hostFootprint.rows().begin; y < hostFootprint.rows().end; ++y)
  {
    const RowInterval need = hostFootprint.row(y), have = scanned.row(y);
    if (!need.isEmpty() && (have.isEmpty() || have.x0 > need.x0 || have.x1 < need.x1))
    {
      missed = "row " + std::to_string(y) + " [" + std::to_string(need.x0) + ", " + std::to_string(need.x1) +
        ") against [" + std::to_string(have.x0) + ", " + std::to_string(have.x1) + ")";
      return false;
    }
  }
  return true;
}
} // namespace

// The region a rank scans for its drawn region holds the host camera's whole footprint whenever
// the cameras pass the check: random boxes, cameras and margins, the rank's camera moved by up to
// the tolerance, on one trial in three with its near plane through the box; and a sliver whose
// hull covers a pixel centre under the host's camera only.
TEST(CameraAgreement, TheDrawnRegionScanHoldsTheHostsFootprint)
{
  RandomCaseGenerator generator(1712);
  std::mt19937_64 random(5);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const RandomCase c = generator.next(120 * 120);
    const Box& box = c.boxes[size_t(trial) % c.boxes.size()];
    const double shift = CameraTolerancePixels * std::uniform_real_distribution<double>(-0.99, 0.99)(random);
    Eigen::Matrix4d own = c.viewProjection;
    const Eigen::Vector3d inside = box.min + (box.max - box.min).cwiseProduct(Eigen::Vector3d::Constant(0.37));
    const Eigen::Vector4d insideClip = own * inside.homogeneous();
    if (trial % 3 == 0 && insideClip.w() > 0.0 && insideClip.z() / insideClip.w() > -1.0 &&
      insideClip.z() / insideClip.w() < 1.0)
    {
      own = nearPlaneThrough(own, inside);
    }
    own.row(trial % 2) += 2.0 * shift / (trial % 2 ? c.height : c.width) * c.viewProjection.row(3);
    if (!(cameraDeviation(c.viewProjection, own, { box }, c.width, c.height) <= CameraTolerancePixels))
    {
      continue;
    }
    std::string missed;
    ASSERT_TRUE(scanHoldsTheHostFootprint(box, c.viewProjection, own, c.width, c.height, c.margin, missed))
      << c.camera << ", " << c.width << "x" << c.height << ", margin " << c.margin << ", trial " << trial << ": "
      << missed;
    ++checked;
  }
  EXPECT_GT(checked, 400);
  // A sliver 0.002 pixels wide at x = 10.5, seen by a camera 0.005 pixels to its right: no pixel
  // centre is in its hull there, while the host's covers column 10 (and 25 pixels with a margin of 2).
  Box sliver;
  sliver.min = { 0.0499, 0.0499, -0.5 };
  sliver.max = { 0.0501, 0.0501, 0.5 };
  Eigen::Matrix4d right = Eigen::Matrix4d::Identity();
  right(0, 3) = 2.0 * 0.005 / 20;
  for (const int margin : { 0, 2 })
  {
    std::string missed;
    EXPECT_TRUE(scanHoldsTheHostFootprint(sliver, Eigen::Matrix4d::Identity(), right, 20, 20, margin, missed))
      << "margin " << margin << ": " << missed;
  }
}

// The agreement check's checksum sees a hull that moves by a fraction of a pixel.
TEST(CameraAgreement, TheGeometryChecksumSeesAnyDifferenceInHullsFootprintsOrOrder)
{
  Box cube;
  cube.min = Eigen::Vector3d::Zero();
  cube.max = Eigen::Vector3d::Ones();
  const std::vector<Box> bounds = cubeBlocks(4, 0);
  const Eigen::Matrix4d camera = orbitCamera(cube, sphereDirections(7)[3], 120, 90);
  const ViewGeometry view{ 120, 90, camera, 1 };
  FrameScheduler scheduler;
  const uint64_t reference = scheduler.geometryChecksum(bounds, view, { 0, 1, 2, 3 });
  EXPECT_EQ(scheduler.geometryChecksum(bounds, view, { 0, 1, 2, 3 }), reference);
  EXPECT_NE(scheduler.geometryChecksum(bounds, view, { 1, 0, 2, 3 }), reference);
  ViewGeometry moved = view;
  moved.viewProjection = nudged(camera, 1);
  EXPECT_NE(scheduler.geometryChecksum(bounds, moved, { 0, 1, 2, 3 }), reference);
  // Each owner's near plane: the camera's own is the default; one through a block cuts its hull.
  std::vector<Eigen::Vector4d> planes(bounds.size(), nearPlaneOf(camera));
  EXPECT_EQ(scheduler.geometryChecksum(bounds, view, { 0, 1, 2, 3 }, planes), reference);
  planes[2] = nearPlaneOf(nearPlaneThrough(camera, 0.5 * (bounds[2].min + bounds[2].max)));
  EXPECT_NE(scheduler.geometryChecksum(bounds, view, { 0, 1, 2, 3 }, planes), reference);
}

// Ranks that reset their clipping ranges to their own blocks, the host too: each renderer draws
// all of its block beyond its own near plane, which may lie in front of the host's, where the
// host camera's near plane would cut the block and its footprint. On random decompositions,
// cameras (the eye inside a block, orthographic) and margins, every SLIC configuration's image is
// the reference's, with no drawn pixel outside a footprint; and the host's near plane alone would
// have lost some.
TEST(CameraAgreement, EachRanksOwnClippingRangeBoundsItsFootprint)
{
  Communicator comm(MPI_COMM_WORLD);
  RandomCaseGenerator generator(1221);
  std::vector<Candidate> candidates = slicCandidates(comm);
  auto reference = createStrategy("reference", comm);
  uint64_t lostToTheHostsNearPlane = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    RandomCase c = generator.nextDecomposed(140 * 140, comm.size());
    const PixelFormat format = trial % 2 ? PixelFormat::RGBA32F : PixelFormat::RGBA8;
    FrameDescription frame;
    frame.width = c.width;
    frame.height = c.height;
    frame.bounds = c.boxes;
    frame.hostRank = trial % comm.size();
    frame.marginPixels = c.margin;
    std::vector<double> padding(size_t(comm.size()));
    for (double& fraction : padding)
    {
      fraction = std::uniform_real_distribution<double>(0.0, 0.05)(generator.engine());
    }
    const Box& box = c.boxes[size_t(comm.rank())];
    frame.viewProjection = clippingRangeResetTo(c.viewProjection, box, padding[size_t(comm.rank())]);
    Image local(format, c.width, c.height, false);
    renderBlock(box, comm.rank(), frame.viewProjection, CompositeMode::Over, local);
    // What the host's camera alone, its near plane at the host's block, would have left out.
    const size_t host = size_t(frame.hostRank);
    const Eigen::Matrix4d hostCamera = clippingRangeResetTo(c.viewProjection, c.boxes[host], padding[host]);
    const int64_t outsideHosts = drawnOutside(local.view(), box, hostCamera, c.margin);
    const int64_t outsideOwn = drawnOutside(local.view(), box, frame.viewProjection, c.margin);
    lostToTheHostsNearPlane += uint64_t(std::max<int64_t>(0, outsideHosts - outsideOwn));
    const std::string where = std::to_string(c.width) + "x" + std::to_string(c.height) + " " + c.camera +
      ", margin " + std::to_string(c.margin) + ", " + toString(format) + ", trial " + std::to_string(trial);
    Image expected(format, c.width, c.height, false), result = expected;
    ASSERT_EQ(frameErrorOf(*reference, frame, local.view(), expected.view()), "") << where;
    for (Candidate& candidate : candidates)
    {
      ASSERT_EQ(frameErrorOf(*candidate.strategy, frame, local.view(), result.view()), "")
        << candidate.config.label() << ", " << where;
      EXPECT_EQ(candidate.strategy->summary().pixelsOutsideFootprintTotal, 0u)
        << candidate.config.label() << ", " << where;
      if (comm.rank() == frame.hostRank)
      {
        EXPECT_LE(maxAbsDifference(result.view(), expected.view()), format == PixelFormat::RGBA8 ? 1.0 : 1e-5)
          << candidate.config.label() << ", " << where;
      }
    }
  }
  comm.allReduceSum(&lostToTheHostsNearPlane, 1);
  if (comm.size() > 1)
  {
    EXPECT_GT(lostToTheHostsNearPlane, 0u) << "no case had a rank draw in front of the host's near plane";
  }
}

// Depths rendered with clipping ranges reset apart measure different things: in z-buffer mode
// that is an error on every rank, naming the rank, and the next frame works.
TEST(CameraAgreement, ClippingRangesResetApartAreAnErrorInZBufferMode)
{
  Communicator comm(MPI_COMM_WORLD);
  if (comm.size() < 2)
  {
    GTEST_SKIP() << "needs a rank besides the host";
  }
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  SceneFrame scene(comm, 64, 48, PixelFormat::RGBA32F, 3, 0, 0, CompositeMode::ZBuffer);
  FrameDescription apart = scene.frame;
  const int resetRank = comm.size() - 1;
  if (comm.rank() == resetRank)
  {
    apart.viewProjection = clippingRangeResetTo(scene.frame.viewProjection, scene.frame.bounds[resetRank], 0.01);
    renderBlock(scene.frame.bounds[resetRank], resetRank, apart.viewProjection, CompositeMode::ZBuffer, scene.local);
  }
  EXPECT_GT(depthDeviation(scene.frame.viewProjection, apart.viewProjection, scene.frame.bounds),
    comm.rank() == resetRank ? DepthTolerance : -1.0);
  for (Candidate& candidate : candidates)
  {
    const std::string message = frameErrorOf(*candidate.strategy, apart, scene.local.view(), scene.result.view());
    const std::string text = "its depths cannot be compared with the others' in z-buffer mode (first on rank " +
      std::to_string(resetRank) + ")";
    EXPECT_NE(message.find(text), std::string::npos)
      << candidate.config.label() << ", rank " << comm.rank() << ": '" << message << "'";
    EXPECT_EQ(ranksWithError(comm, message), uint64_t(comm.size())) << candidate.config.label();
    EXPECT_EQ(frameErrorOf(*candidate.strategy, scene.frame, scene.local.view(), scene.result.view()), "")
      << candidate.config.label() << " on the next frame";
  }
}

// A clipping range that cuts into a block on one frame and not on the next (the host's camera, the
// bounds and the size unchanged, so the schedule would be kept): every frame's footprints follow
// each rank's near plane, with no drawn pixel outside them and the reference's image.
TEST(CameraAgreement, AClippingRangeThatCutsABlockIsFollowedFromFrameToFrame)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = slicCandidates(comm);
  auto reference = createStrategy("reference", comm);
  SceneFrame scene(comm, 96, 80, PixelFormat::RGBA32F, 1, 0, 0);
  const Box& box = scene.frame.bounds[size_t(comm.rank())];
  const Eigen::Matrix4d cut = nearPlaneThrough(scene.frame.viewProjection, 0.5 * (box.min + box.max));
  for (const bool cutting : { true, false, true })
  {
    FrameDescription frame = scene.frame;
    frame.viewProjection = cutting && comm.rank() != frame.hostRank ? cut : scene.frame.viewProjection;
    renderBlock(box, comm.rank(), frame.viewProjection, CompositeMode::Over, scene.local);
    Image expected = scene.result;
    ASSERT_EQ(frameErrorOf(*reference, frame, scene.local.view(), expected.view()), "");
    for (Candidate& candidate : candidates)
    {
      ASSERT_EQ(frameErrorOf(*candidate.strategy, frame, scene.local.view(), scene.result.view()), "")
        << candidate.config.label();
      EXPECT_EQ(candidate.strategy->summary().pixelsOutsideFootprintTotal, 0u)
        << candidate.config.label() << (cutting ? ", cutting" : ", whole");
      if (comm.rank() == frame.hostRank)
      {
        EXPECT_LE(maxAbsDifference(scene.result.view(), expected.view()), 1e-5)
          << candidate.config.label() << (cutting ? ", cutting" : ", whole");
      }
    }
  }
}

// A rank whose own near plane leaves part of its block behind the eye: the same error on every
// rank, naming it. A rank whose own camera has its block in front of its eye where the host's has
// it behind is another view: the camera error, naming it, rather than the near plane's.
TEST(CameraAgreement, ABlockBehindTheHostsEyeIsAnErrorNamingItsOwner)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  const int ranks = comm.size(), last = ranks - 1;
  // Slabs along x, the host's eye at the centre of the last one, looking along +x.
  std::vector<Box> slabs(static_cast<size_t>(ranks));
  for (int r = 0; r < ranks; ++r)
  {
    slabs[r].min = { double(r) / ranks, 0.0, 0.0 };
    slabs[r].max = { double(r + 1) / ranks, 1.0, 1.0 };
  }
  const Eigen::Vector3d eye((last + 0.5) / ranks, 0.5, 0.5), along(1.0, 0.0, 0.0), up(0.0, 0.0, 1.0);
  const Eigen::Matrix4d lens = perspective(1.0, 4.0 / 3.0, 0.01, 10.0);
  FrameDescription frame;
  frame.width = 40;
  frame.height = 30;
  frame.bounds = slabs;
  Image local(PixelFormat::RGBA8, frame.width, frame.height, false), result = local;
  local.clear();
  struct Case
  {
    int rank, host;
    const char* text;
    bool needsAnotherRank;
  };
  const Case cases[] = {
    // The last rank's near plane 1 >= 0: everywhere, behind the eye too.
    { last, 0, "near plane is not in front of the eye: a rank's block beyond its near plane reaches behind the "
               "host camera's eye (w <= 0)", false },
    // The host's eye on rank 0's slab's far face, looking away from it; rank 0's own camera behind it.
    { 0, last, "a rank's camera differs from the host's by more than 0.01 pixel", true },
  };
  for (const Case& c : cases)
  {
    if (c.needsAnotherRank && ranks < 2)
    {
      continue;
    }
    frame.hostRank = c.host;
    const Eigen::Vector3d hostEye = c.rank == 0 ? Eigen::Vector3d(1.0 / ranks, 0.5, 0.5) : eye;
    frame.viewProjection = lens * lookAt(hostEye, hostEye + along, up);
    if (comm.rank() == c.rank && c.rank == last)
    {
      frame.viewProjection.row(2) = Eigen::RowVector4d(0, 0, 0, 1) - frame.viewProjection.row(3);
    }
    else if (comm.rank() == c.rank)
    {
      const Eigen::Vector3d behind(-2.0, 0.5, 0.5);
      frame.viewProjection = lens * lookAt(behind, behind + along, up);
    }
    for (Candidate& candidate : candidates)
    {
      const std::string message = frameErrorOf(*candidate.strategy, frame, local.view(), result.view());
      const std::string text = std::string(c.text);
      const std::string named = "(first on rank " + std::to_string(c.rank) + ")";
      const size_t at = message.find(text);
      EXPECT_TRUE(at != std::string::npos && message.find(named, at) != std::string::npos)
        << candidate.config.label() << ", rank " << comm.rank() << ": '" << message << "'";
      EXPECT_EQ(ranksWithError(comm, message), uint64_t(ranks)) << candidate.config.label();
    }
  }
}
