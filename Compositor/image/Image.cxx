#include "image/Image.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace slic
{

const char* toString(PixelFormat format)
{
  return format == PixelFormat::RGBA8 ? "rgba8" : "rgba32f";
}

const char* toString(CompositeMode mode)
{
  return mode == CompositeMode::Over ? "over" : "zbuffer";
}

bool parsePixelFormat(const std::string& text, PixelFormat& format)
{
  if (text == "rgba8" || text == "rgba32f")
  {
    format = text == "rgba8" ? PixelFormat::RGBA8 : PixelFormat::RGBA32F;
    return true;
  }
  return false;
}

bool parseCompositeMode(const std::string& text, CompositeMode& mode)
{
  if (text == "over" || text == "zbuffer")
  {
    mode = text == "over" ? CompositeMode::Over : CompositeMode::ZBuffer;
    return true;
  }
  return false;
}

Image::Image(PixelFormat format, int32_t width, int32_t height, bool withDepth)
{
  resize(format, width, height, withDepth);
}

void Image::resize(PixelFormat format, int32_t width, int32_t height, bool withDepth)
{
  format_ = format;
  width_ = width;
  height_ = height;
  const size_t pixels = size_t(std::max(width, 0)) * size_t(std::max(height, 0));
  color_.resize(pixels * colorBytesPerPixel(format));
  depth_.resize(withDepth ? pixels : 0);
}

ImageView Image::view()
{
  return { format_, width_, height_, color_.data(), color_.size(), depth_.empty() ? nullptr : depth_.data(),
    depth_.size() };
}

ConstImageView Image::view() const
{
  return { format_, width_, height_, color_.data(), color_.size(), depth_.empty() ? nullptr : depth_.data(),
    depth_.size() };
}

void Image::clear()
{
  std::fill(color_.begin(), color_.end(), uint8_t{ 0 });
  std::fill(depth_.begin(), depth_.end(), 1.0f);
}

double maxAbsDifference(const ConstImageView& a, const ConstImageView& b)
{
  if (a.format != b.format || a.width != b.width || a.height != b.height)
  {
    return std::numeric_limits<double>::infinity();
  }
  const size_t channels = size_t(a.pixelCount()) * 4;
  double worst = 0.0;
  if (a.format == PixelFormat::RGBA8)
  {
    for (size_t i = 0; i < channels; ++i)
    {
      worst = std::max(worst, std::abs(double(a.color[i]) - double(b.color[i])));
    }
    return worst;
  }
  const float* fa = reinterpret_cast<const float*>(a.color);
  const float* fb = reinterpret_cast<const float*>(b.color);
  for (size_t i = 0; i < channels; ++i)
  {
    const double difference = std::abs(double(fa[i]) - double(fb[i]));
    if (std::isnan(difference))
    {
      return std::numeric_limits<double>::infinity();
    }
    worst = std::max(worst, difference);
  }
  return worst;
}

} // namespace slic
