#include "ViewSource.h"

#include "SyntheticScene.h"
#ifdef SLIC_BENCH_PNG
#include "VolumeScene.h"
#endif

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace slic::bench
{
namespace
{
bool fileExists(const std::string& path)
{
  struct stat status{};
  return ::stat(path.c_str(), &status) == 0;
}

// A volume scene renders with VTK on X; without a display VTK aborts the process instead of
// reporting, so the lack of one is an error found before it tries.
std::string volumeSceneError(const BenchOptions& options)
{
  if (options.mode != CompositeMode::Over)
  {
    return "the ct and mri scenes are volumes: --mode over";
  }
#ifndef SLIC_BENCH_PNG
  return "this build has no VTK (SLIC_ENABLE_VTK is off), so no " + options.scene + " scene";
#else
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "rendering the " + options.scene + " scene needs an X display (DISPLAY is unset): run under "
           "xvfb-run -a -s -noreset, or fill --image-cache DIR with --prerender there first";
  }
  return "";
#endif
}
} // namespace

ViewSource::ViewSource(Communicator& communicator, const BenchOptions& options, int margin)
  : comm_(communicator)
  , options_(options)
  , margin_(margin)
{
  if (options.imageCache.empty())
  {
    return;
  }
  dataIdentity_ = options.scene == "boxes"
    ? "synthetic cubes, " + std::to_string(options.emptyRanks) + " empty ranks"
    : volumeIdentity(volumePath(options), cacheError_);
  std::error_code failure;
  std::filesystem::create_directories(options.imageCache, failure);
  if (failure && cacheError_.empty())
  {
    cacheError_ = "cannot create the image cache " + options.imageCache + ": " + failure.message();
  }
}

bool ViewSource::agree(const std::string& error)
{
  uint64_t failedRank = error.empty() ? 0 : uint64_t(comm_.rank()) + 1;
  comm_.allReduceMax(&failedRank, 1);
  if (failedRank == 0)
  {
    return true;
  }
  // Every rank says why it stops: its own reason, or which rank's to read.
  const std::string reason = !error.empty()
    ? error
    : "stopping: rank " + std::to_string(failedRank - 1) + " reported an error (its message says which)";
  std::fprintf(stderr, "slic-bench: error: rank %d: %s\n", comm_.rank(), reason.c_str());
  return false;
}

bool ViewSource::openScene()
{
  const auto directions = testing::sphereDirections(options_.views);
  if (options_.scene == "boxes")
  {
    sceneBounds_ = testing::cubeBlocks(comm_.size(), std::min(options_.emptyRanks, comm_.size() - 1));
    render_ = [this, directions](int view, Image& local)
    {
      Box cube;
      cube.min = Eigen::Vector3d::Zero();
      cube.max = Eigen::Vector3d::Ones();
      const Eigen::Matrix4d viewProjection =
        testing::orbitCamera(cube, directions[size_t(view)], options_.width, options_.height);
      testing::renderBlock(sceneBounds_[size_t(comm_.rank())], comm_.rank(), viewProjection, options_.mode, local);
      return viewProjection;
    };
    return sceneOpen_ = true;
  }
  std::string error = volumeSceneError(options_);
#ifdef SLIC_BENCH_PNG
  std::shared_ptr<VolumeScene> scene;
  try
  {
    if (error.empty())
    {
      scene = std::make_shared<VolumeScene>(
        volumePath(options_), options_.scene, comm_.rank(), comm_.size(), options_.width, options_.height);
    }
  }
  catch (const std::exception& failure)
  {
    error = failure.what();
  }
  if (!agree(error))
  {
    return false;
  }
  sceneBounds_ = scene->blocks();
  render_ = [scene, directions](int view, Image& local) { return scene->render(directions[size_t(view)], local); };
  return sceneOpen_ = true;
#else
  return agree(error);
#endif
}

