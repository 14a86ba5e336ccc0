#pragma once
// Spans and their cover sets: SLIC's schedule, a pure function of every rank's footprint.
#include "geometry/Footprint.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace slic
{

struct Span
{
  int32_t y = 0;
  int32_t x0 = 0;
  int32_t x1 = 0; // exclusive
  uint32_t coverBegin = 0; // into Schedule::coverRanks
  uint32_t coverCount = 0; // k: 1 = no overlap, >= 2 = overlap
  int32_t compositor = -1; // the rank that blends an overlap span; the owner when k = 1
  int32_t length() const { return x1 - x0; }
};

struct Schedule
{
  std::vector<Span> spans;        // sorted by (y, x0)
  std::vector<int32_t> coverRanks; // each span's cover set, sorted by rank

  const int32_t* cover(const Span& span) const { return coverRanks.data() + span.coverBegin; }
  bool covers(const Span& span, int32_t rank) const
  {
    return std::binary_search(cover(span), cover(span) + span.coverCount, rank);
  }
  void clear()
  {
    spans.clear();
    coverRanks.clear();
  }
};

} // namespace slic
