#include "image/PixelAudit.h"

#include <cmath>

namespace slic
{
namespace
{
bool validColor(const float* rgba)
{
  // Written so that NaN fails every comparison and so every test.
  return rgba[0] >= 0.0f && rgba[1] >= 0.0f && rgba[2] >= 0.0f && rgba[3] >= 0.0f && rgba[3] <= 1.0f;
}

bool validDepth(float depth)
{
  return depth >= 0.0f && depth <= 1.0f;
}
} // namespace

void auditPixels(const ConstImageView& image, const PixelLayout& layout, PixelRange range, PixelAudit& audit)
{
  const bool floats = layout.format == PixelFormat::RGBA32F;
  if (!floats && !layout.hasDepth())
  {
    return;
  }
  const float* color = reinterpret_cast<const float*>(image.color);
  for (int64_t pixel = range.begin; pixel < range.end; ++pixel)
  {
    const bool colorOk = !floats || validColor(color + 4 * pixel);
    const bool depthOk = !layout.hasDepth() || validDepth(image.depth[pixel]);
    if (!colorOk || !depthOk)
    {
      audit.record(pixel);
    }
  }
}

} // namespace slic
