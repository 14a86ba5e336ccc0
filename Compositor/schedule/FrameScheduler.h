#pragma once
// One rank's share of SLIC's scheduling for a frame: project every box, rasterise the footprints
// it needs, and build its spans. The host builds every span, since it must know what it receives.
#include "geometry/Box.h"
#include "geometry/Footprint.h"
#include "geometry/Projection.h"
#include "schedule/ScheduleBuilder.h"

#include <Eigen/Core>

#include <vector>

namespace slic
{

class AssignmentPolicy;

struct ViewGeometry
{
  int32_t width = 0;
  int32_t height = 0;
  Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();
  int32_t marginPixels = 0;
};

// What each box's owner did that the frame's camera does not say, one entry per box. nearPlanes:
// where its own camera clipped (world space, geometry/Projection.h), for ranks whose clipping
// ranges differ; empty: every box clipped at the camera's near plane. drawn: the rectangle around
// what it drew (strategy/FrameAgreement.h), to which its footprint is clipped; empty: none.
struct FootprintClipping
{
  std::vector<Eigen::Vector4d> nearPlanes;
  std::vector<PixelRect> drawn;
  bool operator==(const FootprintClipping& other) const
  {
    return nearPlanes == other.nearPlanes && drawn == other.drawn;
  }
};

class FrameScheduler
{
public:
  explicit FrameScheduler(ScheduleBuilder::Sweep sweep = ScheduleBuilder::Sweep::Fast) : builder_(sweep) {}
  void compute(const std::vector<Box>& bounds, const ViewGeometry& view, int32_t rank, bool wholeFrame,
    const AssignmentPolicy& policy, const FootprintClipping& clipping = {});

  // What every rank computes alike, as one number: every box's hull and whole footprint and the
  // visibility order. Ranks compare it to prove their arithmetic agrees (it rasterises every
  // footprint in full, which a non-host rank's schedule does not).
  uint64_t geometryChecksum(const std::vector<Box>& bounds, const ViewGeometry& view, const std::vector<int>& order,
    const std::vector<Eigen::Vector4d>& nearPlanes = {});

  const std::vector<Footprint>& footprints() const { return footprints_; }
  const Schedule& schedule() const { return schedule_; }

private:
  void projectAndRasterize(const Box& box, const ViewGeometry& view, const Eigen::Vector4d* nearPlane,
    RowRange window, Footprint& footprint);

  ScheduleBuilder builder_;
  ProjectionScratch projection_; // scratch, reused
  Polygon hull_;                 // scratch, reused
  std::vector<Footprint> footprints_;
  Footprint checkedFootprint_; // scratch, reused
  Schedule schedule_;
};

} // namespace slic
