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

// Pixels before end that are background, back to start.
size_t backgroundBefore(const uint8_t* color, const float* depth, size_t start, size_t end, size_t colorBytes)
{
  size_t first = end;
  while (first > start && isBackground(color + (first - 1) * colorBytes, colorBytes, depth ? depth + first - 1 : nullptr))
  {
    --first;
  }
  return end - first;
}

// Fast path for stretch() and backgroundBefore() over background in over mode: pixels as whole
// words, four at a time, so that a background stretch costs one test per four pixels.
template <size_t PixelBytes>
bool isClear(const uint8_t* pixel)
{
  using Word = std::conditional_t<PixelBytes == 4, uint32_t, uint64_t>;
  Word words[PixelBytes / sizeof(Word)];
  std::memcpy(words, pixel, PixelBytes);
  Word any = 0;
  for (const Word word : words)
  {
    any |= word;
  }
  return any == 0;
}

// Without branches between the four tests, so that a clear stretch costs one branch per four pixels.
template <size_t PixelBytes>
bool fourClear(const uint8_t* first)
{
  return isClear<PixelBytes>(first) & isClear<PixelBytes>(first + PixelBytes) &
    isClear<PixelBytes>(first + 2 * PixelBytes) & isClear<PixelBytes>(first + 3 * PixelBytes);
}

template <size_t PixelBytes>
size_t trailingClear(const uint8_t* color, size_t count)
{
  size_t n = 0;
  for (; n + 4 <= count; n += 4)
  {
    const uint8_t* four = color + (count - n - 4) * PixelBytes;
    if (!fourClear<PixelBytes>(four))
    {
      break;
    }
  }
  while (n < count && isClear<PixelBytes>(color + (count - n - 1) * PixelBytes))
  {
    ++n;
  }
  return n;
}

// Fast path for stretch() in over mode, both ways: whole-word tests, one branch per four pixels.
template <size_t PixelBytes>
size_t clearRun(const uint8_t* color, size_t start, size_t limit)
{
  size_t end = start;
  for (; end + 4 <= limit && fourClear<PixelBytes>(color + end * PixelBytes); end += 4)
  {
  }
  while (end < limit && isClear<PixelBytes>(color + end * PixelBytes))
  {
    ++end;
  }
  return end - start;
}

template <size_t PixelBytes>
bool noneOfFourClear(const uint8_t* first)
{
  return !isClear<PixelBytes>(first) & !isClear<PixelBytes>(first + PixelBytes) &
    !isClear<PixelBytes>(first + 2 * PixelBytes) & !isClear<PixelBytes>(first + 3 * PixelBytes);
}

template <size_t PixelBytes>
size_t unclearRun(const uint8_t* color, size_t start, size_t limit)
{
  size_t end = start;
  for (; end + 4 <= limit && noneOfFourClear<PixelBytes>(color + end * PixelBytes); end += 4)
  {
  }
  while (end < limit && !isClear<PixelBytes>(color + end * PixelBytes))
  {
    ++end;
  }
  return end - start;
}

// The background (backgroundRun) or non-background (dataRun) pixels from start, up to limit.
size_t backgroundRun(const uint8_t* color, const float* depth, size_t start, size_t limit, const PixelLayout& layout)
{
  if (!depth)
  {
    return layout.colorBytes() == 4 ? clearRun<4>(color, start, limit) : clearRun<16>(color, start, limit);
  }
  return stretch(color, depth, start, limit, layout.colorBytes(), true);
}

size_t dataRun(const uint8_t* color, const float* depth, size_t start, size_t limit, const PixelLayout& layout)
{
  if (!depth)
  {
    return layout.colorBytes() == 4 ? unclearRun<4>(color, start, limit) : unclearRun<16>(color, start, limit);
  }
  return stretch(color, depth, start, limit, layout.colorBytes(), false);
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
  if (!layout.hasDepth())
  {
    return layout.colorBytes() == 4 ? trailingClear<4>(color, count) : trailingClear<16>(color, count);
  }
  return backgroundBefore(color, depth, 0, count, layout.colorBytes());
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

const uint8_t* skipActivePixels(const uint8_t* in, const uint8_t* end, size_t count, const PixelLayout& layout)
{
  return forEachActiveRun(in, end, count, layout, [](size_t, size_t, const uint8_t*, const float*) {});
}

} // namespace slic
