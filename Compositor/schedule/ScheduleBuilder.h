#pragma once
// SLIC's schedule from every rank's footprint: the paper's scan conversion, row by row.
#include "geometry/Footprint.h"
#include "schedule/RowSweep.h"
#include "schedule/Schedule.h"

#include <vector>

namespace slic
{

class AssignmentPolicy;


class ScheduleBuilder
{
public:
  // Which sweep cuts each row into spans: both give the same schedule (RowSweep.h).
  enum class Sweep
  {
    Readable,
    Fast
  };
  explicit ScheduleBuilder(Sweep sweep = Sweep::Fast) : sweep_(sweep) {}

  // The spans covered by localRank's footprint, or every covered span when localRank is
  // AllRanks (the host needs them all to know what it receives). footprints[q] must hold at
  // least the rows of localRank's footprint.
  static constexpr int32_t AllRanks = -1;
  void build(const std::vector<Footprint>& footprints, int32_t localRank, const AssignmentPolicy& policy,
    Schedule& schedule);

private:
  Sweep sweep_;
  ReadableRowSweep readable_;
  FastRowSweep fast_;
};

} // namespace slic
