// The blend kernels against float64 arithmetic.
#include "blend/Blend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace slic;

TEST(Blend, DivideBy255RoundsToNearestForEveryProduct)
{
  for (uint32_t x = 0; x <= 255u * 255u; ++x)
  {
    ASSERT_EQ(divideBy255Rounded(x), uint32_t(std::floor(x / 255.0 + 0.5))) << x;
  }
}

TEST(Blend, RGBA8OverIsWithinHalfALevelOfExactForEveryPremultipliedPair)
{
  // Every front alpha, every front channel at or below it, every back channel.
  std::vector<uint8_t> front, back, out;
  double worst = 0.0;
  for (int fa = 0; fa < 256; ++fa)
  {
    front.clear();
    back.clear();
    for (int fc = 0; fc <= fa; ++fc)
    {
      for (int bc = 0; bc < 256; ++bc)
      {
        front.insert(front.end(), { uint8_t(fc), uint8_t(fc), uint8_t(fc), uint8_t(fa) });
        back.insert(back.end(), { uint8_t(bc), uint8_t(bc), uint8_t(bc), uint8_t(bc) });
      }
    }
    out.resize(front.size());
    blendOver(PixelFormat::RGBA8, front.data(), back.data(), out.data(), front.size() / 4);
    for (size_t i = 0; i < out.size(); ++i)
    {
      const double exact = front[i] + (1.0 - front[(i & ~size_t(3)) + 3] / 255.0) * back[i];
      const double error = std::abs(out[i] - exact);
      worst = std::max(worst, error);
      ASSERT_LE(error, 0.5 + 1e-9) << "front " << int(front[i]) << "/" << fa << " back " << int(back[i]);
    }
  }
  EXPECT_GT(worst, 0.4); // the bound is attained: rounding, not exactness, is what is being tested
}

TEST(Blend, RGBA8OverSaturatesInputThatIsNotPremultiplied)
{
  const uint8_t front[4] = { 200, 200, 200, 10 };
  const uint8_t back[4] = { 250, 250, 250, 250 };
  uint8_t out[4];
  blendOver(PixelFormat::RGBA8, front, back, out, 1);
  EXPECT_EQ(out[0], 255);
  EXPECT_EQ(out[3], 10 + int(std::lround(245.0 * 250 / 255)));
}

TEST(Blend, RGBA32FOverMatchesFloat64AndAliasesSafely)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const size_t count = 10000;
  std::vector<float> front(4 * count), back(4 * count), out(4 * count);
  for (size_t p = 0; p < count; ++p)
  {
    const float fa = unit(random), ba = unit(random);
    for (int c = 0; c < 3; ++c)
    {
      front[4 * p + c] = fa * unit(random);
      back[4 * p + c] = ba * unit(random);
    }
    front[4 * p + 3] = fa;
    back[4 * p + 3] = ba;
  }
  const auto bytes = [](std::vector<float>& v) { return reinterpret_cast<uint8_t*>(v.data()); };
  blendOver(PixelFormat::RGBA32F, bytes(front), bytes(back), bytes(out), count);
  for (size_t i = 0; i < 4 * count; ++i)
  {
    const double exact = double(front[i]) + (1.0 - double(front[(i & ~size_t(3)) + 3])) * double(back[i]);
    ASSERT_NEAR(out[i], exact, 1e-6);
  }
  std::vector<float> inPlace = front;
  blendOver(PixelFormat::RGBA32F, bytes(inPlace), bytes(back), bytes(inPlace), count);
  EXPECT_EQ(inPlace, out);
}

TEST(Blend, RGBA8ChainsOfPiecesAreUnbiasedAndBounded)
{
  // Rounding at every blend keeps long chains centred on the exact value; truncation would drift
  // down by about half a level per blend.
  std::mt19937 random(11);
  std::uniform_int_distribution<int> level(0, 255);
  double signedError = 0.0, truncatedSignedError = 0.0;
  int64_t samples = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const int pieces = 2 + trial % 15;
    uint8_t accum[4], truncated[4];
    double exact[4];
    for (int p = 0; p < pieces; ++p)
    {
      const int a = level(random);
      uint8_t piece[4];
      for (int c = 0; c < 3; ++c)
      {
        piece[c] = uint8_t(std::uniform_int_distribution<int>(0, a)(random));
      }
      piece[3] = uint8_t(a);
      if (p == 0)
      {
        std::copy(piece, piece + 4, accum);
        std::copy(piece, piece + 4, truncated);
        std::copy(piece, piece + 4, exact);
        continue;
      }
      const double transmit = 1.0 - exact[3] / 255.0;
      const uint32_t truncatedTransmit = 255u - truncated[3];
      for (int c = 0; c < 4; ++c)
      {
        exact[c] += transmit * piece[c];
        truncated[c] = uint8_t(truncated[c] + truncatedTransmit * piece[c] / 255u);
      }
      blendOver(PixelFormat::RGBA8, accum, piece, accum, 1);
    }
    // Alpha errors add at most half a level per blend; colour also inherits alpha's error.
    ASSERT_LE(std::abs(accum[3] - exact[3]), 0.5 * (pieces - 1) + 1e-9);
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_LE(std::abs(accum[c] - exact[c]), 1.0 * (pieces - 1) + 1e-9);
      signedError += accum[c] - exact[c];
      truncatedSignedError += truncated[c] - exact[c];
      ++samples;
    }
  }
  EXPECT_LT(std::abs(signedError), 0.1 * std::abs(truncatedSignedError));
  EXPECT_LT(std::abs(signedError / samples), 0.25);
}

