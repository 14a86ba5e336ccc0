#pragma once
// Image views over caller-owned pixels, and an owning image for tools and tests.
// Colour is premultiplied RGBA; depth, when present, is one float per pixel (1 = far).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace slic
{

enum class PixelFormat : uint8_t
{
  RGBA8,
  RGBA32F,
};

enum class CompositeMode : uint8_t
{
  Over,    // premultiplied colour blended front to back in visibility order
  ZBuffer, // colour and depth; the nearest depth wins, order does not matter
};

const char* toString(PixelFormat format);
const char* toString(CompositeMode mode);
bool parsePixelFormat(const std::string& text, PixelFormat& format);
bool parseCompositeMode(const std::string& text, CompositeMode& mode);

constexpr size_t colorBytesPerPixel(PixelFormat format)
{
  return format == PixelFormat::RGBA8 ? 4 : 16;
}

// What one pixel costs on the wire: its colour, plus its depth in z-buffer mode.
constexpr size_t wireBytesPerPixel(PixelFormat format, CompositeMode mode)
{
  return colorBytesPerPixel(format) + (mode == CompositeMode::ZBuffer ? sizeof(float) : 0);
}

template <typename Byte, typename Depth>
struct BasicImageView
{
  PixelFormat format = PixelFormat::RGBA8;
  int32_t width = 0;
  int32_t height = 0;
  Byte* color = nullptr;
  size_t colorBytes = 0; // capacity of color
  Depth* depth = nullptr;
  size_t depthCount = 0; // capacity of depth, in floats

  int64_t pixelCount() const { return int64_t{ width } * int64_t{ height }; }
  size_t pixelIndex(int32_t x, int32_t y) const { return size_t(y) * size_t(width) + size_t(x); }
  Byte* colorAt(int32_t x, int32_t y) const { return color + pixelIndex(x, y) * colorBytesPerPixel(format); }
  Depth* depthAt(int32_t x, int32_t y) const { return depth + pixelIndex(x, y); }

  // A writable view reads as a read-only one.
  operator BasicImageView<const Byte, const Depth>() const
  {
    return { format, width, height, color, colorBytes, depth, depthCount };
  }
};

using ImageView = BasicImageView<uint8_t, float>;
using ConstImageView = BasicImageView<const uint8_t, const float>;

class Image
{
public:
  Image() = default;
  Image(PixelFormat format, int32_t width, int32_t height, bool withDepth = false);
  void resize(PixelFormat format, int32_t width, int32_t height, bool withDepth = false);

  ImageView view();
  ConstImageView view() const;
  // Transparent black colour, far depth.
  void clear();

private:
  PixelFormat format_ = PixelFormat::RGBA8;
  int32_t width_ = 0;
  int32_t height_ = 0;
  std::vector<uint8_t> color_;
  std::vector<float> depth_;
};

// Largest difference of any channel, in the format's units (levels for RGBA8), colour only.
double maxAbsDifference(const ConstImageView& a, const ConstImageView& b);

} // namespace slic
