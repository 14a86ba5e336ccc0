#include "schedule/AssignmentPolicy.h"

#include <algorithm>

namespace slic
{

namespace
{
// Fast path for (key * Prime) % k with k <= 8, the cover counts of nearly every span
// (Benchmarks.md, "Schedule computation"): while key * Prime does not wrap, the result depends
// only on key mod 840 = lcm(2..8), so a table indexed by that residue replaces the division.
constexpr uint64_t SmallChoices = 8;
constexpr uint64_t SmallPeriod = 840;
constexpr uint64_t NoWrapKey = ~uint64_t{ 0 } / AssignmentPolicy::Prime;

struct SmallIndexTable
{
  uint8_t index[SmallPeriod][SmallChoices + 1] = {};
  constexpr SmallIndexTable()
  {
    for (uint64_t residue = 0; residue < SmallPeriod; ++residue)
    {
      for (uint64_t choices = 1; choices <= SmallChoices; ++choices)
      {
        index[residue][choices] = static_cast<uint8_t>((residue * AssignmentPolicy::Prime) % choices);
      }
    }
  }
};
constexpr SmallIndexTable SmallIndex;

// The paper's index among `choices` candidates: ((x0 + y) * Prime) mod choices.
uint64_t paperIndex(const Span& span, uint64_t choices)
{
  const uint64_t key = static_cast<uint64_t>(span.x0) + static_cast<uint64_t>(span.y);
  if (choices <= SmallChoices && key <= NoWrapKey)
  {
    return SmallIndex.index[key % SmallPeriod][choices];
  }
  return (key * AssignmentPolicy::Prime) % choices;
}
} // namespace

int32_t AssignmentPolicy::assign(const Span& span, const int32_t* cover) const
{
  if (rule_ == AssignmentRule::HostAware)
  {
    return hostAwareChoice(span, cover);
  }
  return cover[paperIndex(span, span.coverCount)];
}

int32_t AssignmentPolicy::hostAwareChoice(const Span& span, const int32_t* cover) const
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

// Fast path for calling assign() span by span: the rule is chosen once for the spans, so that
// the paper's index is inlined into the loop (Benchmarks.md, "Schedule computation").
void AssignmentPolicy::assignSpans(Schedule& schedule, size_t first) const
{
  const auto assignEach = [&](auto&& choose) {
    for (size_t i = first; i < schedule.spans.size(); ++i)
    {
      Span& span = schedule.spans[i];
      span.compositor = choose(span, schedule.cover(span));
    }
  };
  if (rule_ == AssignmentRule::HostAware)
  {
    // Fast path for hostAwareChoice: the covers are sorted, so the scan for the host stops at the
    // first cover not below it (at once when the host is rank 0, as it nearly always is), and k = 1
    // needs no test of its own: its owner is the host or not. With std::find and that test, the
    // rule took a fifth of the host's schedule (Benchmarks.md, "Schedule computation").
    assignEach([this](const Span& span, const int32_t* cover) {
      const int32_t* const end = cover + span.coverCount;
      const int32_t* host = cover;
      while (host != end && *host < host_)
      {
        ++host;
      }
      if (host == end || *host != host_)
      {
        return cover[paperIndex(span, span.coverCount)];
      }
      if (span.coverCount <= 2)
      {
        return host_;
      }
      const uint64_t index = paperIndex(span, span.coverCount - 1);
      return cover[index + (index >= uint64_t(host - cover) ? 1 : 0)];
    });
  }
  else
  {
    // No test of k: for k = 1 the paper's index is 0, the owner, and a test per span would be
    // mispredicted span by span.
    assignEach([](const Span& span, const int32_t* cover) { return cover[paperIndex(span, span.coverCount)]; });
  }
}

} // namespace slic
