#pragma once
// Which rank of an overlap span's cover set composites it.
#include "schedule/Schedule.h"

namespace slic
{

enum class AssignmentRule
{
  // The paper's rule, restricted to the cover set: cover[((x0 + y) * P) mod k]. The compositor is
  // always one of the ranks that rendered the span, so one of its k pieces never travels.
  Paper,
  // Host-aware: the host composites an overlap span it covers exactly when that lowers the total
  // bytes without raising its own ingress. With the host among k covers, blending there costs
  // k - 1 pieces into the host; elsewhere, k - 1 pieces plus one result, of which one result
  // enters the host. So the host takes every k = 2 span it covers (one piece in either way, one
  // span less in total), and no span of k >= 3, which goes to the paper's rule over the other
  // covers (where the host lies behind them, the plan then keeps its piece home: SLICPlan.h).
  // Spans the host does not cover follow the paper's rule.
  HostAware,
};

// A rule and the host it is aware of: a value, so that the schedule calls it without a vtable.
// assign() is a pure function of its arguments: every rank evaluates it and all must agree.
class AssignmentPolicy
{
public:
  static constexpr uint64_t Prime = 1000003;
  static AssignmentPolicy paper() { return AssignmentPolicy(AssignmentRule::Paper, 0); }
  static AssignmentPolicy hostAware(int32_t host) { return AssignmentPolicy(AssignmentRule::HostAware, host); }
  AssignmentPolicy(AssignmentRule rule, int32_t host) : rule_(rule), host_(host) {}

  // The compositor of an overlap span; cover holds span.coverCount >= 2 ranks, sorted.
  int32_t assign(const Span& span, const int32_t* cover) const;
  // Sets the compositor of schedule.spans[first..]: the owner when k = 1, assign() otherwise.
  void assignSpans(Schedule& schedule, size_t first) const;

private:
  int32_t hostAwareChoice(const Span& span, const int32_t* cover) const;

  AssignmentRule rule_;
  int32_t host_;
};

} // namespace slic
