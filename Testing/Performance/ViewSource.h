#pragma once
// Where slic-bench's inputs for each view come from: this rank's image, the camera and every
// rank's bounds, rendered now (the boxes, or the CT or MRI with VTK) or taken from the on-disk
// image cache (ImageCache.h), which is filled by rendering what it lacks. Everything here happens
// between timed frames, never inside one.
#include "BenchOptions.h"
#include "ImageCache.h"
#include "strategy/Frame.h"
#include "transport/Communicator.h"

#include <Eigen/Core>

#include <functional>
#include <string>

namespace slic::bench
{

enum class ViewOrigin
{
  Rendered,       // no cache: rendered for this run
  RenderedCached, // the cache lacked it on some rank: rendered and written
  Loaded,         // every rank loaded it from the cache
};

class ViewSource
{
public:
  // margin is the frame's footprint margin (part of the cache key).
  ViewSource(Communicator& communicator, const BenchOptions& options, int margin);

  // Collective. Sets frame's bounds and view-projection and this rank's image for view. False
  // when any rank cannot (no volume, no X display to render on, a bad or unwritable cache
  // file), after every rank has printed why; no rank is left waiting.
  bool obtain(int view, FrameDescription& frame, Image& local, ViewOrigin& origin);

private:
  using Renderer = std::function<Eigen::Matrix4d(int view, Image& local)>;

  bool openScene(); // collective
  bool checkCache(const Image& local); // collective
  bool obtainCached(int view, FrameDescription& frame, Image& local, ViewOrigin& origin);
  void renderInto(int view, FrameDescription& frame, Image& local);
  CacheKey keyOf(int view) const;
  bool agree(const std::string& error); // collective: true when no rank has an error
  bool geometryAgrees(const ViewGeometry& geometry); // collective: the same on every rank

  Communicator& comm_;
  const BenchOptions& options_;
  int margin_;
  std::string dataIdentity_, cacheError_; // the latter found before the first view
  bool checked_ = false; // the cache, before the first view
  bool sceneOpen_ = false;
  std::vector<Box> sceneBounds_;
  Renderer render_;
};

} // namespace slic::bench
