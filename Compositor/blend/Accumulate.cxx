#include "blend/Accumulate.h"

#include <algorithm>
#include <cstring>

namespace slic
{

size_t accumulateBehind(const PixelLayout& layout, uint8_t* color, float* depth, const uint8_t* inColor,
  const float* inDepth, size_t count, bool first)
{
  if (first)
  {
    std::memcpy(color, inColor, count * layout.colorBytes());
    if (layout.hasDepth())
    {
      std::memcpy(depth, inDepth, count * sizeof(float));
    }
    return 0;
  }
  if (layout.hasDepth())
  {
    keepNearest(layout.format, color, depth, inColor, inDepth, count);
  }
  else
  {
    blendOver(layout.format, color, inColor, color, count);
  }
  return count;
}

const uint8_t* accumulatePacked(const RangeCodec& codec, const uint8_t* in, const uint8_t* end, size_t count,
  uint8_t* color, float* depth, bool first, uint64_t* blended)
{
  const PixelLayout& layout = codec.layout();
  if (first && codec.activePixels())
  {
    std::memset(color, 0, count * layout.colorBytes());
    if (layout.hasDepth())
    {
      std::fill(depth, depth + count, 1.0f);
    }
  }
  uint64_t merged = 0;
  const uint8_t* next = codec.forEachRun(in, end, int64_t(count),
    [&](size_t offset, size_t n, const uint8_t* inColor, const float* inDepth)
    {
      merged += accumulateBehind(layout, color + offset * layout.colorBytes(),
        layout.hasDepth() ? depth + offset : nullptr, inColor, inDepth, n, first);
    });
  if (blended)
  {
    *blended += merged;
  }
  return next;
}

} // namespace slic
