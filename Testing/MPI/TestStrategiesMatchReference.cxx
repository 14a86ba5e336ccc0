// Every strategy's final image equals the serial reference's: dense, trimmed and active-pixel
// encoded, over and z-buffer, on odd sizes, both formats, with ranks without data, with fully
// transparent images, with background inside the footprints, and with the host on the last rank.
#include "MPICase.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>

using namespace slic;
using namespace slic::testing;

namespace
{
struct Shape
{
  int width, height;
};

enum Variant
{
  EveryRankHasData,
  LastRankEmpty,
  HostIsLastRank,
  FullyTransparent,
  BackgroundInsideFootprints,
  VariantCount
};

bool anyVisible(const ConstImageView& image)
{
  for (size_t i = 0; i < image.colorBytes; ++i)
  {
    if (image.color[i] != 0)
    {
      return true;
    }
  }
  return false;
}

// Background where the footprints expect data, as a real volume leaves it: the left 40% of the
// image and a diagonal hatching, so that spans start, end and break inside background.
void clearInsideFootprints(const ImageView& image)
{
  const size_t pixelBytes = colorBytesPerPixel(image.format);
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      if (5 * x < 2 * image.width || (x + 3 * y) % 11 < 3)
      {
        std::memset(image.colorAt(x, y), 0, pixelBytes);
        if (image.depth)
        {
          *image.depthAt(x, y) = 1.0f;
        }
      }
    }
  }
}

// A result image full of what no strategy writes, so that a pixel a strategy leaves unwritten
// shows: the contract is that the host's result receives the whole final image.
void poison(const ImageView& image)
{
  if (image.color)
  {
    std::memset(image.color, 0x5a, image.colorBytes);
  }
  if (image.depth)
  {
    std::fill(image.depth, image.depth + image.depthCount, 0.375f);
  }
}

// RGBA8 channels that differ by more than one level.
double fractionBeyondOneLevel(const ConstImageView& a, const ConstImageView& b)
{
  size_t beyond = 0;
  for (size_t i = 0; i < a.colorBytes; ++i)
  {
    beyond += std::abs(int(a.color[i]) - int(b.color[i])) > 1;
  }
  return a.colorBytes ? double(beyond) / double(a.colorBytes) : 0.0;
}

// Binary swap and radix-k blend in a tree, the reference in a chain. In RGBA8 every blend rounds
// once, so each level of the tree may move a channel by another half level: they are allowed one
// level per round beyond the chain's, on at most 1% of the channels (0.1% measured at 16 ranks).
bool blendsInATree(const std::string& name)
{
  return name == "binary-swap" || name == "radix-k";
}

double treeTolerance(int ranks)
{
  int rounds = 0;
  while ((1 << rounds) < ranks)
  {
    ++rounds;
  }
  return 1.0 + rounds;
}

// Over mode within the format's tolerance; z-buffer bit for bit, colour and depth, since its
// merge is commutative and associative.
void expectMatches(const SceneFrame& scene, const Image& expected, const StrategyConfig& config, int ranks,
  const std::string& context = "")
{
  const std::string where =
    config.label() + ", " + scene.describe() + ", " + std::to_string(ranks) + " ranks" + context;
  if (scene.frame.mode == CompositeMode::ZBuffer)
  {
    EXPECT_TRUE(sameColor(scene.result.view(), expected.view())) << where;
    EXPECT_TRUE(sameDepth(scene.result.view(), expected.view())) << where;
    return;
  }
  const PixelFormat format = scene.local.view().format;
  const double difference = maxAbsDifference(scene.result.view(), expected.view());
  if (format == PixelFormat::RGBA32F)
  {
    EXPECT_LE(difference, 1e-5) << where;
  }
  else if (!blendsInATree(config.name))
  {
    EXPECT_LE(difference, 1.0) << where;
  }
  else
  {
    EXPECT_LE(difference, treeTolerance(ranks)) << where;
    EXPECT_LE(fractionBeyondOneLevel(scene.result.view(), expected.view()), 1e-2) << where;
  }
}
} // namespace

TEST(Strategies, MatchTheSerialReference)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm);
  auto reference = createStrategy("reference", comm);
  const Shape shapes[] = { { 1, 1 }, { 509, 503 }, { 997, 1 }, { 1024, 1024 } };
  int frames = 0;
  for (const Shape& shape : shapes)
  {
    const bool large = shape.width * shape.height > 600000;
    for (CompositeMode mode : { CompositeMode::Over, CompositeMode::ZBuffer })
    {
      for (PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
      {
        // The large image takes one variant per mode and format: four of the variants.
        for (int variant = 0; variant < VariantCount; ++variant, ++frames)
        {
          if (large && variant != frames / VariantCount % VariantCount)
          {
            continue;
          }
          const int emptyRanks = variant == LastRankEmpty && comm.size() > 1 ? 1 : 0;
          const int host = variant == HostIsLastRank ? comm.size() - 1 : 0;
          const int view = frames % 7;
          SceneFrame scene(comm, shape.width, shape.height, format, view, emptyRanks, host, mode,
            variant == FullyTransparent);
          if (variant == BackgroundInsideFootprints)
          {
            clearInsideFootprints(scene.local.view());
          }
          Image expected = scene.result;
          reference->composite(scene.frame, scene.local.view(), expected.view());
          if (comm.rank() == host && shape.width * shape.height > 1)
          {
            EXPECT_EQ(anyVisible(expected.view()), variant != FullyTransparent) << scene.describe();
          }
          for (Candidate& candidate : candidates)
          {
            poison(scene.result.view());
            candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
            if (comm.rank() == host)
            {
              expectMatches(scene, expected, candidate.config, comm.size());
            }
          }
        }
      }
    }
  }
}

TEST(Strategies, RepeatedFramesOfChangingSizeReuseBuffersCorrectly)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm);
  auto reference = createStrategy("reference", comm);
  for (int frame = 0; frame < 12; ++frame)
  {
    const int width = 64 + 37 * (frame % 4), height = 48 + 29 * (frame % 3);
    const CompositeMode mode = frame % 2 ? CompositeMode::ZBuffer : CompositeMode::Over;
    SceneFrame scene(comm, width, height, PixelFormat::RGBA32F, frame, 0, 0, mode);
    Image expected = scene.result;
    reference->composite(scene.frame, scene.local.view(), expected.view());
    for (Candidate& candidate : candidates)
    {
      poison(scene.result.view());
      candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
      if (comm.rank() == 0)
      {
        expectMatches(scene, expected, candidate.config, comm.size(), ", frame " + std::to_string(frame));
      }
    }
  }
}
