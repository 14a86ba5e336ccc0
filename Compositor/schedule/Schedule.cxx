#include "schedule/Schedule.h"

#include "schedule/AssignmentPolicy.h"

#include <algorithm>
#include <limits>

namespace slic
{
namespace
{
// An event sorts by column first; the low bits say which rank starts or stops covering there.
constexpr uint64_t StartBit = 1;

uint64_t packEvent(int32_t x, int32_t rank, bool start)
{
  const uint64_t column = static_cast<uint64_t>(static_cast<int64_t>(x) + (int64_t{ 1 } << 31));
  return (column << 32) | (static_cast<uint64_t>(rank) << 1) | (start ? StartBit : 0);
}

uint64_t withColumn(uint64_t event, int32_t x)
{
  return packEvent(x, 0, false) | (event & 0xffffffffu);
}

int32_t eventColumn(uint64_t event)
{
  return static_cast<int32_t>(static_cast<int64_t>(event >> 32) - (int64_t{ 1 } << 31));
}

int32_t eventRank(uint64_t event)
{
  return static_cast<int32_t>((event & 0xffffffffu) >> 1);
}

RowInterval clippedRow(const Footprint& footprint, int32_t y, RowInterval window)
{
  const RowInterval row = footprint.row(y);
  return { std::max(row.x0, window.x0), std::min(row.x1, window.x1) };
}

// Cover sets up to this size are written in a fixed number of steps.
constexpr uint32_t FixedCover = 8;

// The ranks of the set bits of one word, lowest first, plus base. With at most FixedCover of
// them, always FixedCover steps (junk past coverCount): the loop's exit varied span by span and
// was mispredicted about once a span.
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

bool Schedule::covers(const Span& span, int32_t rank) const
{
  const int32_t* first = cover(span);
  return std::binary_search(first, first + span.coverCount, rank);
}

void ScheduleBuilder::build(const std::vector<Footprint>& footprints, int32_t localRank,
  const AssignmentPolicy& policy, Schedule& schedule)
{
  schedule.clear();
  startSweep(footprints);
  RowRange rows{ std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::min() };
  if (localRank == AllRanks)
  {
    for (const Footprint& footprint : footprints)
    {
      if (!footprint.isEmpty())
      {
        rows.begin = std::min(rows.begin, footprint.rows().begin);
        rows.end = std::max(rows.end, footprint.rows().end);
      }
    }
  }
  else
  {
    rows = footprints[localRank].rows();
  }
  for (int32_t y = rows.begin; y < rows.end; ++y)
  {
    RowInterval window{ std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max() };
    if (localRank != AllRanks)
    {
      window = footprints[localRank].row(y);
      if (window.isEmpty())
      {
        continue;
      }
    }
    buildRow(footprints, y, window, policy, schedule);
  }
}

void ScheduleBuilder::buildRow(const std::vector<Footprint>& footprints, int32_t y, RowInterval window,
  const AssignmentPolicy& policy, Schedule& schedule)
{
  refreshEvents(footprints, y, window);
  sortEvents();
  rowCoverCount_ = 0;
  const size_t firstSpan = schedule.spans.size();
  if (activeBits_.size() == 1)
  {
    sweepRow<true>(y, schedule);
  }
  else
  {
    sweepRow<false>(y, schedule);
  }
  schedule.coverRanks.insert(schedule.coverRanks.end(), rowCovers_.begin(), rowCovers_.begin() + rowCoverCount_);
  policy.assignSpans(schedule, firstSpan);
}

// The spans of row y from its sorted events. With at most 64 ranks the cover set lives in a
// register: toggling a word in memory chained every event to the last through a store and a reload.
template <bool OneWord>
void ScheduleBuilder::sweepRow(int32_t y, Schedule& schedule)
{
  uint64_t word = 0;
  uint32_t active = 0;
  size_t next = 0;
  while (next < events_.size())
  {
    const int32_t x = eventColumn(events_[next]);
    for (; next < events_.size() && eventColumn(events_[next]) == x; ++next)
    {
      // Each rank starts once and stops once on a row, so a toggle sets or clears its bit.
      const int32_t rank = eventRank(events_[next]);
      const uint64_t bit = uint64_t{ 1 } << (rank % 64);
      if constexpr (OneWord)
      {
        word ^= bit;
      }
      else
      {
        activeBits_[rank / 64] ^= bit;
      }
      active = (events_[next] & StartBit) ? active + 1 : active - 1;
    }
    if (active > 0 && next < events_.size())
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
      appendSpan(y, x, eventColumn(events_[next]), active, schedule);
    }
  }
}

// Every row starts from the previous row's events, and ranks join in the order their rows begin.
void ScheduleBuilder::startSweep(const std::vector<Footprint>& footprints)
{
  events_.clear();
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
}

// Row y's events: the previous row's, in their order, with row y's columns; then those of the
// ranks that arrive or come back (a row of a footprint can be empty, or outside the window),
// sorted among themselves at the end. Only ranks whose rows have begun are looked at.
void ScheduleBuilder::refreshEvents(const std::vector<Footprint>& footprints, int32_t y, RowInterval window)
{
  size_t kept = 0;
  for (size_t i = 0; i < events_.size(); ++i)
  {
    const uint64_t event = events_[i];
    const int32_t rank = eventRank(event);
    const RowInterval row = clippedRow(footprints[rank], y, window);
    if (row.isEmpty())
    {
      if (event & StartBit)
      {
        waiting_.push_back(rank);
      }
      continue;
    }
    // Starts and stops alternate unpredictably: pick the column by index, not by a branch.
    const int32_t columns[2] = { row.x1, row.x0 };
    events_[kept++] = withColumn(event, columns[event & StartBit]);
  }
  events_.resize(kept);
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
      events_.push_back(packEvent(row.x0, rank, true));
      events_.push_back(packEvent(row.x1, rank, false));
    }
    else if (y < footprints[rank].rows().end)
    {
      waiting_[stillWaiting++] = rank;
    }
  }
  waiting_.resize(stillWaiting);
  std::sort(events_.begin() + kept, events_.end());
}

// Insertion sort, linear on the nearly sorted events that refreshEvents leaves. Events are
// distinct (a rank's two events differ in column), so any sort gives the same order; a row whose
// order changed a lot falls back to std::sort rather than go quadratic.
void ScheduleBuilder::sortEvents()
{
  size_t budget = 4 * events_.size() + 64;
  for (size_t i = 1; i < events_.size(); ++i)
  {
    const uint64_t event = events_[i];
    size_t j = i;
    for (; j > 0 && events_[j - 1] > event; --j)
    {
      events_[j] = events_[j - 1];
    }
    events_[j] = event;
    if (i - j > budget)
    {
      std::sort(events_.begin(), events_.end());
      return;
    }
    budget -= i - j;
  }
}

// Room for a cover set of coverCount ranks, and writeCover's junk past them, in rowCovers_, which buildRow
// appends to the schedule once per row.
int32_t* ScheduleBuilder::coverRoom(uint32_t coverCount)
{
  const size_t room = rowCoverCount_ + coverCount + FixedCover;
  if (rowCovers_.size() < room)
  {
    rowCovers_.resize(2 * room);
  }
  return rowCovers_.data() + rowCoverCount_;
}

// A span over [x0, x1) of row y whose coverCount ranks coverRoom's room holds; its compositor
// comes after, for the whole row.
void ScheduleBuilder::appendSpan(int32_t y, int32_t x0, int32_t x1, uint32_t coverCount, Schedule& schedule)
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
