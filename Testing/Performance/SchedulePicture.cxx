#include "SchedulePicture.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace slic::bench
{
namespace
{
using Colour = std::array<uint8_t, 4>;

// Opaque, so premultiplied and straight alpha agree. Background is white.
const Colour Background{ 255, 255, 255, 255 };
const Colour Outline{ 40, 40, 40, 255 };
const Colour ByCover[] = {
  { 160, 200, 235, 255 }, // k = 1: no overlap, straight to the host
  { 250, 215, 90, 255 },  // k = 2
  { 245, 150, 60, 255 },  // k = 3
  { 215, 60, 50, 255 },   // k >= 4
};

void paint(Image& image, int x, int y, const Colour& colour)
{
  std::memcpy(image.view().color + (size_t(y) * size_t(image.view().width) + size_t(x)) * 4, colour.data(), 4);
}

bool inside(const Footprint& footprint, int x, int y)
{
  const RowInterval row = footprint.row(y);
  return !row.isEmpty() && x >= row.x0 && x < row.x1;
}

// A footprint's pixels with a 4-neighbour outside it.
void outline(Image& image, const Footprint& footprint, int width, int height)
{
  for (int y = 0; y < height; ++y)
  {
    const RowInterval row = footprint.row(y);
    for (int x = row.isEmpty() ? 0 : row.x0; !row.isEmpty() && x < row.x1; ++x)
    {
      const bool edge = !inside(footprint, x - 1, y) || !inside(footprint, x + 1, y) ||
        !inside(footprint, x, y - 1) || !inside(footprint, x, y + 1);
      if (edge)
      {
        paint(image, x, y, Outline);
      }
    }
  }
}
} // namespace

Image drawSchedulePicture(const Schedule& schedule, const std::vector<Footprint>& footprints, int width, int height)
{
  Image image(PixelFormat::RGBA8, width, height, false);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      paint(image, x, y, Background);
    }
  }
  for (const Span& span : schedule.spans)
  {
    const Colour& colour = ByCover[std::min<uint32_t>(span.coverCount, 4) - 1];
    for (int x = span.x0; x < span.x1; ++x)
    {
      paint(image, x, span.y, colour);
    }
  }
  for (const Footprint& footprint : footprints)
  {
    outline(image, footprint, width, height);
  }
  return image;
}

} // namespace slic::bench
