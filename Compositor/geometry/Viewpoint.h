#pragma once
// Where a view-projection matrix looks from: an eye point (perspective) or a direction
// (orthographic). Visibility ordering needs nothing else.
#include "geometry/Box.h"

#include <Eigen/Core>

#include <vector>

namespace slic
{

struct Viewpoint
{
  bool perspective = false;
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();       // perspective only
  Eigen::Vector3d direction = Eigen::Vector3d::Zero(); // orthographic only: away from the viewer
};

// The eye is the homogeneous point that maps to clip x = y = w = 0: the null vector of rows 0, 1
// and 3 of the matrix. When its w is zero the projection is orthographic and the null vector is
// the viewing direction, oriented so that depth (clip z) grows along it. The test of w is
// relative to the matrix's own rows, so scaling or moving the world does not change the answer.
Viewpoint viewpointOf(const Eigen::Matrix4d& viewProjection);

// The same for a scene of these boxes: an eye more than 1e12 times the scene's size from it is a
// direction. Rounding in row 3 of an orthographic matrix (x, y or z of 1e-17 where 0 is meant) puts
// an "eye" that far away, on either side of the scene, and seen from the far side the order would be
// back to front.
Viewpoint viewpointOf(const Eigen::Matrix4d& viewProjection, const std::vector<Box>& scene);

} // namespace slic
