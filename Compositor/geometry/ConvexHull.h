#pragma once
#include <Eigen/Core>

#include <vector>

namespace slic
{

using Point2 = Eigen::Vector2d;
// A convex polygon, counter-clockwise, without repeated or collinear vertices.
using Polygon = std::vector<Point2>;

// Andrew's monotone chain. Degenerate inputs give a segment (2 points), a point, or nothing.
Polygon convexHull(std::vector<Point2> points);
// The same into hull, sorting points in place: no allocation once hull has the capacity.
void convexHull(std::vector<Point2>& points, Polygon& hull);

} // namespace slic
