#pragma once
// The front-to-back order of non-overlapping axis-aligned boxes for one viewpoint.
#include "geometry/Box.h"
#include "geometry/Viewpoint.h"

#include <vector>

namespace slic
{

// True when some ray from the viewer could meet box a before box b. Boxes that share only a face
// are separated; overlapping boxes can each occlude the other.
bool canOcclude(const Box& a, const Box& b, const Viewpoint& viewpoint);

// Fills order with every index of boxes, front to back: a topological order of canOcclude,
// ties broken by the smaller index so that every rank gets the same answer. Empty boxes come last.
// Returns false, leaving order unspecified, when no order exists (boxes overlap).
bool visibilityOrder(const std::vector<Box>& boxes, const Viewpoint& viewpoint, std::vector<int>& order);

} // namespace slic
