#include "schedule/ScheduleBuilder.h"

#include "schedule/AssignmentPolicy.h"

#include <algorithm>
#include <limits>

namespace slic
{
namespace
{
// The rows a schedule spans: localRank's own, or every footprint's for the host.
RowRange scheduledRows(const std::vector<Footprint>& footprints, int32_t localRank)
{
  if (localRank != ScheduleBuilder::AllRanks)
  {
    return footprints[localRank].rows();
  }
  RowRange rows{ std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::min() };
  for (const Footprint& footprint : footprints)
  {
    if (!footprint.isEmpty())
    {
      rows.begin = std::min(rows.begin, footprint.rows().begin);
      rows.end = std::max(rows.end, footprint.rows().end);
    }
  }
  return rows;
}
} // namespace

// The paper's scan conversion: each row is cut into spans where the footprints' intervals begin
// and end (RowSweep.h), and each overlap span gets its compositor from the policy. A rank other
// than the host needs only the spans it covers, so its rows are its own and each is clipped to
// its own interval.
void ScheduleBuilder::build(const std::vector<Footprint>& footprints, int32_t localRank,
  const AssignmentPolicy& policy, Schedule& schedule)
{
  schedule.clear();
  if (sweep_ == Sweep::Fast)
  {
    fast_.start(footprints);
  }
  const RowRange rows = scheduledRows(footprints, localRank);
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
    const size_t firstSpan = schedule.spans.size();
    if (sweep_ == Sweep::Readable)
    {
      readable_.appendSpans(footprints, y, window, schedule);
    }
    else
    {
      fast_.appendSpans(footprints, y, window, schedule);
    }
    policy.assignSpans(schedule, firstSpan);
  }
}

} // namespace slic
