// Bad input, for every strategy: the frame is checked on every rank before any exchange, every
// rank raises the same error, and the next, valid frame composites correctly. Pixels that break
// the premultiplied contract are reported, not hidden. And the same input always gives the same
// bits.
#include "MPICase.h"
#include "geometry/Camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>

using namespace slic;
using namespace slic::testing;

namespace
{
constexpr int Width = 40;
constexpr int Height = 30;

// What a bad case does to this rank's frame, image and result before compositing.
struct Inputs
{
  FrameDescription frame;
  ConstImageView local;
  ImageView result;
};

struct BadCase
{
  const char* what;
  const char* message; // expected in the error text on every rank
  std::function<void(Inputs&, int rank, int ranks)> spoil;
  int minimumRanks = 1; // overlap and disagreement need two ranks
};

const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Infinity = std::numeric_limits<double>::infinity();

std::vector<BadCase> badCases()
{
  return {
    { "a smaller image on the last rank", "a rank's image size differs from the frame's size",
      [](Inputs& in, int rank, int ranks) { in.local.width -= rank == ranks - 1 ? 1 : 0; } },
    { "zero width", "width and height must be positive", [](Inputs& in, int, int) { in.frame.width = 0; } },
    { "negative height", "width and height must be positive", [](Inputs& in, int, int) { in.frame.height = -3; } },
    { "more pixels than memory can address", "more pixels than this machine can address",
      [](Inputs& in, int, int) { in.frame.width = in.frame.height = std::numeric_limits<int32_t>::max(); } },
    { "a null colour buffer on rank 0", "colour buffer is null or smaller",
      [](Inputs& in, int rank, int) { in.local.color = rank == 0 ? nullptr : in.local.color; } },
    { "a short colour buffer on the last rank", "colour buffer is null or smaller",
      [](Inputs& in, int rank, int ranks) { in.local.colorBytes -= rank == ranks - 1 ? 1 : 0; } },
    { "a pixel format no strategy knows", "does not support the image's pixel format",
      [](Inputs& in, int, int) { in.local.format = in.result.format = static_cast<PixelFormat>(7); } },
    { "a mode no strategy knows", "does not support the image's pixel format or the frame's mode",
      [](Inputs& in, int, int) { in.frame.mode = static_cast<CompositeMode>(9); } },
    { "z-buffer mode without depth", "z-buffer mode needs a depth buffer",
      [](Inputs& in, int, int) { in.frame.mode = CompositeMode::ZBuffer; } },
    { "a NaN matrix entry", "the view-projection matrix has a NaN or infinite entry",
      [](Inputs& in, int, int) { in.frame.viewProjection(2, 1) = NaN; } },
    { "an infinite matrix entry", "the view-projection matrix has a NaN or infinite entry",
      [](Inputs& in, int, int) { in.frame.viewProjection(0, 3) = Infinity; } },
    { "a singular matrix", "the view-projection matrix is singular",
      [](Inputs& in, int, int) { in.frame.viewProjection.row(3) = in.frame.viewProjection.row(2); } },
    { "NaN bounds", "a rank's bounds have a NaN or infinite value",
      [](Inputs& in, int, int) { in.frame.bounds.back().max.y() = NaN; } },
    { "infinite bounds", "a rank's bounds have a NaN or infinite value",
      [](Inputs& in, int, int) { in.frame.bounds.front().min.x() = -Infinity; } },
    { "one box too many", "the frame must hold one box per rank",
      [](Inputs& in, int, int) { in.frame.bounds.push_back(in.frame.bounds.back()); } },
    { "overlapping boxes in ordered mode", "ranks' bounds overlap",
      [](Inputs& in, int, int) { in.frame.bounds.front().max = Eigen::Vector3d::Ones(); }, 2 },
    // Three boxes that touch but do not overlap, each occluding the next from this eye, and a
    // fourth between them and the eye: the order breaks off after the fourth, which must not give
    // it a place (it once wrote past the order's table).
    { "boxes that occlude one another in a cycle", "or occlude one another in a cycle",
      [](Inputs& in, int, int) {
        const Box cycle[4] = { { { 0, 0, 1 }, { 1, 3, 2 } }, { { 1, 0, 0 }, { 3, 1, 2 } }, { { 0, 1, 0 }, { 3, 3, 1 } },
          { { -5, -5, -5 }, { -4, -4, -4 } } };
        for (size_t rank = 0; rank < in.frame.bounds.size(); ++rank)
        {
          in.frame.bounds[rank] = rank < 4 ? cycle[rank] : Box();
        }
        in.frame.viewProjection = perspective(1.0, double(in.frame.width) / in.frame.height, 0.5, 100.0) *
          lookAt(Eigen::Vector3d(-10, -10, -10), Eigen::Vector3d(1.5, 1.5, 1.0), Eigen::Vector3d(0, 0, 1));
      },
      4 },
    { "a negative host rank", "the host rank is outside the communicator",
      [](Inputs& in, int, int) { in.frame.hostRank = -1; } },
    { "a host rank past the last", "the host rank is outside the communicator",
      [](Inputs& in, int, int ranks) { in.frame.hostRank = ranks; } },
    { "a negative margin", "the footprint margin must be at least 0 and at most (2^31 - 3",
      [](Inputs& in, int, int) { in.frame.marginPixels = -1; } },
    { "a margin past int32 with the image's side", "the footprint margin must be at least 0 and at most (2^31 - 3",
      [](Inputs& in, int, int) { in.frame.marginPixels = std::numeric_limits<int>::max(); } },
    { "the last rank's camera is another view", "camera differs from the host's",
      [](Inputs& in, int rank, int ranks) { in.frame.viewProjection(0, 0) *= rank == ranks - 1 ? 1.05 : 1.0; }, 2 },
    { "the last rank's bounds differ", "ranks disagree about the ranks' bounds",
      [](Inputs& in, int rank, int ranks) { in.frame.bounds[0].max.x() += rank == ranks - 1 ? 1e-9 : 0.0; }, 2 },
    { "the last rank's host differs", "ranks disagree about the frame description",
      [](Inputs& in, int rank, int ranks) { in.frame.hostRank = rank == ranks - 1 ? 1 : 0; }, 2 },
    { "the host's result of the wrong size", "the host's result image must match",
      [](Inputs& in, int, int) { in.result.height = Height - 1; } },
  };
}

} // namespace

