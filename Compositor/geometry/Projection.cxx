#include "geometry/Projection.h"

#include <Eigen/Geometry>

namespace slic
{
namespace
{
// The 12 edges of a box as pairs of corner indices (corner bit i = max on axis i).
constexpr int BoxEdges[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 },
  { 4, 6 }, { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };

double nearDistance(const Eigen::Vector4d& clip)
{
  return clip.z() + clip.w();
}
} // namespace

std::vector<Eigen::Vector4d> clipBoxToNearPlane(const Box& box, const Eigen::Matrix4d& viewProjection)
{
  std::vector<Eigen::Vector4d> vertices;
  clipBoxToNearPlane(box, viewProjection, vertices);
  return vertices;
}

void clipBoxToNearPlane(const Box& box, const Eigen::Matrix4d& viewProjection, std::vector<Eigen::Vector4d>& vertices)
{
  vertices.clear();
  if (box.isEmpty())
  {
    return;
  }
  Eigen::Vector4d corners[8];
  for (int i = 0; i < 8; ++i)
  {
    corners[i] = viewProjection * box.corner(i).homogeneous();
    if (nearDistance(corners[i]) >= 0.0)
    {
      vertices.push_back(corners[i]);
    }
  }
  for (const auto& edge : BoxEdges)
  {
    const Eigen::Vector4d& a = corners[edge[0]];
    const Eigen::Vector4d& b = corners[edge[1]];
    const double da = nearDistance(a);
    const double db = nearDistance(b);
    if ((da < 0.0) != (db < 0.0))
    {
      const double t = da / (da - db);
      vertices.push_back(a + t * (b - a));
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
  clipBoxToNearPlane(box, viewProjection, scratch.clipped);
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
