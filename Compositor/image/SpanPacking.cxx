#include "image/SpanPacking.h"

#include <cstring>

namespace slic
{

uint8_t* packSegment(const ConstImageView& image, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  uint8_t* out)
{
  const size_t count = size_t(x1 - x0);
  const size_t colorBytes = count * layout.colorBytes();
  std::memcpy(out, image.colorAt(x0, y), colorBytes);
  out += colorBytes;
  if (layout.hasDepth())
  {
    std::memcpy(out, image.depthAt(x0, y), count * sizeof(float));
    out += count * sizeof(float);
  }
  return out;
}

const uint8_t* unpackSegment(const uint8_t* in, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  const ImageView& image)
{
  const size_t count = size_t(x1 - x0);
  const size_t colorBytes = count * layout.colorBytes();
  std::memcpy(image.colorAt(x0, y), in, colorBytes);
  in += colorBytes;
  if (layout.hasDepth())
  {
    std::memcpy(image.depthAt(x0, y), in, count * sizeof(float));
    in += count * sizeof(float);
  }
  return in;
}

} // namespace slic

namespace slic
{
void copySegment(const ConstImageView& from, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  const ImageView& to)
{
  const size_t count = size_t(x1 - x0);
  std::memcpy(to.colorAt(x0, y), from.colorAt(x0, y), count * layout.colorBytes());
  if (layout.hasDepth())
  {
    std::memcpy(to.depthAt(x0, y), from.depthAt(x0, y), count * sizeof(float));
  }
}
} // namespace slic
