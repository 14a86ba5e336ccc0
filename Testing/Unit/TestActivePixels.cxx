// Active-pixel encoding: round trips of random run patterns in every layout, the capacity bound,
// and rejection of every malformed or truncated encoding without reading outside it; trimmed ends
// against a brute-force search for the first and last data pixel.
#include "blend/Accumulate.h"
#include "RandomCases.h"
#include "geometry/Projection.h"
#include "image/ActivePixels.h"
#include "image/DrawnRegion.h"
#include "image/RangeCodec.h"
#include "strategy/PartitionExchange.h"
#include "strategy/RadixKStrategy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <numeric>
#include <random>

using namespace slic;

namespace
{
const PixelLayout Layouts[] = { { PixelFormat::RGBA8, CompositeMode::Over },
  { PixelFormat::RGBA32F, CompositeMode::Over }, { PixelFormat::RGBA8, CompositeMode::ZBuffer },
  { PixelFormat::RGBA32F, CompositeMode::ZBuffer } };

// A random image whose pixels come in runs of background and data, longest runs 1 to 40.
Image randomRuns(const PixelLayout& layout, int width, std::mt19937& random)
{
  Image image(layout.format, width, 1, layout.hasDepth());
  image.clear();
  ImageView view = image.view();
  const int longest = 1 + int(random() % 40);
  bool active = random() % 2;
  for (int x = 0; x < width;)
  {
    const int run = 1 + int(random() % unsigned(longest));
    for (int i = x; i < std::min(width, x + run) && active; ++i)
    {
      // In z-buffer mode data is also a colourless pixel nearer than far, or a coloured one at far.
      const bool colorless = layout.hasDepth() && random() % 4 == 0;
      if (!colorless)
      {
        view.colorAt(i, 0)[random() % layout.colorBytes()] = uint8_t(1 + random() % 200);
      }
      if (layout.hasDepth())
      {
        view.depth[i] = colorless || random() % 3 ? float(random() % 1000) / 1000.0f : 1.0f;
      }
    }
    x += run;
    active = !active;
  }
  return image;
}

// An exactly sized heap copy, so that a read past its end is a read past an allocation.
std::unique_ptr<uint8_t[]> exactCopy(const uint8_t* bytes, size_t size)
{
  std::unique_ptr<uint8_t[]> copy(new uint8_t[std::max<size_t>(size, 1)]);
  if (size > 0)
  {
    std::memcpy(copy.get(), bytes, size);
  }
  return copy;
}
} // namespace

TEST(ActivePixels, RoundTripsEveryLayoutWithinTheCapacity)
{
  std::mt19937 random(11);
  for (const PixelLayout& layout : Layouts)
  {
    for (int trial = 0; trial < 300; ++trial)
    {
      const int width = 1 + int(random() % 300);
      const Image image = randomRuns(layout, width, random);
      const ConstImageView view = image.view();
      std::vector<uint8_t> wire(activePixelCapacity(size_t(width), layout));
      const RangeCodec codec(layout, true);
      const uint8_t* end = codec.pack(view, { 0, width }, wire.data());
      ASSERT_LE(size_t(end - wire.data()), wire.size());

      Image decoded(layout.format, width, 1, layout.hasDepth());
      ImageView out = decoded.view();
      ASSERT_EQ(accumulatePacked(codec, wire.data(), end, size_t(width), out.color, out.depth, true), end);
      ASSERT_EQ(std::memcmp(out.color, view.color, view.colorBytes), 0);
      if (layout.hasDepth())
      {
        ASSERT_EQ(std::memcmp(out.depth, view.depth, size_t(width) * sizeof(float)), 0);
      }
    }
  }
}

// A pixel is background when its colour is all zero bits and, in z-buffer mode, its depth is 1.
bool isBackgroundPixel(const ConstImageView& view, const PixelLayout& layout, int x);

