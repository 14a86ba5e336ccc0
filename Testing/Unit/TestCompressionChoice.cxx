// Auto compression's choice from frame summaries alone: it measures every codec, then keeps the
// one whose frames moved their bytes fastest, on slow links and on fast ones, and measures again.
#include "strategy/CompressionChoice.h"

#include <gtest/gtest.h>

#include <map>

using namespace slic;

namespace
{
// The summary of a frame that moved `payload` bytes as `wire` bytes: its slowest rank's exchange
// took `exchange` seconds, of which `codec` compressing and decompressing.
FrameSummary frameThatTook(double exchange, uint64_t payload, uint64_t wire, double codec)
{
  FrameSummary summary;
  summary.maxSeconds.exchange = exchange;
  summary.payloadBytesSentTotal = payload;
  summary.bytesSentTotal = wire;
  summary.codecSecondsMaxRank = codec;
  return summary;
}

using Link = std::map<Compression, FrameSummary>; // each codec's frame, as it runs on one link

// 1 MB of packed spans on a 100 Mbit/s link: about 84 ms as it is; the codecs halve the bytes or
// better for a few milliseconds of their own.
Link slowLink()
{
  const uint64_t payload = 1000000;
  return { { Compression::Off, frameThatTook(0.084, payload, payload, 0.0) },
    { Compression::LZ4, frameThatTook(0.050, payload, 560000, 0.003) },
    { Compression::Zstd, frameThatTook(0.040, payload, 500000, 0.004) } };
}

// Shared memory: the bytes move in a millisecond, and most of a frame's exchange is waiting for
// slower peers. Compression only adds its own time, though the wire bytes halve.
Link fastLink()
{
  const uint64_t payload = 1000000;
  return { { Compression::Off, frameThatTook(0.010, payload, payload, 0.0) },
    { Compression::LZ4, frameThatTook(0.013, payload, 560000, 0.003) },
    { Compression::Zstd, frameThatTook(0.015, payload, 500000, 0.005) } };
}

// A link where the two codecs' frames take `lz4` and `zstd` seconds, and frames without one 84 ms.
Link linkWhereCodecsTake(double lz4, double zstd)
{
  const uint64_t payload = 1000000;
  return { { Compression::Off, frameThatTook(0.084, payload, payload, 0.0) },
    { Compression::LZ4, frameThatTook(lz4, payload, 560000, 0.003) },
    { Compression::Zstd, frameThatTook(zstd, payload, 500000, 0.004) } };
}

// Runs frames on link from frame to frame `until`, and returns the codec the last one used.
Compression runOn(CompressionChoice& choice, const Link& link, int& frame, int until)
{
  Compression used = Compression::Off;
  for (; frame < until; ++frame)
  {
    used = choice.forNextFrame();
    choice.learn(used, link.at(used));
  }
  return used;
}
} // namespace

TEST(CompressionChoice, CompressesOnASlowLink)
{
  CompressionChoice choice(Compression::Auto);
  int frame = 0;
  EXPECT_EQ(runOn(choice, slowLink(), frame, 10), Compression::Zstd);
}

TEST(CompressionChoice, KeepsOffWhereTheCodecCostsMoreThanItSaves)
{
  CompressionChoice choice(Compression::Auto);
  int frame = 0;
  EXPECT_EQ(runOn(choice, fastLink(), frame, 10), Compression::Off);
}

// A fixed option is used as it is, whatever the frames show.
TEST(CompressionChoice, AFixedOptionIsKept)
{
  CompressionChoice choice(Compression::LZ4);
  for (int frame = 0; frame < 5; ++frame)
  {
    EXPECT_EQ(choice.forNextFrame(), Compression::LZ4);
    choice.learn(Compression::LZ4, frameThatTook(1.0, 1000, 1000, 0.5));
  }
}

