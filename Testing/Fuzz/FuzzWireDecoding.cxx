// libFuzzer target: a received message of arbitrary bytes read as a sequence of packed spans,
// dense or active-pixel encoded, the way SLIC and the partition strategies read their receive
// buffers. The reader must reject what does not decode and never touch memory outside the message
// or the image (AddressSanitizer watches both).
#include "blend/Accumulate.h"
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
  const int width = 1 + data[3] % 64, height = 4;
  Image image(layout.format, width, height, layout.hasDepth());
  image.clear();
  ImageView view = image.view();
  // Spans as SLIC would read them: one per row, of a length taken from the row's index.
  const uint8_t* wire = data + 4;
  const uint8_t* end = data + size;
  for (int y = 0; y < height && wire; ++y)
  {
    const int x0 = (y * 7) % width, x1 = width;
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
