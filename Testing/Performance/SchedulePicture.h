#pragma once
// A picture of one view's schedule, for the documentation: every span coloured by how many blocks
// cover it (k = 1 goes straight to the host; k >= 2 is blended by one rank of its cover set), and
// every block's footprint outlined.
#include "geometry/Footprint.h"
#include "image/Image.h"
#include "schedule/Schedule.h"

#include <vector>

namespace slic::bench
{

Image drawSchedulePicture(const Schedule& schedule, const std::vector<Footprint>& footprints, int width, int height);

} // namespace slic::bench
