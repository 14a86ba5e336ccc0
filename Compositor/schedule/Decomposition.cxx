#include "schedule/Decomposition.h"

namespace slic
{
namespace
{
void split(const Box& box, int blocks, std::vector<Box>& out)
{
  if (blocks <= 1)
  {
    out.push_back(box);
    return;
  }
  const Eigen::Vector3d extent = box.max - box.min;
  int axis = 0;
  extent.maxCoeff(&axis);
  const int lowerBlocks = blocks / 2;
  const double cut = box.min[axis] + extent[axis] * lowerBlocks / blocks;
  Box lower = box, upper = box;
  lower.max[axis] = cut;
  upper.min[axis] = cut;
  split(lower, lowerBlocks, out);
  split(upper, blocks - lowerBlocks, out);
}
} // namespace

std::vector<Box> kdDecomposition(const Box& domain, int blocks)
{
  std::vector<Box> boxes;
  boxes.reserve(blocks > 0 ? blocks : 0);
  if (blocks > 0)
  {
    split(domain, blocks, boxes);
  }
  return boxes;
}

} // namespace slic
