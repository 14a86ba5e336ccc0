#include "schedule/FrameScheduler.h"

#include "geometry/Projection.h"
#include "schedule/Checksum.h"

namespace slic
{

void FrameScheduler::compute(const std::vector<Box>& bounds, const ViewGeometry& view, int32_t rank,
  bool wholeFrame, const AssignmentPolicy& policy, const std::vector<PixelRect>& drawn)
{
  const auto rasterize = [&](size_t owner, RowRange window) {
    projectBox(bounds[owner], view.viewProjection, view.width, view.height, projection_, hull_);
    footprints_[owner].rasterize(hull_, view.width, view.height, view.marginPixels, window);
    if (!drawn.empty())
    {
      footprints_[owner].clipTo(drawn[owner]);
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

uint64_t FrameScheduler::geometryChecksum(
  const std::vector<Box>& bounds, const ViewGeometry& view, const std::vector<int>& order)
{
  uint64_t hash = checksum(ChecksumBasis, order.data(), order.size() * sizeof(int));
  for (const Box& box : bounds)
  {
    projectBox(box, view.viewProjection, view.width, view.height, projection_, hull_);
    hash = checksum(hash, hull_.data(), hull_.size() * sizeof(Point2));
    checkedFootprint_.rasterize(hull_, view.width, view.height, view.marginPixels, { 0, view.height });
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
