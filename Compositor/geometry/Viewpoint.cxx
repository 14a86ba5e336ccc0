#include "geometry/Viewpoint.h"

#include <Eigen/Dense>

#include <cmath>

namespace slic
{
namespace
{
// The vector orthogonal to three rows of a 4x4 matrix: the 4-D cross product by cofactors.
Eigen::Vector4d nullVectorOfRows(const Eigen::Matrix4d& m, int r0, int r1, int r2)
{
  Eigen::Matrix<double, 3, 4> rows;
  rows.row(0) = m.row(r0);
  rows.row(1) = m.row(r1);
  rows.row(2) = m.row(r2);
  Eigen::Vector4d result;
  for (int column = 0; column < 4; ++column)
  {
    Eigen::Matrix3d minor;
    for (int c = 0, k = 0; c < 4; ++c)
    {
      if (c != column)
      {
        minor.col(k++) = rows.col(c);
      }
    }
    result[column] = ((column % 2) ? -1.0 : 1.0) * minor.determinant();
  }
  return result;
}

// The direction along the null vector eye, oriented so that depth (clip z) grows along it.
Viewpoint orthographic(const Eigen::Matrix4d& viewProjection, const Eigen::Vector4d& eye)
{
  Eigen::Vector3d direction = eye.head<3>().normalized();
  if (viewProjection.block<1, 3>(2, 0).dot(direction) < 0.0)
  {
    direction = -direction;
  }
  Viewpoint viewpoint;
  viewpoint.direction = direction;
  return viewpoint;
}

// viewpointOf(viewProjection) from its null vector eye.
Viewpoint viewpointFromEye(const Eigen::Matrix4d& viewProjection, const Eigen::Vector4d& eye)
{
  // eye.w() is the determinant of the first three columns of rows 0, 1 and 3, zero when row 3 has
  // no x, y or z (orthographic). It is compared with its bound, the product of those rows' lengths,
  // so that the answer depends on neither the world's units nor its origin (against the eye's
  // distance from the origin, an eye 1e12 units away passed for an orthographic view).
  const double bound = viewProjection.block<1, 3>(0, 0).norm() * viewProjection.block<1, 3>(1, 0).norm() *
    viewProjection.block<1, 3>(3, 0).norm();
  if (!(std::abs(eye.w()) > 1e-12 * bound))
  {
    return orthographic(viewProjection, eye);
  }
  Viewpoint viewpoint;
  viewpoint.perspective = true;
  viewpoint.eye = eye.head<3>() / eye.w();
  return viewpoint;
}
} // namespace

Viewpoint viewpointOf(const Eigen::Matrix4d& viewProjection)
{
  return viewpointFromEye(viewProjection, nullVectorOfRows(viewProjection, 0, 1, 3));
}

Viewpoint viewpointOf(const Eigen::Matrix4d& viewProjection, const std::vector<Box>& scene)
{
  const Eigen::Vector4d eye = nullVectorOfRows(viewProjection, 0, 1, 3);
  const Viewpoint viewpoint = viewpointFromEye(viewProjection, eye);
  Box all;
  for (const Box& box : scene)
  {
    if (!box.isEmpty())
    {
      all.min = all.isEmpty() ? box.min : all.min.cwiseMin(box.min);
      all.max = all.isEmpty() ? box.max : all.max.cwiseMax(box.max);
    }
  }
  if (!viewpoint.perspective || all.isEmpty())
  {
    return viewpoint;
  }
  const double size = (all.max - all.min).norm();
  const double distance = (viewpoint.eye - 0.5 * (all.min + all.max)).norm();
  return size > 0.0 && distance > 1e12 * size ? orthographic(viewProjection, eye) : viewpoint;
}

} // namespace slic
