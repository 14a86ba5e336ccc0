#pragma once
// The premultiplied contract, checked on the pixels a strategy ships or blends: no channel NaN or
// negative, alpha at most 1, and in z-buffer mode depth in [0, 1]. Such pixels are composited as
// they are (nothing is clamped), and reported: how many, and the first in row-major order. RGBA8
// colour cannot break the contract (colour above alpha saturates in the blend, see Blend.h).
//
// In z-buffer mode the same pass counts the pixels with alpha at the far depth, 1: what a volume
// leaves, since it writes no depth. Nearest-depth compositing cannot order them; the caller
// decides whether that is an error (the VTK layer's is), so they are counted apart.
#include "image/SpanPacking.h"

#include <cstdint>

namespace slic
{

struct PixelAudit
{
  uint64_t invalidPixels = 0;
  int64_t firstInvalid = -1; // row-major pixel index; -1 when none
  uint64_t alphaAtFarDepth = 0;

  void record(int64_t pixel)
  {
    firstInvalid = invalidPixels++ == 0 || pixel < firstInvalid ? pixel : firstInvalid;
  }
};

void auditPixels(const ConstImageView& image, const PixelLayout& layout, PixelRange range, PixelAudit& audit);

} // namespace slic
