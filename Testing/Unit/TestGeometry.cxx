// Projection, near-plane clipping, hulls and viewpoints.
#include "RandomCases.h"
#include "geometry/Camera.h"
#include "geometry/ConvexHull.h"
#include "geometry/Footprint.h"
#include "geometry/Projection.h"
#include "geometry/Viewpoint.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace slic;

namespace
{
Box unitBox()
{
  Box box;
  box.min = Eigen::Vector3d::Zero();
  box.max = Eigen::Vector3d::Ones();
  return box;
}

double cross(const Point2& o, const Point2& a, const Point2& b)
{
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}
} // namespace

TEST(ConvexHull, ContainsEveryPointAndIsStrictlyConvex)
{
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 2000; ++trial)
  {
    std::vector<Point2> points(1 + trial % 40);
    for (Point2& p : points)
    {
      p = { normal(random), normal(random) };
      if (trial % 5 == 0)
      {
        p = p.array().round(); // duplicates and collinear runs
      }
    }
    const Polygon hull = convexHull(points);
    if (hull.size() < 3)
    {
      continue;
    }
    for (size_t i = 0; i < hull.size(); ++i)
    {
      const Point2& a = hull[i];
      const Point2& b = hull[(i + 1) % hull.size()];
      EXPECT_GT(cross(a, b, hull[(i + 2) % hull.size()]), 0.0);
      for (const Point2& p : points)
      {
        EXPECT_GE(cross(a, b, p), -1e-12);
      }
    }
  }
}

TEST(ConvexHull, DegenerateInputs)
{
  EXPECT_TRUE(convexHull({}).empty());
  EXPECT_EQ(convexHull({ { 1, 1 }, { 1, 1 } }).size(), 1u);
  EXPECT_EQ(convexHull({ { 0, 0 }, { 1, 1 }, { 2, 2 } }).size(), 2u);
}

// Rasterisation crosses the edges row range by row range (extentsOfRows); extentAt is the plain
// per-line definition. They must agree to the bit, or ranks could disagree with older builds.
TEST(Footprint, RowRangeExtentsEqualPerLineExtentsBitForBit)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-40.0, 140.0);
  std::uniform_int_distribution<int> count(1, 12);
  HullEdges edges;
  std::vector<double> left, right;
  for (int trial = 0; trial < 5000; ++trial)
  {
    std::vector<Point2> points(count(random));
    for (Point2& p : points)
    {
      p = { coordinate(random), coordinate(random) };
      if (trial % 3 == 0)
      {
        p = (p * 0.25).array().round() * 4.0; // horizontal edges, vertices on pixel centres' lines
      }
      if (trial % 7 == 0)
      {
        p.y() = std::round(p.y()) + 0.5;
      }
    }
    edges.assign(convexHull(points));
    const int32_t begin = trial % 5 == 0 ? -60 : 0;
    const int32_t end = 100 + trial % 50;
    edges.extentsOfRows(begin, end, left, right);
    for (int32_t y = begin; y < end; ++y)
    {
      double xLeft, xRight;
      if (edges.extentAt(y + 0.5, xLeft, xRight))
      {
        ASSERT_EQ(left[y - begin], xLeft) << "trial " << trial << ", row " << y;
        ASSERT_EQ(right[y - begin], xRight) << "trial " << trial << ", row " << y;
      }
      else
      {
        ASSERT_FALSE(left[y - begin] <= right[y - begin]) << "trial " << trial << ", row " << y;
      }
    }
  }
}

TEST(Projection, ScratchOverloadEqualsTheAllocatingOne)
{
  slic::testing::RandomCaseGenerator generator(77);
  ProjectionScratch scratch;
  Polygon hull;
  for (int trial = 0; trial < 300; ++trial)
  {
    const slic::testing::RandomCase c = generator.next(200 * 200);
    for (const Box& box : c.boxes)
    {
      projectBox(box, c.viewProjection, c.width, c.height, scratch, hull);
      const Polygon expected = projectBox(box, c.viewProjection, c.width, c.height);
      ASSERT_EQ(hull.size(), expected.size());
      for (size_t i = 0; i < hull.size(); ++i)
      {
        ASSERT_EQ(hull[i], expected[i]);
      }
    }
  }
}

