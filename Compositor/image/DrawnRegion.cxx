#include "image/DrawnRegion.h"

#include "image/ActivePixels.h"

#include <algorithm>

namespace slic
{
namespace
{
// Widens columns to hold the data of row y within [x0, x1); false when that part is all background.
bool includeRow(const ConstImageView& image, const PixelLayout& layout, int32_t y, int32_t x0, int32_t x1,
  PixelRect& columns)
{
  if (x0 >= x1)
  {
    return false;
  }
  const uint8_t* color = image.colorAt(x0, y);
  const float* depth = layout.hasDepth() ? image.depthAt(x0, y) : nullptr;
  const size_t count = size_t(x1 - x0);
  const size_t lead = leadingBackground(color, depth, count, layout);
  if (lead == count)
  {
    return false;
  }
  const size_t trail = trailingBackground(color, depth, count, layout);
  columns.x0 = std::min(columns.x0, x0 + int32_t(lead));
  columns.x1 = std::max(columns.x1, x1 - int32_t(trail));
  return true;
}
} // namespace

PixelRect drawnRegion(const ConstImageView& image, const PixelLayout& layout, const Footprint& scanned)
{
  const RowRange rows = scanned.rows();
  PixelRect found{ image.width, 0, 0, 0 };
  int32_t top = rows.begin;
  while (top < rows.end && !includeRow(image, layout, top, scanned.row(top).x0, scanned.row(top).x1, found))
  {
    ++top;
  }
  if (top == rows.end)
  {
    return {};
  }
  int32_t bottom = rows.end - 1;
  while (bottom > top && !includeRow(image, layout, bottom, scanned.row(bottom).x0, scanned.row(bottom).x1, found))
  {
    --bottom;
  }
  // Between them only the columns outside those found can widen the rectangle.
  for (int32_t y = top + 1; y < bottom; ++y)
  {
    const RowInterval row = scanned.row(y);
    includeRow(image, layout, y, row.x0, std::min(row.x1, found.x0), found);
    includeRow(image, layout, y, std::max(row.x0, found.x1), row.x1, found);
  }
  found.y0 = top;
  found.y1 = bottom + 1;
  return found;
}

} // namespace slic
