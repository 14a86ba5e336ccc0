#pragma once
// One composited frame of the synthetic scene on every rank of MPI_COMM_WORLD, and the strategy
// configurations the MPI tests run.
#include "StrategyConfig.h"
#include "SyntheticScene.h"
#include "strategy/Strategy.h"

#include <cstring>
#include <memory>
#include <string>

namespace slic::testing
{

struct SceneFrame
{
  FrameDescription frame;
  Image local;
  Image result; // sized on the host only

  SceneFrame(const Communicator& comm, int width, int height, PixelFormat format, int view, int emptyRanks,
    int hostRank, CompositeMode mode = CompositeMode::Over, bool transparent = false)
  {
    frame.width = width;
    frame.height = height;
    frame.mode = mode;
    frame.hostRank = hostRank;
    frame.bounds = cubeBlocks(comm.size(), emptyRanks);
    Box cube;
    cube.min = Eigen::Vector3d::Zero();
    cube.max = Eigen::Vector3d::Ones();
    frame.viewProjection = orbitCamera(cube, sphereDirections(7)[view % 7], width, height);
    const bool depth = mode == CompositeMode::ZBuffer;
    local.resize(format, width, height, depth);
    if (transparent)
    {
      local.clear();
    }
    else
    {
      renderBlock(frame.bounds[comm.rank()], comm.rank(), frame.viewProjection, mode, local);
    }
    if (comm.rank() == hostRank)
    {
      result.resize(format, width, height, depth);
    }
  }

  std::string describe() const
  {
    return std::to_string(frame.width) + "x" + std::to_string(frame.height) + " " + toString(local.view().format) +
      " " + toString(frame.mode) + " host " + std::to_string(frame.hostRank);
  }
};

// Every strategy configuration, made on comm; the reference too when asked for.
struct Candidate
{
  StrategyConfig config;
  std::unique_ptr<Strategy> strategy;
};

constexpr bool WithReference = true;

inline std::vector<Candidate> makeCandidates(Communicator& comm, bool withReference = false)
{
  std::vector<Candidate> candidates;
  for (StrategyConfig& config : allStrategyConfigs())
  {
    auto strategy = createStrategy(config.name, comm, config.options);
    candidates.push_back({ std::move(config), std::move(strategy) });
  }
  if (withReference)
  {
    candidates.push_back({ { "reference", {} }, createStrategy("reference", comm) });
  }
  return candidates;
}

// The text of the FrameError this rank raised compositing the frame; empty when it raised none.
inline std::string frameErrorOf(
  Strategy& strategy, const FrameDescription& frame, const ConstImageView& local, const ImageView& result)
{
  try
  {
    strategy.composite(frame, local, result);
  }
  catch (const FrameError& error)
  {
    return error.what();
  }
  return {};
}

// How many ranks raised an error: every rank must, or none, since a rank that went on would now
// be blocked in an exchange.
inline uint64_t ranksWithError(Communicator& comm, const std::string& message)
{
  uint64_t failed = message.empty() ? 0 : 1;
  comm.allReduceSum(&failed, 1);
  return failed;
}

inline bool sameDepth(const ConstImageView& a, const ConstImageView& b)
{
  const size_t pixels = size_t(a.pixelCount());
  return a.depth && b.depth && a.pixelCount() == b.pixelCount() &&
    std::memcmp(a.depth, b.depth, pixels * sizeof(float)) == 0;
}

inline bool sameColor(const ConstImageView& a, const ConstImageView& b)
{
  return a.colorBytes == b.colorBytes && std::memcmp(a.color, b.color, a.colorBytes) == 0;
}

} // namespace slic::testing
