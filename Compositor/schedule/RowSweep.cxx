#include "schedule/RowSweep.h"

#include <algorithm>

namespace slic
{
namespace
{
RowInterval clippedRow(const Footprint& footprint, int32_t y, RowInterval window)
{
  const RowInterval row = footprint.row(y);
  return { std::max(row.x0, window.x0), std::min(row.x1, window.x1) };
}
} // namespace

void ReadableRowSweep::appendSpans(
  const std::vector<Footprint>& footprints, int32_t y, RowInterval window, Schedule& schedule)
{
  ends_.clear();
  for (int32_t rank = 0; rank < static_cast<int32_t>(footprints.size()); ++rank)
  {
    const RowInterval row = clippedRow(footprints[rank], y, window);
    if (!row.isEmpty())
    {
      ends_.push_back({ row.x0, rank, true });
      ends_.push_back({ row.x1, rank, false });
    }
  }
  std::sort(ends_.begin(), ends_.end());
  cover_.clear();
  for (size_t next = 0; next < ends_.size();)
  {
    // Every end at this column changes the cover set before the next span begins; a rank's two
    // ends never share a column, so their order within it does not matter.
    const int32_t x = ends_[next].x;
    for (; next < ends_.size() && ends_[next].x == x; ++next)
    {
      const auto place = std::lower_bound(cover_.begin(), cover_.end(), ends_[next].rank);
      if (ends_[next].starts)
      {
        cover_.insert(place, ends_[next].rank);
      }
      else
      {
        cover_.erase(place);
      }
    }
    if (!cover_.empty()) // then some rank's end is still to come, at ends_[next]
    {
      Span& span = schedule.spans.emplace_back();
      span.y = y;
      span.x0 = x;
      span.x1 = ends_[next].x;
      span.coverBegin = static_cast<uint32_t>(schedule.coverRanks.size());
      span.coverCount = static_cast<uint32_t>(cover_.size());
      schedule.coverRanks.insert(schedule.coverRanks.end(), cover_.begin(), cover_.end());
    }
  }
}

// ---- Fast path -------------------------------------------------------------------------------

namespace
{
// Fast path for ReadableRowSweep::End: (column, rank, start) in one word that sorts by column.
constexpr uint64_t StartBit = 1;

uint64_t packEnd(int32_t x, int32_t rank, bool start)
{
  const uint64_t column = static_cast<uint64_t>(static_cast<int64_t>(x) + (int64_t{ 1 } << 31));
  return (column << 32) | (static_cast<uint64_t>(rank) << 1) | (start ? StartBit : 0);
}

uint64_t withColumn(uint64_t end, int32_t x)
{
  return packEnd(x, 0, false) | (end & 0xffffffffu);
}

int32_t endColumn(uint64_t end)
{
  return static_cast<int32_t>(static_cast<int64_t>(end >> 32) - (int64_t{ 1 } << 31));
}

int32_t endRank(uint64_t end)
{
  return static_cast<int32_t>((end & 0xffffffffu) >> 1);
}

constexpr uint32_t FixedCover = 8;

// The ranks of the set bits of one word, lowest first, plus base.
// Fast path for the loop over set bits: with at most FixedCover of them, always FixedCover steps,
// so the loop's exit is predictable; the entries past coverCount are junk, inside coverRoom's room.
void writeCover(uint64_t bits, uint32_t coverCount, int32_t base, int32_t* out)
{
  if (coverCount <= FixedCover)
  {
    for (uint32_t i = 0; i < FixedCover; ++i)
    {
      out[i] = base + __builtin_ctzll(bits | (uint64_t{ 1 } << 63)); // defined once bits run out
      bits &= bits - 1;
    }
    return;
  }
  for (; bits != 0; bits &= bits - 1)
  {
    *out++ = base + __builtin_ctzll(bits);
  }
}

// The same over several words.
void writeCover(const std::vector<uint64_t>& words, uint32_t coverCount, int32_t* out)
{
  uint32_t found = 0;
  for (size_t word = 0; found < coverCount; ++word)
  {
    const uint32_t count = static_cast<uint32_t>(__builtin_popcountll(words[word]));
    writeCover(words[word], std::min(count, FixedCover + 1), static_cast<int32_t>(64 * word), out + found);
    found += count;
  }
}
} // namespace

// Ranks join the sweep in the order their rows begin.
void FastRowSweep::start(const std::vector<Footprint>& footprints)
{
  ends_.clear();
  waiting_.clear();
  activeBits_.assign((footprints.size() + 63) / 64, 0);
  arrivals_.clear();
  for (size_t rank = 0; rank < footprints.size(); ++rank)
  {
    if (!footprints[rank].isEmpty())
    {
      arrivals_.push_back(static_cast<int32_t>(rank));
    }
  }
  std::sort(arrivals_.begin(), arrivals_.end(),
    [&](int32_t a, int32_t b) { return footprints[a].rows().begin < footprints[b].rows().begin; });
  nextArrival_ = 0;
  orderKept_ = false;
}

void FastRowSweep::appendSpans(
  const std::vector<Footprint>& footprints, int32_t y, RowInterval window, Schedule& schedule)
{
  refreshEnds(footprints, y, window);
  if (!orderKept_)
  {
    sortEnds();
  }
  rowCoverCount_ = 0;
  markSharedColumns();
  if (orderKept_ && sharesColumn_ == sweptSharesColumn_)
  {
    repeatSweptRow(y, schedule);
    return;
  }
  sweptSharesColumn_.swap(sharesColumn_);
  sweptSpans_.clear();
  orderKept_ = true;
  if (activeBits_.size() == 1)
  {
    sweep<true>(y, schedule);
  }
  else
  {
    sweep<false>(y, schedule);
  }
  schedule.coverRanks.insert(schedule.coverRanks.end(), rowCovers_.begin(), rowCovers_.begin() + rowCoverCount_);
}

// Fast path for gathering every rank's ends: row y's ends are the previous row's, in their order,
// with row y's columns; then those of the ranks that arrive or come back (a row of a footprint can
// be empty, or outside the window), sorted among themselves at the end. Only ranks whose rows have
// begun are looked at.
void FastRowSweep::refreshEnds(const std::vector<Footprint>& footprints, int32_t y, RowInterval window)
{
  size_t kept = 0;
  for (size_t i = 0; i < ends_.size(); ++i)
  {
    const uint64_t end = ends_[i];
    const int32_t rank = endRank(end);
    const RowInterval row = clippedRow(footprints[rank], y, window);
    if (row.isEmpty())
    {
      orderKept_ = false;
      if (end & StartBit)
      {
        waiting_.push_back(rank);
      }
      continue;
    }
    const int32_t columns[2] = { row.x1, row.x0 }; // by index: starts and stops alternate unpredictably
    const uint64_t moved = withColumn(end, columns[end & StartBit]);
    orderKept_ &= kept == 0 || ends_[kept - 1] < moved; // then sortEnds has nothing to do
    ends_[kept++] = moved;
  }
  ends_.resize(kept);
  for (; nextArrival_ < arrivals_.size() && footprints[arrivals_[nextArrival_]].rows().begin <= y; ++nextArrival_)
  {
    waiting_.push_back(arrivals_[nextArrival_]);
  }
  size_t stillWaiting = 0;
  for (const int32_t rank : waiting_)
  {
    const RowInterval row = clippedRow(footprints[rank], y, window);
    if (!row.isEmpty())
    {
      orderKept_ = false;
      ends_.push_back(packEnd(row.x0, rank, true));
      ends_.push_back(packEnd(row.x1, rank, false));
    }
    else if (y < footprints[rank].rows().end)
    {
      waiting_[stillWaiting++] = rank;
    }
  }
  waiting_.resize(stillWaiting);
  std::sort(ends_.begin() + kept, ends_.end());
}

// Fast path for std::sort of the row's ends: an insertion sort, linear on the nearly sorted ends
// that refreshEnds leaves. Ends are distinct words, so any sort gives the same order; a row whose
// order changed a lot falls back to std::sort rather than go quadratic.
void FastRowSweep::sortEnds()
{
  size_t budget = 4 * ends_.size() + 64;
  for (size_t i = 1; i < ends_.size(); ++i)
  {
    const uint64_t end = ends_[i];
    size_t j = i;
    for (; j > 0 && ends_[j - 1] > end; --j)
    {
      ends_[j] = ends_[j - 1];
    }
    ends_[j] = end;
    if (i - j > budget)
    {
      std::sort(ends_.begin(), ends_.end());
      return;
    }
    budget -= i - j;
  }
}

void FastRowSweep::markSharedColumns()
{
  sharesColumn_.assign(ends_.size(), 0);
  for (size_t i = 1; i < ends_.size(); ++i)
  {
    sharesColumn_[i] = endColumn(ends_[i]) == endColumn(ends_[i - 1]);
  }
}

// Fast path for sweeping a row whose ends keep the last swept row's order and the same runs of
// shared columns: the sweep would meet the same ranks' ends in the same groups, so it would make
// the same spans with the same cover sets, only at this row's columns.
void FastRowSweep::repeatSweptRow(int32_t y, Schedule& schedule)
{
  for (const SweptSpan& swept : sweptSpans_)
  {
    Span& span = schedule.spans.emplace_back();
    span.y = y;
    span.x0 = endColumn(ends_[swept.first]);
    span.x1 = endColumn(ends_[swept.stop]);
    span.coverBegin = swept.coverBegin;
    span.coverCount = swept.coverCount;
  }
}

// ReadableRowSweep's sweep over the sorted ends, with the cover set as bits. Fast path for the
// bit set in memory: with at most 64 ranks it is one word in a register (OneWord).
template <bool OneWord>
void FastRowSweep::sweep(int32_t y, Schedule& schedule)
{
  uint64_t word = 0;
  uint32_t active = 0;
  size_t next = 0;
  while (next < ends_.size())
  {
    const int32_t x = endColumn(ends_[next]);
    const size_t first = next;
    for (; next < ends_.size() && endColumn(ends_[next]) == x; ++next)
    {
      // Each rank starts once and stops once on a row, so a toggle sets or clears its bit.
      const int32_t rank = endRank(ends_[next]);
      const uint64_t bit = uint64_t{ 1 } << (rank % 64);
      if constexpr (OneWord)
      {
        word ^= bit;
      }
      else
      {
        activeBits_[rank / 64] ^= bit;
      }
      active = (ends_[next] & StartBit) ? active + 1 : active - 1;
    }
    if (active > 0)
    {
      int32_t* cover = coverRoom(active);
      if constexpr (OneWord)
      {
        writeCover(word, active, 0, cover);
      }
      else
      {
        writeCover(activeBits_, active, cover);
      }
      sweptSpans_.push_back({ uint32_t(first), uint32_t(next),
        uint32_t(schedule.coverRanks.size() + rowCoverCount_), active });
      appendSpan(y, x, endColumn(ends_[next]), active, schedule);
    }
  }
}

// Room for a cover set of coverCount ranks, and writeCover's junk past them, in rowCovers_, which
// appendSpans adds to the schedule once per row.
int32_t* FastRowSweep::coverRoom(uint32_t coverCount)
{
  const size_t room = rowCoverCount_ + coverCount + FixedCover;
  if (rowCovers_.size() < room)
  {
    rowCovers_.resize(2 * room);
  }
  return rowCovers_.data() + rowCoverCount_;
}

// A span over [x0, x1) of row y whose coverCount ranks coverRoom's room holds.
void FastRowSweep::appendSpan(int32_t y, int32_t x0, int32_t x1, uint32_t coverCount, Schedule& schedule)
{
  Span& span = schedule.spans.emplace_back();
  span.y = y;
  span.x0 = x0;
  span.x1 = x1;
  span.coverBegin = static_cast<uint32_t>(schedule.coverRanks.size() + rowCoverCount_);
  span.coverCount = coverCount;
  rowCoverCount_ += coverCount;
}

} // namespace slic