// The fewest bytes records can carry width pixels in, from the pixels one by one: the first
// record's header, every data pixel, and for each gap after a data pixel (between data, or at the
// end) whichever is smaller, a new record's header or the gap's pixels sent as data. A header is
// two uint16 counts up to 65,535 pixels, two uint32 counts beyond.
size_t fewestRecordBytes(const ConstImageView& view, const PixelLayout& layout, int width)
{
  const size_t header = width <= 65535 ? 4 : 8;
  size_t bytes = header;
  int x = 0;
  while (x < width && isBackgroundPixel(view, layout, x))
  {
    ++x;
  }
  while (x < width)
  {
    int gapStart = x;
    while (x < width && !isBackgroundPixel(view, layout, x))
    {
      ++x;
    }
    bytes += size_t(x - gapStart) * layout.wireBytes();
    gapStart = x;
    while (x < width && isBackgroundPixel(view, layout, x))
    {
      ++x;
    }
    bytes += std::min(header, size_t(x - gapStart) * layout.wireBytes());
  }
  return bytes;
}

// Every encoding is the smallest the format allows, in every layout, with uint16 counts and, past
// 65,535 pixels, uint32 counts; and it decodes to the pixels themselves.
TEST(ActivePixels, EncodingIsTheFewestBytesTheRecordsAllow)
{
  std::mt19937 random(13);
  const int wide[] = { 65535, 65536, 70001 };
  for (const PixelLayout& layout : Layouts)
  {
    for (int trial = 0; trial < 306; ++trial)
    {
      const int width = trial < 300 ? 1 + int(random() % 300) : wide[trial % 3];
      const Image image = randomRuns(layout, width, random);
      const ConstImageView view = image.view();
      const RangeCodec codec(layout, true);
      std::vector<uint8_t> wire(codec.capacity(width));
      const uint8_t* end = codec.pack(view, { 0, width }, wire.data());
      ASSERT_EQ(size_t(end - wire.data()), fewestRecordBytes(view, layout, width)) << "width " << width;

      Image decoded(layout.format, width, 1, layout.hasDepth());
      ImageView out = decoded.view();
      ASSERT_EQ(accumulatePacked(codec, wire.data(), end, size_t(width), out.color, out.depth, true), end);
      ASSERT_EQ(std::memcmp(out.color, view.color, view.colorBytes), 0) << "width " << width;
      if (layout.hasDepth())
      {
        ASSERT_EQ(std::memcmp(out.depth, view.depth, size_t(width) * sizeof(float)), 0);
      }
    }
  }
}

// A pixel is background when its colour is all zero bits and, in z-buffer mode, its depth is 1.
bool isBackgroundPixel(const ConstImageView& view, const PixelLayout& layout, int x)
{
  const uint8_t* pixel = view.colorAt(x, 0);
  const bool clear = std::all_of(pixel, pixel + layout.colorBytes(), [](uint8_t byte) { return byte == 0; });
  return clear && (!layout.hasDepth() || view.depth[x] == 1.0f);
}

// Trimmed ends against the first and last non-background pixel found one by one: the bytes are
// those pixels and one or two headers, the decode is the range itself, and the capacity holds.
TEST(TrimmedEnds, KeepExactlyWhatLiesBetweenTheFirstAndLastDataPixel)
{
  std::mt19937 random(17);
  for (const PixelLayout& layout : Layouts)
  {
    for (int trial = 0; trial < 400; ++trial)
    {
      const int width = 1 + int(random() % 300);
      Image image = randomRuns(layout, width, random);
      if (trial % 5 == 0)
      {
        image.clear(); // all background: one record, no pixels
      }
      const ConstImageView view = image.view();
      int first = 0, last = width - 1;
      while (first < width && isBackgroundPixel(view, layout, first))
      {
        ++first;
      }
      while (last >= first && isBackgroundPixel(view, layout, last))
      {
        --last;
      }
      const size_t kept = first < width ? size_t(last - first + 1) : 0;
      const size_t headers = first == width ? 1 : last < width - 1 ? 2 : 1;

      const RangeCodec codec(layout, RangeEncoding::TrimmedEnds);
      std::vector<uint8_t> wire(codec.capacity(width));
      const uint8_t* end = codec.pack(view, { 0, width }, wire.data());
      ASSERT_EQ(size_t(end - wire.data()), headers * recordHeaderBytes(size_t(width)) + kept * layout.wireBytes())
        << "width " << width << ", data pixels " << first << " to " << last;
      ASSERT_LE(size_t(end - wire.data()), wire.size());

      Image decoded(layout.format, width, 1, layout.hasDepth());
      std::memset(decoded.view().color, 0x5a, decoded.view().colorBytes); // what a decode must overwrite
      ImageView out = decoded.view();
      if (layout.hasDepth())
      {
        std::fill(out.depth, out.depth + width, 0.375f);
      }
      ASSERT_EQ(accumulatePacked(codec, wire.data(), end, size_t(width), out.color, out.depth, true), end);
      ASSERT_EQ(std::memcmp(out.color, view.color, view.colorBytes), 0) << "width " << width;
      if (layout.hasDepth())
      {
        ASSERT_EQ(std::memcmp(out.depth, view.depth, size_t(width) * sizeof(float)), 0);
      }
      // Truncations are refused: every cut in the first header, then cuts spaced further apart.
      for (size_t cut = 0; cut < size_t(end - wire.data()); cut += 1 + cut / 8)
      {
        const auto copy = exactCopy(wire.data(), cut);
        ASSERT_EQ(skipActivePixels(copy.get(), copy.get() + cut, size_t(width), layout), nullptr) << "cut " << cut;
      }
    }
  }
}

