#pragma once
// Rays through pixel centres, found by unprojecting them: the tests' independent route from a
// pixel to the boxes, which shares no code with the projection and scan conversion under test.
#include "geometry/Box.h"

#include <Eigen/Core>

namespace slic::testing
{

struct Ray
{
  Eigen::Vector3d origin;    // on the near plane
  Eigen::Vector3d direction; // to the far plane
};

struct Interval
{
  double enter;
  double leave;
  bool isEmpty() const { return !(enter <= leave); }
};

class PixelRays
{
public:
  PixelRays(const Eigen::Matrix4d& viewProjection, int width, int height);
  Ray through(double px, double py) const;
  Ray throughCentre(int x, int y) const { return through(x + 0.5, y + 0.5); }

private:
  Eigen::Matrix4d inverse_;
  int width_, height_;
};

// The parameters t along the ray where it is inside the box (the slab method), unrestricted.
Interval intersect(const Ray& ray, const Box& box);

enum class Coverage : unsigned char
{
  Outside,
  Inside,
  Ambiguous, // within eps of the box's surface or the near plane: either answer is right
};

// Does the ray meet the box beyond the near plane (t >= 0)? eps is a world-space tolerance.
Coverage coverage(const Ray& ray, const Box& box, double eps);

} // namespace slic::testing
