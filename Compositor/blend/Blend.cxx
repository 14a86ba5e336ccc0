#include "blend/Blend.h"

#include <algorithm>
#include <cstring>

namespace slic
{
namespace
{
void blendOverRGBA8(const uint8_t* front, const uint8_t* back, uint8_t* out, size_t count)
{
  for (size_t i = 0; i < count; ++i, front += 4, back += 4, out += 4)
  {
    // Transparent black in front leaves the back, an opaque front hides it: both exactly what the
    // rounding below gives, and common (air and bone) in volume renders.
    uint32_t frontWord;
    std::memcpy(&frontWord, front, 4);
    if (frontWord == 0 || front[3] == 255)
    {
      std::memmove(out, frontWord == 0 ? back : front, 4);
      continue;
    }
    const uint32_t transmit = 255u - front[3];
    uint8_t result[4];
    for (int c = 0; c < 4; ++c)
    {
      const uint32_t value = front[c] + divideBy255Rounded(transmit * back[c]);
      result[c] = static_cast<uint8_t>(std::min<uint32_t>(value, 255u));
    }
    std::memcpy(out, result, 4);
  }
}

void blendOverRGBA32F(const float* front, const float* back, float* out, size_t count)
{
  for (size_t i = 0; i < count; ++i, front += 4, back += 4, out += 4)
  {
    const float transmit = 1.0f - front[3];
    const float result[4] = { front[0] + transmit * back[0], front[1] + transmit * back[1],
      front[2] + transmit * back[2], front[3] + transmit * back[3] };
    std::memcpy(out, result, sizeof(result));
  }
}
} // namespace

void blendOver(PixelFormat format, const uint8_t* front, const uint8_t* back, uint8_t* out, size_t count)
{
  if (format == PixelFormat::RGBA8)
  {
    blendOverRGBA8(front, back, out, count);
    return;
  }
  // Wire buffers and images hold RGBA32F pixels at 16-byte strides from float-aligned bases.
  blendOverRGBA32F(reinterpret_cast<const float*>(front), reinterpret_cast<const float*>(back),
    reinterpret_cast<float*>(out), count);
}

void keepNearest(PixelFormat format, uint8_t* color, float* depth, const uint8_t* otherColor,
  const float* otherDepth, size_t count)
{
  const size_t pixelBytes = colorBytesPerPixel(format);
  for (size_t i = 0; i < count; ++i)
  {
    const bool nearer = otherDepth[i] < depth[i] ||
      (otherDepth[i] == depth[i] && std::memcmp(otherColor + i * pixelBytes, color + i * pixelBytes, pixelBytes) > 0);
    if (nearer)
    {
      depth[i] = otherDepth[i];
      std::memcpy(color + i * pixelBytes, otherColor + i * pixelBytes, pixelBytes);
    }
  }
}

} // namespace slic
