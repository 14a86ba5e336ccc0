#include "geometry/Footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slic
{
namespace
{
// Fast path for static_cast<int32_t>(std::ceil(v)) and std::floor(v), v within int32_t's range:
// truncate, then step by one where that went the wrong way. Without SSE4.1 the library functions
// take a general path (Benchmarks.md, "Schedule computation").
int32_t ceilToInt(double v)
{
  const int32_t truncated = static_cast<int32_t>(v);
  return truncated + (truncated < v ? 1 : 0);
}

int32_t floorToInt(double v)
{
  const int32_t truncated = static_cast<int32_t>(v);
  return truncated - (truncated > v ? 1 : 0);
}
} // namespace

void HullEdges::assign(const Polygon& hull)
{
  edges_.clear();
  yMin_ = std::numeric_limits<double>::infinity();
  yMax_ = -std::numeric_limits<double>::infinity();
  const size_t n = hull.size();
  leftmost_ = rightmost_ = n > 0 ? hull.front() : Point2(0.0, 0.0);
  for (size_t i = 0; i < n; ++i)
  {
    const Point2& a = hull[i];
    leftmost_ = a.x() < leftmost_.x() ? a : leftmost_;
    rightmost_ = a.x() > rightmost_.x() ? a : rightmost_;
    const Point2& b = hull[(i + 1) % n];
    // Always interpolate from the lower end so that an edge gives one x for one yc, whoever asks.
    const Point2& low = a.y() <= b.y() ? a : b;
    const Point2& high = a.y() <= b.y() ? b : a;
    const double rise = high.y() - low.y();
    const double slope = rise > 0.0 ? (high.x() - low.x()) / rise : 0.0;
    edges_.push_back({ low.y(), high.y(), low.x(), slope, high.x() });
    yMin_ = std::min(yMin_, low.y());
    yMax_ = std::max(yMax_, high.y());
  }
}

bool HullEdges::extentAt(double yc, double& xLeft, double& xRight) const
{
  xLeft = std::numeric_limits<double>::infinity();
  xRight = -std::numeric_limits<double>::infinity();
  for (const Edge& edge : edges_)
  {
    if (yc < edge.yLow || yc > edge.yHigh)
    {
      continue;
    }
    if (edge.yLow == edge.yHigh)
    {
      // A horizontal edge (or a single point) on the line: both ends are inside.
      xLeft = std::min({ xLeft, edge.xLow, edge.xHigh });
      xRight = std::max({ xRight, edge.xLow, edge.xHigh });
      continue;
    }
    const double x = edge.xLow + (yc - edge.yLow) * edge.slope;
    xLeft = std::min(xLeft, x);
    xRight = std::max(xRight, x);
  }
  return xLeft <= xRight;
}

// The rows y of [begin, end) whose line y + offset meets the edge, [first, last): the same test as
// extentAt's, found by bisection since it holds on one run of rows (NaN ends: on all of them).
void HullEdges::crossedRows(const Edge& edge, int32_t begin, int32_t end, double offset, int32_t& first, int32_t& last)
{
  const auto firstRow = [&](int32_t lo, int32_t hi, auto&& reached) {
    while (lo < hi)
    {
      const int32_t mid = lo + (hi - lo) / 2;
      if (reached(mid + offset))
      {
        hi = mid;
      }
      else
      {
        lo = mid + 1;
      }
    }
    return lo;
  };
  first = firstRow(begin, end, [&](double yc) { return !(yc < edge.yLow); });
  last = firstRow(first, end, [&](double yc) { return yc > edge.yHigh; });
}

void HullEdges::extentsOfRows(
  int32_t begin, int32_t end, std::vector<double>& left, std::vector<double>& right, double offset) const
{
  left.assign(end - begin, std::numeric_limits<double>::infinity());
  right.assign(end - begin, -std::numeric_limits<double>::infinity());
  // Edge order and the min/max expressions are extentAt's, so every row gets the same doubles.
  for (const Edge& edge : edges_)
  {
    int32_t first, last;
    crossedRows(edge, begin, end, offset, first, last);
    double* l = left.data();
    double* r = right.data();
    if (edge.yLow == edge.yHigh)
    {
      for (int32_t y = first; y < last; ++y)
      {
        l[y - begin] = std::min({ l[y - begin], edge.xLow, edge.xHigh });
        r[y - begin] = std::max({ r[y - begin], edge.xLow, edge.xHigh });
      }
      continue;
    }
    for (int32_t y = first; y < last; ++y)
    {
      const double x = edge.xLow + ((y + offset) - edge.yLow) * edge.slope;
      l[y - begin] = std::min(l[y - begin], x);
      r[y - begin] = std::max(r[y - begin], x);
    }
  }
}

void Footprint::clear()
{
  first_ = 0;
  rows_.clear();
}

void Footprint::clipTo(const PixelRect& rect)
{
  if (rect.isEmpty())
  {
    clear();
    return;
  }
  const int32_t begin = std::max(first_, rect.y0);
  const int32_t end = std::min(first_ + static_cast<int32_t>(rows_.size()), rect.y1);
  if (begin >= end)
  {
    clear();
    return;
  }
  rows_.erase(rows_.begin() + (end - first_), rows_.end());
  rows_.erase(rows_.begin(), rows_.begin() + (begin - first_));
  first_ = begin;
  for (RowInterval& row : rows_)
  {
    row = { std::max(row.x0, rect.x0), std::min(row.x1, rect.x1) };
    row = row.isEmpty() ? RowInterval{} : row;
  }
  trimEmptyRows();
}

int64_t Footprint::pixelCount() const
{
  int64_t count = 0;
  for (const RowInterval& row : rows_)
  {
    count += row.length();
  }
  return count;
}

// Row y's slab is the band of the hull within margin + slack of its centre line, bounded by the
// lines y' = (y - margin) + lowOffset and y' = (y + margin) + highOffset. The footprint's row is the
// slab's extent, widened by margin + slack. The hull's left boundary is convex in y' and its right
// concave, so the slab reaches furthest left at one of its lines or at the hull's leftmost vertex,
// and furthest right at a line or the rightmost vertex; a line below or above the hull stands for
// the hull's bottom or top.
struct Footprint::Slabs
{
  int32_t begin, end, margin;
  double lowOffset, highOffset;
  double low(int32_t y) const { return (y - margin) + lowOffset; }
  double high(int32_t y) const { return (y + margin) + highOffset; }
  bool holds(int32_t y, double yc) const { return low(y) <= yc && yc <= high(y); }
};

// The hull's extent on its lowest and highest lines, which stand in for lines below and above it.
struct Footprint::HullEnds
{
  double bottomLeft, bottomRight, topLeft, topRight;
};

// The lines' extents where they miss the hull: its bottom's below it, its top's above it.
void Footprint::standIn(
  const HullEnds& ends, int32_t first, double offset, std::vector<double>& left, std::vector<double>& right) const
{
  const int32_t count = static_cast<int32_t>(left.size());
  for (int32_t i = 0; i < count && (first + i) + offset < edges_.yMin(); ++i)
  {
    left[i] = ends.bottomLeft;
    right[i] = ends.bottomRight;
  }
  for (int32_t i = count - 1; i >= 0 && (first + i) + offset > edges_.yMax(); --i)
  {
    left[i] = ends.topLeft;
    right[i] = ends.topRight;
  }
}

// The footprint's columns of rows [begin, end), into out[y - begin]: the pixels whose centre lies
// within margin + slack (Chebyshev) of the hull.
void Footprint::dilatedColumns(int32_t begin, int32_t end, int width, int margin, double slack, RowInterval* out)
{
  const Slabs slabs{ begin, end, margin, 0.5 - slack, 0.5 + slack };
  const bool oneLine = margin == 0 && slack == 0.0;
  edges_.extentsOfRows(begin - margin, end - margin, left_, right_, slabs.lowOffset);
  HullEnds ends;
  edges_.extentAt(edges_.yMin(), ends.bottomLeft, ends.bottomRight);
  edges_.extentAt(edges_.yMax(), ends.topLeft, ends.topRight);
  standIn(ends, begin - margin, slabs.lowOffset, left_, right_);
  if (!oneLine)
  {
    edges_.extentsOfRows(begin + margin, end + margin, highLeft_, highRight_, slabs.highOffset);
    standIn(ends, begin + margin, slabs.highOffset, highLeft_, highRight_);
  }
  const double* lowLeft = left_.data();
  const double* lowRight = right_.data();
  const double* highLeft = oneLine ? lowLeft : highLeft_.data();
  const double* highRight = oneLine ? lowRight : highRight_.data();
  // Clamp before converting so that far-off hull coordinates cannot overflow an int.
  const double reach = margin + slack;
  const double lowest = -1.0 - reach, highest = width + 1.0 + reach;
  const auto firstColumn = [&](double x) {
    return std::max(ceilToInt(std::clamp(x, lowest, highest) - reach - 0.5), 0);
  };
  const auto endColumn = [&](double x) {
    return std::min(floorToInt(std::clamp(x, lowest, highest) + reach - 0.5) + 1, width);
  };
  // Every row by its lines, in a loop without branches; then the few rows whose slab holds the
  // leftmost or rightmost vertex.
  for (int32_t i = 0; i < end - begin; ++i)
  {
    out[i].x0 = firstColumn(std::min(lowLeft[i], highLeft[i]));
    out[i].x1 = endColumn(std::max(lowRight[i], highRight[i]));
  }
  const Point2 leftmost = edges_.leftmost(), rightmost = edges_.rightmost();
  forRowsHolding(slabs, leftmost.y(), [&](int32_t i) { out[i].x0 = firstColumn(leftmost.x()); });
  forRowsHolding(slabs, rightmost.y(), [&](int32_t i) { out[i].x1 = endColumn(rightmost.x()); });
  // Rows whose slab misses the hull, which rounding can leave at either end.
  for (int32_t y = begin; y < end && slabs.high(y) < edges_.yMin(); ++y)
  {
    out[y - begin] = {};
  }
  for (int32_t y = end - 1; y >= begin && slabs.low(y) > edges_.yMax(); --y)
  {
    out[y - begin] = {};
  }
}

// Calls visit(y - begin) for the rows y of [begin, end) whose slab holds the line y' = yc.
template <typename Visit>
void Footprint::forRowsHolding(const Slabs& slabs, double yc, Visit&& visit)
{
  // low(y) <= yc <= high(y) for y in about [yc - margin - 1, yc + margin]: test a row more on each side.
  const double from = std::clamp(std::floor(yc) - slabs.margin - 2.0, double(slabs.begin), double(slabs.end));
  const double to = std::clamp(std::ceil(yc) + slabs.margin + 2.0, double(slabs.begin), double(slabs.end));
  for (int32_t y = static_cast<int32_t>(from); y < static_cast<int32_t>(to); ++y)
  {
    if (slabs.holds(y, yc))
    {
      visit(y - slabs.begin);
    }
  }
}

void Footprint::rasterize(const Polygon& hull, int width, int height, int margin, RowRange window)
{
  clear();
  if (hull.empty() || width <= 0 || height <= 0)
  {
    return;
  }
  // A hull past double's range (a box near 1e308, a vanishing w) cannot be scanned: it may cover
  // anything, so it covers the whole window.
  const auto finite = [](const Point2& vertex) { return vertex.allFinite(); };
  if (!std::all_of(hull.begin(), hull.end(), finite))
  {
    first_ = std::max(window.begin, 0);
    rows_.assign(std::max(std::min(window.end, height) - first_, 0), RowInterval{ 0, width });
    return;
  }
  edges_.assign(hull);
  const double slack = margin > 0 ? MarginSlackPixels : 0.0;
  // Rows whose centre line lies within margin + slack of the hull, with the hull's rows clamped
  // (as doubles) to the dilated viewport.
  const double lowest = -1.0 - margin;
  const double highest = height + 1.0 + margin;
  const int32_t rawBegin = static_cast<int32_t>(std::ceil(std::clamp(edges_.yMin(), lowest, highest) - 0.5 - slack));
  const int32_t rawEnd = static_cast<int32_t>(std::floor(std::clamp(edges_.yMax(), lowest, highest) - 0.5 + slack)) + 1;
  const int32_t begin = std::max({ rawBegin - margin, window.begin, 0 });
  const int32_t end = std::min({ rawEnd + margin, window.end, static_cast<int32_t>(height) });
  if (begin >= end)
  {
    return;
  }
  first_ = begin;
  rows_.resize(end - begin);
  dilatedColumns(begin, end, width, margin, slack, rows_.data());
  for (RowInterval& row : rows_)
  {
    row = row.isEmpty() ? RowInterval{} : row;
  }
  trimEmptyRows();
}

// Keeps rows() tight: no empty rows at either end.
void Footprint::trimEmptyRows()
{
  size_t lead = 0;
  while (lead < rows_.size() && rows_[lead].isEmpty())
  {
    ++lead;
  }
  size_t trail = rows_.size();
  while (trail > lead && rows_[trail - 1].isEmpty())
  {
    --trail;
  }
  rows_.erase(rows_.begin() + trail, rows_.end());
  rows_.erase(rows_.begin(), rows_.begin() + lead);
  first_ += static_cast<int32_t>(lead);
}

} // namespace slic
