#pragma once
// The two lower bounds of Documentation/Design.md ("Lower bounds"), from every rank's footprint.
#include "geometry/Box.h"
#include "schedule/FrameScheduler.h"

#include <cstdint>
#include <vector>

namespace slic::bench
{

struct LowerBounds
{
  uint64_t frameBytes = 0; // b * sum over p of (c(p) - [host covers p])
  uint64_t hostBytes = 0;  // b * pixels with c(p) >= 1 that the host does not cover alone
};

LowerBounds lowerBounds(const std::vector<Footprint>& footprints, int height, int host, size_t pixelBytes);

} // namespace slic::bench
