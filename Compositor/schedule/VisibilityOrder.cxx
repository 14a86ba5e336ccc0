#include "schedule/VisibilityOrder.h"

#include <queue>

namespace slic
{
namespace
{
// Along one axis where a lies wholly below b (a.max <= b.min): a ray goes from a to b only by
// moving up the axis, which needs the viewer below a's top (perspective) or a direction up it.
bool canReachUpward(double aMax, const Viewpoint& viewpoint, int axis)
{
  return viewpoint.perspective ? viewpoint.eye[axis] < aMax : viewpoint.direction[axis] > 0.0;
}

bool canReachDownward(double aMin, const Viewpoint& viewpoint, int axis)
{
  return viewpoint.perspective ? viewpoint.eye[axis] > aMin : viewpoint.direction[axis] < 0.0;
}
} // namespace

bool canOcclude(const Box& a, const Box& b, const Viewpoint& viewpoint)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    if (a.max[axis] <= b.min[axis] && !canReachUpward(a.max[axis], viewpoint, axis))
    {
      return false;
    }
    if (b.max[axis] <= a.min[axis] && !canReachDownward(a.min[axis], viewpoint, axis))
    {
      return false;
    }
  }
  return true;
}

bool visibilityOrder(const std::vector<Box>& boxes, const Viewpoint& viewpoint, std::vector<int>& order)
{
  const int count = static_cast<int>(boxes.size());
  std::vector<int> nonEmpty;
  for (int i = 0; i < count; ++i)
  {
    if (!boxes[i].isEmpty())
    {
      nonEmpty.push_back(i);
    }
  }
  const size_t n = nonEmpty.size();
  std::vector<std::vector<int>> successors(n);
  std::vector<int> predecessorCount(n, 0);
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = i + 1; j < n; ++j)
    {
      const bool iFirst = canOcclude(boxes[nonEmpty[i]], boxes[nonEmpty[j]], viewpoint);
      const bool jFirst = canOcclude(boxes[nonEmpty[j]], boxes[nonEmpty[i]], viewpoint);
      if (iFirst && jFirst)
      {
        return false;
      }
      if (iFirst || jFirst)
      {
        const size_t from = iFirst ? i : j, to = iFirst ? j : i;
        successors[from].push_back(static_cast<int>(to));
        ++predecessorCount[to];
      }
    }
  }
  // Kahn's algorithm; the smallest ready index goes first.
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (size_t i = 0; i < n; ++i)
  {
    if (predecessorCount[i] == 0)
    {
      ready.push(static_cast<int>(i));
    }
  }
  order.clear();
  while (!ready.empty())
  {
    const int next = ready.top();
    ready.pop();
    order.push_back(nonEmpty[next]);
    for (int successor : successors[next])
    {
      if (--predecessorCount[successor] == 0)
      {
        ready.push(successor);
      }
    }
  }
  if (order.size() != n)
  {
    order.clear(); // a cycle: no order, not part of one
    return false;
  }
  for (int i = 0; i < count; ++i)
  {
    if (boxes[i].isEmpty())
    {
      order.push_back(i);
    }
  }
  return true;
}

} // namespace slic
