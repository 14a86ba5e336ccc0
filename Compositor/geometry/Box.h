#pragma once
// An axis-aligned box in world coordinates: the bounds of one rank's block.
#include <Eigen/Core>

namespace slic
{

struct Box
{
  // VTK's convention for "no data": min greater than max on some axis.
  Eigen::Vector3d min{ 1.0, 1.0, 1.0 };
  Eigen::Vector3d max{ -1.0, -1.0, -1.0 };

  static Box fromBounds(const double bounds[6])
  {
    Box box;
    box.min = { bounds[0], bounds[2], bounds[4] };
    box.max = { bounds[1], bounds[3], bounds[5] };
    return box;
  }

  bool isEmpty() const
  {
    return min.x() > max.x() || min.y() > max.y() || min.z() > max.z();
  }

  bool isFinite() const { return min.allFinite() && max.allFinite(); }

  Eigen::Vector3d corner(int index) const
  {
    return { (index & 1) ? max.x() : min.x(), (index & 2) ? max.y() : min.y(),
      (index & 4) ? max.z() : min.z() };
  }

  bool operator==(const Box& other) const { return min == other.min && max == other.max; }
};

} // namespace slic
