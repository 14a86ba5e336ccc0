// Message compression: every codec gives back the exact payload for payloads of every kind
// (empty, incompressible, background-heavy packed spans, several blocks), its messages stay within
// the bound both sides compute, and a damaged message is refused, never read past. The filter
// against its byte-by-byte definition, and smooth pixels compressing further than the codec
// alone takes them.
#include "image/MessageCompression.h"

#include <gtest/gtest.h>
#include <lz4.h>
#include <zstd.h>

#include <cmath>
#include <random>
#include <vector>

using namespace slic;

namespace
{
const Compression Codecs[] = { Compression::Off, Compression::LZ4, Compression::Zstd };

std::vector<uint8_t> randomBytes(size_t count, std::mt19937& random)
{
  std::vector<uint8_t> bytes(count);
  for (uint8_t& byte : bytes)
  {
    byte = uint8_t(random());
  }
  return bytes;
}

// Mostly zero with short bursts, as packed volume spans are.
std::vector<uint8_t> sparseBytes(size_t count, std::mt19937& random)
{
  std::vector<uint8_t> bytes(count, 0);
  for (size_t i = 0; i < count; i += 1 + random() % 64)
  {
    bytes[i] = uint8_t(random());
  }
  return bytes;
}

std::vector<uint8_t> roundTrip(MessageCompressor& compressor, const std::vector<uint8_t>& payload)
{
  std::vector<uint8_t> message(compressor.capacity(payload.size()));
  const size_t length = compressor.compress(payload.data(), payload.size(), message.data());
  EXPECT_LE(length, message.size());
  std::vector<uint8_t> out(payload.size() + 1, 0xAB);
  size_t got = 0;
  EXPECT_TRUE(compressor.decompress(message.data(), length, out.data(), payload.size(), &got));
  EXPECT_EQ(got, payload.size());
  EXPECT_EQ(out.back(), 0xAB) << "wrote past the payload";
  out.resize(got);
  return out;
}
} // namespace

TEST(MessageCompression, RoundTripsAreExactForEveryCodecAndPayload)
{
  std::mt19937 random(7);
  for (const Compression codec : Codecs)
  {
    MessageCompressor compressor(codec);
    for (const size_t size : { size_t{ 0 }, size_t{ 1 }, size_t{ 17 }, size_t{ 4096 }, size_t{ 300001 } })
    {
      for (const auto& payload : { randomBytes(size, random), sparseBytes(size, random), std::vector<uint8_t>(size) })
      {
        EXPECT_EQ(roundTrip(compressor, payload), payload) << nameOf(codec) << ", " << size << " bytes";
      }
    }
  }
}

TEST(MessageCompression, SparsePayloadsShrinkAndIncompressibleOnesStayWithinTheBound)
{
  std::mt19937 random(11);
  const std::vector<uint8_t> sparse = sparseBytes(1 << 20, random);
  const std::vector<uint8_t> noise = randomBytes(1 << 20, random);
  for (const Compression codec : { Compression::LZ4, Compression::Zstd })
  {
    MessageCompressor compressor(codec);
    std::vector<uint8_t> message(compressor.capacity(sparse.size()));
    EXPECT_LT(compressor.compress(sparse.data(), sparse.size(), message.data()), sparse.size() / 2) << nameOf(codec);
    EXPECT_LE(compressor.compress(noise.data(), noise.size(), message.data()), compressor.capacity(noise.size()));
    EXPECT_LT(compressor.capacity(noise.size()), noise.size() + 64) << "the bound stays close to the payload";
    EXPECT_EQ(compressor.capacity(0), 0u) << "a message that can hold nothing is not sent, as uncompressed";
  }
}

TEST(MessageCompression, PayloadsOfSeveralBlocksRoundTrip)
{
  std::mt19937 random(3);
  const std::vector<uint8_t> payload = sparseBytes(MessageCompressor::BlockBytes * 2 + 12345, random);
  for (const Compression codec : { Compression::LZ4, Compression::Zstd })
  {
    MessageCompressor compressor(codec);
    EXPECT_TRUE(roundTrip(compressor, payload) == payload) << nameOf(codec);
  }
}

