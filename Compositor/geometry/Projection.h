#pragma once
// Projection of a box to pixel space. The view-projection matrix follows OpenGL's conventions:
// world -> clip space, visible points satisfy -w <= z <= w, pixel x = (x/w + 1) / 2 * width.
#include "geometry/Box.h"
#include "geometry/ConvexHull.h"

#include <Eigen/Core>

#include <vector>

namespace slic
{

// The matrix's near plane (z + w >= 0 in its clip space) as a world-space plane: a point p lies
// beyond it where nearPlane.dot(p.homogeneous()) >= 0.
Eigen::Vector4d nearPlaneOf(const Eigen::Matrix4d& viewProjection);

// The vertices, in viewProjection's clip space, of the part of the box beyond the world-space
// plane: the corners there plus the crossings of the box edges.
void clipBox(const Box& box, const Eigen::Vector4d& plane, const Eigen::Matrix4d& viewProjection,
  std::vector<Eigen::Vector4d>& vertices);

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
// The same with the box clipped at nearPlane rather than the matrix's own: the near plane of the
// camera the box was rendered with, which may be another than the one projecting it.
void projectBox(const Box& box, const Eigen::Matrix4d& viewProjection, const Eigen::Vector4d& nearPlane, int width,
  int height, ProjectionScratch& scratch, Polygon& hull);

} // namespace slic
