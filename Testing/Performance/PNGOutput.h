#pragma once
#include "image/Image.h"

#include <string>

namespace slic::bench
{

// Writes the premultiplied image as an 8-bit RGBA PNG with straight alpha, row 0 at the bottom.
bool writePNG(const ConstImageView& image, const std::string& path);

} // namespace slic::bench
