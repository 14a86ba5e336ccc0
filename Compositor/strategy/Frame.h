#pragma once
// What each rank knows about a frame before compositing it. Ranks pass the same size, mode, host,
// margin and bounds; their cameras may differ by rounding, and the host's is the one every rank
// schedules with (strategy/FrameAgreement.h).
#include "geometry/Box.h"
#include "image/Image.h"

#include <Eigen/Core>

#include <vector>

namespace slic
{

struct FrameDescription
{
  int32_t width = 0;
  int32_t height = 0;
  // World to clip space, OpenGL conventions (see geometry/Projection.h).
  Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();
  // One box per rank, in rank order (EveryRank), or this rank's box alone (ThisRank: the frame's
  // agreement gathers the others). An empty box means the rank holds no data.
  std::vector<Box> bounds;
  enum class BoundsScope : int32_t
  {
    EveryRank,
    ThisRank
  } boundsScope = BoundsScope::EveryRank;
  CompositeMode mode = CompositeMode::Over;
  int32_t hostRank = 0;
  // Whole pixels by which every footprint is dilated, for renderers that spill past their bounds.
  int32_t marginPixels = 0;
};

} // namespace slic