TEST(Blend, KeepNearestTakesTheSmallerDepthAndTheHigherColourOnTies)
{
  uint8_t color[16] = { 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 8, 9, 9, 9 };
  float depth[4] = { 0.5f, 0.5f, 0.2f, 0.7f };
  const uint8_t other[16] = { 9, 9, 9, 9, 8, 8, 8, 8, 7, 7, 7, 7, 9, 0, 0, 0 };
  const float otherDepth[4] = { 0.4f, 0.5f, 0.3f, 0.7f };
  keepNearest(PixelFormat::RGBA8, color, depth, other, otherDepth, 4);
  EXPECT_EQ(color[0], 9);
  EXPECT_EQ(color[4], 8);  // tie: 8,8,8,8 is above 2,2,2,2
  EXPECT_EQ(color[8], 3);
  EXPECT_EQ(color[12], 9); // tie: 9,0,0,0 is above 8,9,9,9
  EXPECT_FLOAT_EQ(depth[0], 0.4f);
  EXPECT_FLOAT_EQ(depth[1], 0.5f);
  EXPECT_FLOAT_EQ(depth[2], 0.2f);
}

// Background (colour all zero, depth 1) is the merge's identity, even against colour at depth 1,
// which a renderer leaves where something lies on the far plane: on either side of a tie the
// colour is kept. With the lower colour winning ties, background erased it where a rank sent its
// background (dense spans) and kept it where the rank left background out (active pixels).
TEST(Blend, BackgroundNeverWinsADepthTie)
{
  for (const PixelFormat format : { PixelFormat::RGBA8, PixelFormat::RGBA32F })
  {
    const size_t bytes = colorBytesPerPixel(format);
    std::vector<uint8_t> colour(bytes * 256), background(bytes * 256, 0);
    for (size_t i = 0; i < colour.size(); ++i)
    {
      colour[i] = uint8_t(i % bytes == 0 ? 1 + i / bytes % 255 : (i * 37) % 256); // never all zero
    }
    std::vector<float> far(256, 1.0f);
    std::vector<uint8_t> kept = colour;
    std::vector<float> keptDepth = far;
    keepNearest(format, kept.data(), keptDepth.data(), background.data(), far.data(), 256);
    EXPECT_EQ(kept, colour) << "background merged into colour";
    std::vector<uint8_t> merged = background;
    keepNearest(format, merged.data(), keptDepth.data(), colour.data(), far.data(), 256);
    EXPECT_EQ(merged, colour) << "colour merged into background";
  }
}

// Merging any number of images in any order and grouping gives the same bits: what lets every
// z-buffer strategy equal the reference exactly.
TEST(Blend, KeepNearestIsCommutativeAndAssociativeWithTies)
{
  std::mt19937 random(7);
  constexpr size_t Pixels = 4096, Images = 5;
  std::vector<std::vector<uint8_t>> colors(Images, std::vector<uint8_t>(Pixels * 4));
  std::vector<std::vector<float>> depths(Images, std::vector<float>(Pixels));
  for (size_t i = 0; i < Images; ++i)
  {
    for (auto& byte : colors[i])
    {
      byte = uint8_t(random() % 3); // few distinct values: many ties in colour too
    }
    for (auto& value : depths[i])
    {
      value = float(random() % 4) / 4.0f; // and in depth
    }
  }
  auto mergeInOrder = [&](const std::vector<size_t>& order, std::vector<uint8_t>& color, std::vector<float>& depth)
  {
    color = colors[order[0]];
    depth = depths[order[0]];
    for (size_t i = 1; i < order.size(); ++i)
    {
      keepNearest(PixelFormat::RGBA8, color.data(), depth.data(), colors[order[i]].data(), depths[order[i]].data(), Pixels);
    }
  };
  std::vector<size_t> order{ 0, 1, 2, 3, 4 };
  std::vector<uint8_t> expectedColor, color;
  std::vector<float> expectedDepth, depth;
  mergeInOrder(order, expectedColor, expectedDepth);
  for (int trial = 0; trial < 20; ++trial)
  {
    std::shuffle(order.begin(), order.end(), random);
    mergeInOrder(order, color, depth);
    ASSERT_EQ(color, expectedColor);
    ASSERT_EQ(depth, expectedDepth);
  }
  // A tree: (0 1) (2 (3 4)).
  std::vector<uint8_t> left = colors[0], right = colors[3];
  std::vector<float> leftDepth = depths[0], rightDepth = depths[3];
  keepNearest(PixelFormat::RGBA8, left.data(), leftDepth.data(), colors[1].data(), depths[1].data(), Pixels);
  keepNearest(PixelFormat::RGBA8, right.data(), rightDepth.data(), colors[4].data(), depths[4].data(), Pixels);
  keepNearest(PixelFormat::RGBA8, right.data(), rightDepth.data(), colors[2].data(), depths[2].data(), Pixels);
  keepNearest(PixelFormat::RGBA8, left.data(), leftDepth.data(), right.data(), rightDepth.data(), Pixels);
  EXPECT_EQ(left, expectedColor);
  EXPECT_EQ(leftDepth, expectedDepth);
}