TEST(Projection, BoxBehindTheNearPlaneHasNoFootprint)
{
  const Eigen::Matrix4d vp = perspective(1.0, 1.0, 0.1, 100.0) *
    lookAt(Eigen::Vector3d(0.5, 0.5, -1.0), Eigen::Vector3d(0.5, 0.5, -5.0), Eigen::Vector3d::UnitY());
  EXPECT_TRUE(projectBox(unitBox(), vp, 64, 64).empty());
}

TEST(Projection, EyeInsideTheBoxCoversTheWholeViewport)
{
  const Eigen::Matrix4d vp = perspective(1.0, 1.0, 0.01, 100.0) *
    lookAt(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0.3, 0.9, 2.0), Eigen::Vector3d::UnitY());
  Footprint footprint;
  footprint.rasterize(projectBox(unitBox(), vp, 33, 17), 33, 17, 0, { 0, 17 });
  EXPECT_EQ(footprint.pixelCount(), 33 * 17);
}

TEST(Projection, OrthographicFaceOnViewCoversExactlyThePixelsItsEdgesEnclose)
{
  // The unit box seen face-on fills x, y in [0,1] of a view spanning [-1, 3]: pixels 16..31 of 64.
  const Eigen::Matrix4d vp = orthographic(2.0, 2.0, 0.5, 10.0) *
    lookAt(Eigen::Vector3d(1.0, 1.0, 5.0), Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d::UnitY());
  Footprint footprint;
  footprint.rasterize(projectBox(unitBox(), vp, 64, 64), 64, 64, 0, { 0, 64 });
  EXPECT_EQ(footprint.rows().begin, 16);
  EXPECT_EQ(footprint.rows().end, 32);
  EXPECT_EQ(footprint.row(20).x0, 16);
  EXPECT_EQ(footprint.row(20).x1, 32);
  // A margin of 2 grows it by two pixels on every side.
  footprint.rasterize(projectBox(unitBox(), vp, 64, 64), 64, 64, 2, { 0, 64 });
  EXPECT_EQ(footprint.rows().begin, 14);
  EXPECT_EQ(footprint.row(14).x0, 14);
  EXPECT_EQ(footprint.row(14).x1, 34);
}

// The plugin lets points and lines s <= 2m pixels wide draw with a margin of m: a vertex anywhere in
// the hull (its corners and slivers included) covers the pixel centres within m of it, and the
// footprint must hold them all. A footprint dilated from the covered pixel centres alone misses
// some near the hull's edges, where the nearest such centre lies up to a pixel or more away.
TEST(Footprint, HoldsEveryPixelWithinTheMarginOfAnyPointOfTheHull)
{
  std::mt19937 random(1408);
  std::uniform_real_distribution<double> coordinate(-12.0, 76.0), unit(0.0, 1.0), thin(-0.4, 0.4);
  std::uniform_int_distribution<int> count(1, 7), margin(1, 4);
  const int width = 64, height = 48;
  for (int trial = 0; trial < 2000; ++trial)
  {
    std::vector<Point2> points;
    const Point2 from(coordinate(random), coordinate(random)), to(coordinate(random), coordinate(random));
    const int n = count(random);
    for (int i = 0; i < n; ++i)
    {
      // Every third hull a sliver along from-to, narrower than a pixel.
      points.push_back(trial % 3 == 0 ? Point2(from + unit(random) * (to - from) + Point2(thin(random), thin(random)))
                                      : Point2(coordinate(random), coordinate(random)));
    }
    const Polygon hull = convexHull(points);
    const int m = margin(random);
    Footprint footprint;
    footprint.rasterize(hull, width, height, m, { 0, height });
    std::vector<Point2> drawn(hull.begin(), hull.end());
    for (int i = 0; i < 8; ++i)
    {
      // Convex combinations of three vertices: points of the hull.
      const double a = unit(random), b = unit(random) * (1.0 - a);
      drawn.push_back(a * hull[random() % hull.size()] + b * hull[random() % hull.size()] +
        (1.0 - a - b) * hull[random() % hull.size()]);
    }
    for (const Point2& vertex : drawn)
    {
      for (int y = int(std::ceil(vertex.y() - m - 0.5)); y <= int(std::floor(vertex.y() + m - 0.5)); ++y)
      {
        for (int x = int(std::ceil(vertex.x() - m - 0.5)); x <= int(std::floor(vertex.x() + m - 0.5)); ++x)
        {
          if (x < 0 || y < 0 || x >= width || y >= height)
          {
            continue;
          }
          const RowInterval row = footprint.row(y);
          ASSERT_TRUE(x >= row.x0 && x < row.x1) << "trial " << trial << ", margin " << m << ": pixel " << x << ", "
                                                 << y << " within the margin of (" << vertex.x() << ", "
                                                 << vertex.y() << ")";
        }
      }
    }
  }
}