TEST(BadInput, EveryRankRaisesTheSameErrorAndTheNextFrameWorks)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  SceneFrame scene(comm, Width, Height, PixelFormat::RGBA32F, 1, 0, 0);
  Image expected = scene.result;
  createStrategy("reference", comm)->composite(scene.frame, scene.local.view(), expected.view());
  for (const BadCase& bad : badCases())
  {
    if (comm.size() < bad.minimumRanks)
    {
      continue;
    }
    for (Candidate& candidate : candidates)
    {
      Inputs inputs{ scene.frame, scene.local.view(), scene.result.view() };
      bad.spoil(inputs, comm.rank(), comm.size());
      const std::string message = frameErrorOf(*candidate.strategy, inputs.frame, inputs.local, inputs.result);
      EXPECT_NE(message.find(bad.message), std::string::npos)
        << candidate.config.label() << ", " << bad.what << ", rank " << comm.rank() << ": '" << message << "'";
      EXPECT_EQ(ranksWithError(comm, message), uint64_t(comm.size())) << bad.what;

      candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
      if (comm.rank() == 0)
      {
        EXPECT_LE(maxAbsDifference(scene.result.view(), expected.view()), 1e-5)
          << candidate.config.label() << " after " << bad.what;
      }
    }
  }
}

// A message that arrives short on the host: every strategy decodes what it receives and records
// it, every message still completes, every rank raises the same error after the exchange, and
// the next frame is right. Under the sanitizers this also shows that nothing reads past a buffer.
TEST(BadInput, AMessageThatDoesNotDecodeIsTheSameErrorEverywhereAndTheNextFrameWorks)
{
  Communicator comm(MPI_COMM_WORLD);
  if (comm.size() < 2)
  {
    GTEST_SKIP() << "needs a message";
  }
  std::vector<Candidate> candidates = makeCandidates(comm);
  for (const PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
  {
    SceneFrame scene(comm, Width, Height, format, 2, 0, 0);
    for (Candidate& candidate : candidates)
    {
      Image expected = scene.result;
      candidate.strategy->composite(scene.frame, scene.local.view(), expected.view());
      // The host receives in every strategy (SLIC: the no-overlap spans; the others: collection).
      const int victim = 0;
      comm.setTruncateNextBoundedReceive(comm.rank() == victim);
      const std::string message =
        frameErrorOf(*candidate.strategy, scene.frame, scene.local.view(), scene.result.view());
      comm.setTruncateNextBoundedReceive(false);
      EXPECT_NE(message.find("does not hold the spans its schedule says (first on rank 0)"), std::string::npos)
        << candidate.config.label() << ", rank " << comm.rank() << ": '" << message << "'";
      EXPECT_EQ(ranksWithError(comm, message), uint64_t(comm.size())) << candidate.config.label();
      candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
      if (comm.rank() == 0)
      {
        EXPECT_TRUE(sameColor(expected.view(), scene.result.view())) << candidate.config.label() << " after the fault";
      }
    }
  }
}

namespace
{
// Which post fails on the victim rank, after `count` good ones (negative: none fails).
using ArmFault = void (Communicator::*)(int);

// A rank that throws part-way through the exchange (a send or a receive it cannot post, the first
// or a later one) still posts every message its peers wait for, drops only the messages it had no
// receive for, and completes every request. Every rank then raises the same error, naming that
// rank, and the next frame is right. Under the sanitizers this also shows that no request outlives
// its buffer. With `sendsRequired`, a victim other than the host failing at its first post must
// fail the frame (it has a message to send). Returns how many SLIC frames failed after at least one
// good post, so that a caller can require the part-way case to have happened.
int expectAFailurePartWayIsEveryRanksError(ArmFault arm, const char* posts, bool sendsRequired)
{
  Communicator comm(MPI_COMM_WORLD);
  int slicFailedPartWay = 0;
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  SceneFrame scene(comm, Width, Height, PixelFormat::RGBA8, 3, 0, 0);
  for (Candidate& candidate : candidates)
  {
    Image expected = scene.result;
    candidate.strategy->composite(scene.frame, scene.local.view(), expected.view());
    for (const int victim : { 0, comm.size() - 1 })
    {
      for (const int before : { 0, 1, 2, 3 })
      {
        const std::string what = candidate.config.label() + ", rank " + std::to_string(victim) + " failing after " +
          std::to_string(before) + " " + posts;
        (comm.*arm)(comm.rank() == victim ? before : -1);
        std::string message, detail;
        try
        {
          candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
        }
        catch (const FrameError& error)
        {
          message = error.what();
          detail = error.detail();
        }
        (comm.*arm)(-1);
        const uint64_t failed = ranksWithError(comm, message);
        if (failed != 0 && failed != uint64_t(comm.size()))
        {
          ADD_FAILURE() << what << ": " << failed << " of " << comm.size() << " ranks raised the error";
          return slicFailedPartWay; // the others would wait for ever in the next frame
        }
        if (sendsRequired && victim != 0 && before == 0)
        {
          EXPECT_EQ(failed, uint64_t(comm.size())) << what << ": every rank but the host sends";
        }
        slicFailedPartWay += candidate.config.name == "slic" && before > 0 && failed > 0 ? 1 : 0;
        if (failed > 0)
        {
          const std::string expectedText =
            "a rank failed during the exchange (out of memory or an internal error) (first on rank " +
            std::to_string(victim) + ")";
          EXPECT_NE(message.find(expectedText), std::string::npos) << what << ": '" << message << "'";
          EXPECT_EQ(detail.find("injected test fault") != std::string::npos, comm.rank() == victim) << what;
          EXPECT_EQ(message.find("injected"), std::string::npos) << what << ": the message is alike on every rank";
        }
        else if (comm.rank() == 0)
        {
          EXPECT_TRUE(sameColor(expected.view(), scene.result.view())) << what << ": the fault never fired";
        }
        candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
        if (comm.rank() == 0)
        {
          EXPECT_TRUE(sameColor(expected.view(), scene.result.view())) << what << ", the next frame";
        }
      }
    }
  }
  return slicFailedPartWay;
}
} // namespace

TEST(BadInput, ARankThatFailsPartWayFinishesTheExchangeAndTheNextFrameWorks)
{
  if (Communicator(MPI_COMM_WORLD).size() < 2)
  {
    GTEST_SKIP() << "needs a peer";
  }
  expectAFailurePartWayIsEveryRanksError(&Communicator::setFailSendPostAfter, "sends", true);
}

// A rank that has posted some of its receives when the next one fails (a staging buffer it cannot
// allocate) keeps the posted ones, and their buffers, until they complete.
TEST(BadInput, ARankThatFailsPostingItsReceivesKeepsThePostedOnesAndTheNextFrameWorks)
{
  if (Communicator(MPI_COMM_WORLD).size() < 2)
  {
    GTEST_SKIP() << "needs a peer";
  }
  // The host receives pieces and results, so a failure after its first receive is part-way.
  EXPECT_GT(expectAFailurePartWayIsEveryRanksError(&Communicator::setFailReceivePostAfter, "receives", false), 0);
}

// A rank whose strategy or options differ from its peers' would post other messages (or, with the
// footprint check, a collective more) than they wait for, and every rank would hang: the options
// that shape the messages travel in the agreement, so such a frame is the same error everywhere
// before anything is sent, and the next frame with alike strategies works.
TEST(BadInput, StrategiesOrOptionsThatDifferBetweenRanksAreTheSameErrorEverywhere)
{
  Communicator comm(MPI_COMM_WORLD);
  if (comm.size() < 2)
  {
    GTEST_SKIP() << "needs a peer";
  }
  SceneFrame scene(comm, Width, Height, PixelFormat::RGBA8, 3, 0, 0);
  const bool odd = comm.rank() == comm.size() - 1;
  StrategyOptions base;
  const auto with = [&](auto&& change) {
    StrategyOptions options = base;
    change(options);
    return options;
  };
  const struct
  {
    const char* what;
    const char* algorithm;   // every rank's
    const char* oddAlgorithm; // the last rank's
    StrategyOptions odd;
  } cases[] = {
    { "another algorithm", "slic", "direct-send", base },
    { "the paper's rule", "slic", "slic", with([](StrategyOptions& o) { o.assignment = AssignmentRule::Paper; }) },
    { "active pixels", "slic", "slic", with([](StrategyOptions& o) { o.activePixels = true; }) },
    { "trimmed ends", "slic", "slic", with([](StrategyOptions& o) { o.trimSpanEnds = true; }) },
    { "the footprint check", "slic", "slic", with([](StrategyOptions& o) { o.checkFootprints = true; }) },
    { "the agreement check", "slic", "slic", with([](StrategyOptions& o) { o.checkAgreement = true; }) },
    { "clipped footprints", "slic", "slic", with([](StrategyOptions& o) { o.clipToDrawnRegion = true; }) },
    { "LZ4", "slic", "slic", with([](StrategyOptions& o) { o.compression = Compression::LZ4; }) },
    { "radix-k's k", "radix-k", "radix-k", with([](StrategyOptions& o) { o.radixK = 2; }) },
    { "encoded direct send", "direct-send", "direct-send", with([](StrategyOptions& o) { o.activePixels = true; }) },
  };
  const std::string text = "ranks disagree about the frame description (size, mode, host, margin or format) or "
                           "about the strategy and its options (first on rank " +
    std::to_string(comm.size() - 1) + ")";
  for (const auto& c : cases)
  {
    std::unique_ptr<Strategy> mine =
      createStrategy(odd ? c.oddAlgorithm : c.algorithm, comm, odd ? c.odd : base);
    const std::string message = frameErrorOf(*mine, scene.frame, scene.local.view(), scene.result.view());
    EXPECT_NE(message.find(text), std::string::npos) << c.what << ", rank " << comm.rank() << ": '" << message << "'";
    EXPECT_EQ(ranksWithError(comm, message), uint64_t(comm.size())) << c.what;
    std::unique_ptr<Strategy> alike = createStrategy(c.algorithm, comm, base);
    EXPECT_EQ(frameErrorOf(*alike, scene.frame, scene.local.view(), scene.result.view()), "") << c.what << ", next";
  }
}

TEST(BadInput, EmptyBoxesAreValidAndOverlapIsFineInZBufferMode)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  for (const CompositeMode mode : { CompositeMode::Over, CompositeMode::ZBuffer })
  {
    // Every rank but the host holds nothing in over mode; in z-buffer mode all blocks overlap.
    SceneFrame scene(comm, Width, Height, PixelFormat::RGBA8, 3, mode == CompositeMode::Over ? comm.size() - 1 : 0,
      0, mode);
    if (mode == CompositeMode::ZBuffer)
    {
      for (Box& box : scene.frame.bounds)
      {
        box.min = Eigen::Vector3d::Zero();
        box.max = Eigen::Vector3d::Ones();
      }
    }
    Image expected = scene.result;
    createStrategy("reference", comm)->composite(scene.frame, scene.local.view(), expected.view());
    for (Candidate& candidate : candidates)
    {
      candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
      if (comm.rank() == 0)
      {
        EXPECT_TRUE(sameColor(scene.result.view(), expected.view())) << candidate.config.label() << " " << toString(mode);
      }
    }
  }
}

