// libFuzzer target: the schedule builder against the brute-force coverage count. The input picks
// a random case (boxes, camera, viewport, margin) and may replace its boxes with free boxes on a
// coarse grid, where faces coincide with each other and with the eye far more often than chance.
#include "ScheduleCheck.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace slic;
using namespace slic::testing;

namespace
{
class ByteReader
{
public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t byte() { return used_ < size_ ? data_[used_++] : 0; }
  uint64_t word()
  {
    uint64_t value = 0;
    for (int i = 0; i < 8; ++i)
    {
      value = (value << 8) | byte();
    }
    return value;
  }

private:
  const uint8_t* data_;
  size_t size_;
  size_t used_ = 0;
};

std::vector<Box> gridBoxes(ByteReader& in)
{
  std::vector<Box> boxes(1 + in.byte() % 6);
  for (Box& box : boxes)
  {
    for (int a = 0; a < 3; ++a)
    {
      box.min[a] = double(in.byte() % 9) / 8.0;
      box.max[a] = box.min[a] + double(in.byte() % 9) / 8.0; // zero extent: an empty box
    }
  }
  return boxes;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  ByteReader in(data, size);
  RandomCaseGenerator generator(in.word());
  RandomCase c = generator.next(1);
  c.width = 1 + in.byte() % 48;
  c.height = 1 + in.byte() % 48;
  c.margin = in.byte() % 4;
  if (in.byte() % 2)
  {
    c.boxes = gridBoxes(in);
    c.partition = false;
    c.scale = 3.0;
  }
  if (c.boxes.size() > 16)
  {
    c.boxes.resize(16);
  }
  if (!generator.redrawCamera(c))
  {
    return 0;
  }
  ScheduleTally tally;
  const std::string problem = checkScheduleCase(c, 0, tally);
  if (!problem.empty())
  {
    std::fprintf(stderr, "schedule disagrees with the brute force: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
