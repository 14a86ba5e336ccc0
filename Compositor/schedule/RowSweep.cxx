#include "schedule/RowSweep.h"

#include <algorithm>
#include <cstring>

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

// Rows of fewer spans are swept whole rather than by stretches: on a non-host rank's few spans a
// row, finding the stretches cost more than they saved (Benchmarks.md, "Schedule computation").
constexpr size_t FewSpans = 16;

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
  sameEnds_ = false;
}

void FastRowSweep::appendSpans(
  const std::vector<Footprint>& footprints, int32_t y, RowInterval window, Schedule& schedule)
{
  const bool inOrder = refreshEnds(footprints, y, window);
  changed_.clear();
  if (!inOrder && !sortEnds())
  {
    sameEnds_ = false; // reordered past the insertion sort's budget: sweep it all
  }
  const bool manySpans = lastSpans_.size() >= FewSpans;
  const bool regrouped = markSharedColumns(manySpans);
  rowCoverCount_ = 0;
  if (!sameEnds_)
  {
    sweepWholeRow(y, schedule);
  }
  else if (changed_.empty() && !regrouped)
  {
    repeatSpans(y, schedule);
  }
  else if (!manySpans)
  {
    sweepWholeRow(y, schedule);
  }
  else
  {
    mergeChangedStretches();
    sweepChangedStretches(y, schedule);
  }
}

// Fast path for gathering every rank's ends: row y's ends are the previous row's, in their order,
// with row y's columns; then those of the ranks that arrive or come back (a row of a footprint can
// be empty, or outside the window), sorted among themselves at the end. Only ranks whose rows have
// begun are looked at. Returns whether the ends came out still in order.
bool FastRowSweep::refreshEnds(const std::vector<Footprint>& footprints, int32_t y, RowInterval window)
{
  size_t kept = 0;
  bool inOrder = true;
  for (size_t i = 0; i < ends_.size(); ++i)
  {
    const uint64_t end = ends_[i];
    const int32_t rank = endRank(end);
    const RowInterval row = clippedRow(footprints[rank], y, window);
    if (row.isEmpty())
    {
      sameEnds_ = false;
      if (end & StartBit)
      {
        waiting_.push_back(rank);
      }
      continue;
    }
    const int32_t columns[2] = { row.x1, row.x0 }; // by index: starts and stops alternate unpredictably
    const uint64_t moved = withColumn(end, columns[end & StartBit]);
    inOrder &= kept == 0 || ends_[kept - 1] < moved; // then sortEnds has nothing to do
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
      inOrder = sameEnds_ = false;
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
  return inOrder;
}

// Fast path for std::sort of the row's ends: an insertion sort, linear on the nearly sorted ends
// that refreshEnds leaves. Ends are distinct words, so any sort gives the same order; a row whose
// order changed a lot falls back to std::sort rather than go quadratic (and returns false). Each
// end it moves adds the stretch of positions it moved across to changed_.
bool FastRowSweep::sortEnds()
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
    if (j == i)
    {
      continue;
    }
    changed_.push_back({ j, i });
    if (i - j > budget)
    {
      std::sort(ends_.begin(), ends_.end());
      return false;
    }
    budget -= i - j;
  }
  return true;
}

// Marks which ends share the previous end's column; returns whether that differs anywhere from
// the last row (with the same ends), and if asked, adds each position where it does to changed_.
bool FastRowSweep::markSharedColumns(bool findStretches)
{
  const size_t count = ends_.size();
  sharesColumn_.resize(count);
  for (size_t i = 1; i < count; ++i)
  {
    sharesColumn_[i] = endColumn(ends_[i]) == endColumn(ends_[i - 1]);
  }
  if (count > 0)
  {
    sharesColumn_[0] = 0;
  }
  const bool regrouped =
    sameEnds_ && count > 0 && std::memcmp(sharesColumn_.data(), lastSharesColumn_.data(), count) != 0;
  if (regrouped && findStretches)
  {
    // Fast path for appending a stretch where the flags differ: every position is written, and
    // only those that differ are kept, so the loop has no branch to mispredict.
    size_t found = changed_.size();
    changed_.resize(found + count);
    for (size_t i = 1; i < count; ++i)
    {
      changed_[found] = { i, i };
      found += sharesColumn_[i] != lastSharesColumn_[i];
    }
    changed_.resize(found);
  }
  sharesColumn_.swap(lastSharesColumn_);
  return regrouped;
}

// Orders changed_ by position and joins the stretches that overlap.
void FastRowSweep::mergeChangedStretches()
{
  std::sort(changed_.begin(), changed_.end(), [](const Stretch& a, const Stretch& b) { return a.first < b.first; });
  size_t merged = 0;
  for (size_t i = 1; i < changed_.size(); ++i)
  {
    if (changed_[i].first <= changed_[merged].last)
    {
      changed_[merged].last = std::max(changed_[merged].last, changed_[i].last);
    }
    else
    {
      changed_[++merged] = changed_[i];
    }
  }
  changed_.resize(merged + 1);
}

