#include "image/ActivePixels.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace slic
{
namespace
{
// Records never count more pixels than a header word holds.
constexpr size_t LongestRecord = std::numeric_limits<uint32_t>::max();

// Fast path for detail::stretch() and detail::backgroundBefore(): pixels tested as whole words,
// four a branch. Depth 1 is tested as its bits, which no other float has.
constexpr uint32_t FarDepthBits = 0x3f800000;

template <size_t PixelBytes, bool WithDepth>
bool isClear(const uint8_t* color, const float* depth, size_t i)
{
  using Word = std::conditional_t<PixelBytes == 4, uint32_t, uint64_t>;
  Word words[PixelBytes / sizeof(Word)];
  std::memcpy(words, color + i * PixelBytes, PixelBytes);
  Word any = 0;
  for (const Word word : words)
  {
    any |= word;
  }
  if constexpr (WithDepth)
  {
    uint32_t depthBits;
    std::memcpy(&depthBits, depth + i, sizeof(depthBits));
    return (any == 0) & (depthBits == FarDepthBits);
  }
  return any == 0;
}

// Without branches between the four tests, so that a clear stretch costs one branch per four pixels.
template <size_t PixelBytes, bool WithDepth>
bool fourClear(const uint8_t* color, const float* depth, size_t first)
{
  return isClear<PixelBytes, WithDepth>(color, depth, first) &
    isClear<PixelBytes, WithDepth>(color, depth, first + 1) &
    isClear<PixelBytes, WithDepth>(color, depth, first + 2) &
    isClear<PixelBytes, WithDepth>(color, depth, first + 3);
}

template <size_t PixelBytes, bool WithDepth>
bool noneOfFourClear(const uint8_t* color, const float* depth, size_t first)
{
  return !isClear<PixelBytes, WithDepth>(color, depth, first) &
    !isClear<PixelBytes, WithDepth>(color, depth, first + 1) &
    !isClear<PixelBytes, WithDepth>(color, depth, first + 2) &
    !isClear<PixelBytes, WithDepth>(color, depth, first + 3);
}

template <size_t PixelBytes, bool WithDepth>
size_t clearRun(const uint8_t* color, const float* depth, size_t start, size_t limit)
{
  size_t end = start;
  for (; end + 4 <= limit && fourClear<PixelBytes, WithDepth>(color, depth, end); end += 4)
  {
  }
  while (end < limit && isClear<PixelBytes, WithDepth>(color, depth, end))
  {
    ++end;
  }
  return end - start;
}

template <size_t PixelBytes, bool WithDepth>
size_t unclearRun(const uint8_t* color, const float* depth, size_t start, size_t limit)
{
  size_t end = start;
  for (; end + 4 <= limit && noneOfFourClear<PixelBytes, WithDepth>(color, depth, end); end += 4)
  {
  }
  while (end < limit && !isClear<PixelBytes, WithDepth>(color, depth, end))
  {
    ++end;
  }
  return end - start;
}

template <size_t PixelBytes, bool WithDepth>
size_t trailingClear(const uint8_t* color, const float* depth, size_t count)
{
  size_t n = 0;
  for (; n + 4 <= count && fourClear<PixelBytes, WithDepth>(color, depth, count - n - 4); n += 4)
  {
  }
  while (n < count && isClear<PixelBytes, WithDepth>(color, depth, count - n - 1))
  {
    ++n;
  }
  return n;
}

// The background (backgroundRun) or non-background (dataRun) pixels from start, up to limit.
size_t backgroundRun(const uint8_t* color, const float* depth, size_t start, size_t limit, const PixelLayout& layout)
{
  if (layout.colorBytes() == 4)
  {
    return depth ? clearRun<4, true>(color, depth, start, limit) : clearRun<4, false>(color, depth, start, limit);
  }
  return depth ? clearRun<16, true>(color, depth, start, limit) : clearRun<16, false>(color, depth, start, limit);
}

size_t dataRun(const uint8_t* color, const float* depth, size_t start, size_t limit, const PixelLayout& layout)
{
  if (layout.colorBytes() == 4)
  {
    return depth ? unclearRun<4, true>(color, depth, start, limit) : unclearRun<4, false>(color, depth, start, limit);
  }
  return depth ? unclearRun<16, true>(color, depth, start, limit) : unclearRun<16, false>(color, depth, start, limit);
}

// The longest background gap between data pixels that costs no more bytes sent as pixels than as
// the record that leaving it out would start: with 4-byte headers one pixel of RGBA8, none with
// depth or of RGBA32F.
size_t longestSentGap(size_t headerBytes, const PixelLayout& layout)
{
  return headerBytes / layout.wireBytes();
}

uint8_t* writeHeader(uint8_t* out, size_t headerBytes, size_t background, size_t active)
{
  if (headerBytes == 2 * sizeof(uint16_t))
  {
    const uint16_t header[2] = { uint16_t(background), uint16_t(active) };
    std::memcpy(out, header, sizeof(header));
  }
  else
  {
    const uint32_t header[2] = { uint32_t(background), uint32_t(active) };
    std::memcpy(out, header, sizeof(header));
  }
  return out + headerBytes;
}

uint8_t* writeRecord(uint8_t* out, size_t headerBytes, size_t background, const uint8_t* color, const float* depth,
  size_t first, size_t active, size_t colorBytes)
{
  out = writeHeader(out, headerBytes, background, active);
  std::memcpy(out, color + first * colorBytes, active * colorBytes);
  out += active * colorBytes;
  if (depth)
  {
    std::memcpy(out, depth + first, active * sizeof(float));
    out += active * sizeof(float);
  }
  return out;
}
} // namespace

size_t leadingBackground(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout)
{
  return backgroundRun(color, layout.hasDepth() ? depth : nullptr, 0, count, layout);
}

size_t trailingBackground(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout)
{
  depth = layout.hasDepth() ? depth : nullptr;
  if (layout.colorBytes() == 4)
  {
    return depth ? trailingClear<4, true>(color, depth, count) : trailingClear<4, false>(color, depth, count);
  }
  return depth ? trailingClear<16, true>(color, depth, count) : trailingClear<16, false>(color, depth, count);
}

size_t activePixelCapacity(size_t pixels, const PixelLayout& layout)
{
  // Every record but the first starts with at least one background pixel after an active one.
  return (pixels / 2 + 1) * recordHeaderBytes(pixels) + pixels * layout.wireBytes();
}

uint8_t* encodeActivePixels(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout,
  uint8_t* out)
{
  const size_t colorBytes = layout.colorBytes();
  const float* depthOrNull = layout.hasDepth() ? depth : nullptr;
  const size_t headerBytes = recordHeaderBytes(count);
  const size_t sentGap = longestSentGap(headerBytes, layout);
  size_t offset = 0;
  while (offset < count)
  {
    const size_t limit = std::min(count, offset + LongestRecord);
    const size_t first = offset + backgroundRun(color, depthOrNull, offset, limit, layout);
    const size_t activeLimit = std::min(count, first + LongestRecord);
    size_t end = first;
    while (end < activeLimit)
    {
      end += dataRun(color, depthOrNull, end, activeLimit, layout);
      // A gap that would cost more as a record than as pixels travels with the stretch.
      const size_t gap = backgroundRun(color, depthOrNull, end, std::min(activeLimit, end + sentGap + 1), layout);
      if (gap == 0 || gap > sentGap)
      {
        break;
      }
      end += gap;
    }
    out = writeRecord(out, headerBytes, first - offset, color, depthOrNull, first, end - first, colorBytes);
    offset = end;
  }
  return out;
}

size_t trimmedEndsCapacity(size_t pixels, const PixelLayout& layout)
{
  return 2 * recordHeaderBytes(pixels) + pixels * layout.wireBytes();
}

uint8_t* encodeTrimmedEnds(const uint8_t* color, const float* depth, size_t count, const PixelLayout& layout,
  uint8_t* out)
{
  if (count > LongestRecord)
  {
    throw std::length_error("a trimmed range of " + std::to_string(count) + " pixels does not fit one record");
  }
  const size_t colorBytes = layout.colorBytes();
  const float* depthOrNull = layout.hasDepth() ? depth : nullptr;
  const size_t headerBytes = recordHeaderBytes(count);
  const size_t lead = leadingBackground(color, depthOrNull, count, layout);
  if (lead == count)
  {
    return count > 0 ? writeRecord(out, headerBytes, count, color, depthOrNull, 0, 0, colorBytes) : out;
  }
  const size_t tail = trailingBackground(color + lead * colorBytes, depthOrNull ? depthOrNull + lead : nullptr,
    count - lead, layout);
  out = writeRecord(out, headerBytes, lead, color, depthOrNull, lead, count - lead - tail, colorBytes);
  return tail > 0 ? writeRecord(out, headerBytes, tail, color, depthOrNull, count, 0, colorBytes) : out;
}

namespace detail
{
bool isBackground(const uint8_t* color, const float* depth, size_t i, const PixelLayout& layout)
{
  static constexpr uint8_t Zero[16] = {};
  return std::memcmp(color + i * layout.colorBytes(), Zero, layout.colorBytes()) == 0 && (!depth || depth[i] == 1.0f);
}

size_t stretch(const uint8_t* color, const float* depth, size_t start, size_t limit, const PixelLayout& layout,
  bool background)
{
  size_t end = start;
  while (end < limit && isBackground(color, depth, end, layout) == background)
  {
    ++end;
  }
  return end - start;
}

size_t backgroundBefore(const uint8_t* color, const float* depth, size_t start, size_t end, const PixelLayout& layout)
{
  size_t first = end;
  while (first > start && isBackground(color, depth, first - 1, layout))
  {
    --first;
  }
  return end - first;
}
} // namespace detail

const uint8_t* skipActivePixels(const uint8_t* in, const uint8_t* end, size_t count, const PixelLayout& layout)
{
  return forEachActiveRun(in, end, count, layout, [](size_t, size_t, const uint8_t*, const float*) {});
}

} // namespace slic
