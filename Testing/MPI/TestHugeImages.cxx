// Images of a gigabyte and more: 8192x8192 RGBA32F (1 GiB per image) with every strategy, and a
// 16384x8200 RGBA32F frame (2.15 GB per image) whose messages cross 2^31 bytes, dense (the
// reference sends a whole image) and bounded (SLIC, host-aware and encoded, receives all of the
// other rank's pixels in one message). Every rank's image is one translucent colour over the whole
// screen, behind the others along the view, so the exact answer is known at every pixel.
#include "MPICase.h"
#include "geometry/Camera.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace slic;
using namespace slic::testing;

namespace
{
uint64_t availableBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);)
  {
    std::istringstream fields(line);
    std::string key;
    uint64_t kibibytes = 0;
    if (fields >> key >> kibibytes && key == "MemAvailable:")
    {
      return kibibytes * 1024;
    }
  }
  return 0;
}

// Collective: true on every rank when the machine has bytes free; otherwise says why on rank 0.
bool haveMemory(Communicator& comm, uint64_t bytes)
{
  uint64_t available = comm.rank() == 0 ? availableBytes() : 0;
  comm.allReduceMax(&available, 1);
  return available >= bytes;
}

std::array<float, 4> colorOf(int rank)
{
  const float alpha = 0.25f + 0.1f * float(rank % 5);
  return { alpha * 0.2f * float(rank + 1), alpha * 0.5f, alpha * (1.0f - 0.1f * float(rank)), alpha };
}

// Rank r's box is [0,1] x [0,1] x [r, r + 1]; an orthographic camera looks down the z axis from
// above, through a window inside the boxes' cross-section, so every box covers every pixel and
// the last rank is in front.
SceneFrame stackedFrame(Communicator& comm, int width, int height, int host)
{
  SceneFrame scene(comm, 1, 1, PixelFormat::RGBA32F, 0, 0, host);
  FrameDescription& frame = scene.frame;
  frame.width = width;
  frame.height = height;
  frame.bounds.clear();
  for (int r = 0; r < comm.size(); ++r)
  {
    Box box;
    box.min = Eigen::Vector3d(0, 0, r);
    box.max = Eigen::Vector3d(1, 1, r + 1);
    frame.bounds.push_back(box);
  }
  const double top = comm.size() + 2.0;
  frame.viewProjection = orthographic(0.4, 0.4, 1.0, top + 1.0) *
    lookAt(Eigen::Vector3d(0.5, 0.5, top), Eigen::Vector3d(0.5, 0.5, 0.0), Eigen::Vector3d(0, 1, 0));
  scene.local.resize(PixelFormat::RGBA32F, width, height);
  const std::array<float, 4> color = colorOf(comm.rank());
  float* pixels = reinterpret_cast<float*>(scene.local.view().color);
  for (int64_t i = 0; i < scene.local.view().pixelCount(); ++i)
  {
    std::copy(color.begin(), color.end(), pixels + 4 * i);
  }
  if (comm.rank() == host)
  {
    scene.result.resize(PixelFormat::RGBA32F, width, height);
  }
  return scene;
}

std::array<double, 4> expectedColor(int ranks)
{
  std::array<double, 4> out{};
  for (int r = ranks - 1; r >= 0; --r) // front to back
  {
    const std::array<float, 4> c = colorOf(r);
    const double transmit = 1.0 - out[3];
    for (int channel = 0; channel < 4; ++channel)
    {
      out[channel] += transmit * c[channel];
    }
  }
  return out;
}

// The largest difference of any channel of any pixel from the exact answer.
double worstError(const Image& result, int ranks)
{
  const std::array<double, 4> expected = expectedColor(ranks);
  const float* pixels = reinterpret_cast<const float*>(result.view().color);
  double worst = 0.0;
  for (int64_t i = 0; i < result.view().pixelCount(); ++i)
  {
    for (int channel = 0; channel < 4; ++channel)
    {
      const double difference = std::abs(double(pixels[4 * i + channel]) - expected[channel]);
      worst = std::isnan(difference) ? 1e9 : std::max(worst, difference);
    }
  }
  return worst;
}

void compositeAndCheck(Communicator& comm, SceneFrame& scene, const StrategyConfig& config)
{
  auto strategy = createStrategy(config.name, comm, config.options);
  const Statistics& statistics = strategy->composite(scene.frame, scene.local.view(), scene.result.view());
  const FrameSummary& summary = strategy->summary();
  if (comm.rank() == scene.frame.hostRank)
  {
    EXPECT_LE(worstError(scene.result, comm.size()), 1e-5) << config.label() << ", " << scene.describe();
    EXPECT_GT(summary.bytesIntoHost, 0u);
    std::printf("%-24s %dx%d: %.3f s, %llu bytes into the host, largest rank sent %llu bytes\n",
      config.label().c_str(), scene.frame.width, scene.frame.height, statistics.seconds.total,
      (unsigned long long)summary.bytesIntoHost, (unsigned long long)summary.bytesSentMaxRank);
    std::fflush(stdout);
  }
}
} // namespace

TEST(HugeImages, OneGibibytePerImageWithEveryStrategy)
{
  Communicator comm(MPI_COMM_WORLD);
  const int side = 8192;
  const uint64_t image = uint64_t(side) * side * 16;
  // Per rank: its image, a working image and message buffers; the host also a result.
  const uint64_t needed = image * (4 * uint64_t(comm.size()) + 2);
  if (!haveMemory(comm, needed))
  {
    GTEST_SKIP() << "needs " << (needed >> 30) << " GiB free";
  }
  SceneFrame scene = stackedFrame(comm, side, side, comm.size() - 1);
  for (const char* name : { "slic", "direct-send", "binary-swap", "radix-k", "reference" })
  {
    for (const bool activePixels : { false, true })
    {
      StrategyOptions options;
      options.activePixels = activePixels && std::string(name) != "reference";
      compositeAndCheck(comm, scene, { name, options });
    }
  }
}

TEST(HugeImages, MessagesAbove2GiBAreSplitAndArriveWhole)
{
  Communicator comm(MPI_COMM_WORLD);
  if (comm.size() != 2)
  {
    GTEST_SKIP() << "runs on 2 ranks";
  }
  const int width = 16384, height = 8200;
  const uint64_t image = uint64_t(width) * height * 16;
  ASSERT_GT(image, uint64_t(1) << 31);
  const uint64_t needed = image * 7;
  if (!haveMemory(comm, needed))
  {
    GTEST_SKIP() << "needs " << (needed >> 30) << " GiB free";
  }
  SceneFrame scene = stackedFrame(comm, width, height, 0);
  compositeAndCheck(comm, scene, { "reference", {} });
  StrategyOptions hostAware;
  hostAware.activePixels = true;
  hostAware.assignment = AssignmentRule::HostAware;
  compositeAndCheck(comm, scene, { "slic", hostAware });
}
