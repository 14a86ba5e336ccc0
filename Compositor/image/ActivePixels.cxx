#include "image/ActivePixels.h"

#include <algorithm>
#include <limits>

namespace slic
{
namespace
{
constexpr size_t HeaderBytes = 2 * sizeof(uint32_t);
// Records never count more pixels than a header word holds.
constexpr size_t LongestRecord = std::numeric_limits<uint32_t>::max();

bool isBackground(const uint8_t* color, size_t colorBytes, const float* depth)
{
  static constexpr uint8_t Zero[16] = {};
  return std::memcmp(color, Zero, colorBytes) == 0 && (!depth || *depth == 1.0f);
}

// Pixels from start that are (or are not, per background) background, up to limit.
size_t stretch(const uint8_t* color, const float* depth, size_t start, size_t limit, size_t colorBytes,
  bool background)
{
  size_t end = start;
  while (end < limit && isBackground(color + end * colorBytes, colorBytes, depth ? depth + end : nullptr) == background)
  {
    ++end;
  }
  return end - start;
}
} // namespace

size_t activePixelCapacity(size_t pixels, const PixelLayout& layout)
{
  // Every record but the first starts with at least one background pixel after an active one.
  return (pixels / 2 + 1) * HeaderBytes + pixels * layout.wireBytes();
}

uint8_t* encodeActivePixels(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout,
  uint8_t* out)
{
  const size_t colorBytes = layout.colorBytes();
  const float* depthOrNull = layout.hasDepth() ? depth : nullptr;
  size_t offset = 0;
  while (offset < count)
  {
    const size_t limit = std::min(count, offset + LongestRecord);
    const size_t background = stretch(color, depthOrNull, offset, limit, colorBytes, true);
    const size_t activeLimit = std::min(count, offset + background + LongestRecord);
    const size_t active = stretch(color, depthOrNull, offset + background, activeLimit, colorBytes, false);
    const uint32_t header[2] = { uint32_t(background), uint32_t(active) };
    std::memcpy(out, header, HeaderBytes);
    out += HeaderBytes;
    const size_t first = offset + background;
    std::memcpy(out, color + first * colorBytes, active * colorBytes);
    out += active * colorBytes;
    if (depthOrNull)
    {
      std::memcpy(out, depth + first, active * sizeof(float));
      out += active * sizeof(float);
    }
    offset = first + active;
  }
  return out;
}

const uint8_t* skipActivePixels(const uint8_t* in, const uint8_t* end, size_t count, const PixelLayout& layout)
{
  return forEachActiveRun(in, end, count, layout, [](size_t, size_t, const uint8_t*, const float*) {});
}

} // namespace slic
