#include "schedule/FrameScheduler.h"

#include "geometry/Projection.h"

namespace slic
{

void FrameScheduler::compute(const std::vector<Box>& bounds, const ViewGeometry& view, int32_t rank,
  bool wholeFrame, const AssignmentPolicy& policy)
{
  const auto rasterize = [&](size_t owner, RowRange window) {
    projectBox(bounds[owner], view.viewProjection, view.width, view.height, projection_, hull_);
    footprints_[owner].rasterize(hull_, view.width, view.height, view.marginPixels, window);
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

} // namespace slic
