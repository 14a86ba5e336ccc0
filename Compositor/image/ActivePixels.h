#pragma once
// Active-pixel encoding: a run of pixels as the lengths of its background and non-background
// stretches, with only the non-background pixels' values (the paper's "optimized" baselines, and
// IceT's sparse images). Background is exactly what the host's final image starts as: colour all
// zero bits and, in z-buffer mode, depth 1. Blending a background pixel changes nothing, so
// leaving it out is exact.
//
// Encoding of count pixels: records { background; active; colour[active]; depth[active] (z-buffer
// mode) } until count pixels are covered. No record is empty. The two counts are uint16 when count
// fits one (every row segment of an image up to 65,535 pixels wide), uint32 otherwise: the receiver
// knows count, so the width needs no flag, and a span's record costs 4 bytes, not 8 (IceT's run
// lengths are 8). A gap of background between data pixels is left out only where that saves
// bytes, so a gap whose pixels weigh no more than a header travels as pixels.
//
// The same records also carry a range trimmed at its ends: the background before its first and
// after its last non-background pixel is left out, and everything between travels as one active
// stretch, background included. That scans only the two ends, not every pixel, and reads back
// through the same decoder.
#include "image/SpanPacking.h"

#include <cstring>

namespace slic
{

// The background pixels at the start (leadingBackground) or the end (trailingBackground) of count
// pixels: count when all are background. Read from that end in, one pixel past the background.
size_t leadingBackground(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout);
size_t trailingBackground(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout);

// The most bytes an encoding of pixels pixels can take (alternating single pixels).
size_t activePixelCapacity(size_t pixels, const PixelLayout& layout);

// Encodes count pixels from color (and depth in z-buffer mode); returns the end of what was written.
uint8_t* encodeActivePixels(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout,
  uint8_t* out);

// The most bytes a trimmed encoding of pixels pixels can take (two records: the stretch, the tail).
size_t trimmedEndsCapacity(size_t pixels, const PixelLayout& layout);

// Encodes count pixels with only their two ends' background left out; count must fit a record
// (a row segment always does: std::length_error otherwise). Returns the end of what was written.
uint8_t* encodeTrimmedEnds(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout,
  uint8_t* out);

// Counts up to this travel in uint16 record headers.
constexpr size_t ShortRecordPixels = 0xffff;

// The bytes of one record's header in an encoding of count pixels.
inline size_t recordHeaderBytes(size_t count)
{
  return count <= ShortRecordPixels ? 2 * sizeof(uint16_t) : 2 * sizeof(uint32_t);
}

namespace detail
{
// The readable algorithm that the encoder's word-wise scans replace, one pixel at a time (the unit
// tests hold the scans to it): whether pixel i is background; the pixels from start up to limit
// that are (or, with background false, are not) background; the background pixels before end,
// back to start. depth is null in over mode.
bool isBackground(const uint8_t* color, const float* depth, size_t i, const PixelLayout& layout);
size_t stretch(const uint8_t* color, const float* depth, size_t start, size_t limit, const PixelLayout& layout,
  bool background);
size_t backgroundBefore(const uint8_t* color, const float* depth, size_t start, size_t end, const PixelLayout& layout);

template <typename Count, typename Visit>
const uint8_t* forEachRecord(const uint8_t* in, const uint8_t* end, size_t count, const PixelLayout& layout,
  Visit&& visit)
{
  const size_t pixelBytes = layout.wireBytes();
  size_t offset = 0;
  while (offset < count)
  {
    Count header[2];
    if (size_t(end - in) < sizeof(header))
    {
      return nullptr;
    }
    std::memcpy(header, in, sizeof(header));
    in += sizeof(header);
    const size_t background = header[0], active = header[1];
    if (background + active == 0 || background > count - offset || active > count - offset - background ||
      size_t(end - in) / pixelBytes < active)
    {
      return nullptr;
    }
    offset += background;
    if (active > 0)
    {
      const uint8_t* color = in;
      const float* depth =
        layout.hasDepth() ? reinterpret_cast<const float*>(in + active * layout.colorBytes()) : nullptr;
      visit(offset, active, color, depth);
    }
    in += active * pixelBytes;
    offset += active;
  }
  return in;
}
} // namespace detail

// Calls visit(offset, n, color, depth) for each stretch of n active pixels starting offset pixels
// into the run; depth is null in over mode. Returns the end of the encoding, or null when
// [in, end) does not start with a valid encoding of exactly count pixels. Never reads outside
// [in, end).
template <typename Visit>
const uint8_t* forEachActiveRun(const uint8_t* in, const uint8_t* end, size_t count, const PixelLayout& layout,
  Visit&& visit)
{
  return count <= ShortRecordPixels ? detail::forEachRecord<uint16_t>(in, end, count, layout, visit)
                                    : detail::forEachRecord<uint32_t>(in, end, count, layout, visit);
}

// The end of the encoding of count pixels at in, or null when it is not valid.
const uint8_t* skipActivePixels(const uint8_t* in, const uint8_t* end, size_t count, const PixelLayout& layout);

} // namespace slic
