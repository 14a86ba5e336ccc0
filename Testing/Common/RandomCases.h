#pragma once
// Random scheduling problems: box decompositions, cameras and viewports, including the awkward
// ones (eye inside a box or on a split plane, edge-on and axis-aligned views, slivers, 1-pixel
// viewports).
#include "geometry/Box.h"

#include <Eigen/Core>

#include <random>
#include <string>
#include <vector>

namespace slic::testing
{

struct RandomCase
{
  std::vector<Box> boxes;
  Eigen::Matrix4d viewProjection;
  int width = 1;
  int height = 1;
  int margin = 0;
  bool partition = true; // boxes tile a domain without overlap
  std::string camera;    // what kind of camera, for failure messages
  double scale = 1.0;    // size of the scene, for tolerances
};

class RandomCaseGenerator
{
public:
  explicit RandomCaseGenerator(uint64_t seed) : random_(seed) {}
  // maxPixels bounds width * height.
  RandomCase next(int64_t maxPixels);
  std::vector<Box> randomDecomposition(const Box& domain, int blocks);
  Eigen::Matrix4d randomCamera(const std::vector<Box>& boxes, const Box& domain, int width, int height,
    std::string& kind);
  // Draws a new camera for c's boxes and viewport (after either changed). False when every box is
  // empty, leaving c as it was.
  bool redrawCamera(RandomCase& c);
  // A case whose boxes cut the cube [-1, 1]^3 into blocks (one per rank), with a camera drawn for them.
  RandomCase nextDecomposed(int64_t maxPixels, int blocks);
  std::mt19937_64& engine() { return random_; }

private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random_); }
  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(random_); }
  int logUniform(int lo, int hi);
  Eigen::Vector3d randomDirection(bool axisAligned);
  void size(int64_t maxPixels, RandomCase& c);

  std::mt19937_64 random_;
};

} // namespace slic::testing
