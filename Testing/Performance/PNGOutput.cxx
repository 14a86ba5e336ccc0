#include "PNGOutput.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <algorithm>
#include <cmath>

namespace slic::bench
{
namespace
{
double channel(const ConstImageView& image, size_t pixel, int c)
{
  if (image.format == PixelFormat::RGBA8)
  {
    return image.color[4 * pixel + c] / 255.0;
  }
  return reinterpret_cast<const float*>(image.color)[4 * pixel + c];
}
} // namespace

bool writePNG(const ConstImageView& image, const std::string& path)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  for (size_t pixel = 0; pixel < size_t(image.pixelCount()); ++pixel)
  {
    const double alpha = channel(image, pixel, 3);
    for (int c = 0; c < 4; ++c)
    {
      const double straight = c == 3 ? alpha : (alpha > 0.0 ? channel(image, pixel, c) / alpha : 0.0);
      out[4 * pixel + c] = static_cast<unsigned char>(std::lround(std::clamp(straight, 0.0, 1.0) * 255.0));
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->Write();
  return writer->GetErrorCode() == 0;
}

} // namespace slic::bench
