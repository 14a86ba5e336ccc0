#pragma once
// The real-volume scenes of slic-bench: each rank renders its block of the CT or MRI volume with
// VTK (vtkSmartVolumeMapper, offscreen, transparent background) and reads back premultiplied
// RGBA. Rendering happens before a frame is timed, never inside it.
#include "geometry/Box.h"
#include "image/Image.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace slic::bench
{

class VolumeScene
{
public:
  // kind is "ct" or "mri"; path its .vti. Throws std::runtime_error when the file is unusable.
  VolumeScene(const std::string& path, const std::string& kind, int rank, int ranks, int width, int height);
  ~VolumeScene();

  // Every rank's block, in rank order: a k-d split of the volume, longest axis first.
  const std::vector<Box>& blocks() const { return blocks_; }

  // Renders this rank's block seen from direction (away from the viewer's eye toward the volume's
  // centre) into local, and returns the camera's world-to-clip matrix.
  Eigen::Matrix4d render(const Eigen::Vector3d& direction, Image& local);

  // Points the camera as render does and returns its world-to-clip matrix, without rendering: the
  // schedule of a view needs only this and the blocks, so it needs no X display.
  Eigen::Matrix4d aim(const Eigen::Vector3d& direction);

private:
  Eigen::Matrix4d viewProjection() const;

  struct Pipeline;
  std::unique_ptr<Pipeline> pipeline_;
  std::vector<Box> blocks_;
  int width_, height_;
};

} // namespace slic::bench
