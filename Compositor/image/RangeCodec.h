#pragma once
// How a range of pixels travels: packed densely (colour, then depth), dense with the background
// at its two ends left out, or active-pixel encoded so that no background leaves. Every strategy
// packs and reads its wire buffers through one codec, so the option changes bytes, never the
// algorithm.
#include "image/ActivePixels.h"

namespace slic
{

enum class RangeEncoding : uint8_t
{
  Dense,
  TrimmedEnds,  // one active-pixel record for what lies between the first and last non-background pixel
  ActivePixels,
};

class RangeCodec
{
public:
  RangeCodec() = default;
  RangeCodec(const PixelLayout& layout, bool activePixels)
    : RangeCodec(layout, activePixels ? RangeEncoding::ActivePixels : RangeEncoding::Dense)
  {
  }
  RangeCodec(const PixelLayout& layout, RangeEncoding encoding) : layout_(layout), encoding_(encoding) {}

  const PixelLayout& layout() const { return layout_; }
  // Whether ranges travel as active-pixel records (whose gaps are background), not dense.
  bool sendsRecords() const { return encoding_ != RangeEncoding::Dense; }

  // The most bytes pixels pixels take on the wire; exactly that when dense.
  size_t capacity(int64_t pixels) const
  {
    switch (encoding_)
    {
      case RangeEncoding::ActivePixels: return activePixelCapacity(size_t(pixels), layout_);
      case RangeEncoding::TrimmedEnds: return trimmedEndsCapacity(size_t(pixels), layout_);
      default: return size_t(pixels) * layout_.wireBytes();
    }
  }

  // Returns the end of what was written.
  uint8_t* pack(const ConstImageView& image, PixelRange range, uint8_t* out) const
  {
    if (!sendsRecords())
    {
      return packRange(image, layout_, range, out);
    }
    const size_t offset = size_t(range.begin);
    return encode(image.color + offset * layout_.colorBytes(), layout_.hasDepth() ? image.depth + offset : nullptr,
      size_t(range.count()), out);
  }

  // Encodes count pixels (their colours at color, their depths at depth in z-buffer mode) into
  // records; only when sendsRecords(). Returns the end of what was written.
  uint8_t* encode(const uint8_t* color, const float* depth, size_t count, uint8_t* out) const
  {
    return encoding_ == RangeEncoding::TrimmedEnds ? encodeTrimmedEnds(color, depth, count, layout_, out)
                                                   : encodeActivePixels(color, depth, count, layout_, out);
  }

  // Calls visit(offset, n, color, depth) for the stretches of a packed range of pixels pixels
  // that carry data: the whole range when dense, its records' stretches otherwise. Pixels not
  // visited are background. Returns the end of the packed range, or null when [in, end) does not
  // hold one.
  template <typename Visit>
  const uint8_t* forEachRun(const uint8_t* in, const uint8_t* end, int64_t pixels, Visit&& visit) const
  {
    if (sendsRecords())
    {
      return forEachActiveRun(in, end, size_t(pixels), layout_, visit);
    }
    const size_t count = size_t(pixels);
    if (size_t(end - in) / layout_.wireBytes() < count)
    {
      return nullptr;
    }
    if (count > 0)
    {
      visit(size_t{ 0 }, count, in,
        layout_.hasDepth() ? reinterpret_cast<const float*>(in + count * layout_.colorBytes()) : nullptr);
    }
    return in + count * layout_.wireBytes();
  }

private:
  PixelLayout layout_;
  RangeEncoding encoding_ = RangeEncoding::Dense;
};

} // namespace slic
