// The visibility order against a per-pixel depth sort of where rays enter the boxes.
#include "RandomCases.h"
#include "Rays.h"
#include "geometry/Viewpoint.h"
#include "schedule/VisibilityOrder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace slic;
using namespace slic::testing;

namespace
{
// Trial's decomposition of a domain near the origin, 1 to 40 blocks, and a camera for it at 24x24.
struct OrderScene
{
  std::vector<Box> boxes;
  Eigen::Matrix4d viewProjection;
  std::string kind;
};

OrderScene orderScene(RandomCaseGenerator& generator, int trial)
{
  Box domain;
  domain.min = Eigen::Vector3d(-1.0, -0.5, 0.2) * (1 + trial % 3);
  domain.max = domain.min + Eigen::Vector3d(1.5, 2.0, 1.0);
  OrderScene scene;
  scene.boxes = generator.randomDecomposition(domain, 1 + trial % 40);
  scene.viewProjection = generator.randomCamera(scene.boxes, domain, 24, 24, scene.kind);
  return scene;
}
} // namespace

TEST(VisibilityOrder, AgreesWithEntryDepthsAlongRaysForRandomDecompositions)
{
  RandomCaseGenerator generator(99);
  int64_t orderedPairs = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    const OrderScene scene = orderScene(generator, trial);
    const std::vector<Box>& boxes = scene.boxes;
    const std::string& kind = scene.kind;
    const int size = 24;
    const Eigen::Matrix4d& vp = scene.viewProjection;
    std::vector<int> order;
    ASSERT_TRUE(visibilityOrder(boxes, viewpointOf(vp, boxes), order)) << "trial " << trial << ", " << kind;
    ASSERT_EQ(order.size(), boxes.size());
    std::vector<int> position(boxes.size());
    for (size_t i = 0; i < order.size(); ++i)
    {
      position[order[i]] = int(i);
    }
    const PixelRays rays(vp, size, size);
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        const Ray ray = rays.throughCentre(x, y);
        std::vector<std::pair<Interval, int>> hits;
        for (size_t b = 0; b < boxes.size(); ++b)
        {
          Interval hit = intersect(ray, boxes[b]);
          hit.enter = std::max(hit.enter, 0.0);
          if (hit.leave - hit.enter > 1e-9)
          {
            hits.push_back({ hit, int(b) });
          }
        }
        std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first.enter < b.first.enter; });
        for (size_t i = 1; i < hits.size(); ++i)
        {
          ASSERT_LE(hits[i - 1].first.leave, hits[i].first.enter + 1e-9) << "boxes overlap along a ray";
          ASSERT_LT(position[hits[i - 1].second], position[hits[i].second])
            << "trial " << trial << ", " << kind << ": box " << hits[i - 1].second << " is in front of box "
            << hits[i].second << " at pixel (" << x << "," << y << ")";
          ++orderedPairs;
        }
      }
    }
  }
  EXPECT_GT(orderedPairs, 100000);
}

// Scaling the world by a power of two, and the matrix by its inverse, changes no clip coordinate
// and rounds nothing, so the order must not change: not for astronomers' centimetres (2^75, about
// 4e22) nor for nanometres. A test of the eye against its distance from the origin once took
// every perspective camera past 1e12 units for an orthographic one.
TEST(VisibilityOrder, IsTheSameInAnyUnitsOfLength)
{
  RandomCaseGenerator generator(1003);
  int scaled = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const OrderScene scene = orderScene(generator, trial);
    std::vector<int> order;
    const Viewpoint viewpoint = viewpointOf(scene.viewProjection, scene.boxes);
    ASSERT_TRUE(visibilityOrder(scene.boxes, viewpoint, order)) << "trial " << trial << ", " << scene.kind;
    for (const int exponent : { -60, -30, 30, 45, 75 })
    {
      const double factor = std::ldexp(1.0, exponent);
      std::vector<Box> scaledBoxes = scene.boxes;
      for (Box& box : scaledBoxes)
      {
        box.min *= factor;
        box.max *= factor;
      }
      Eigen::Matrix4d scaledVp = scene.viewProjection;
      scaledVp.leftCols<3>() /= factor;
      const Viewpoint scaledViewpoint = viewpointOf(scaledVp, scaledBoxes);
      ASSERT_EQ(scaledViewpoint.perspective, viewpoint.perspective) << "trial " << trial << ", 2^" << exponent;
      std::vector<int> scaledOrder;
      ASSERT_TRUE(visibilityOrder(scaledBoxes, scaledViewpoint, scaledOrder)) << "trial " << trial;
      ASSERT_EQ(scaledOrder, order) << "trial " << trial << ", " << scene.kind << ", world scaled by 2^" << exponent;
      ++scaled;
    }
  }
  EXPECT_EQ(scaled, 10000);
}

// An orthographic matrix with rounding in row 3, where 0 is meant, puts its null vector's "eye"
// 1e13 or more scene sizes away, on either side of the scene: it is still the orthographic view.
// Seen from such an eye on the far side, the order came out back to front.
TEST(VisibilityOrder, RoundingInAnOrthographicMatrixKeepsItsOrder)
{
  RandomCaseGenerator generator(1005);
  int perturbed = 0;
  for (int trial = 0; trial < 4000 && perturbed < 2000; ++trial)
  {
    const OrderScene scene = orderScene(generator, trial);
    if (scene.kind.rfind("orthographic", 0) != 0)
    {
      continue;
    }
    std::vector<int> order;
    ASSERT_TRUE(visibilityOrder(scene.boxes, viewpointOf(scene.viewProjection, scene.boxes), order));
    for (const double rounding : { 1e-17, -1e-17, 1e-14, -1e-14 })
    {
      for (int column = 0; column < 3; ++column)
      {
        Eigen::Matrix4d noisy = scene.viewProjection;
        noisy(3, column) = rounding;
        const Viewpoint viewpoint = viewpointOf(noisy, scene.boxes);
        ASSERT_FALSE(viewpoint.perspective) << "trial " << trial << ", row 3 column " << column << " " << rounding;
        std::vector<int> noisyOrder;
        ASSERT_TRUE(visibilityOrder(scene.boxes, viewpoint, noisyOrder));
        ASSERT_EQ(noisyOrder, order) << "trial " << trial << ", row 3 column " << column << " " << rounding;
        ++perturbed;
      }
    }
  }
  EXPECT_GE(perturbed, 2000);
}

TEST(VisibilityOrder, EmptyBoxesComeLastAndOverlapsHaveNoOrder)
{
  Box a, b, empty;
  a.min = { 0, 0, 0 };
  a.max = { 1, 1, 1 };
  b.min = { 1, 0, 0 };
  b.max = { 2, 1, 1 };
  Viewpoint fromRight;
  fromRight.perspective = true;
  fromRight.eye = { 5, 0.5, 0.5 };
  std::vector<int> order;
  ASSERT_TRUE(visibilityOrder({ a, empty, b }, fromRight, order));
  EXPECT_EQ(order, (std::vector<int>{ 2, 0, 1 }));

  Box overlapping = b;
  overlapping.min.x() = 0.5;
  EXPECT_FALSE(visibilityOrder({ a, overlapping }, fromRight, order));
}
