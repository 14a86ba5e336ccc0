#pragma once
// One row of the schedule: the spans that the footprints' intervals cut the row into.
//
// On row y each footprint is one interval [x0, x1). Cut the row at every interval's ends: between
// two consecutive ends the set of ranks covering the row does not change, so each piece that
// some rank covers is one span, its cover set those ranks (sorted), its class their count k.
//
// ReadableRowSweep is that algorithm as written. FastRowSweep is the fast path that replaces it
// in the schedule, giving the same spans and cover sets bit for bit (TestSchedule, FuzzSchedule).
#include "geometry/Footprint.h"
#include "schedule/Schedule.h"

#include <cstdint>
#include <vector>

namespace slic
{

class ReadableRowSweep
{
public:
  // Appends row y's spans, and their cover sets, within window; leaves their compositors unset.
  void appendSpans(const std::vector<Footprint>& footprints, int32_t y, RowInterval window, Schedule& schedule);

private:
  struct End
  {
    int32_t x;
    int32_t rank;
    bool starts;
    bool operator<(const End& other) const { return x < other.x; }
  };
  std::vector<End> ends_;     // scratch, reused
  std::vector<int32_t> cover_; // the ranks covering the row at the sweep's column, sorted
};

// Fast path for ReadableRowSweep, with six changes, each labelled where it is made:
// - a row starts from the previous row's ends in their order, which an insertion sort repairs in
//   near-linear time (neighbouring rows cross nearly the same edges at nearly the same columns),
//   instead of gathering and sorting every rank's ends, and not sorted at all when still in order;
// - a row whose ends come in the last row's order, sharing columns where it shared them, has that
//   row's cover sets span for span, so it repeats them without a sweep;
// - a row whose ends are the last row's, reordered or regrouped only in a few stretches, repeats
//   the last row's spans between those stretches and sweeps only across them;
// - an end is one 64-bit word (column, rank, start), so sorting compares integers;
// - the cover set is a bitmask, sorted for free, instead of a sorted vector;
// - a cover set of up to 8 ranks is written in a fixed number of steps.
// Spans of repeated rows point at the cover sets already in Schedule::coverRanks.
// The measurements behind each are in Benchmarks.md, "Schedule computation".
class FastRowSweep
{
public:
  void start(const std::vector<Footprint>& footprints);
  // As ReadableRowSweep::appendSpans; rows must come in increasing order after start().
  void appendSpans(const std::vector<Footprint>& footprints, int32_t y, RowInterval window, Schedule& schedule);

private:
  // A span of the last row, by the ends that bound it: ends_[first] begins it, ends_[stop] ends
  // it; its cover set is in Schedule::coverRanks.
  struct RowSpan
  {
    uint32_t first, stop, coverBegin, coverCount;
  };
  // Positions [first, last] of ends_ where this row's ends differ from the last row's, in rank or
  // in grouping by column.
  struct Stretch
  {
    size_t first, last;
  };

  bool refreshEnds(const std::vector<Footprint>& footprints, int32_t y, RowInterval window);
  bool sortEnds();
  bool markSharedColumns(bool findStretches);
  void mergeChangedStretches();
  void repeatSpans(int32_t y, Schedule& schedule);
  void repeatSpansBefore(int32_t y, const RowSpan*& next, const RowSpan* spansEnd, size_t end, Schedule& schedule);
  void appendRepeated(int32_t y, const RowSpan& last, Schedule& schedule);
  void sweepWholeRow(int32_t y, Schedule& schedule);
  void sweepChangedStretches(int32_t y, Schedule& schedule);
  uint32_t startFrom(const RowSpan* before, const Schedule& schedule);
  void finishRow(Schedule& schedule);
  void sweepEnds(int32_t y, size_t from, size_t to, uint32_t active, Schedule& schedule);
  template <bool OneWord>
  void sweep(int32_t y, size_t from, size_t to, uint32_t active, Schedule& schedule);
  int32_t* coverRoom(uint32_t coverCount);
  void appendSpan(int32_t y, int32_t x0, int32_t x1, uint32_t coverCount, Schedule& schedule);

  std::vector<uint64_t> ends_;       // packed; carried from row to row
  bool sameEnds_ = false;            // ends_ holds exactly the last row's ends (order aside)
  std::vector<uint8_t> sharesColumn_;     // sharesColumn_[i]: ends_[i] has ends_[i - 1]'s column
  std::vector<uint8_t> lastSharesColumn_; // the same for the last row
  std::vector<RowSpan> lastSpans_;   // the last row's spans
  std::vector<RowSpan> rowSpans_;    // this row's, while it is swept
  std::vector<Stretch> changed_;     // where this row's ends differ from the last row's, in order
  std::vector<int32_t> arrivals_;    // ranks with a footprint, by first row
  size_t nextArrival_ = 0;           // arrivals_[nextArrival_..] have not begun yet
  std::vector<int32_t> waiting_;     // ranks whose rows have begun that have no ends on this row
  std::vector<uint64_t> activeBits_; // the cover set, one bit per rank, past 64 ranks
  std::vector<int32_t> rowCovers_;   // this row's cover sets, with room to spare
  size_t rowCoverCount_ = 0;
};

} // namespace slic
