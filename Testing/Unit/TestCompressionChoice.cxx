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

struct Link
{
  // Each codec's frame, as it would run on this link.
  std::map<Compression, FrameSummary> frames;
};

// The codec auto settles on after its measuring frames, run on link.
Compression settledChoice(const Link& link)
{
  CompressionChoice choice(Compression::Auto);
  Compression used = Compression::Off;
  for (int frame = 0; frame < 10; ++frame)
  {
    used = choice.forNextFrame();
    choice.learn(used, link.frames.at(used));
  }
  return used;
}
} // namespace

// 1 MB of packed spans on a 100 Mbit/s link: about 84 ms as it is, and zstd halves the bytes for
// 4 ms of codec time.
TEST(CompressionChoice, CompressesOnASlowLink)
{
  const uint64_t payload = 1000000;
  Link slow;
  slow.frames[Compression::Off] = frameThatTook(0.084, payload, payload, 0.0);
  slow.frames[Compression::LZ4] = frameThatTook(0.050, payload, 560000, 0.003);
  slow.frames[Compression::Zstd] = frameThatTook(0.040, payload, 500000, 0.004);
  EXPECT_EQ(settledChoice(slow), Compression::Zstd);
}

// Shared memory: the bytes move in a millisecond, and most of a frame's exchange is waiting for
// slower peers. Compression only adds its own time, though the wire bytes halve.
TEST(CompressionChoice, KeepsOffWhereTheCodecCostsMoreThanItSaves)
{
  const uint64_t payload = 1000000;
  Link fast;
  fast.frames[Compression::Off] = frameThatTook(0.010, payload, payload, 0.0);
  fast.frames[Compression::LZ4] = frameThatTook(0.013, payload, 560000, 0.003);
  fast.frames[Compression::Zstd] = frameThatTook(0.015, payload, 500000, 0.005);
  EXPECT_EQ(settledChoice(fast), Compression::Off);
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
  const uint64_t payload = 1000000;
  CompressionChoice choice(Compression::Auto);
  std::map<Compression, FrameSummary> slow = {
    { Compression::Off, frameThatTook(0.084, payload, payload, 0.0) },
    { Compression::LZ4, frameThatTook(0.050, payload, 560000, 0.003) },
    { Compression::Zstd, frameThatTook(0.040, payload, 500000, 0.004) } };
  std::map<Compression, FrameSummary> fast = {
    { Compression::Off, frameThatTook(0.010, payload, payload, 0.0) },
    { Compression::LZ4, frameThatTook(0.013, payload, 560000, 0.003) },
    { Compression::Zstd, frameThatTook(0.015, payload, 500000, 0.005) } };
  int frame = 0;
  for (; frame < 10; ++frame)
  {
    const Compression used = choice.forNextFrame();
    choice.learn(used, slow.at(used));
  }
  EXPECT_EQ(choice.forNextFrame(), Compression::Zstd);
  // Until the next measuring frames, only zstd's own figures change, and it stays.
  for (; frame < CompressionChoice::RemeasureEvery; ++frame)
  {
    const Compression used = choice.forNextFrame();
    EXPECT_EQ(used, Compression::Zstd) << "frame " << frame;
    choice.learn(used, fast.at(used));
  }
  for (; frame < 2 * CompressionChoice::RemeasureEvery - 1; ++frame)
  {
    const Compression used = choice.forNextFrame();
    choice.learn(used, fast.at(used));
  }
  EXPECT_EQ(choice.forNextFrame(), Compression::Off);
}
