#pragma once
// What every rank knows about a frame before compositing it. All ranks pass the same description.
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
  // One box per rank, in rank order; an empty box means the rank holds no data.
  std::vector<Box> bounds;
  CompositeMode mode = CompositeMode::Over;
  int32_t hostRank = 0;
  // Whole pixels by which every footprint is dilated, for renderers that spill past their bounds.
  int32_t marginPixels = 0;
};

} // namespace slic
