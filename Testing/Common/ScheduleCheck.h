#pragma once
// One scheduling problem against a brute-force per-pixel coverage count. The brute force casts a
// ray through every pixel centre into every box, sharing no code with projection, hulls or scan
// conversion; pixels whose ray grazes a box within a tolerance may go either way. A margin's
// dilation is checked against its definition on the hulls, pixel by pixel, sharing no code with
// scan conversion. Used by the unit tests and the schedule fuzzer.
#include "RandomCases.h"
#include "schedule/Schedule.h"

#include <cstdint>
#include <string>
#include <vector>

namespace slic::testing
{

struct ScheduleTally
{
  int64_t definite = 0;
  int64_t ambiguous = 0;
  int64_t coveredPixels = 0;
  int64_t overlapSpans = 0;
  int64_t cases = 0;
};

// Checks the footprints against the brute force, each span's cover set against the footprints,
// the readable sweep's schedule against the fast one's, and every rank's own schedule against
// the host's. Returns what is wrong, or "" when all agree.
std::string checkScheduleCase(const RandomCase& c, int index, ScheduleTally& tally);

// "" when the two schedules are the same, span for span and cover set for cover set; else where
// they first differ.
std::string sameSchedule(const Schedule& expected, const Schedule& actual);

// Whether the host blends its own piece of an overlap span behind another compositor's result,
// worked out from the rule's statement (Documentation/Design.md, "Host-aware assignment") rather
// than the plan's code: the host-aware rule, a compositor other than the host, the host among the
// covers, and no cover behind it in orderPosition (any cover where the merge ignores order).
bool hostFinishesSpan(const Schedule& schedule, const Span& span, int host, bool hostAware, bool orderFree,
  const std::vector<int>& orderPosition);

} // namespace slic::testing
