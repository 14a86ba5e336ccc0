#include "schedule/FrameScheduler.h"

#include "geometry/Projection.h"
#include "schedule/Checksum.h"

#include <stdexcept>

namespace slic
{
namespace
{
template <typename Entry>
void requireOnePerBox(const std::vector<Entry>& entries, const std::vector<Box>& bounds)
{
  if (!entries.empty() && entries.size() != bounds.size())
  {
    throw std::invalid_argument("FrameScheduler: footprint clipping needs one entry per box, or none");
  }
}
} // namespace

// The box clipped at nearPlane (the camera's own where null), projected and rasterised on window.
void FrameScheduler::projectAndRasterize(const Box& box, const ViewGeometry& view, const Eigen::Vector4d* nearPlane,
  RowRange window, Footprint& footprint)
{
  projectBox(box, view.viewProjection, nearPlane ? *nearPlane : nearPlaneOf(view.viewProjection), view.width,
    view.height, projection_, hull_);
  footprint.rasterize(hull_, view.width, view.height, view.marginPixels, window);
}

void FrameScheduler::compute(const std::vector<Box>& bounds, const ViewGeometry& view, int32_t rank,
  bool wholeFrame, const AssignmentPolicy& policy, const FootprintClipping& clipping)
{
  requireOnePerBox(clipping.nearPlanes, bounds);
  requireOnePerBox(clipping.drawn, bounds);
  const auto rasterize = [&](size_t owner, RowRange window) {
    const Eigen::Vector4d* nearPlane = clipping.nearPlanes.empty() ? nullptr : &clipping.nearPlanes[owner];
    projectAndRasterize(bounds[owner], view, nearPlane, window, footprints_[owner]);
    if (!clipping.drawn.empty())
    {
      footprints_[owner].clipTo(clipping.drawn[owner]);
    }
  };
  footprints_.resize(bounds.size());
  rasterize(size_t(rank), { 0, view.height });
  // A rank only needs the others' footprints on its own rows.
  const RowRange window = wholeFrame ? RowRange{ 0, view.height } : footprints_[rank].rows();
  for (size_t other = 0; other < bounds.size(); ++other)
  {
    if (int32_t(other) == rank)
    {
      continue;
    }
    if (window.isEmpty())
    {
      footprints_[other].clear();
      continue;
    }
    rasterize(other, window);
  }
  builder_.build(footprints_, wholeFrame ? ScheduleBuilder::AllRanks : rank, policy, schedule_);
}

uint64_t FrameScheduler::geometryChecksum(const std::vector<Box>& bounds, const ViewGeometry& view,
  const std::vector<int>& order, const std::vector<Eigen::Vector4d>& nearPlanes)
{
  requireOnePerBox(nearPlanes, bounds);
  uint64_t hash = checksum(ChecksumBasis, order.data(), order.size() * sizeof(int));
  for (size_t owner = 0; owner < bounds.size(); ++owner)
  {
    const Eigen::Vector4d* nearPlane = nearPlanes.empty() ? nullptr : &nearPlanes[owner];
    projectAndRasterize(bounds[owner], view, nearPlane, { 0, view.height }, checkedFootprint_);
    hash = checksum(hash, hull_.data(), hull_.size() * sizeof(Point2));
    for (int32_t y = checkedFootprint_.rows().begin; y < checkedFootprint_.rows().end; ++y)
    {
      const RowInterval row = checkedFootprint_.row(y);
      const int32_t entry[3] = { y, row.x0, row.x1 };
      hash = checksum(hash, entry, sizeof(entry));
    }
  }
  return hash;
}

} // namespace slic
