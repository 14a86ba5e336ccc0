#pragma once
// Projection of a box to pixel space. The view-projection matrix follows OpenGL's conventions:
// world -> clip space, visible points satisfy -w <= z <= w, pixel x = (x/w + 1) / 2 * width.
#include "geometry/Box.h"
#include "geometry/ConvexHull.h"

#include <Eigen/Core>

#include <vector>

namespace slic
{

// The vertices, in clip space, of the part of the box on the far side of the near plane
// (z + w >= 0): the corners that are there plus the crossings of the box edges.
std::vector<Eigen::Vector4d> clipBoxToNearPlane(const Box& box, const Eigen::Matrix4d& viewProjection);
void clipBoxToNearPlane(const Box& box, const Eigen::Matrix4d& viewProjection, std::vector<Eigen::Vector4d>& vertices);

// The convex hull in pixel coordinates of the visible part of the box; empty if none is visible.
// Requires w > 0 at every clipped vertex (the frame's agreement checks it).
Polygon projectBox(const Box& box, const Eigen::Matrix4d& viewProjection, int width, int height);

// Scratch for projectBox, reused from frame to frame so that projecting allocates nothing.
struct ProjectionScratch
{
  std::vector<Eigen::Vector4d> clipped;
  std::vector<Point2> points;
};
void projectBox(const Box& box, const Eigen::Matrix4d& viewProjection, int width, int height,
  ProjectionScratch& scratch, Polygon& hull);

} // namespace slic