// A hull that cannot be scanned may cover anything, so it covers the whole window: an empty
// footprint would drop the rank's pixels without a word.
TEST(Footprint, ANonFiniteHullCoversTheWholeWindow)
{
  const double huge = std::numeric_limits<double>::infinity();
  for (const Point2& odd : { Point2(huge, 3.0), Point2(2.0, std::nan("")) })
  {
    Footprint footprint;
    footprint.rasterize(Polygon{ Point2(1.0, 1.0), odd, Point2(5.0, 9.0) }, 40, 30, 1, { 4, 25 });
    ASSERT_EQ(footprint.rows().begin, 4);
    ASSERT_EQ(footprint.rows().end, 25);
    EXPECT_EQ(footprint.pixelCount(), 40 * 21);
  }
}

// Clipping a footprint to a rectangle keeps exactly the pixels in both, on random hulls and rectangles.
TEST(Footprint, ClippedToARectangleKeepsThePixelsInBoth)
{
  slic::testing::RandomCaseGenerator generator(1221);
  std::mt19937 random(8);
  for (int trial = 0; trial < 300; ++trial)
  {
    const slic::testing::RandomCase c = generator.next(120 * 120);
    const Box& box = c.boxes[size_t(trial) % c.boxes.size()];
    Footprint whole, clipped;
    whole.rasterize(projectBox(box, c.viewProjection, c.width, c.height), c.width, c.height, c.margin, { 0, c.height });
    clipped = whole;
    const auto coordinate = [&](int size) { return int(random() % unsigned(size + 3)) - 1; };
    PixelRect rect{ coordinate(c.width), coordinate(c.height), coordinate(c.width), coordinate(c.height) };
    if (trial % 4 == 0)
    {
      rect = { 0, 0, c.width, c.height };
    }
    clipped.clipTo(rect);
    int64_t kept = 0;
    for (int y = 0; y < c.height; ++y)
    {
      for (int x = 0; x < c.width; ++x)
      {
        const RowInterval in = whole.row(y), out = clipped.row(y);
        const bool inWhole = x >= in.x0 && x < in.x1;
        const bool inRect = x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1;
        ASSERT_EQ(x >= out.x0 && x < out.x1, inWhole && inRect) << "trial " << trial << " at " << x << ", " << y;
        kept += inWhole && inRect;
      }
    }
    ASSERT_EQ(clipped.pixelCount(), kept);
    // rows() stays tight: its first and last rows hold pixels.
    if (!clipped.isEmpty())
    {
      ASSERT_FALSE(clipped.row(clipped.rows().begin).isEmpty());
      ASSERT_FALSE(clipped.row(clipped.rows().end - 1).isEmpty());
    }
  }
}

TEST(Viewpoint, RecoversThePerspectiveEye)
{
  const Eigen::Vector3d eye(3.0, -2.0, 7.5);
  const Eigen::Matrix4d vp = perspective(0.8, 1.3, 0.2, 50.0) * lookAt(eye, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d::UnitZ());
  const Viewpoint viewpoint = viewpointOf(vp);
  ASSERT_TRUE(viewpoint.perspective);
  EXPECT_LT((viewpoint.eye - eye).norm(), 1e-9);
}

TEST(Viewpoint, RecoversTheOrthographicDirection)
{
  const Eigen::Vector3d eye(3.0, -2.0, 7.5), target(0.1, 0.2, 0.3);
  const Eigen::Matrix4d vp = orthographic(2.0, 1.0, 0.2, 50.0) * lookAt(eye, target, Eigen::Vector3d::UnitZ());
  const Viewpoint viewpoint = viewpointOf(vp);
  ASSERT_FALSE(viewpoint.perspective);
  EXPECT_LT((viewpoint.direction - (target - eye).normalized()).norm(), 1e-9);
}
