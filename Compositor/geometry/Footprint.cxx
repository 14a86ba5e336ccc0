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
  for (size_t i = 0; i < n; ++i)
  {
    const Point2& a = hull[i];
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

// The rows y of [begin, end) whose centre line meets the edge, [first, last): the same test as
// extentAt's, found by bisection since it holds on one run of rows (NaN ends: on all of them).
void HullEdges::crossedRows(const Edge& edge, int32_t begin, int32_t end, int32_t& first, int32_t& last)
{
  const auto firstRow = [&](int32_t lo, int32_t hi, auto&& reached) {
    while (lo < hi)
    {
      const int32_t mid = lo + (hi - lo) / 2;
      if (reached(mid + 0.5))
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

void HullEdges::extentsOfRows(int32_t begin, int32_t end, std::vector<double>& left, std::vector<double>& right) const
{
  left.assign(end - begin, std::numeric_limits<double>::infinity());
  right.assign(end - begin, -std::numeric_limits<double>::infinity());
  // Edge order and the min/max expressions are extentAt's, so every row gets the same doubles.
  for (const Edge& edge : edges_)
  {
    int32_t first, last;
    crossedRows(edge, begin, end, first, last);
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
      const double x = edge.xLow + ((y + 0.5) - edge.yLow) * edge.slope;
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

// The covered columns of rows [begin, end), into out[y - begin].
void Footprint::coveredColumns(int32_t begin, int32_t end, int width, int margin, RowInterval* out)
{
  edges_.extentsOfRows(begin, end, left_, right_);
  // Clamp before converting so that far-off hull coordinates cannot overflow an int.
  const double lowest = -1.0 - margin;
  const double highest = width + 1.0 + margin;
  for (int32_t i = 0; i < end - begin; ++i)
  {
    if (!(left_[i] <= right_[i]))
    {
      out[i] = {};
      continue;
    }
    const double xLeft = std::clamp(left_[i], lowest, highest);
    const double xRight = std::clamp(right_[i], lowest, highest);
    // Only pixels within the margin of the viewport can reach it through dilation; keeping the
    // others out keeps the row-hull rule from joining far-off pixels across rows.
    out[i].x0 = std::max(ceilToInt(xLeft - 0.5), -margin);
    out[i].x1 = std::min(floorToInt(xRight - 0.5) + 1, width + margin);
  }
}

void Footprint::rasterize(const Polygon& hull, int width, int height, int margin, RowRange window)
{
  clear();
  if (hull.empty() || width <= 0 || height <= 0)
  {
    return;
  }
  edges_.assign(hull);
  const double yMin = edges_.yMin(), yMax = edges_.yMax();
  // Rows whose centre line meets the hull, clamped (as doubles) to the dilated viewport.
  const double lowest = -1.0 - margin;
  const double highest = height + 1.0 + margin;
  const int32_t rawBegin = static_cast<int32_t>(std::ceil(std::clamp(yMin, lowest, highest) - 0.5));
  const int32_t rawEnd = static_cast<int32_t>(std::floor(std::clamp(yMax, lowest, highest) - 0.5)) + 1;
  const int32_t begin = std::max({ rawBegin - margin, window.begin, 0 });
  const int32_t end = std::min({ rawEnd + margin, window.end, static_cast<int32_t>(height) });
  if (begin >= end)
  {
    return;
  }
  first_ = begin;
  if (margin == 0)
  {
    // No dilation: the covered columns are the footprint.
    rows_.resize(end - begin);
    coveredColumns(begin, end, width, 0, rows_.data());
    for (RowInterval& row : rows_)
    {
      row = row.isEmpty() ? RowInterval{} : row;
    }
    trimEmptyRows();
    return;
  }
  const int32_t undilatedBegin = std::max(rawBegin, begin - margin);
  const int32_t undilatedEnd = std::min(rawEnd, end + margin);
  undilated_.resize(std::max(0, undilatedEnd - undilatedBegin));
  coveredColumns(undilatedBegin, std::max(undilatedBegin, undilatedEnd), width, margin, undilated_.data());

  rows_.resize(end - begin);
  for (int32_t y = begin; y < end; ++y)
  {
    RowInterval dilated{ std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::min() };
    const int32_t from = std::max(y - margin, undilatedBegin);
    const int32_t to = std::min(y + margin + 1, undilatedEnd);
    for (int32_t source = from; source < to; ++source)
    {
      const RowInterval& row = undilated_[source - undilatedBegin];
      if (!row.isEmpty())
      {
        dilated.x0 = std::min(dilated.x0, row.x0);
        dilated.x1 = std::max(dilated.x1, row.x1);
      }
    }
    RowInterval& out = rows_[y - begin];
    out.x0 = std::max(dilated.x0 - margin, 0);
    out.x1 = std::min(dilated.x1 + margin, static_cast<int32_t>(width));
    if (out.isEmpty())
    {
      out = {};
    }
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
