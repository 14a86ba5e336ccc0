#pragma once
// The one collective before any exchange. Every rank checks its own view of the frame and
// contributes a record: the problems it saw, a hash of what all ranks must share, its camera and
// its box. One allgather hands every rank every record, and from them every rank computes the
// same verdict, the same camera (the host's), the same bounds and the same visibility order.
//
// The host's camera is the frame's camera by construction: ParaView and VTK deliver cameras that
// agree only to rounding (vtkCamera::Elevation leaves rank 0's matrix a function of more than
// the position, focal point and view-up the other ranks receive). A rank whose own camera puts a
// block's corner more than CameraTolerancePixels from where the host's does rendered another view;
// it reports that with its statistics after the exchange, so the check costs no collective.
#include "geometry/Footprint.h"
#include "image/SpanPacking.h"
#include "schedule/FrameScheduler.h"
#include "strategy/Frame.h"
#include "strategy/Verdict.h"
#include "transport/Communicator.h"

#include <vector>

namespace slic
{

constexpr double CameraTolerancePixels = 0.01;
// In z-buffer mode depths are compared across ranks, so each rank's camera must map depth as the
// host's does, to within this in [0, 1] depth units. A clipping range reset to a rank's own block
// moved the blocks' depths by 0.24 to 0.81 in the tests; cameras off by ulps, by nothing past the
// 1e-9 forgiven, so the bound has room for rounding in scenes far from the origin.
constexpr double DepthTolerance = 1e-5;

// What one rank contributes to the agreement, as bytes.
struct AgreementRecord
{
  uint64_t problems = 0;
  uint64_t sharedHash = 0; // size, mode, host, margin, pixel format, bounds scope
  uint64_t boundsHash = 0; // every rank's bounds as this rank passed them (BoundsScope::EveryRank)
  double viewProjection[16] = {};
  double box[6] = {};
  int32_t drawn[4] = {};      // x0, y0, x1, y1 of this rank's drawn region, where measured
  uint64_t drawnMeasured = 0; // 1 when drawn holds it
};

// A frame as every rank agreed on it, with what every strategy derives from it.
struct PreparedFrame
{
  FrameDescription description;     // the host's camera, every rank's box
  PixelLayout layout;
  std::vector<int> visibilityOrder; // front to back, every rank (over mode only)
  std::vector<int> orderPosition;   // rank -> its place in visibilityOrder
  Verdict verdict;                  // the same on every rank; clean when the frame can be composited
  ProblemSet deferred;              // this rank's problems that travel with its statistics
  std::vector<AgreementRecord> records; // every rank's, in rank order
  // clipping.nearPlanes: every rank's own camera's near plane, beyond which alone its renderer
  // drew (ranks may reset their clipping ranges to their own blocks). clipping.drawn: every rank's
  // drawn region (image/DrawnRegion.h) where the strategy asked for it, the whole image for a rank
  // that did not measure one; empty when the strategy did not ask.
  FootprintClipping clipping;
  double agreementSeconds = 0.0;
  Footprint scanned; // scratch, reused: where this rank looks for its drawn region
  std::vector<Eigen::Vector4d> clipped; // scratch, reused: a box's vertices beyond a near plane
};

struct StrategySupport
{
  const char* name = "";
  bool rgba8 = true;
  bool rgba32f = true;
  bool zbuffer = true;
  bool measuresDrawnRegion = false; // whether the agreement gathers every rank's drawn region
};

// Where a rank looks for its drawn region (image/DrawnRegion.h): the footprint, under its own
// camera and with the frame's margin, of its box's hull grown by twice CameraTolerancePixels. A
// host camera that passes the camera check puts every corner of the box within the tolerance of
// where this one does, so its hull lies inside the grown one and its footprint inside this
// region, even where a sliver of a hull covers no pixel centre under one camera. Both clip the box
// at this rank's own near plane (PreparedFrame::clipping).
void drawnRegionScan(const Box& box, const Eigen::Matrix4d& ownCamera, int width, int height, int margin,
  Footprint& scanned);

// Collective. strategyChecksum (the strategy and the options that shape its messages) must be
// alike on every rank, as the frame's description must. With support.measuresDrawnRegion each rank finds its drawn region within its
// drawnRegionScan. A bad frame does not throw: prepared.verdict says what is wrong, the same on every
// rank. callerProblems are this rank's own (the VTK layer's), agreed in the same collective. Short of
// memory before the collective, a rank takes its drawn region for the whole image, or, without room
// for the records, ends the job (Communicator::abort) rather than leave its peers waiting.
void agreeOnFrame(Communicator& communicator, const FrameDescription& frame, const ConstImageView& local,
  const ImageView& result, const StrategySupport& support, uint64_t strategyChecksum, ProblemSet callerProblems,
  PreparedFrame& prepared);

// The largest distance, in pixels along either axis, between where the two matrices put the
// corners of the visible part of each non-empty box, beyond either matrix's near plane; infinite
// where one puts a point behind the eye. Rounding in huge off-screen coordinates is forgiven at
// 1e-9 of their size.
double cameraDeviation(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const std::vector<Box>& bounds,
  int width, int height);

// The same for depth (0.5 z / w + 0.5): the largest difference between the two matrices' depths
// of those points, which differ where one clipping range was reset apart from the other.
double depthDeviation(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const std::vector<Box>& bounds);

} // namespace slic