// Three pixels of the last rank's image break the contract inside its block: NaN, negative
// colour, alpha above 1. Every strategy ships them, so every strategy reports them.
TEST(BadInput, InvalidPixelsAreCountedWithTheFirstPosition)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  SceneFrame scene(comm, Width, Height, PixelFormat::RGBA32F, 2, 0, 0);
  const int spoiler = comm.size() - 1;
  int64_t first = -1;
  if (comm.rank() == spoiler)
  {
    float* rgba = reinterpret_cast<float*>(scene.local.view().color);
    int spoiled = 0;
    for (int64_t pixel = 0; pixel < int64_t(Width) * Height && spoiled < 3; ++pixel)
    {
      if (rgba[4 * pixel + 3] > 0.0f)
      {
        first = first < 0 ? pixel : first;
        float* channel = rgba + 4 * pixel;
        (spoiled == 0 ? channel[1] : spoiled == 1 ? channel[0] : channel[3]) =
          spoiled == 0 ? std::numeric_limits<float>::quiet_NaN() : spoiled == 1 ? -0.25f : 1.5f;
        ++spoiled;
      }
    }
    ASSERT_EQ(spoiled, 3) << "the block must show at least three pixels";
  }
  for (Candidate& candidate : candidates)
  {
    const Statistics& statistics = candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
    const PixelAudit audit = statistics.invalidInput;
    const FrameSummary& summary = candidate.strategy->summary();
    EXPECT_EQ(summary.invalidPixelsTotal, 3u) << candidate.config.label();
    EXPECT_EQ(audit.invalidPixels, comm.rank() == spoiler ? 3u : 0u) << candidate.config.label();
    EXPECT_EQ(audit.firstInvalid, comm.rank() == spoiler ? first : -1) << candidate.config.label();
  }
}

