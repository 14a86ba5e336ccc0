#include "ImageCache.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace slic::bench
{
namespace
{
constexpr char Magic[8] = { 'S', 'L', 'I', 'C', 'V', 'I', 'E', 'W' };
constexpr uint32_t Version = 1;

// The fixed part after the key; no padding, so that every byte of the file is defined.
struct Layout
{
  int32_t width = 0, height = 0;
  uint32_t boxes = 0; // every rank's bounds follow the matrix
  uint8_t format = 0, hasDepth = 0;
  uint16_t reserved = 0;
};
static_assert(sizeof(Layout) == 16, "Layout is written as it is in memory");

size_t depthBytesOf(const Layout& layout)
{
  return layout.hasDepth ? size_t(layout.width) * size_t(layout.height) * sizeof(float) : 0;
}

size_t colorBytesOf(const Layout& layout)
{
  return size_t(layout.width) * size_t(layout.height) * colorBytesPerPixel(PixelFormat(layout.format));
}

template <typename T>
void append(std::string& out, const T& value)
{
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Reads from a byte string, remembering whether it ran past the end.
struct Reader
{
  const std::string& bytes;
  size_t at = 0;
  bool overran = false;

  template <typename T>
  T next()
  {
    T value{};
    take(&value, sizeof(T));
    return value;
  }
  void take(void* to, size_t count)
  {
    if (at + count > bytes.size())
    {
      overran = true;
      return;
    }
    std::memcpy(to, bytes.data() + at, count);
    at += count;
  }
};

std::string readWholeFile(const std::string& path, bool& ok)
{
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream contents;
  contents << stream.rdbuf();
  ok = bool(stream);
  return contents.str();
}

std::string layoutMismatch(const Layout& found, const ConstImageView& image)
{
  if (found.format > uint8_t(PixelFormat::RGBA32F) || found.hasDepth > 1)
  {
    return "has a corrupted header";
  }
  const bool matches = found.width == image.width && found.height == image.height &&
    PixelFormat(found.format) == image.format && (found.hasDepth != 0) == (image.depth != nullptr);
  if (matches)
  {
    return "";
  }
  std::ostringstream text;
  text << "holds a " << found.width << "x" << found.height << " " << toString(PixelFormat(found.format))
       << (found.hasDepth ? " image with depth" : " image") << ", not the frame's " << image.width << "x"
       << image.height << " " << toString(image.format);
  return text.str();
}
} // namespace

uint64_t digestBytes(const void* data, size_t bytes, uint64_t seed)
{
  const auto* p = static_cast<const uint8_t*>(data);
  uint64_t hash = seed;
  for (size_t i = 0; i < bytes; ++i)
  {
    hash = (hash ^ p[i]) * 1099511628211ull;
  }
  return hash;
}

std::string CacheKey::text() const
{
  std::ostringstream key;
  key << "scene=" << scene << "; data=" << dataIdentity << "; ranks=" << ranks << "; rank=" << rank
      << "; view=" << view << " of " << views << "; size=" << width << "x" << height << "; format=" << toString(format)
      << "; mode=" << toString(mode) << "; margin=" << margin;
  return key.str();
}

std::string CacheKey::fileName() const
{
  // The data identity is long and has spaces: its digest stands for it in the name.
  char data[17];
  std::snprintf(data, sizeof(data), "%016llx",
    (unsigned long long)digestBytes(dataIdentity.data(), dataIdentity.size()));
  std::ostringstream name;
  name << scene << "-" << data << "-n" << ranks << "-r" << rank << "-v" << view << "of" << views << "-" << width
       << "x" << height << "-" << toString(format) << "-" << toString(mode) << "-m" << margin << ".slicview";
  return name.str();
}

std::string volumeIdentity(const std::string& path, std::string& error)
{
  struct stat status{};
  if (::stat(path.c_str(), &status) != 0)
  {
    error = "cannot read " + path + " (./slic build extracts it)";
    return "";
  }
  bool stamped = false;
  std::string stamp = readWholeFile(path + ".sha256", stamped);
  while (!stamp.empty() && (stamp.back() == '\n' || stamp.back() == ' '))
  {
    stamp.pop_back();
  }
  std::ostringstream identity;
  identity << path.substr(path.find_last_of('/') + 1) << " " << status.st_size << " bytes, mtime "
           << status.st_mtim.tv_sec << "." << status.st_mtim.tv_nsec << ", sha256 " << (stamped ? stamp : "none");
  return identity.str();
}

std::string writeCachedView(
  const std::string& path, const CacheKey& key, const ViewGeometry& geometry, const ConstImageView& image)
{
  std::string out(Magic, sizeof(Magic));
  append(out, Version);
  const std::string keyText = key.text();
  append(out, uint32_t(keyText.size()));
  out += keyText;
  const Layout layout{ image.width, image.height, uint32_t(geometry.bounds.size()), uint8_t(image.format),
    uint8_t(image.depth ? 1 : 0) };
  append(out, layout);
  out.append(reinterpret_cast<const char*>(geometry.viewProjection.data()), 16 * sizeof(double));
  for (const Box& box : geometry.bounds)
  {
    out.append(reinterpret_cast<const char*>(box.min.data()), 3 * sizeof(double));
    out.append(reinterpret_cast<const char*>(box.max.data()), 3 * sizeof(double));
  }
  out.append(reinterpret_cast<const char*>(image.color), colorBytesOf(layout));
  out.append(reinterpret_cast<const char*>(image.depth), depthBytesOf(layout));
  append(out, digestBytes(out.data(), out.size()));

  const std::string temporary = path + ".part";
  {
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    stream.write(out.data(), std::streamsize(out.size()));
    if (!stream)
    {
      return "cannot write " + temporary;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    return "cannot rename " + temporary + " to " + path;
  }
  return "";
}

namespace
{
// Checks everything before the pixels, and that the file's size is what they make: the bytes
// given may be only the file's beginning. Sets the layout and where the matrix starts.
std::string checkHeader(const std::string& bytes, size_t fileSize, const CacheKey& key, const ConstImageView& image,
  Layout& layout, size_t& bodyOffset)
{
  Reader in{ bytes };
  char magic[sizeof(Magic)] = {};
  in.take(magic, sizeof(magic));
  if (in.overran || std::memcmp(magic, Magic, sizeof(Magic)) != 0 || in.next<uint32_t>() != Version)
  {
    return "not a slic-bench image cache file of version " + std::to_string(Version);
  }
  std::string keyText(std::min<size_t>(in.next<uint32_t>(), bytes.size()), '\0');
  in.take(keyText.data(), keyText.size());
  if (in.overran || keyText != key.text())
  {
    return "holds '" + keyText + "', not '" + key.text() + "'";
  }
  layout = in.next<Layout>();
  const std::string mismatch = in.overran ? "has a truncated header" : layoutMismatch(layout, image);
  if (!mismatch.empty() || layout.boxes != uint32_t(key.ranks))
  {
    return mismatch.empty() ? "holds " + std::to_string(layout.boxes) + " blocks' bounds" : mismatch;
  }
  bodyOffset = in.at;
  const size_t expected = in.at + 16 * sizeof(double) + layout.boxes * 6 * sizeof(double) + colorBytesOf(layout) +
    depthBytesOf(layout) + sizeof(uint64_t);
  if (fileSize != expected)
  {
    return "is " + std::to_string(fileSize) + " bytes, not " + std::to_string(expected) +
      (fileSize < expected ? " (truncated)" : " (trailing bytes)");
  }
  return "";
}

std::string headerBytes(const std::string& path, size_t count, size_t& fileSize, bool& ok)
{
  std::ifstream stream(path, std::ios::binary | std::ios::ate);
  fileSize = stream ? size_t(stream.tellg()) : 0;
  stream.seekg(0);
  std::string bytes(std::min(count, fileSize), '\0');
  stream.read(bytes.data(), std::streamsize(bytes.size()));
  ok = bool(stream);
  return bytes;
}
} // namespace

std::string inspectCachedView(const std::string& path, const CacheKey& key, const ConstImageView& image)
{
  const size_t headerSize = sizeof(Magic) + 2 * sizeof(uint32_t) + key.text().size() + sizeof(Layout);
  size_t fileSize = 0, bodyOffset = 0;
  bool ok = false;
  const std::string bytes = headerBytes(path, headerSize, fileSize, ok);
  Layout layout;
  const std::string error = ok ? checkHeader(bytes, fileSize, key, image, layout, bodyOffset) : "cannot be read";
  return error.empty() ? "" : "cached view " + path + ": " + error;
}

std::string readCachedView(const std::string& path, const CacheKey& key, ViewGeometry& geometry, const ImageView& image)
{
  bool ok = false;
  const std::string bytes = readWholeFile(path, ok);
  const std::string where = "cached view " + path + ": ";
  Layout layout;
  size_t bodyOffset = 0;
  const std::string error = ok ? checkHeader(bytes, bytes.size(), key, image, layout, bodyOffset) : "cannot be read";
  if (!error.empty())
  {
    return where + error;
  }
  const size_t checksummed = bytes.size() - sizeof(uint64_t);
  uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + checksummed, sizeof(stored));
  if (stored != digestBytes(bytes.data(), checksummed))
  {
    return where + "checksum mismatch (the file is corrupted)";
  }
  Reader in{ bytes, bodyOffset };
  in.take(geometry.viewProjection.data(), 16 * sizeof(double));
  geometry.bounds.assign(layout.boxes, Box());
  for (Box& box : geometry.bounds)
  {
    in.take(box.min.data(), 3 * sizeof(double));
    in.take(box.max.data(), 3 * sizeof(double));
  }
  in.take(image.color, colorBytesOf(layout));
  in.take(image.depth, depthBytesOf(layout));
  return "";
}

} // namespace slic::bench
