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

bool hasAlpha(const ConstImageView& image, bool floats, int64_t pixel)
{
  return floats ? reinterpret_cast<const float*>(image.color)[4 * pixel + 3] != 0.0f
                : image.color[4 * pixel + 3] != 0;
}
} // namespace

void auditPixels(const ConstImageView& image, const PixelLayout& layout, PixelRange range, PixelAudit& audit)
{
  const bool floats = layout.format == PixelFormat::RGBA32F;
  const bool depth = layout.hasDepth();
  if (!floats && !depth)
  {
    return;
  }
  const float* color = reinterpret_cast<const float*>(image.color);
  for (int64_t pixel = range.begin; pixel < range.end; ++pixel)
  {
    const bool colorOk = !floats || validColor(color + 4 * pixel);
    const bool depthOk = !depth || validDepth(image.depth[pixel]);
    if (!colorOk || !depthOk)
    {
      audit.record(pixel);
    }
    audit.alphaAtFarDepth += depth && image.depth[pixel] >= 1.0f && hasAlpha(image, floats, pixel) ? 1 : 0;
  }
}

} // namespace slic
