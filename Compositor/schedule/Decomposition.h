#pragma once
// Splits a domain into axis-aligned blocks, one per rank, the way a k-d tree would: the longest
// axis is cut in proportion to the block counts on either side. Any block count works.
#include "geometry/Box.h"

#include <vector>

namespace slic
{

std::vector<Box> kdDecomposition(const Box& domain, int blocks);

} // namespace slic
