#pragma once
// Spans and their cover sets: SLIC's schedule, a pure function of every rank's footprint.
#include "geometry/Footprint.h"

#include <cstdint>
#include <vector>

namespace slic
{

class AssignmentPolicy;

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
  bool covers(const Span& span, int32_t rank) const;
  void clear()
  {
    spans.clear();
    coverRanks.clear();
  }
};

class ScheduleBuilder
{
public:
  // The spans covered by localRank's footprint, or every covered span when localRank is
  // AllRanks (the host needs them all to know what it receives). footprints[q] must hold at
  // least the rows of localRank's footprint.
  static constexpr int32_t AllRanks = -1;
  void build(const std::vector<Footprint>& footprints, int32_t localRank, const AssignmentPolicy& policy,
    Schedule& schedule);

private:
  void buildRow(const std::vector<Footprint>& footprints, int32_t y, RowInterval window,
    const AssignmentPolicy& policy, Schedule& schedule);
  void startSweep(const std::vector<Footprint>& footprints);
  void refreshEvents(const std::vector<Footprint>& footprints, int32_t y, RowInterval window);
  void sortEvents();
  template <bool OneWord>
  void sweepRow(int32_t y, Schedule& schedule);
  int32_t* coverRoom(uint32_t coverCount);
  void appendSpan(int32_t y, int32_t x0, int32_t x1, uint32_t coverCount, Schedule& schedule);

  // Scratch, reused. events_ carries one row's sorted events to the next: neighbouring rows
  // cross nearly the same edges at nearly the same columns, so the order barely changes.
  std::vector<uint64_t> events_;
  std::vector<int32_t> arrivals_;    // ranks with a footprint, by first row
  size_t nextArrival_ = 0;           // arrivals_[nextArrival_..] have not begun yet
  std::vector<int32_t> waiting_;     // ranks whose rows have begun that have no events on this row
  std::vector<uint64_t> activeBits_; // the sweep's cover set, one bit per rank: sorted for free
  std::vector<int32_t> rowCovers_;   // this row's cover sets, with room to spare
  size_t rowCoverCount_ = 0;
};

} // namespace slic
