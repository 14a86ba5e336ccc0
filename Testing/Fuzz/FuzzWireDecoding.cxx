// libFuzzer target: a received message of arbitrary bytes read as a sequence of packed spans,
// dense or active-pixel encoded, and possibly compressed, the way SLIC and the partition
// strategies read their receive buffers. The reader must reject what does not decode and never
// touch memory outside the message, the payload or the image (AddressSanitizer watches all three).
#include "blend/Accumulate.h"
#include "image/MessageCompression.h"
#include "image/RangeCodec.h"

#include <cstdlib>
#include <vector>

using namespace slic;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size < 4)
  {
    return 0;
  }
  const PixelLayout layout{ data[0] % 2 ? PixelFormat::RGBA32F : PixelFormat::RGBA8,
    data[1] % 2 ? CompositeMode::ZBuffer : CompositeMode::Over };
  const RangeCodec codec(layout, data[2] % 4 != 0);
  // With data[3]'s top bit, one row past 65,535 pixels, whose records count in uint32.
  const bool wide = data[3] & 0x80;
  const int width = (wide ? 65536 : 1) + data[3] % 64, height = wide ? 1 : 4;
  Image image(layout.format, width, height, layout.hasDepth());
  image.clear();
  ImageView view = image.view();
  // Spans as SLIC would read them: one per row, of a length taken from the row's index.
  const auto spanStart = [&](int y) { return (y * 7) % width; };
  const uint8_t* wire = data + 4;
  const uint8_t* end = data + size;
  // A compressed message is first decompressed into a payload of the capacity its spans bound.
  const Compression compression = Compression(data[2] / 4 % 3);
  std::vector<uint8_t> payload;
  if (compression != Compression::Off)
  {
    size_t capacity = 0;
    for (int y = 0; y < height; ++y)
    {
      capacity += codec.capacity(width - spanStart(y));
    }
    payload.resize(capacity);
    MessageCompressor compressor(compression);
    size_t length = 0;
    if (!compressor.decompress(wire, size_t(end - wire), payload.data(), capacity, &length))
    {
      return 0;
    }
    // Exactly the bytes that arrived, so that AddressSanitizer sees a read past them.
    payload = std::vector<uint8_t>(payload.begin(), payload.begin() + std::ptrdiff_t(length));
    wire = payload.data();
    end = payload.data() + payload.size();
  }
  for (int y = 0; y < height && wire; ++y)
  {
    const int x0 = spanStart(y), x1 = width;
    const size_t pixel = size_t(y) * size_t(width) + size_t(x0);
    const uint8_t* next = accumulatePacked(codec, wire, end, size_t(x1 - x0),
      view.color + pixel * layout.colorBytes(), layout.hasDepth() ? view.depth + pixel : nullptr, y % 2 == 0);
    if (next && (next < wire || next > end))
    {
      std::abort(); // a reader that claims to have read past the message
    }
    wire = next;
  }
  return 0;
}
