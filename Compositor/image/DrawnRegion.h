#pragma once
// Where a rank's image holds data: the smallest rectangle around its non-background pixels. SLIC
// clips each rank's footprint to it (strategy/FrameAgreement.h), so that the parts of a block's
// projection where the volume is empty (air around a scan, a block's corners) are neither spans
// nor overlaps.
#include "geometry/Footprint.h"
#include "image/SpanPacking.h"

namespace slic
{

// The rectangle around the non-background pixels of image on the rows and columns of scanned;
// empty when there are none. Reads only background, and the first data pixel from each end of a
// row: rows from the top and from the bottom until one holds data, and on the rows between them
// only what lies outside the columns already found.
PixelRect drawnRegion(const ConstImageView& image, const PixelLayout& layout, const Footprint& scanned);

} // namespace slic