// In z-buffer mode four drawn pixels of the last rank's image lose their depth, as a volume's
// would: every strategy counts them on its way through the pixels, in both formats, and no
// background pixel (alpha 0 at depth 1) is counted.
TEST(BadInput, AlphaAtTheFarDepthIsCounted)
{
  Communicator comm(MPI_COMM_WORLD);
  std::vector<Candidate> candidates = makeCandidates(comm, WithReference);
  for (const PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
  {
    SceneFrame scene(comm, Width, Height, format, 2, 0, 0, CompositeMode::ZBuffer);
    const int spoiler = comm.size() - 1;
    if (comm.rank() == spoiler)
    {
      ImageView local = scene.local.view();
      int spoiled = 0;
      for (int64_t pixel = 0; pixel < int64_t(Width) * Height && spoiled < 4; ++pixel)
      {
        if (local.depth[pixel] < 1.0f)
        {
          local.depth[pixel] = 1.0f;
          ++spoiled;
        }
      }
      ASSERT_EQ(spoiled, 4) << "the block must show at least four pixels";
    }
    for (Candidate& candidate : candidates)
    {
      candidate.strategy->composite(scene.frame, scene.local.view(), scene.result.view());
      EXPECT_EQ(candidate.strategy->summary().alphaAtFarDepthTotal, 4u)
        << candidate.config.label() << ", " << toString(format);
      EXPECT_EQ(candidate.strategy->summary().invalidPixelsTotal, 0u) << candidate.config.label();
    }
  }
}

TEST(Determinism, TheSameInputGivesTheSameBitsEveryTime)
{
  Communicator comm(MPI_COMM_WORLD);
  for (const PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
  {
    for (const CompositeMode mode : { CompositeMode::Over, CompositeMode::ZBuffer })
    {
      SceneFrame scene(comm, 211, 97, format, 5, 0, 0, mode);
      for (const StrategyConfig& config : allStrategyConfigs())
      {
        Image first = scene.result;
        auto strategy = createStrategy(config.name, comm, config.options);
        strategy->composite(scene.frame, scene.local.view(), first.view());
        // A second frame through the same strategy, and a third through a fresh one.
        strategy->composite(scene.frame, scene.local.view(), scene.result.view());
        Image third = scene.result;
        createStrategy(config.name, comm, config.options)->composite(scene.frame, scene.local.view(), third.view());
        if (comm.rank() == 0)
        {
          const std::string where = config.label() + " " + toString(format) + " " + toString(mode);
          EXPECT_TRUE(sameColor(first.view(), scene.result.view())) << where;
          EXPECT_TRUE(sameColor(first.view(), third.view())) << where;
          if (mode == CompositeMode::ZBuffer)
          {
            EXPECT_TRUE(sameDepth(first.view(), third.view())) << where;
          }
        }
      }
    }
  }
}
