#include "schedule/AssignmentPolicy.h"

#include <algorithm>

namespace slic
{

namespace
{
uint64_t paperIndex(const Span& span, uint64_t choices)
{
  const uint64_t key = static_cast<uint64_t>(span.x0) + static_cast<uint64_t>(span.y);
  return (key * PaperAssignment::Prime) % choices;
}
} // namespace

int32_t PaperAssignment::assign(const Span& span, const int32_t* cover) const
{
  return cover[paperIndex(span, span.coverCount)];
}

int32_t HostAwareAssignment::assign(const Span& span, const int32_t* cover) const
{
  const int32_t* end = cover + span.coverCount;
  const int32_t* host = std::find(cover, end, host_);
  if (host == end)
  {
    return cover[paperIndex(span, span.coverCount)];
  }
  if (span.coverCount == 2)
  {
    return host_;
  }
  // The paper's rule over the covers other than the host, skipping its place in the list.
  const uint64_t index = paperIndex(span, span.coverCount - 1);
  return cover[index + (index >= uint64_t(host - cover) ? 1 : 0)];
}

} // namespace slic
