#pragma once
// How a range of pixels travels: packed densely (colour, then depth), or active-pixel encoded so
// that background stays home. Every strategy packs and reads its wire buffers through one codec,
// so the option changes bytes, never the algorithm.
#include "image/ActivePixels.h"

namespace slic
{

class RangeCodec
{
public:
  RangeCodec() = default;
  RangeCodec(const PixelLayout& layout, bool activePixels) : layout_(layout), activePixels_(activePixels) {}

  const PixelLayout& layout() const { return layout_; }
  bool activePixels() const { return activePixels_; }

  // The most bytes pixels pixels take on the wire; exactly that when dense.
  size_t capacity(int64_t pixels) const
  {
    return activePixels_ ? activePixelCapacity(size_t(pixels), layout_) : size_t(pixels) * layout_.wireBytes();
  }

  // Returns the end of what was written.
  uint8_t* pack(const ConstImageView& image, PixelRange range, uint8_t* out) const
  {
    if (!activePixels_)
    {
      return packRange(image, layout_, range, out);
    }
    const size_t offset = size_t(range.begin);
    return encodeActivePixels(image.color + offset * layout_.colorBytes(),
      layout_.hasDepth() ? image.depth + offset : nullptr, size_t(range.count()), layout_, out);
  }

  // Calls visit(offset, n, color, depth) for the stretches of a packed range of pixels pixels
  // that carry data: the whole range when dense, its active stretches when encoded. Pixels not
  // visited are background. Returns the end of the packed range, or null when [in, end) does not
  // hold one.
  template <typename Visit>
  const uint8_t* forEachRun(const uint8_t* in, const uint8_t* end, int64_t pixels, Visit&& visit) const
  {
    if (activePixels_)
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
  bool activePixels_ = false;
};

} // namespace slic
