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

namespace
{
// Pixels [begin, end) of a run to background: transparent black, far depth.
void clearPixels(const PixelLayout& layout, uint8_t* color, float* depth, size_t begin, size_t end)
{
  if (begin < end)
  {
    std::memset(color + begin * layout.colorBytes(), 0, (end - begin) * layout.colorBytes());
    if (layout.hasDepth())
    {
      std::fill(depth + begin, depth + end, 1.0f);
    }
  }
}
} // namespace

const uint8_t* accumulatePacked(const RangeCodec& codec, const uint8_t* in, const uint8_t* end, size_t count,
  uint8_t* color, float* depth, bool first, uint64_t* blended)
{
  const PixelLayout& layout = codec.layout();
  // A first piece sent as records writes the background of its gaps, each pixel once.
  const bool clearsGaps = first && codec.sendsRecords();
  size_t written = 0;
  uint64_t merged = 0;
  const uint8_t* next = codec.forEachRun(in, end, int64_t(count),
    [&](size_t offset, size_t n, const uint8_t* inColor, const float* inDepth)
    {
      if (clearsGaps)
      {
        clearPixels(layout, color, depth, written, offset);
        written = offset + n;
      }
      merged += accumulateBehind(layout, color + offset * layout.colorBytes(),
        layout.hasDepth() ? depth + offset : nullptr, inColor, inDepth, n, first);
    });
  if (clearsGaps)
  {
    clearPixels(layout, color, depth, written, count); // the tail, and all the rest where decoding failed
  }
  if (blended)
  {
    *blended += merged;
  }
  return next;
}

} // namespace slic
