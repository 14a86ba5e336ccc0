#include "geometry/Camera.h"

#include <Eigen/Geometry>

#include <cmath>

namespace slic
{

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up)
{
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d side = forward.cross(up).normalized();
  const Eigen::Vector3d trueUp = side.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = trueUp.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -side.dot(eye);
  view(1, 3) = -trueUp.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

Eigen::Matrix4d perspective(double fovYRadians, double aspect, double zNear, double zFar)
{
  const double f = 1.0 / std::tan(0.5 * fovYRadians);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (zFar + zNear) / (zNear - zFar);
  m(2, 3) = 2.0 * zFar * zNear / (zNear - zFar);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d orthographic(double halfWidth, double halfHeight, double zNear, double zFar)
{
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / halfWidth;
  m(1, 1) = 1.0 / halfHeight;
  m(2, 2) = -2.0 / (zFar - zNear);
  m(2, 3) = -(zFar + zNear) / (zFar - zNear);
  return m;
}

} // namespace slic
