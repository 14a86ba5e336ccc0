// Every strategy's final image equals the serial reference's: dense, trimmed and active-pixel
// encoded, over and z-buffer, on odd sizes, both formats, with ranks without data, with fully
// transparent images, with background inside the footprints, and with the host on the last rank.
#include "MPICase.h"
#include "RandomCases.h"
#include "geometry/Projection.h"
#include "strategy/SLICStrategy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>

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

namespace
{
// Background over most of a block's image, as a real volume leaves it, differently on every rank:
// all of it, everything outside a random rectangle, or a random hatching besides.
void clearRandomly(const ImageView& image, std::mt19937_64& random)
{
  const auto below = [&](int n) { return n > 0 ? int(random() % uint64_t(n)) : 0; };
  const int kind = below(4);
  const int x0 = below(image.width), y0 = below(image.height);
  const int x1 = x0 + 1 + below(image.width - x0), y1 = y0 + 1 + below(image.height - y0);
  const int hatch = 2 + below(9);
  const size_t pixelBytes = colorBytesPerPixel(image.format);
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      const bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
      if (kind == 0 || (kind >= 2 && !inside) || (kind == 3 && (x + 2 * y) % hatch == 0))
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

StrategyOptions slicOptions(RangeEncoding encoding, bool clip)
{
  StrategyOptions options = checkedOptions(encoding == RangeEncoding::ActivePixels);
  options.trimSpanEnds = encoding == RangeEncoding::TrimmedEnds;
  options.clipToDrawnRegion = clip;
  return options;
}

int64_t schedulePixels(const Schedule& schedule)
{
  int64_t pixels = 0;
  for (const Span& span : schedule.spans)
  {
    pixels += span.length();
  }
  return pixels;
}

// This rank's camera: the host's moved by up to 0.9 of the tolerance along one axis, as renderers
// deliver cameras that agree only to rounding (0.9 of it so that the rounding of the move stays inside).
Eigen::Matrix4d ownCamera(const Eigen::Matrix4d& host, int width, int height, bool isHost, std::mt19937_64& random)
{
  if (isHost)
  {
    return host;
  }
  const bool alongY = random() % 2;
  const double pixels = 0.9 * CameraTolerancePixels * std::uniform_real_distribution<double>(-1.0, 1.0)(random);
  Eigen::Matrix4d moved = host;
  moved.row(alongY ? 1 : 0) += 2.0 * pixels / (alongY ? height : width) * host.row(3);
  return moved;
}

// A renderer that spills past its bounds within the margin: data on random pixels of the host
// camera's footprint with the margin that the footprint without it leaves out.
void spillIntoTheMargin(const ImageView& image, const Box& box, const Eigen::Matrix4d& host, int margin,
  std::mt19937_64& random)
{
  if (margin == 0)
  {
    return;
  }
  const Polygon hull = projectBox(box, host, image.width, image.height);
  Footprint inner, outer;
  inner.rasterize(hull, image.width, image.height, 0, { 0, image.height });
  outer.rasterize(hull, image.width, image.height, margin, { 0, image.height });
  for (int32_t y = outer.rows().begin; y < outer.rows().end; ++y)
  {
    for (int32_t x = outer.row(y).x0; x < outer.row(y).x1; ++x)
    {
      const bool inside = x >= inner.row(y).x0 && x < inner.row(y).x1;
      if (!inside && random() % 3 == 0)
      {
        image.colorAt(x, y)[colorBytesPerPixel(image.format) - 1] = 0x3f; // alpha: an RGBA32F exponent byte
        if (image.depth)
        {
          *image.depthAt(x, y) = 0.25f;
        }
      }
    }
  }
}
} // namespace

// Footprints clipped to what each rank drew, on random decompositions, cameras (the eye inside a
// block, on a corner, orthographic), sizes and margins, each rank's camera off the host's by up
// to the tolerance and its renderer spilling into the margin, with random background on every
// rank; each strategy keeps its schedule across frames, and each case has a second frame with the
// same camera and other background. The image is the unclipped one bit for bit, and the
// reference's within rounding where the ray caster drew nothing outside the footprints (a ray
// grazing a face in the eye's plane can).
TEST(Strategies, FootprintsClippedToTheDrawnRegionGiveTheSameImageOnRandomCases)
{
  Communicator comm(MPI_COMM_WORLD);
  RandomCaseGenerator generator(20261221);
  std::mt19937_64 random(977 + uint64_t(comm.rank()));
  auto reference = createStrategy("reference", comm);
  const RangeEncoding encodings[] = { RangeEncoding::Dense, RangeEncoding::TrimmedEnds, RangeEncoding::ActivePixels };
  std::vector<std::unique_ptr<SLICStrategy>> plain, clipping;
  for (const RangeEncoding encoding : encodings)
  {
    plain.push_back(std::make_unique<SLICStrategy>(comm, slicOptions(encoding, false)));
    clipping.push_back(std::make_unique<SLICStrategy>(comm, slicOptions(encoding, true)));
  }
  int tighter = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    RandomCase c = generator.nextDecomposed(160 * 160, comm.size());
    const CompositeMode mode = trial % 3 == 2 ? CompositeMode::ZBuffer : CompositeMode::Over;
    const PixelFormat format = trial % 2 ? PixelFormat::RGBA32F : PixelFormat::RGBA8;
    const int host = trial % comm.size();
    FrameDescription frame;
    frame.width = c.width;
    frame.height = c.height;
    frame.viewProjection = ownCamera(c.viewProjection, c.width, c.height, comm.rank() == host, random);
    frame.bounds = c.boxes;
    frame.mode = mode;
    frame.hostRank = host;
    frame.marginPixels = c.margin;
    const bool depth = mode == CompositeMode::ZBuffer;
    const Box& box = c.boxes[size_t(comm.rank())];
    Image rendered(format, c.width, c.height, depth);
    renderBlock(box, comm.rank(), frame.viewProjection, mode, rendered);
    for (int repeat = 0; repeat < 2; ++repeat)
    {
      Image local = rendered;
      clearRandomly(local.view(), random);
      spillIntoTheMargin(local.view(), box, c.viewProjection, c.margin, random);
      Image expected(format, c.width, c.height, depth), unclipped = expected, clipped = expected;
      const std::string where = std::to_string(c.width) + "x" + std::to_string(c.height) + " " + c.camera +
        ", margin " + std::to_string(c.margin) + ", " + toString(mode) + " " + toString(format) + ", trial " +
        std::to_string(trial) + ", frame " + std::to_string(repeat);
      const std::string referenceError = frameErrorOf(*reference, frame, local.view(), expected.view());
      for (size_t e = 0; e < plain.size(); ++e)
      {
        ASSERT_EQ(frameErrorOf(*plain[e], frame, local.view(), unclipped.view()).empty(), referenceError.empty())
          << where;
        ASSERT_EQ(frameErrorOf(*clipping[e], frame, local.view(), clipped.view()).empty(), referenceError.empty())
          << where;
        if (!referenceError.empty() || comm.rank() != host)
        {
          continue;
        }
        EXPECT_TRUE(sameColor(clipped.view(), unclipped.view())) << where;
        EXPECT_TRUE(!depth || sameDepth(clipped.view(), unclipped.view())) << where;
        // The footprint check sees the same pixels outside either footprint; where it sees none, the
        // reference's image (where it sees some, the VTK layer composites with the reference).
        const uint64_t outside = plain[e]->summary().pixelsOutsideFootprintTotal;
        EXPECT_EQ(clipping[e]->summary().pixelsOutsideFootprintTotal, outside) << where;
        if (outside == 0)
        {
          EXPECT_LE(maxAbsDifference(clipped.view(), expected.view()), format == PixelFormat::RGBA8 ? 1.0 : 1e-5)
            << where;
        }
        tighter += schedulePixels(clipping[e]->schedule()) < schedulePixels(plain[e]->schedule()) ? 1 : 0;
      }
    }
  }
  // The clipping must have changed schedules, or the test proves nothing.
  uint64_t schedulesTightened = uint64_t(tighter);
  comm.allReduceSum(&schedulesTightened, 1);
  EXPECT_GT(schedulesTightened, 0u);
}

