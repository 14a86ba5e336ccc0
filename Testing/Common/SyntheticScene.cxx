#include "SyntheticScene.h"

#include "Rays.h"
#include "geometry/Camera.h"
#include "schedule/Decomposition.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace slic::testing
{
namespace
{
constexpr double Density = 2.0; // per unit length: a full traverse of the cube is 86% opaque

Eigen::Vector3d rankColor(int rank)
{
  // Golden-angle hues, so neighbouring ranks differ.
  const double hue = std::fmod(rank * 0.61803398875, 1.0) * 6.0;
  const double f = hue - std::floor(hue);
  switch (int(hue))
  {
    case 0: return { 1.0, f, 0.2 };
    case 1: return { 1.0 - f, 1.0, 0.2 };
    case 2: return { 0.2, 1.0, f };
    case 3: return { 0.2, 1.0 - f, 1.0 };
    case 4: return { f, 0.2, 1.0 };
    default: return { 1.0, 0.2, 1.0 - f };
  }
}

void writePixel(Image& image, int x, int y, const Eigen::Vector4d& rgba, float depth)
{
  ImageView view = image.view();
  if (view.format == PixelFormat::RGBA8)
  {
    uint8_t* p = view.colorAt(x, y);
    for (int c = 0; c < 4; ++c)
    {
      p[c] = static_cast<uint8_t>(std::lround(std::clamp(rgba[c], 0.0, 1.0) * 255.0));
    }
  }
  else
  {
    float* p = reinterpret_cast<float*>(view.colorAt(x, y));
    for (int c = 0; c < 4; ++c)
    {
      p[c] = static_cast<float>(rgba[c]);
    }
  }
  if (view.depth)
  {
    *view.depthAt(x, y) = depth;
  }
}
} // namespace

std::vector<Eigen::Vector3d> sphereDirections(int count)
{
  std::vector<Eigen::Vector3d> directions;
  // A fixed tilt keeps the lattice off the axes, so that even a single view is oblique.
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - (i + 0.5) * 2.0 / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    directions.push_back(tilt * Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z));
  }
  return directions;
}

Eigen::Matrix4d orbitCamera(const Box& domain, const Eigen::Vector3d& direction, int width, int height)
{
  const Eigen::Vector3d centre = 0.5 * (domain.min + domain.max);
  const double radius = 0.5 * (domain.max - domain.min).norm();
  const double fovY = 30.0 * M_PI / 180.0;
  const double distance = 1.05 * radius / std::sin(0.5 * fovY); // the bounding sphere fits the view
  const Eigen::Vector3d eye = centre + distance * direction.normalized();
  const Eigen::Vector3d up = std::abs(direction.normalized().z()) > 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  const double aspect = double(std::max(width, 1)) / double(std::max(height, 1));
  return perspective(fovY, aspect, distance - 1.01 * radius, distance + 1.01 * radius) *
    lookAt(eye, centre, up);
}

std::vector<Box> cubeBlocks(int ranks, int emptyRanks)
{
  Box cube;
  cube.min = Eigen::Vector3d::Zero();
  cube.max = Eigen::Vector3d::Ones();
  std::vector<Box> blocks = kdDecomposition(cube, std::max(ranks - emptyRanks, 0));
  blocks.resize(ranks, Box{});
  return blocks;
}

void renderBlock(const Box& block, int rank, const Eigen::Matrix4d& viewProjection, CompositeMode mode, Image& image)
{
  image.clear();
  ImageView view = image.view();
  if (block.isEmpty())
  {
    return;
  }
  const PixelRays rays(viewProjection, view.width, view.height);
  const Eigen::Vector3d color = rankColor(rank);
  for (int y = 0; y < view.height; ++y)
  {
    for (int x = 0; x < view.width; ++x)
    {
      const Ray ray = rays.throughCentre(x, y);
      Interval hit = intersect(ray, block);
      hit.enter = std::max(hit.enter, 0.0);
      if (hit.isEmpty())
      {
        continue;
      }
      if (mode == CompositeMode::ZBuffer)
      {
        const Eigen::Vector3d point = ray.origin + hit.enter * ray.direction;
        const Eigen::Vector4d clip = viewProjection * point.homogeneous();
        const float depth = static_cast<float>(0.5 * (clip.z() / clip.w()) + 0.5);
        const double shade = 0.5 + 0.5 * std::abs(ray.direction.normalized().dot(Eigen::Vector3d(0.3, 0.5, 0.8)));
        writePixel(image, x, y, Eigen::Vector4d(color.x() * shade, color.y() * shade, color.z() * shade, 1.0), depth);
        continue;
      }
      const double length = (hit.leave - hit.enter) * ray.direction.norm();
      const double alpha = 1.0 - std::exp(-Density * length);
      writePixel(image, x, y, Eigen::Vector4d(color.x() * alpha, color.y() * alpha, color.z() * alpha, alpha), 1.0f);
    }
  }
}

} // namespace slic::testing
