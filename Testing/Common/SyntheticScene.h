#pragma once
// The synthetic scene of the benchmarks and MPI tests, after IceT's SimpleTiming: a translucent
// unit cube cut into one block per rank, each rank ray-casting its own block. In z-buffer mode the
// blocks are opaque and write the depth of the surface they show.
#include "geometry/Box.h"
#include "image/Image.h"

#include <Eigen/Core>

#include <vector>

namespace slic::testing
{

// count directions spread evenly over the sphere (a Fibonacci lattice), always the same ones.
std::vector<Eigen::Vector3d> sphereDirections(int count);

// A perspective camera looking at the centre of the domain from direction, far enough to see all.
Eigen::Matrix4d orbitCamera(const Box& domain, const Eigen::Vector3d& direction, int width, int height);

// The domain [0,1]^3 split among ranks - emptyRanks blocks; the last emptyRanks ranks hold nothing.
std::vector<Box> cubeBlocks(int ranks, int emptyRanks = 0);

// Premultiplied RGBA of one block; depth too in z-buffer mode. image must be sized already.
void renderBlock(const Box& block, int rank, const Eigen::Matrix4d& viewProjection, CompositeMode mode, Image& image);

} // namespace slic::testing