// Fast path for sweeping a row whose ends keep the last row's order and the same runs of shared
// columns: the sweep would meet the same ranks' ends in the same groups, so it would make the
// same spans with the same cover sets, only at this row's columns.
void FastRowSweep::repeatSpans(int32_t y, Schedule& schedule)
{
  for (const RowSpan& last : lastSpans_)
  {
    appendRepeated(y, last, schedule);
  }
}

// The same for the last row's spans from `next` on that stop before position `end`, into
// rowSpans_ as well; advances next past them.
void FastRowSweep::repeatSpansBefore(
  int32_t y, const RowSpan*& next, const RowSpan* spansEnd, size_t end, Schedule& schedule)
{
  for (; next != spansEnd && next->stop < end; ++next)
  {
    appendRepeated(y, *next, schedule);
    rowSpans_.push_back(*next);
  }
}

void FastRowSweep::appendRepeated(int32_t y, const RowSpan& last, Schedule& schedule)
{
  Span& span = schedule.spans.emplace_back();
  span.y = y;
  span.x0 = endColumn(ends_[last.first]);
  span.x1 = endColumn(ends_[last.stop]);
  span.coverBegin = last.coverBegin;
  span.coverCount = last.coverCount;
}

void FastRowSweep::sweepWholeRow(int32_t y, Schedule& schedule)
{
  rowSpans_.clear();
  sweepEnds(y, 0, ends_.size(), 0, schedule);
  finishRow(schedule);
  sameEnds_ = true;
}

// This row's spans become the last row's, and its cover sets join the schedule.
void FastRowSweep::finishRow(Schedule& schedule)
{
  lastSpans_.swap(rowSpans_);
  schedule.coverRanks.insert(schedule.coverRanks.end(), rowCovers_.begin(), rowCovers_.begin() + rowCoverCount_);
}

// Fast path for sweeping a row whose ends are the last row's, changed only in the stretches of
// changed_: the last row's spans that end before a stretch or begin after it meet the same ends in
// the same groups, so they are repeated, and the sweep runs only across the stretches. It starts
// from the cover set of the last span repeated before it: the ends before that span's stop are the
// last row's, reordered at most among themselves, so the cover set there is the last row's too.
void FastRowSweep::sweepChangedStretches(int32_t y, Schedule& schedule)
{
  const RowSpan* const spans = lastSpans_.data();
  const RowSpan* const spansEnd = spans + lastSpans_.size();
  const RowSpan* next = spans; // the last row's spans before it are done
  rowSpans_.clear();
  for (size_t stretch = 0; stretch < changed_.size();)
  {
    repeatSpansBefore(y, next, spansEnd, changed_[stretch].first, schedule);
    const RowSpan* const before = next;
    do // through every stretch that no repeated span separates from this one
    {
      for (const size_t changedLast = changed_[stretch].last; next != spansEnd && next->first <= changedLast;)
      {
        ++next;
      }
      ++stretch;
    } while (stretch < changed_.size() && next != spansEnd && next->stop >= changed_[stretch].first);
    if (next == spansEnd)
    {
      stretch = changed_.size(); // the sweep runs to the row's last end
    }
    const uint32_t active = startFrom(before == spans ? nullptr : before - 1, schedule);
    const size_t from = before == spans ? 0 : before[-1].stop;
    const size_t to = next == spansEnd ? ends_.size() : next->first;
    sweepEnds(y, from, to, active, schedule);
  }
  std::fill(activeBits_.begin(), activeBits_.end(), 0);
  repeatSpansBefore(y, next, spansEnd, ends_.size(), schedule);
  finishRow(schedule);
}

// The cover set at the stop of the last row's span `before` (none: empty) into activeBits_;
// returns its size.
uint32_t FastRowSweep::startFrom(const RowSpan* before, const Schedule& schedule)
{
  std::fill(activeBits_.begin(), activeBits_.end(), 0);
  const uint32_t active = before ? before->coverCount : 0;
  const int32_t* cover = before ? schedule.coverRanks.data() + before->coverBegin : nullptr;
  for (uint32_t i = 0; i < active; ++i)
  {
    activeBits_[cover[i] / 64] |= uint64_t{ 1 } << (cover[i] % 64);
  }
  return active;
}

void FastRowSweep::sweepEnds(int32_t y, size_t from, size_t to, uint32_t active, Schedule& schedule)
{
  if (activeBits_.size() == 1)
  {
    sweep<true>(y, from, to, active, schedule);
  }
  else
  {
    sweep<false>(y, from, to, active, schedule);
  }
}

// ReadableRowSweep's sweep over the sorted ends [from, to), with the cover set as bits, starting
// from the `active` ranks of activeBits_; the spans go to rowSpans_ too. Fast path for the bit set in
// memory: with at most 64 ranks it is one word in a register (OneWord).
template <bool OneWord>
void FastRowSweep::sweep(int32_t y, size_t from, size_t to, uint32_t active, Schedule& schedule)
{
  uint64_t word = OneWord ? activeBits_[0] : 0;
  size_t next = from;
  while (next < to)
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
      rowSpans_.push_back({ uint32_t(first), uint32_t(next),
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
