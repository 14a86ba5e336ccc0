#include "geometry/ConvexHull.h"

#include <algorithm>

namespace slic
{
namespace
{
double cross(const Point2& o, const Point2& a, const Point2& b)
{
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
} // namespace

Polygon convexHull(std::vector<Point2> points)
{
  Polygon hull;
  convexHull(points, hull);
  return hull;
}

void convexHull(std::vector<Point2>& points, Polygon& hull)
{
  std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3)
  {
    hull.assign(points.begin(), points.end());
    return;
  }
  hull.resize(2 * points.size());
  size_t count = 0;
  for (const Point2& p : points)
  {
    while (count >= 2 && cross(hull[count - 2], hull[count - 1], p) <= 0.0)
    {
      --count;
    }
    hull[count++] = p;
  }
  const size_t lowerCount = count + 1;
  for (size_t i = points.size() - 1; i-- > 0;)
  {
    while (count >= lowerCount && cross(hull[count - 2], hull[count - 1], points[i]) <= 0.0)
    {
      --count;
    }
    hull[count++] = points[i];
  }
  hull.resize(count - 1);
}

} // namespace slic
