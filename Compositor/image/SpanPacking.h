#pragma once
// Copies pixels between an image and a contiguous wire buffer, by row segment or by stretch of
// the row-major pixel array. Wire layout of one segment: its colour, then (z-buffer mode) its depth.
#include "image/Image.h"

namespace slic
{

struct PixelLayout
{
  PixelFormat format = PixelFormat::RGBA8;
  CompositeMode mode = CompositeMode::Over;
  size_t colorBytes() const { return colorBytesPerPixel(format); }
  size_t wireBytes() const { return wireBytesPerPixel(format, mode); }
  bool hasDepth() const { return mode == CompositeMode::ZBuffer; }
};

// Pixels [begin, end) of the row-major pixel array.
struct PixelRange
{
  int64_t begin = 0;
  int64_t end = 0;
  int64_t count() const { return end - begin; }
  bool isEmpty() const { return end <= begin; }
};

inline PixelRange rowSegment(const ConstImageView& image, int32_t y, int32_t x0, int32_t x1)
{
  const int64_t row = int64_t{ y } * image.width;
  return { row + x0, row + x1 };
}

// Returns the end of what was written.
uint8_t* packRange(const ConstImageView& image, const PixelLayout& layout, PixelRange range, uint8_t* out);
// Returns the end of what was read.
const uint8_t* unpackRange(const uint8_t* in, const PixelLayout& layout, PixelRange range, const ImageView& image);
// Copies a range between two images of the same size and format (colour, and depth when the
// layout has it).
void copyRange(const ConstImageView& from, const PixelLayout& layout, PixelRange range, const ImageView& to);
// Sets a range to background: transparent black, far depth.
void clearRange(const ImageView& image, const PixelLayout& layout, PixelRange range);

inline uint8_t* packSegment(const ConstImageView& image, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  uint8_t* out)
{
  return packRange(image, layout, rowSegment(image, y, x0, x1), out);
}

inline const uint8_t* unpackSegment(const uint8_t* in, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  const ImageView& image)
{
  return unpackRange(in, layout, rowSegment(image, y, x0, x1), image);
}

inline void copySegment(const ConstImageView& from, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  const ImageView& to)
{
  copyRange(from, layout, rowSegment(from, y, x0, x1), to);
}

} // namespace slic