// The background scans from either end, fast path and readable loop, against a pixel-by-pixel count.
TEST(Background, LeadingAndTrailingCountsMatchPixelByPixel)
{
  std::mt19937 random(29);
  for (const PixelLayout& layout : Layouts)
  {
    for (int trial = 0; trial < 400; ++trial)
    {
      const int width = 1 + int(random() % 70);
      Image image = randomRuns(layout, width, random);
      if (trial % 7 == 0)
      {
        image.clear();
      }
      const ConstImageView view = image.view();
      size_t lead = 0, trail = 0;
      while (lead < size_t(width) && isBackgroundPixel(view, layout, int(lead)))
      {
        ++lead;
      }
      while (trail < size_t(width) && isBackgroundPixel(view, layout, width - 1 - int(trail)))
      {
        ++trail;
      }
      const float* depth = layout.hasDepth() ? view.depth : nullptr;
      ASSERT_EQ(leadingBackground(view.color, depth, size_t(width), layout), lead) << "width " << width;
      ASSERT_EQ(trailingBackground(view.color, depth, size_t(width), layout), trail) << "width " << width;
      // The readable loops that the word-wise scans replace.
      ASSERT_EQ(detail::stretch(view.color, depth, 0, size_t(width), layout, true), lead);
      ASSERT_EQ(detail::backgroundBefore(view.color, depth, 0, size_t(width), layout), trail);
    }
  }
}

