#include "schedule/AssignmentPolicy.h"

#include <algorithm>

namespace slic
{

namespace
{
// Most spans have k <= 8 covers, and a 64-bit division per span took about a tenth of the host's
// schedule. While key * Prime does not wrap, (key * Prime) mod k depends only on key mod k, hence
// on key mod 840 = lcm(2..8): a division by a constant, which compiles to a multiplication.
constexpr uint64_t SmallChoices = 8;
constexpr uint64_t SmallPeriod = 840;
constexpr uint64_t NoWrapKey = ~uint64_t{ 0 } / PaperAssignment::Prime;

struct SmallIndexTable
{
  uint8_t index[SmallPeriod][SmallChoices + 1] = {};
  constexpr SmallIndexTable()
  {
    for (uint64_t residue = 0; residue < SmallPeriod; ++residue)
    {
      for (uint64_t choices = 1; choices <= SmallChoices; ++choices)
      {
        index[residue][choices] = static_cast<uint8_t>((residue * PaperAssignment::Prime) % choices);
      }
    }
  }
};
constexpr SmallIndexTable SmallIndex;

uint64_t paperIndex(const Span& span, uint64_t choices)
{
  const uint64_t key = static_cast<uint64_t>(span.x0) + static_cast<uint64_t>(span.y);
  if (choices <= SmallChoices && key <= NoWrapKey)
  {
    return SmallIndex.index[key % SmallPeriod][choices];
  }
  return (key * PaperAssignment::Prime) % choices;
}

// The loop behind assignSpans. For a final Policy, assign() is called directly (and inlined)
// rather than through the vtable.
template <class Policy>
void assignEach(const Policy& policy, Schedule& schedule, size_t first)
{
  for (size_t i = first; i < schedule.spans.size(); ++i)
  {
    Span& span = schedule.spans[i];
    const int32_t* cover = schedule.cover(span);
    span.compositor = span.coverCount == 1 ? cover[0] : policy.assign(span, cover);
  }
}
} // namespace

void AssignmentPolicy::assignSpans(Schedule& schedule, size_t first) const
{
  assignEach(*this, schedule, first);
}

int32_t PaperAssignment::assign(const Span& span, const int32_t* cover) const
{
  return cover[paperIndex(span, span.coverCount)];
}

void PaperAssignment::assignSpans(Schedule& schedule, size_t first) const
{
  assignEach(*this, schedule, first);
}

void HostAwareAssignment::assignSpans(Schedule& schedule, size_t first) const
{
  assignEach(*this, schedule, first);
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
