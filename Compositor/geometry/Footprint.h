#pragma once
// The pixels a rank's hull covers, one interval per row.
//
// Pixel (x, y) is covered when its centre (x + 0.5, y + 0.5) lies in the closed hull. With a
// margin m > 0 the footprint is the pixels whose centre lies within m + MarginSlackPixels of the
// hull in the maximum norm: the hull dilated by that square, so that a point or line drawn s / 2
// <= m pixels around any point of the hull stays inside. Each row is one interval, since the
// dilated hull is convex.
#include "geometry/ConvexHull.h"

#include <cstdint>
#include <vector>

namespace slic
{

// What a margin holds beyond its whole pixels: the rasterizer's sub-pixel snapping of a vertex (at
// least 4 bits, so 1/32 pixel) and float rounding of its position.
constexpr double MarginSlackPixels = 1.0 / 16.0;

struct RowInterval
{
  int32_t x0 = 0;
  int32_t x1 = 0; // exclusive
  bool isEmpty() const { return x1 <= x0; }
  int32_t length() const { return isEmpty() ? 0 : x1 - x0; }
};

struct RowRange
{
  int32_t begin = 0;
  int32_t end = 0; // exclusive
  bool isEmpty() const { return end <= begin; }
};

// Columns [x0, x1) of rows [y0, y1): where a rank's image holds data (strategy/FrameAgreement.h).
struct PixelRect
{
  int32_t x0 = 0, y0 = 0;
  int32_t x1 = 0, y1 = 0; // exclusive
  bool isEmpty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const PixelRect& other) const
  {
    return x0 == other.x0 && y0 == other.y0 && x1 == other.x1 && y1 == other.y1;
  }
};

// A convex polygon's edges prepared for crossing many horizontal lines. Every rank evaluates the
// crossings with the same code on the same doubles, so their spans agree to the pixel.
class HullEdges
{
public:
  void assign(const Polygon& hull);
  // The closed polygon's extent on the line y = yc; false when the line misses it.
  bool extentAt(double yc, double& xLeft, double& xRight) const;
  // extentAt(y + offset) for rows [begin, end), bit for bit, into left[y - begin] and
  // right[y - begin] (left > right where the line misses). Edge by edge rather than row by row:
  // each edge visits only the rows it crosses, in a loop without branches.
  void extentsOfRows(int32_t begin, int32_t end, std::vector<double>& left, std::vector<double>& right,
    double offset = 0.5) const;
  double yMin() const { return yMin_; }
  double yMax() const { return yMax_; }
  // The first vertex of least x, and of greatest x.
  Point2 leftmost() const { return leftmost_; }
  Point2 rightmost() const { return rightmost_; }

private:
  struct Edge
  {
    double yLow, yHigh, xLow, slope; // x = xLow + (yc - yLow) * slope; slope 0 and both ends for horizontal
    double xHigh;
  };
  static void crossedRows(const Edge& edge, int32_t begin, int32_t end, double offset, int32_t& first, int32_t& last);
  std::vector<Edge> edges_;
  double yMin_ = 0.0, yMax_ = -1.0;
  Point2 leftmost_, rightmost_;
};

class Footprint
{
public:
  // Rasterises the hull into rows [window.begin, window.end) of a width x height viewport.
  void rasterize(const Polygon& hull, int width, int height, int margin, RowRange window);
  void clear();
  // Keeps only the pixels inside rect.
  void clipTo(const PixelRect& rect);

  RowRange rows() const { return { first_, first_ + static_cast<int32_t>(rows_.size()) }; }
  RowInterval row(int32_t y) const
  {
    const int32_t index = y - first_;
    return (index >= 0 && index < static_cast<int32_t>(rows_.size())) ? rows_[index] : RowInterval{};
  }
  bool isEmpty() const { return rows_.empty(); }
  int64_t pixelCount() const;

private:
  struct Slabs;
  void dilatedColumns(int32_t begin, int32_t end, int width, int margin, double slack, RowInterval* out);
  struct HullEnds;
  void standIn(
    const HullEnds& ends, int32_t first, double offset, std::vector<double>& left, std::vector<double>& right) const;
  template <typename Visit>
  static void forRowsHolding(const Slabs& slabs, double yc, Visit&& visit);
  void trimEmptyRows();

  int32_t first_ = 0;
  std::vector<RowInterval> rows_;
  // Scratch, reused: the hull's edges, and its extent on the lines below and above each row.
  HullEdges edges_;
  std::vector<double> left_, right_, highLeft_, highRight_;
};

} // namespace slic
