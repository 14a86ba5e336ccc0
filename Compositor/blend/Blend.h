#pragma once
// The compositing kernels, on runs of pixels in one format.
#include "image/Image.h"

#include <cstddef>
#include <cstdint>

namespace slic
{

// round(x / 255) for x in [0, 255 * 255], exactly, without a division.
constexpr uint32_t divideBy255Rounded(uint32_t x)
{
  return (x + 128 + ((x + 128) >> 8)) >> 8;
}

// out = front + (1 - front.alpha) * back per channel, premultiplied. out may alias front or back.
// RGBA8 rounds to nearest (never truncates) and saturates at 255, which only input that is not
// premultiplied (colour above alpha) can reach.
void blendOver(PixelFormat format, const uint8_t* front, const uint8_t* back, uint8_t* out, size_t count);

// Keeps, per pixel, whichever of (color, depth) and (otherColor, otherDepth) is nearer; on equal
// depths, the one whose colour bytes compare higher. The tie rule makes the merge commutative and
// associative, so every strategy, in whatever order it merges, gives the same bits; and since
// background's colour bytes are all zero, the lowest, background never wins a tie, so leaving it
// out (active-pixel encoding) is exact even against colour at the far depth.
// Results go to (color, depth).
void keepNearest(PixelFormat format, uint8_t* color, float* depth, const uint8_t* otherColor,
  const float* otherDepth, size_t count);

} // namespace slic
