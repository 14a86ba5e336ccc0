#pragma once
// Building one composited run of pixels from its contributors, front to back (over) or in any
// order (z-buffer). Every strategy blends through these, whether a contributor is in an image,
// in a dense wire buffer or active-pixel encoded.
#include "blend/Blend.h"
#include "image/RangeCodec.h"

namespace slic
{

// Merges count pixels lying behind the accumulator (color, depth) into it; the first
// contributor is copied. depth and inDepth are null in over mode. Returns the pixels blended.
size_t accumulateBehind(const PixelLayout& layout, uint8_t* color, float* depth, const uint8_t* inColor,
  const float* inDepth, size_t count, bool first);

// The same for a range of count pixels packed by codec at [in, end): a first contributor that is
// encoded leaves background where it has none. Returns the end of the packed range, or null when
// it is malformed. *blended, when given, gains the pixels blended.
const uint8_t* accumulatePacked(const RangeCodec& codec, const uint8_t* in, const uint8_t* end, size_t count,
  uint8_t* color, float* depth, bool first, uint64_t* blended = nullptr);

} // namespace slic
