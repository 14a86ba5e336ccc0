#pragma once
// Which rank of an overlap span's cover set composites it.
#include "schedule/Schedule.h"

namespace slic
{

class AssignmentPolicy
{
public:
  virtual ~AssignmentPolicy() = default;
  // cover holds span.coverCount >= 2 ranks, sorted. Must be a pure function of its arguments:
  // every rank evaluates it and all must agree.
  virtual int32_t assign(const Span& span, const int32_t* cover) const = 0;
  // Sets the compositor of schedule.spans[first..]: the owner when k = 1, assign() otherwise.
  // The schedule builder calls it once a row instead of assign() once a span; an override
  // must give the same compositors, only faster.
  virtual void assignSpans(Schedule& schedule, size_t first) const;
};

// The paper's rule, restricted to the cover set: cover[((x0 + y) * P) mod k]. The compositor is
// always one of the ranks that rendered the span, so one of its k pieces never travels.
class PaperAssignment final : public AssignmentPolicy
{
public:
  static constexpr uint64_t Prime = 1000003;
  int32_t assign(const Span& span, const int32_t* cover) const override;
  void assignSpans(Schedule& schedule, size_t first) const override;
};

// Host-aware: the host composites an overlap span it covers exactly when that lowers the total
// bytes without raising its own ingress. With the host among k covers, blending there costs k - 1
// pieces into the host; elsewhere, k - 1 pieces plus one result, of which one result enters the
// host. So the host takes every k = 2 span it covers (one piece in either way, one span less in
// total), and no span of k >= 3, which goes to the paper's rule over the other covers. Spans the
// host does not cover follow the paper's rule.
class HostAwareAssignment final : public AssignmentPolicy
{
public:
  explicit HostAwareAssignment(int32_t host) : host_(host) {}
  int32_t assign(const Span& span, const int32_t* cover) const override;
  void assignSpans(Schedule& schedule, size_t first) const override;

private:
  int32_t host_;
};

} // namespace slic
