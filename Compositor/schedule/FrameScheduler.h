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

class FrameScheduler
{
public:
  explicit FrameScheduler(ScheduleBuilder::Sweep sweep = ScheduleBuilder::Sweep::Fast) : builder_(sweep) {}
  // drawn: every rank's drawn region, to which its footprint is clipped; empty for none.
  void compute(const std::vector<Box>& bounds, const ViewGeometry& view, int32_t rank, bool wholeFrame,
    const AssignmentPolicy& policy, const std::vector<PixelRect>& drawn = {});

  // What every rank computes alike, as one number: every box's hull and whole footprint and the
  // visibility order. Ranks compare it to prove their arithmetic agrees (it rasterises every
  // footprint in full, which a non-host rank's schedule does not).
  uint64_t geometryChecksum(const std::vector<Box>& bounds, const ViewGeometry& view, const std::vector<int>& order);

  const std::vector<Footprint>& footprints() const { return footprints_; }
  const Schedule& schedule() const { return schedule_; }

private:
  ScheduleBuilder builder_;
  ProjectionScratch projection_; // scratch, reused
  Polygon hull_;                 // scratch, reused
  std::vector<Footprint> footprints_;
  Footprint checkedFootprint_; // scratch, reused
  Schedule schedule_;
};

} // namespace slic
