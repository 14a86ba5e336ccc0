#include "image/SpanPacking.h"

#include <algorithm>
#include <cstring>

namespace slic
{

// An empty range may come with buffers that have no address; memcpy must not see them.
uint8_t* packRange(const ConstImageView& image, const PixelLayout& layout, PixelRange range, uint8_t* out)
{
  const size_t count = size_t(range.count());
  if (count == 0)
  {
    return out;
  }
  const size_t colorBytes = count * layout.colorBytes();
  std::memcpy(out, image.color + size_t(range.begin) * layout.colorBytes(), colorBytes);
  out += colorBytes;
  if (layout.hasDepth())
  {
    std::memcpy(out, image.depth + range.begin, count * sizeof(float));
    out += count * sizeof(float);
  }
  return out;
}

const uint8_t* unpackRange(const uint8_t* in, const PixelLayout& layout, PixelRange range, const ImageView& image)
{
  const size_t count = size_t(range.count());
  if (count == 0)
  {
    return in;
  }
  const size_t colorBytes = count * layout.colorBytes();
  std::memcpy(image.color + size_t(range.begin) * layout.colorBytes(), in, colorBytes);
  in += colorBytes;
  if (layout.hasDepth())
  {
    std::memcpy(image.depth + range.begin, in, count * sizeof(float));
    in += count * sizeof(float);
  }
  return in;
}

void copyRange(const ConstImageView& from, const PixelLayout& layout, PixelRange range, const ImageView& to)
{
  const size_t count = size_t(range.count());
  const size_t offset = size_t(range.begin) * layout.colorBytes();
  std::memcpy(to.color + offset, from.color + offset, count * layout.colorBytes());
  if (layout.hasDepth())
  {
    std::memcpy(to.depth + range.begin, from.depth + range.begin, count * sizeof(float));
  }
}

void clearRange(const ImageView& image, const PixelLayout& layout, PixelRange range)
{
  const size_t count = size_t(range.count());
  std::memset(image.color + size_t(range.begin) * layout.colorBytes(), 0, count * layout.colorBytes());
  if (layout.hasDepth())
  {
    std::fill(image.depth + range.begin, image.depth + range.end, 1.0f);
  }
}

} // namespace slic