// The drawn region against every pixel of the scanned footprint: random hulls, margins, sizes and
// images, in every layout (z-buffer data includes colourless pixels nearer than far).
TEST(DrawnRegion, IsTheRectangleAroundEveryDataPixelOfTheFootprint)
{
  slic::testing::RandomCaseGenerator generator(404);
  std::mt19937 random(31);
  for (int trial = 0; trial < 400; ++trial)
  {
    const PixelLayout& layout = Layouts[trial % 4];
    const slic::testing::RandomCase c = generator.next(90 * 90);
    Footprint scanned;
    scanned.rasterize(projectBox(c.boxes[0], c.viewProjection, c.width, c.height), c.width, c.height, c.margin,
      { 0, c.height });
    Image image(layout.format, c.width, c.height, layout.hasDepth());
    image.clear();
    const ImageView view = image.view();
    const int data = int(random() % 4); // none, sparse, dense or everywhere
    for (int64_t pixel = 0; pixel < int64_t(c.width) * c.height; ++pixel)
    {
      if (data == 0 || (data == 1 && random() % 50 != 0) || (data == 2 && random() % 3 == 0))
      {
        continue;
      }
      if (layout.hasDepth() && random() % 4 == 0)
      {
        view.depth[pixel] = 0.5f; // no colour, but nearer than far
        continue;
      }
      view.color[size_t(pixel) * layout.colorBytes() + random() % layout.colorBytes()] = uint8_t(1 + random() % 9);
    }
    PixelRect expected{ c.width, c.height, 0, 0 };
    for (int y = scanned.rows().begin; y < scanned.rows().end; ++y)
    {
      for (int x = scanned.row(y).x0; x < scanned.row(y).x1; ++x)
      {
        const uint8_t* pixel = view.colorAt(x, y);
        const bool clear = std::all_of(pixel, pixel + layout.colorBytes(), [](uint8_t byte) { return byte == 0; });
        if (!clear || (layout.hasDepth() && *view.depthAt(x, y) != 1.0f))
        {
          expected = { std::min(expected.x0, x), std::min(expected.y0, y), std::max(expected.x1, x + 1),
            std::max(expected.y1, y + 1) };
        }
      }
    }
    const PixelRect found = drawnRegion(view, layout, scanned);
    if (expected.isEmpty())
    {
      ASSERT_TRUE(found.isEmpty()) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(found == expected) << "trial " << trial << ": " << found.x0 << "," << found.y0 << " to " << found.x1
                                   << "," << found.y1 << " where " << expected.x0 << "," << expected.y0 << " to "
                                   << expected.x1 << "," << expected.y1;
  }
}

// Colour at the far depth, which the VTK layer refuses (a volume composited by depth): there the
// nearest-depth merge prefers background, so leaving background out would not be exact.
Image withDataNearerThanFar(Image image, const PixelLayout& layout)
{
  const ImageView view = image.view();
  for (int x = 0; layout.hasDepth() && x < view.width; ++x)
  {
    const uint8_t* pixel = view.colorAt(x, 0);
    const bool data = std::any_of(pixel, pixel + layout.colorBytes(), [](uint8_t byte) { return byte != 0; });
    view.depth[x] = data ? std::min(view.depth[x], 0.999f) : view.depth[x];
  }
  return image;
}

// Blending a trimmed piece behind others gives what blending the dense piece gives.
TEST(TrimmedEnds, BlendBehindLikeTheDenseRange)
{
  std::mt19937 random(23);
  for (const PixelLayout& layout : Layouts)
  {
    for (int trial = 0; trial < 100; ++trial)
    {
      const int width = 1 + int(random() % 200);
      const Image front = withDataNearerThanFar(randomRuns(layout, width, random), layout);
      const Image back = withDataNearerThanFar(randomRuns(layout, width, random), layout);
      Image viaDense = front, viaTrimmed = front;
      for (const RangeEncoding encoding : { RangeEncoding::Dense, RangeEncoding::TrimmedEnds })
      {
        const RangeCodec codec(layout, encoding);
        std::vector<uint8_t> wire(codec.capacity(width));
        const uint8_t* end = codec.pack(back.view(), { 0, width }, wire.data());
        ImageView out = (encoding == RangeEncoding::Dense ? viaDense : viaTrimmed).view();
        ASSERT_EQ(accumulatePacked(codec, wire.data(), end, size_t(width), out.color, out.depth, false), end);
      }
      ASSERT_EQ(std::memcmp(viaDense.view().color, viaTrimmed.view().color, viaDense.view().colorBytes), 0);
      if (layout.hasDepth())
      {
        ASSERT_EQ(std::memcmp(viaDense.view().depth, viaTrimmed.view().depth, size_t(width) * sizeof(float)), 0);
      }
    }
  }
}

TEST(ActivePixels, WorstCaseAlternationFitsTheCapacity)
{
  for (const PixelLayout& layout : Layouts)
  {
    for (int width : { 1, 2, 3, 4, 5, 100, 101 })
    {
      for (int phase : { 0, 1 })
      {
        Image image(layout.format, width, 1, layout.hasDepth());
        image.clear();
        for (int x = phase; x < width; x += 2)
        {
          image.view().colorAt(x, 0)[0] = 1;
        }
        std::vector<uint8_t> wire(activePixelCapacity(size_t(width), layout));
        const uint8_t* end = encodeActivePixels(image.view().color, image.view().depth, size_t(width), layout, wire.data());
        EXPECT_LE(size_t(end - wire.data()), wire.size()) << width << " phase " << phase;
      }
    }
  }
}

TEST(ActivePixels, RejectsEveryTruncationAndCorruptHeaders)
{
  std::mt19937 random(5);
  for (const PixelLayout& layout : Layouts)
  {
    const int width = 97;
    const Image image = randomRuns(layout, width, random);
    std::vector<uint8_t> wire(activePixelCapacity(size_t(width), layout));
    const size_t size =
      size_t(encodeActivePixels(image.view().color, image.view().depth, size_t(width), layout, wire.data()) - wire.data());
    for (size_t cut = 0; cut < size; ++cut)
    {
      const auto copy = exactCopy(wire.data(), cut);
      EXPECT_EQ(skipActivePixels(copy.get(), copy.get() + cut, size_t(width), layout), nullptr) << "cut at " << cut;
    }
    // A first record that claims too many pixels, or none (a width this small has uint16 counts).
    ASSERT_EQ(recordHeaderBytes(size_t(width)), 2 * sizeof(uint16_t));
    for (const uint16_t header : { uint16_t(width + 1), uint16_t(0) })
    {
      auto copy = exactCopy(wire.data(), size);
      const uint16_t words[2] = { header, 0 };
      std::memcpy(copy.get(), words, sizeof(words));
      EXPECT_EQ(skipActivePixels(copy.get(), copy.get() + size, size_t(width), layout), nullptr);
    }
    const auto whole = exactCopy(wire.data(), size);
    EXPECT_EQ(skipActivePixels(whole.get(), whole.get() + size, size_t(width), layout), whole.get() + size);
  }
}

TEST(ActivePixels, ArbitraryBytesAreRejectedOrStayInBounds)
{
  std::mt19937 random(3);
  const PixelLayout layout{ PixelFormat::RGBA8, CompositeMode::Over };
  int accepted = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const size_t size = random() % 64;
    std::vector<uint8_t> bytes(size);
    for (auto& byte : bytes)
    {
      byte = uint8_t(random() % 4); // small values make plausible headers
    }
    const auto copy = exactCopy(bytes.data(), size);
    const size_t count = random() % 12;
    const uint8_t* end = skipActivePixels(copy.get(), copy.get() + size, count, layout);
    ASSERT_TRUE(end == nullptr || (end >= copy.get() && end <= copy.get() + size));
    accepted += end != nullptr;
  }
  EXPECT_GT(accepted, 0);
}