TEST(MessageCompression, DamagedMessagesAreRefused)
{
  std::mt19937 random(5);
  const std::vector<uint8_t> payload = sparseBytes(50000, random);
  for (const Compression codec : { Compression::LZ4, Compression::Zstd })
  {
    MessageCompressor compressor(codec);
    std::vector<uint8_t> message(compressor.capacity(payload.size()));
    const size_t length = compressor.compress(payload.data(), payload.size(), message.data());
    std::vector<uint8_t> out(payload.size());
    size_t got = 0;
    EXPECT_FALSE(compressor.decompress(message.data(), length / 2, out.data(), out.size(), &got)) << "truncated";
    EXPECT_FALSE(compressor.decompress(message.data(), length, out.data(), out.size() - 1, &got)) << "too small";
    EXPECT_FALSE(compressor.decompress(message.data(), 3, out.data(), out.size(), &got)) << "no header";
    std::vector<uint8_t> longer(message.begin(), message.begin() + std::ptrdiff_t(length));
    longer.push_back(0);
    EXPECT_FALSE(compressor.decompress(longer.data(), longer.size(), out.data(), out.size(), &got)) << "trailing";
  }
}

TEST(MessageCompression, TheFilterIsEachBytesDifferenceFromTheOneAStrideBefore)
{
  std::mt19937 random(19);
  for (size_t size = 0; size < 40; ++size)
  {
    for (const size_t extra : { size_t{ 0 }, size_t{ 4096 } })
    {
      const std::vector<uint8_t> payload = randomBytes(size + extra, random);
      std::vector<uint8_t> filtered(payload.size());
      subtractPrevious(payload.data(), payload.size(), filtered.data());
      for (size_t i = 0; i < payload.size(); ++i)
      {
        const uint8_t before = i >= FilterStride ? payload[i - FilterStride] : 0;
        ASSERT_EQ(filtered[i], uint8_t(payload[i] - before)) << "byte " << i << " of " << payload.size();
      }
      addPrevious(filtered.data(), filtered.size());
      ASSERT_EQ(filtered, payload) << payload.size() << " bytes";
    }
  }
}

// RGBA8 pixels that change slowly along a row, as a volume's do: every codec's message is at most
// three quarters of what the codec alone makes of the same payload.
TEST(MessageCompression, SmoothPixelsCompressFurtherThanWithTheCodecAlone)
{
  std::mt19937 random(23);
  std::vector<uint8_t> pixels(1 << 20);
  for (size_t i = 0; i < pixels.size(); ++i)
  {
    const double x = double(i / 4) / 97.0 + double(i % 4);
    pixels[i] = uint8_t(120.0 + 100.0 * std::sin(x) + double(random() % 3));
  }
  std::vector<uint8_t> alone(ZSTD_compressBound(pixels.size()));
  const size_t lz4Alone = size_t(LZ4_compress_default(reinterpret_cast<const char*>(pixels.data()),
    reinterpret_cast<char*>(alone.data()), int(pixels.size()), int(alone.size())));
  const size_t zstdAlone = ZSTD_compress(alone.data(), alone.size(), pixels.data(), pixels.size(), 1);
  for (const Compression codec : { Compression::LZ4, Compression::Zstd })
  {
    MessageCompressor compressor(codec);
    std::vector<uint8_t> message(compressor.capacity(pixels.size()));
    const size_t length = compressor.compress(pixels.data(), pixels.size(), message.data());
    const size_t codecAlone = codec == Compression::LZ4 ? lz4Alone : zstdAlone;
    EXPECT_LE(4 * length, 3 * codecAlone) << nameOf(codec) << ": " << length << " against " << codecAlone;
    EXPECT_EQ(roundTrip(compressor, pixels), pixels) << nameOf(codec);
  }
}

TEST(MessageCompression, NamesRoundTripAndUnknownNamesThrow)
{
  for (const Compression codec : { Compression::Off, Compression::LZ4, Compression::Zstd, Compression::Auto })
  {
    EXPECT_EQ(compressionNamed(nameOf(codec)), codec);
  }
  EXPECT_THROW(compressionNamed("gzip"), std::invalid_argument);
  EXPECT_THROW(MessageCompressor(Compression::Auto), std::invalid_argument);
}
