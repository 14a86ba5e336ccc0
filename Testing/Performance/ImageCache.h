#pragma once
// slic-bench's on-disk image cache: one file per rank and view holding what a frame needs from
// that rank's render (its image, the camera's view-projection matrix, every rank's bounds), so
// that runs where VTK cannot render (inside netemu's namespaces: no X) can still composite the
// real volumes. Files are keyed by everything that changes the render or the frame; a file that
// is truncated, corrupted or holds another key is refused with the reason, never used.
// Plain file I/O: the collective agreement on errors is the caller's.
#include "geometry/Box.h"
#include "image/Image.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace slic::bench
{

// FNV-1a over bytes, continuing from seed: file checksums and the result-image checksums.
uint64_t digestBytes(const void* data, size_t bytes, uint64_t seed = 14695981039346656037ull);

struct CacheKey
{
  std::string scene;        // boxes, ct, mri
  std::string dataIdentity; // what the scene was made from (see dataIdentity)
  int ranks = 0;            // the decomposition: each rank's block depends on the count
  int rank = 0;
  int view = 0;
  int views = 0; // view directions depend on how many there are
  int width = 0, height = 0;
  PixelFormat format = PixelFormat::RGBA8;
  CompositeMode mode = CompositeMode::Over;
  int margin = 0;

  std::string text() const;     // the whole key, stored in the file and compared on load
  std::string fileName() const; // readable, and distinct for distinct keys
};

// The volume file's size, modification time and extract.py's sha256 stamp beside it; empty,
// with the reason in error, when the file cannot be read.
std::string volumeIdentity(const std::string& path, std::string& error);

// What a frame takes from one cached view, besides the image.
struct ViewGeometry
{
  Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();
  std::vector<Box> bounds; // every rank's, in rank order
};

// Both return an empty string on success, else why not. writeCachedView writes a temporary file
// and renames it, so that a reader never sees half a file. readCachedView reads into image, which
// must already have the key's size, format and depth.
std::string writeCachedView(
  const std::string& path, const CacheKey& key, const ViewGeometry& geometry, const ConstImageView& image);
std::string readCachedView(const std::string& path, const CacheKey& key, ViewGeometry& geometry, const ImageView& image);
// What can be checked without reading the pixels: the key, the layout, the file's length. The
// checksum is checked when the view is read.
std::string inspectCachedView(const std::string& path, const CacheKey& key, const ConstImageView& image);

} // namespace slic::bench
