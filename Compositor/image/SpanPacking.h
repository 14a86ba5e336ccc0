#pragma once
// Copies the pixels of a row segment between an image and a contiguous wire buffer.
// Wire layout of one segment: its colour, then (z-buffer mode) its depth.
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

// Returns the end of what was written.
uint8_t* packSegment(const ConstImageView& image, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  uint8_t* out);
// Returns the end of what was read.
const uint8_t* unpackSegment(const uint8_t* in, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  const ImageView& image);

} // namespace slic

namespace slic
{
// Copies a row segment from one image to another of the same format (colour, and depth when the
// layout has it).
void copySegment(const ConstImageView& from, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  const ImageView& to);
} // namespace slic
