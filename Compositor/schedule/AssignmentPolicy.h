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
};

// The paper's rule, restricted to the cover set: cover[((x0 + y) * P) mod k]. The compositor is
// always one of the ranks that rendered the span, so one of its k pieces never travels.
class PaperAssignment final : public AssignmentPolicy
{
public:
  static constexpr uint64_t Prime = 1000003;
  int32_t assign(const Span& span, const int32_t* cover) const override;
};

} // namespace slic