TEST(Partition, PartsTileTheRangeInOrder)
{
  for (int64_t count : { 0, 1, 7, 1000, 1023 })
  {
    for (int parts = 1; parts <= 17; ++parts)
    {
      int64_t next = 5;
      for (int i = 0; i < parts; ++i)
      {
        const PixelRange part = partOf({ 5, 5 + count }, parts, i);
        ASSERT_EQ(part.begin, next);
        ASSERT_LE(part.count(), count / parts + 1);
        ASSERT_GE(part.count(), count / parts);
        next = part.end;
      }
      ASSERT_EQ(next, 5 + count);
    }
  }
}

TEST(Partition, RadixFactorsMultiplyToTheRankCountAndStayWithinK)
{
  for (int k : { 2, 3, 4, 8, 16 })
  {
    for (int ranks = 1; ranks <= 130; ++ranks)
    {
      const std::vector<int> factors = radixKFactors(ranks, k);
      ASSERT_EQ(std::accumulate(factors.begin(), factors.end(), 1, std::multiplies<int>()), ranks);
      for (int factor : factors)
      {
        const bool prime = [&] { for (int d = 2; d * d <= factor; ++d) if (factor % d == 0) return false; return true; }();
        ASSERT_TRUE(factor <= k || prime) << ranks << " ranks, k = " << k;
        ASSERT_GE(factor, 2);
      }
    }
  }
  EXPECT_EQ(radixKFactors(64, 8), (std::vector<int>{ 8, 8 }));
  EXPECT_EQ(radixKFactors(16, 2), (std::vector<int>{ 2, 2, 2, 2 }));
  EXPECT_EQ(radixKFactors(11, 8), (std::vector<int>{ 11 }));
  EXPECT_EQ(radixKFactors(12, 8), (std::vector<int>{ 6, 2 }));
  EXPECT_THROW(radixKFactors(4, 1), std::invalid_argument);
}

TEST(Partition, RadixPiecesTileTheImage)
{
  for (int ranks : { 1, 5, 6, 12, 16 })
  {
    const std::vector<int> factors = radixKFactors(ranks, 4);
    int64_t covered = 0;
    for (int v = 0; v < ranks; ++v)
    {
      const PixelRange piece = radixPiece({ 0, 1000 }, factors, v);
      covered += piece.count();
      for (int w = 0; w < v; ++w)
      {
        const PixelRange other = radixPiece({ 0, 1000 }, factors, w);
        ASSERT_TRUE(piece.end <= other.begin || other.end <= piece.begin || piece.isEmpty());
      }
    }
    EXPECT_EQ(covered, 1000);
  }
}
