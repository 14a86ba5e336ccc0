#include "Rays.h"

#include <Eigen/LU>

#include <algorithm>
#include <limits>

namespace slic::testing
{

PixelRays::PixelRays(const Eigen::Matrix4d& viewProjection, int width, int height)
  : inverse_(viewProjection.inverse())
  , width_(width)
  , height_(height)
{
}

Ray PixelRays::through(double px, double py) const
{
  const double nx = px / width_ * 2.0 - 1.0;
  const double ny = py / height_ * 2.0 - 1.0;
  const Eigen::Vector4d nearPoint = inverse_ * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  const Eigen::Vector4d farPoint = inverse_ * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  Ray ray;
  ray.origin = nearPoint.head<3>() / nearPoint.w();
  ray.direction = farPoint.head<3>() / farPoint.w() - ray.origin;
  return ray;
}

Interval intersect(const Ray& ray, const Box& box)
{
  Interval result{ -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  if (box.isEmpty())
  {
    return { 1.0, 0.0 };
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    const double o = ray.origin[axis], d = ray.direction[axis];
    if (d == 0.0)
    {
      if (o < box.min[axis] || o > box.max[axis])
      {
        return { 1.0, 0.0 };
      }
      continue;
    }
    double t0 = (box.min[axis] - o) / d, t1 = (box.max[axis] - o) / d;
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    result.enter = std::max(result.enter, t0);
    result.leave = std::min(result.leave, t1);
  }
  return result;
}

Coverage coverage(const Ray& ray, const Box& box, double eps)
{
  if (box.isEmpty())
  {
    return Coverage::Outside;
  }
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(eps);
  Box shrunk = box, grown = box;
  shrunk.min += grow;
  shrunk.max -= grow;
  grown.min -= grow;
  grown.max += grow;
  const double tEps = eps / std::max(ray.direction.norm(), 1e-300);
  const Interval outer = intersect(ray, grown);
  if (outer.isEmpty() || outer.leave < -tEps)
  {
    return Coverage::Outside;
  }
  const Interval inner = intersect(ray, shrunk);
  if (!inner.isEmpty() && inner.leave > tEps && !shrunk.isEmpty())
  {
    return Coverage::Inside;
  }
  return Coverage::Ambiguous;
}

} // namespace slic::testing
