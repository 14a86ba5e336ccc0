#pragma once
// The collective check that runs before any exchange: every rank tests its own view of the
// frame, one allreduce combines the verdicts, and a bad frame raises the same FrameError text on
// every rank, so that no rank is left waiting for a message that will never come.
#include "image/SpanPacking.h"
#include "strategy/Frame.h"
#include "transport/Communicator.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace slic
{

class FrameError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// A frame that passed validation, with what every strategy derives from it.
struct PreparedFrame
{
  const FrameDescription* description = nullptr;
  PixelLayout layout;
  std::vector<int> visibilityOrder; // front to back, every rank (over mode only)
  std::vector<int> orderPosition;   // rank -> its place in visibilityOrder
};

struct StrategySupport
{
  const char* name = "";
  bool rgba8 = true;
  bool rgba32f = true;
  bool zbuffer = true;
};

// Collective. Throws FrameError on every rank, or fills prepared.
void prepareFrame(Communicator& communicator, const FrameDescription& frame, const ConstImageView& local,
  const ImageView& result, const StrategySupport& support, PreparedFrame& prepared);

} // namespace slic
