#pragma once
// OpenGL-convention view and projection matrices, for callers that build their own cameras
// (benchmarks, tests). VTK users pass the matrices VTK computes.
#include <Eigen/Core>

namespace slic
{

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);
Eigen::Matrix4d perspective(double fovYRadians, double aspect, double zNear, double zFar);
Eigen::Matrix4d orthographic(double halfWidth, double halfHeight, double zNear, double zFar);

} // namespace slic
