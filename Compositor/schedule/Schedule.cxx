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

int32_t eventColumn(uint64_t event)
{
  return static_cast<int32_t>(static_cast<int64_t>(event >> 32) - (int64_t{ 1 } << 31));
}

int32_t eventRank(uint64_t event)
{
  return static_cast<int32_t>((event & 0xffffffffu) >> 1);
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
  events_.clear();
  for (size_t rank = 0; rank < footprints.size(); ++rank)
  {
    const RowInterval row = footprints[rank].row(y);
    const int32_t x0 = std::max(row.x0, window.x0);
    const int32_t x1 = std::min(row.x1, window.x1);
    if (x0 < x1)
    {
      events_.push_back(packEvent(x0, static_cast<int32_t>(rank), true));
      events_.push_back(packEvent(x1, static_cast<int32_t>(rank), false));
    }
  }
  std::sort(events_.begin(), events_.end());
  active_.clear();
  size_t next = 0;
  while (next < events_.size())
  {
    const int32_t x = eventColumn(events_[next]);
    for (; next < events_.size() && eventColumn(events_[next]) == x; ++next)
    {
      const int32_t rank = eventRank(events_[next]);
      auto place = std::lower_bound(active_.begin(), active_.end(), rank);
      if (events_[next] & StartBit)
      {
        active_.insert(place, rank);
      }
      else
      {
        active_.erase(place);
      }
    }
    if (active_.empty() || next == events_.size())
    {
      continue;
    }
    Span span;
    span.y = y;
    span.x0 = x;
    span.x1 = eventColumn(events_[next]);
    span.coverBegin = static_cast<uint32_t>(schedule.coverRanks.size());
    span.coverCount = static_cast<uint32_t>(active_.size());
    schedule.coverRanks.insert(schedule.coverRanks.end(), active_.begin(), active_.end());
    span.compositor = span.coverCount == 1 ? active_[0] : policy.assign(span, active_.data());
    schedule.spans.push_back(span);
  }
}

} // namespace slic
