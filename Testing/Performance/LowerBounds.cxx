#include "LowerBounds.h"

#include <algorithm>

namespace slic::bench
{

LowerBounds lowerBounds(const std::vector<Footprint>& footprints, int height, int host, size_t pixelBytes)
{
  LowerBounds bounds;
  std::vector<int32_t> edges;
  for (int32_t y = 0; y < height; ++y)
  {
    // Coverage changes only at footprint ends: sweep them.
    edges.clear();
    for (const Footprint& footprint : footprints)
    {
      const RowInterval row = footprint.row(y);
      if (!row.isEmpty())
      {
        edges.push_back(row.x0);
        edges.push_back(row.x1);
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const RowInterval hostRow = footprints[host].row(y);
    for (size_t i = 0; i + 1 < edges.size(); ++i)
    {
      const int32_t x0 = edges[i], x1 = edges[i + 1];
      uint64_t count = 0;
      for (const Footprint& footprint : footprints)
      {
        const RowInterval row = footprint.row(y);
        count += row.x0 <= x0 && x1 <= row.x1;
      }
      const bool hostCovers = hostRow.x0 <= x0 && x1 <= hostRow.x1;
      const uint64_t pixels = uint64_t(x1 - x0);
      bounds.frameBytes += (count - (hostCovers ? 1 : 0)) * pixels * pixelBytes;
      bounds.hostBytes += (count >= 1 && !(count == 1 && hostCovers)) ? pixels * pixelBytes : 0;
    }
  }
  return bounds;
}

} // namespace slic::bench
