#include "geometry/Projection.h"

#include <Eigen/Geometry>

namespace slic
{
namespace
{
// The 12 edges of a box as pairs of corner indices (corner bit i = max on axis i).
constexpr int BoxEdges[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 },
  { 4, 6 }, { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
} // namespace

Eigen::Vector4d nearPlaneOf(const Eigen::Matrix4d& viewProjection)
{
  return (viewProjection.row(2) + viewProjection.row(3)).transpose();
}

void clipBox(const Box& box, const Eigen::Vector4d& plane, const Eigen::Matrix4d& viewProjection,
  std::vector<Eigen::Vector4d>& vertices)
{
  vertices.clear();
  if (box.isEmpty())
  {
    return;
  }
  Eigen::Vector4d corners[8];
  double beyond[8]; // signed distance from the plane, in its own units
  for (int i = 0; i < 8; ++i)
  {
    const Eigen::Vector4d corner = box.corner(i).homogeneous();
    corners[i] = viewProjection * corner;
    beyond[i] = plane.dot(corner);
    if (beyond[i] >= 0.0)
    {
      vertices.push_back(corners[i]);
    }
  }
  for (const auto& edge : BoxEdges)
  {
    const double da = beyond[edge[0]];
    const double db = beyond[edge[1]];
    if ((da < 0.0) != (db < 0.0))
    {
      const double t = da / (da - db);
      vertices.push_back(corners[edge[0]] + t * (corners[edge[1]] - corners[edge[0]]));
    }
  }
}

Polygon projectBox(const Box& box, const Eigen::Matrix4d& viewProjection, int width, int height)
{
  ProjectionScratch scratch;
  Polygon hull;
  projectBox(box, viewProjection, width, height, scratch, hull);
  return hull;
}

void projectBox(const Box& box, const Eigen::Matrix4d& viewProjection, int width, int height,
  ProjectionScratch& scratch, Polygon& hull)
{
  projectBox(box, viewProjection, nearPlaneOf(viewProjection), width, height, scratch, hull);
}

void projectBox(const Box& box, const Eigen::Matrix4d& viewProjection, const Eigen::Vector4d& nearPlane, int width,
  int height, ProjectionScratch& scratch, Polygon& hull)
{
  clipBox(box, nearPlane, viewProjection, scratch.clipped);
  scratch.points.clear();
  for (const Eigen::Vector4d& clip : scratch.clipped)
  {
    const double x = (clip.x() / clip.w() + 1.0) * 0.5 * width;
    const double y = (clip.y() / clip.w() + 1.0) * 0.5 * height;
    scratch.points.emplace_back(x, y);
  }
  convexHull(scratch.points, hull);
}

} // namespace slic
