// One camera for every rank. Renderers hand ranks cameras that agree only to rounding (ParaView's
// after vtkCamera::Elevation); every rank schedules with the host's, so such frames composite
// exactly as the host's camera says. A camera that is really another view is an error on every
// rank, found without a collective of its own.
#include "MPICase.h"
#include "RandomCases.h"
#include "geometry/Projection.h"
#include "schedule/FrameScheduler.h"

#include <gtest/gtest.h>

#include <cmath>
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
      SceneFrame scene(comm, 93, 71, format, view, 0, host);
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
}

namespace
{
// Whether every pixel of the host camera's footprint of box lies in the region a rank with camera
// own scans for its drawn region.
bool scanHoldsTheHostFootprint(const Box& box, const Eigen::Matrix4d& host, const Eigen::Matrix4d& own, int width,
  int height, int margin, std::string& missed)
{
  Footprint hostFootprint, scanned;
  hostFootprint.rasterize(projectBox(box, host, width, height), width, height, margin, { 0, height });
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
// the tolerance; and a sliver whose hull covers a pixel centre under the host's camera only.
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
}