// The link may change speed: every RemeasureEvery frames each codec runs once more, and the choice
// follows what those frames show.
TEST(CompressionChoice, MeasuresAgainAndFollowsALinkThatChanges)
{
  CompressionChoice choice(Compression::Auto);
  int frame = 0;
  runOn(choice, slowLink(), frame, 10);
  EXPECT_EQ(choice.forNextFrame(), Compression::Zstd);
  // Until the next measuring frames, only zstd's own figures change, and it stays.
  while (frame < CompressionChoice::RemeasureEvery)
  {
    EXPECT_EQ(runOn(choice, fastLink(), frame, frame + 1), Compression::Zstd) << "frame " << frame;
  }
  runOn(choice, fastLink(), frame, 2 * CompressionChoice::RemeasureEvery - 1);
  EXPECT_EQ(choice.forNextFrame(), Compression::Off);
}

// The first choice is the fastest codec, whatever its place in the order of the probes: the
// hysteresis holds a codec in use, not an order.
TEST(CompressionChoice, TheFirstChoiceIsTheFastestEvenByLittle)
{
  CompressionChoice zstdFaster(Compression::Auto);
  int frame = 0;
  EXPECT_EQ(runOn(zstdFaster, linkWhereCodecsTake(0.050, 0.047), frame, 10), Compression::Zstd);
  CompressionChoice lz4Faster(Compression::Auto);
  frame = 0;
  EXPECT_EQ(runOn(lz4Faster, linkWhereCodecsTake(0.047, 0.050), frame, 10), Compression::LZ4);
}

// Once chosen, a codec stays through one slow frame, and through a slowdown that leaves another
// codec less than 10% ahead; it is left when its frames stay slower than that.
TEST(CompressionChoice, ACodecInUseIsLeftOnlyForOneClearlyFaster)
{
  CompressionChoice choice(Compression::Auto);
  int frame = 0;
  ASSERT_EQ(runOn(choice, linkWhereCodecsTake(0.050, 0.040), frame, 10), Compression::Zstd);
  EXPECT_EQ(runOn(choice, linkWhereCodecsTake(0.050, 0.060), frame, 11), Compression::Zstd);
  EXPECT_EQ(runOn(choice, linkWhereCodecsTake(0.050, 0.040), frame, 12), Compression::Zstd);
  EXPECT_EQ(choice.forNextFrame(), Compression::Zstd) << "after one slow frame";
  EXPECT_EQ(runOn(choice, linkWhereCodecsTake(0.050, 0.054), frame, 20), Compression::Zstd);
  EXPECT_EQ(choice.forNextFrame(), Compression::Zstd) << "LZ4 estimated 7% faster";
  runOn(choice, linkWhereCodecsTake(0.050, 0.060), frame, 23);
  EXPECT_EQ(choice.forNextFrame(), Compression::LZ4) << "LZ4 estimated 17% faster";
}

// A codec that two stalled frames made look slow is left, and runs again RecheckAfter frames later:
// where its frames are fast again, the choice returns to it rather than waiting for the next
// measuring frames.
TEST(CompressionChoice, ACodecLeftAfterAStallIsTriedAgainSoon)
{
  CompressionChoice choice(Compression::Auto);
  int frame = 0;
  const Link normal = linkWhereCodecsTake(0.050, 0.040);
  ASSERT_EQ(runOn(choice, normal, frame, 10), Compression::Zstd);
  runOn(choice, linkWhereCodecsTake(0.050, 0.200), frame, 12);
  ASSERT_EQ(choice.forNextFrame(), Compression::LZ4) << "zstd's median took the stall";
  const int switched = frame;
  bool recheckedZstd = false;
  for (; frame < switched + CompressionChoice::RecheckAfter; ++frame)
  {
    const Compression used = choice.forNextFrame();
    recheckedZstd = recheckedZstd || used == Compression::Zstd;
    choice.learn(used, normal.at(used));
  }
  EXPECT_TRUE(recheckedZstd) << "zstd runs again within RecheckAfter frames of the switch";
  EXPECT_EQ(choice.forNextFrame(), Compression::Zstd) << "and is chosen again";
  EXPECT_EQ(runOn(choice, normal, frame, 30), Compression::Zstd);
}
