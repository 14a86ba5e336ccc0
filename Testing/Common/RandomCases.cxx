#include "RandomCases.h"

#include "geometry/Camera.h"
#include "schedule/Decomposition.h"

#include <algorithm>
#include <cmath>

namespace slic::testing
{
namespace
{
void splitRandomly(const Box& box, int blocks, std::mt19937_64& random, std::vector<Box>& out)
{
  if (blocks <= 1)
  {
    out.push_back(box);
    return;
  }
  const int axis = std::uniform_int_distribution<int>(0, 2)(random);
  const int lower = std::uniform_int_distribution<int>(1, blocks - 1)(random);
  const double fraction = std::uniform_real_distribution<double>(0.15, 0.85)(random);
  const double cut = box.min[axis] + fraction * (box.max[axis] - box.min[axis]);
  Box a = box, b = box;
  a.max[axis] = cut;
  b.min[axis] = cut;
  splitRandomly(a, lower, random, out);
  splitRandomly(b, blocks - lower, random, out);
}
} // namespace

int RandomCaseGenerator::logUniform(int lo, int hi)
{
  const double value = std::exp(uniform(std::log(double(lo)), std::log(double(hi) + 1.0)));
  return std::clamp(int(value), lo, hi);
}

Eigen::Vector3d RandomCaseGenerator::randomDirection(bool axisAligned)
{
  if (axisAligned)
  {
    // Along an axis, or in the plane of two axes: views that put box faces edge-on.
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    const int axis = uniformInt(0, 2);
    d[axis] = uniformInt(0, 1) ? 1.0 : -1.0;
    if (uniformInt(0, 1))
    {
      d[(axis + 1 + uniformInt(0, 1)) % 3] = uniform(-1.0, 1.0);
    }
    return d.normalized();
  }
  Eigen::Vector3d d;
  do
  {
    d = { uniform(-1, 1), uniform(-1, 1), uniform(-1, 1) };
  } while (d.norm() < 1e-3 || d.norm() > 1.0);
  return d.normalized();
}

std::vector<Box> RandomCaseGenerator::randomDecomposition(const Box& domain, int blocks)
{
  std::vector<Box> boxes;
  if (uniformInt(0, 3) == 0)
  {
    boxes = kdDecomposition(domain, blocks);
  }
  else
  {
    splitRandomly(domain, blocks, random_, boxes);
  }
  std::shuffle(boxes.begin(), boxes.end(), random_);
  return boxes;
}

Eigen::Matrix4d RandomCaseGenerator::randomCamera(
  const std::vector<Box>& boxes, const Box& domain, int width, int height, std::string& kind)
{
  const Eigen::Vector3d centre = 0.5 * (domain.min + domain.max);
  const double radius = 0.5 * (domain.max - domain.min).norm();
  const double aspect = double(width) / double(height);
  const bool axisAligned = uniformInt(0, 3) == 0;
  const Eigen::Vector3d up0 = randomDirection(uniformInt(0, 1) == 0);
  auto upFor = [&](const Eigen::Vector3d& forward) {
    Eigen::Vector3d up = up0;
    if (std::abs(up.dot(forward)) > 0.99)
    {
      up = std::abs(forward.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    }
    return up;
  };
  switch (uniformInt(0, 4))
  {
    case 0:
    {
      kind = axisAligned ? "orthographic, axis plane" : "orthographic";
      const Eigen::Vector3d d = randomDirection(axisAligned);
      const Eigen::Vector3d eye = centre - 3.0 * radius * d;
      const double half = radius * uniform(0.3, 1.5);
      return orthographic(half * aspect, half, radius * uniform(0.5, 2.5), 5.0 * radius) *
        lookAt(eye, centre + uniform(-0.3, 0.3) * radius * randomDirection(false), upFor(d));
    }
    case 1:
    {
      kind = "perspective, eye inside a box";
      const Box& box = boxes[uniformInt(0, int(boxes.size()) - 1)];
      Eigen::Vector3d eye;
      for (int a = 0; a < 3; ++a)
      {
        eye[a] = uniform(box.min[a], box.max[a]);
      }
      const Eigen::Vector3d d = randomDirection(axisAligned);
      return perspective(uniform(20.0, 120.0) * M_PI / 180.0, aspect, radius * uniform(0.001, 0.3), 4.0 * radius) *
        lookAt(eye, eye + radius * d, upFor(d));
    }
    case 2:
    {
      kind = "perspective, eye on a box corner";
      const Box& box = boxes[uniformInt(0, int(boxes.size()) - 1)];
      const Eigen::Vector3d eye = box.corner(uniformInt(0, 7));
      const Eigen::Vector3d d = randomDirection(axisAligned);
      return perspective(uniform(20.0, 120.0) * M_PI / 180.0, aspect, radius * uniform(0.001, 0.3), 4.0 * radius) *
        lookAt(eye, eye + radius * d, upFor(d));
    }
    case 3:
    {
      kind = "perspective, eye on a face plane";
      const Box& box = boxes[uniformInt(0, int(boxes.size()) - 1)];
      Eigen::Vector3d eye = centre + randomDirection(false) * radius * uniform(1.2, 2.5);
      const int axis = uniformInt(0, 2);
      eye[axis] = uniformInt(0, 1) ? box.min[axis] : box.max[axis];
      const Eigen::Vector3d d = (centre - eye).normalized();
      return perspective(uniform(20.0, 90.0) * M_PI / 180.0, aspect, radius * uniform(0.01, 0.5), 6.0 * radius) *
        lookAt(eye, centre, upFor(d));
    }
    default:
    {
      kind = axisAligned ? "perspective outside, axis plane" : "perspective outside";
      const Eigen::Vector3d d = randomDirection(axisAligned);
      const double distance = radius * uniform(1.05, 4.0);
      const Eigen::Vector3d eye = centre - distance * d;
      return perspective(uniform(15.0, 90.0) * M_PI / 180.0, aspect, radius * uniform(0.01, 0.9),
               distance + 2.0 * radius) *
        lookAt(eye, centre + uniform(-0.2, 0.2) * radius * randomDirection(false), upFor(d));
    }
  }
}

void RandomCaseGenerator::size(int64_t maxPixels, RandomCase& c)
{
  const int kind = uniformInt(0, 19);
  if (kind == 0)
  {
    c.width = 1;
    c.height = 1;
  }
  else if (kind <= 3)
  {
    // Single rows and columns, up to 997 long.
    const int length = logUniform(1, 997);
    c.width = uniformInt(0, 1) ? length : 1;
    c.height = c.width == 1 ? length : 1;
  }
  else
  {
    c.width = logUniform(1, 160);
    c.height = logUniform(1, 160);
  }
  while (int64_t(c.width) * c.height > maxPixels)
  {
    c.width = std::max(1, c.width / 2);
    c.height = std::max(1, c.height / 2);
  }
}

bool RandomCaseGenerator::redrawCamera(RandomCase& c)
{
  std::vector<Box> nonEmpty;
  for (const Box& box : c.boxes)
  {
    if (!box.isEmpty())
    {
      nonEmpty.push_back(box);
    }
  }
  if (nonEmpty.empty())
  {
    return false;
  }
  Box domain = nonEmpty.front();
  for (const Box& box : nonEmpty)
  {
    domain.min = domain.min.cwiseMin(box.min);
    domain.max = domain.max.cwiseMax(box.max);
  }
  c.viewProjection = randomCamera(nonEmpty, domain, c.width, c.height, c.camera);
  return true;
}

RandomCase RandomCaseGenerator::nextDecomposed(int64_t maxPixels, int blocks)
{
  RandomCase c = next(maxPixels);
  Box domain;
  domain.min = { -1.0, -1.0, -1.0 };
  domain.max = { 1.0, 1.0, 1.0 };
  c.boxes = randomDecomposition(domain, blocks);
  redrawCamera(c);
  return c;
}

RandomCase RandomCaseGenerator::next(int64_t maxPixels)
{
  RandomCase c;
  size(maxPixels, c);
  Box domain;
  double s = std::exp(uniform(std::log(0.01), std::log(100.0)));
  if (uniformInt(0, 4) == 0)
  {
    s = std::ldexp(s, uniformInt(-60, 75)); // any units of length: nanometres to astronomers' centimetres
  }
  // Now and then far from the origin for its size, as a tile of a map or a cut of a larger run is.
  const double away = uniformInt(0, 4) == 0 ? std::pow(10.0, uniform(1.0, 6.0)) : 0.0;
  for (int a = 0; a < 3; ++a)
  {
    domain.min[a] = (uniform(-2.0, 2.0) + away * uniform(-1.0, 1.0)) * s;
    domain.max[a] = domain.min[a] + uniform(0.2, 2.0) * s;
  }
  c.scale = (domain.max - domain.min).norm() + domain.min.norm();
  const int blocks = logUniform(1, 64);
  if (uniformInt(0, 9) == 0)
  {
    // Free boxes that may overlap: the schedule does not care, only the visibility order does.
    c.partition = false;
    for (int i = 0; i < blocks; ++i)
    {
      Box box;
      for (int a = 0; a < 3; ++a)
      {
        const double u = uniform(domain.min[a], domain.max[a]), v = uniform(domain.min[a], domain.max[a]);
        box.min[a] = std::min(u, v);
        box.max[a] = std::max(u, v);
      }
      c.boxes.push_back(box);
    }
  }
  else
  {
    c.boxes = randomDecomposition(domain, blocks);
  }
  // Some ranks hold no data.
  if (uniformInt(0, 4) == 0)
  {
    const int empties = uniformInt(1, 3);
    for (int i = 0; i < empties; ++i)
    {
      c.boxes.insert(c.boxes.begin() + uniformInt(0, int(c.boxes.size())), Box{});
    }
  }
  std::vector<Box> nonEmpty;
  for (const Box& box : c.boxes)
  {
    if (!box.isEmpty())
    {
      nonEmpty.push_back(box);
    }
  }
  c.viewProjection = randomCamera(nonEmpty, domain, c.width, c.height, c.camera);
  c.margin = uniformInt(0, 5) == 0 ? uniformInt(1, 3) : 0;
  return c;
}

} // namespace slic::testing
