#include "schedule/AssignmentPolicy.h"

namespace slic
{

int32_t PaperAssignment::assign(const Span& span, const int32_t* cover) const
{
  const uint64_t key = static_cast<uint64_t>(span.x0) + static_cast<uint64_t>(span.y);
  return cover[(key * Prime) % span.coverCount];
}

} // namespace slic
