// Each image-partition strategy's counted bytes and messages, rank by rank, against its closed
// form on a dense scene (every pixel of every image carries data): direct send and radix-k send
// A(1 - 1/n) pixels per rank before collection, binary swap log2 n rounds for a power of two
// (and a fold first otherwise), and each rank that is not the host sends its final A/n (or A/p).
// With active-pixel encoding a dense range costs one record header more: 4 bytes up to 65,535
// pixels, 8 beyond.
#include "MPICase.h"
#include "geometry/Viewpoint.h"
#include "schedule/VisibilityOrder.h"
#include "strategy/RadixKStrategy.h"

#include <gtest/gtest.h>

using namespace slic;
using namespace slic::testing;

namespace
{
// 5040 rows share a divisor with every rank count the tests run, so every piece is exact.
constexpr int Width = 8;
constexpr int Height = 5040;
constexpr uint64_t Pixels = uint64_t(Width) * Height;

uint64_t recordHeader(uint64_t rangePixels)
{
  return rangePixels <= 65535 ? 4 : 8;
}

struct Expected
{
  uint64_t bytes = 0;
  uint64_t messages = 0;
  // pixels in ranges ranges of equal length.
  void send(uint64_t pixels, uint64_t ranges, size_t pixelBytes, bool activePixels)
  {
    bytes += pixels * pixelBytes + (activePixels ? ranges * recordHeader(pixels / ranges) : 0);
    ++messages;
  }
};

int log2Exact(int n)
{
  int bits = 0;
  while ((1 << bits) < n)
  {
    ++bits;
  }
  return bits;
}

Expected directSend(int ranks, bool isHost, size_t pixelBytes, bool activePixels)
{
  Expected e;
  const uint64_t rows = Height / ranks;
  for (int peer = 1; peer < ranks; ++peer)
  {
    e.send(Pixels / ranks, rows, pixelBytes, activePixels);
  }
  if (!isHost)
  {
    e.send(Pixels / ranks, rows, pixelBytes, activePixels);
  }
  return e;
}

// Rounds of sizes factors over the whole image, then the collection.
Expected radixRounds(const std::vector<int>& factors, bool isHost, size_t pixelBytes, bool activePixels)
{
  Expected e;
  uint64_t range = Pixels;
  for (const int k : factors)
  {
    for (int peer = 1; peer < k; ++peer)
    {
      e.send(range / k, 1, pixelBytes, activePixels);
    }
    range /= k;
  }
  if (!isHost)
  {
    e.send(range, 1, pixelBytes, activePixels);
  }
  return e;
}

Expected binarySwap(int ranks, int position, bool isHost, size_t pixelBytes, bool activePixels)
{
  const int swapping = 1 << (log2Exact(ranks + 1) - 1);
  const int folds = ranks - swapping;
  if (position < 2 * folds && position % 2 == 1)
  {
    Expected e;
    e.send(Pixels, 1, pixelBytes, activePixels); // folds into its front partner, then idles
    return e;
  }
  return radixRounds(std::vector<int>(size_t(log2Exact(swapping)), 2), isHost, pixelBytes, activePixels);
}

// Fills every pixel: colour and alpha nonzero, depth varying by rank.
void makeDense(Image& image, int rank)
{
  ImageView view = image.view();
  for (size_t i = 0; i < view.colorBytes; ++i)
  {
    view.color[i] = uint8_t(1 + (i + rank) % 7);
  }
  for (size_t i = 0; i < view.depthCount; ++i)
  {
    view.depth[i] = 0.25f + 0.01f * float((i + rank) % 11);
  }
}
} // namespace

TEST(StrategyTraffic, MatchesTheClosedFormOnADenseScene)
{
  Communicator comm(MPI_COMM_WORLD);
  const int ranks = comm.size();
  int checked = 0;
  for (CompositeMode mode : { CompositeMode::Over, CompositeMode::ZBuffer })
  {
    SceneFrame scene(comm, Width, Height, PixelFormat::RGBA8, 2, 0, 0, mode);
    makeDense(scene.local, comm.rank());
    std::vector<int> order(static_cast<size_t>(ranks));
    for (int r = 0; r < ranks; ++r)
    {
      order[size_t(r)] = r;
    }
    if (mode == CompositeMode::Over)
    {
      ASSERT_TRUE(visibilityOrder(scene.frame.bounds, viewpointOf(scene.frame.viewProjection), order));
    }
    const int position = int(std::find(order.begin(), order.end(), comm.rank()) - order.begin());
    const size_t pixelBytes = wireBytesPerPixel(PixelFormat::RGBA8, mode);
    const bool isHost = comm.rank() == scene.frame.hostRank;
    for (const bool activePixels : { false, true })
    {
      StrategyOptions options;
      options.activePixels = activePixels;
      for (const std::string name : { "direct-send", "binary-swap", "radix-k" })
      {
        auto strategy = createStrategy(name, comm, options);
        const TrafficCounters traffic =
          strategy->composite(scene.frame, scene.local.view(), scene.result.view()).traffic;
        const Expected expected = name == "direct-send" ? directSend(ranks, isHost, pixelBytes, activePixels)
          : name == "binary-swap" ? binarySwap(ranks, position, isHost, pixelBytes, activePixels)
                                  : radixRounds(radixKFactors(ranks, options.radixK), isHost, pixelBytes, activePixels);
        const std::string where = name + (activePixels ? "+rle " : " ") + toString(mode) + ", rank " +
          std::to_string(comm.rank()) + " of " + std::to_string(ranks);
        EXPECT_EQ(traffic.bytesSent, expected.bytes) << where;
        EXPECT_EQ(traffic.messagesSent, expected.messages) << where;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 12);
}

TEST(StrategyTraffic, BinarySwapOnAPowerOfTwoTakesLog2Rounds)
{
  Communicator comm(MPI_COMM_WORLD);
  const int ranks = comm.size();
  if ((ranks & (ranks - 1)) != 0)
  {
    GTEST_SKIP() << ranks << " is not a power of two";
  }
  SceneFrame scene(comm, Width, Height, PixelFormat::RGBA32F, 4, 0, 0, CompositeMode::ZBuffer);
  makeDense(scene.local, comm.rank());
  auto strategy = createStrategy("binary-swap", comm);
  const Statistics& statistics = strategy->composite(scene.frame, scene.local.view(), scene.result.view());
  const uint64_t collection = comm.rank() == 0 ? 0 : 1;
  EXPECT_EQ(statistics.traffic.messagesSent, uint64_t(log2Exact(ranks)) + collection);
  EXPECT_EQ(statistics.traffic.messagesReceived, uint64_t(log2Exact(ranks)) + (comm.rank() == 0 ? ranks - 1 : 0));
}