void ViewSource::renderInto(int view, FrameDescription& frame, Image& local)
{
  frame.viewProjection = render_(view, local);
  frame.bounds = sceneBounds_;
}

bool ViewSource::obtain(int view, FrameDescription& frame, Image& local, ViewOrigin& origin)
{
  if (!options_.imageCache.empty())
  {
    return obtainCached(view, frame, local, origin);
  }
  if (!sceneOpen_ && !openScene())
  {
    return false;
  }
  renderInto(view, frame, local);
  origin = ViewOrigin::Rendered;
  return true;
}

CacheKey ViewSource::keyOf(int view) const
{
  CacheKey key;
  key.scene = options_.scene;
  key.dataIdentity = dataIdentity_;
  key.ranks = comm_.size();
  key.rank = comm_.rank();
  key.view = view;
  key.views = options_.views;
  key.width = options_.width;
  key.height = options_.height;
  key.format = options_.format;
  key.mode = options_.mode;
  key.margin = margin_;
  return key;
}

// Before the first frame: every cached file there is has this run's key, layout and length, so
// a truncated or mismatched file stops the run before any exchange. (A flipped bit inside the
// pixels shows at its view's load, through the checksum, still before that view's frames.)
bool ViewSource::checkCache(const Image& local)
{
  checked_ = true;
  std::string error = cacheError_;
  for (int view = 0; view < options_.views && error.empty(); ++view)
  {
    const CacheKey key = keyOf(view);
    const std::string path = options_.imageCache + "/" + key.fileName();
    error = fileExists(path) ? inspectCachedView(path, key, local.view()) : "";
  }
  return agree(error);
}

// A view every rank has is loaded everywhere; a view some rank lacks is rendered where it is
// missing (the scene, and X for a volume, are needed then) and loaded where it is present.
bool ViewSource::obtainCached(int view, FrameDescription& frame, Image& local, ViewOrigin& origin)
{
  if (!checked_ && !checkCache(local))
  {
    return false;
  }
  const CacheKey key = keyOf(view);
  const std::string path = options_.imageCache + "/" + key.fileName();
  const bool present = fileExists(path);
  uint64_t missingSomewhere = present ? 0 : 1;
  comm_.allReduceMax(&missingSomewhere, 1);
  if (missingSomewhere && !sceneOpen_ && !openScene())
  {
    return false;
  }
  ViewGeometry geometry;
  std::string error;
  if (present)
  {
    error = readCachedView(path, key, geometry, local.view());
  }
  else
  {
    renderInto(view, frame, local);
    geometry = { frame.viewProjection, frame.bounds };
    error = writeCachedView(path, key, geometry, local.view());
  }
  if (!agree(error) || !geometryAgrees(geometry))
  {
    return false;
  }
  frame.viewProjection = geometry.viewProjection;
  frame.bounds = geometry.bounds;
  origin = missingSomewhere ? ViewOrigin::RenderedCached : ViewOrigin::Loaded;
  return true;
}

// Files from different renders (another camera, another decomposition) must not meet in one
// frame: every rank compares the digest of its camera and bounds with every other's.
bool ViewSource::geometryAgrees(const ViewGeometry& geometry)
{
  uint64_t digest = digestBytes(geometry.viewProjection.data(), 16 * sizeof(double));
  for (const Box& box : geometry.bounds)
  {
    digest = digestBytes(box.min.data(), 3 * sizeof(double), digest);
    digest = digestBytes(box.max.data(), 3 * sizeof(double), digest);
  }
  std::vector<uint64_t> digests(size_t(comm_.size()));
  comm_.allGather(&digest, sizeof(digest), digests.data());
  for (size_t r = 0; r < digests.size(); ++r)
  {
    if (digests[r] != digests[0])
    {
      return agree("the cached views disagree: rank " + std::to_string(r) +
        "'s camera or bounds differ from rank 0's (files from different renders?)");
    }
  }
  return true;
}

} // namespace slic::bench
