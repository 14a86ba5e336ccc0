#include "vtkSLICSynchronizedRenderers.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderer.h"
#include "vtkRenderWindow.h"
#include "vtkSLICCompositer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace
{
// Pixels past the margin that the rectangle keeps: this rank's camera and the host's, which SLIC
// schedules with, may differ by up to 0.01 pixel, and the corners' projection rounds.
const int RectanglePadding = 2;

// The renderer's viewport in window pixels, [x0, y0, x1, y1] inclusive, as vtkRawImage::Capture
// reads it.
void viewportInPixels(vtkRenderer* renderer, int viewport[4])
{
  double fraction[4];
  renderer->GetViewport(fraction);
  const int* window = renderer->GetVTKWindow()->GetActualSize();
  viewport[0] = static_cast<int>(window[0] * fraction[0]);
  viewport[1] = static_cast<int>(window[1] * fraction[1]);
  viewport[2] = static_cast<int>(window[0] * fraction[2]) - 1;
  viewport[3] = static_cast<int>(window[1] * fraction[3]) - 1;
}
}

vtkStandardNewMacro(vtkSLICSynchronizedRenderers);

vtkSLICSynchronizedRenderers::vtkSLICSynchronizedRenderers()
{
  vtkNew<vtkSLICCompositer> compositer;
  this->SetCompositer(compositer);
}

vtkSLICSynchronizedRenderers::~vtkSLICSynchronizedRenderers() = default;

void vtkSLICSynchronizedRenderers::MasterEndRender()
{
  if (!this->CompositeInPlace())
  {
    this->Superclass::MasterEndRender();
  }
}

void vtkSLICSynchronizedRenderers::SlaveEndRender()
{
  if (!this->CompositeInPlace())
  {
    this->Superclass::SlaveEndRender();
  }
}

// The root and the other ranks composite alike: the compositer leaves the result in the captured
// image on its host, which vtkSynchronizedRenderers then writes back.
bool vtkSLICSynchronizedRenderers::CompositeInPlace()
{
  auto* compositer = vtkSLICStrategyCompositer::SafeDownCast(this->Compositer);
  if (!compositer)
  {
    return false;
  }
  vtkRawImage& image = this->CaptureRenderedImage();
  vtkFloatArray* depth = nullptr;
  if (!compositer->GetOrderedCompositing())
  {
    this->CaptureRenderedDepthBuffer(this->Depth);
    depth = this->Depth;
  }
  compositer->SetController(this->ParallelController);
  compositer->CompositeBuffer(image.GetRawPtr(), depth, this->NoScratchColor, this->NoScratchDepth);
  return true;
}

// The colour, and of the footprint's rectangle only where SLIC reads no other pixel. A valid image
// is the composited one (the client-server synchronizer asks for it on a server's root).
vtkSynchronizedRenderers::vtkRawImage& vtkSLICSynchronizedRenderers::CaptureRenderedImage()
{
  int viewport[4], rectangle[4];
  if (this->Image.IsValid() || this->CaptureDelegate || !this->Renderer || this->Renderer->GetSelector())
  {
    return this->Superclass::CaptureRenderedImage();
  }
  viewportInPixels(this->Renderer, viewport);
  if (!this->FootprintRectangle(viewport, rectangle))
  {
    return this->Superclass::CaptureRenderedImage();
  }
  this->CaptureRectangle(viewport, rectangle);
  return this->Image;
}

// [x0, x1) x [y0, y1) in image pixels, clipped to the image; false where the whole image is needed.
bool vtkSLICSynchronizedRenderers::FootprintRectangle(const int viewport[4], int rectangle[4])
{
  auto* slic = vtkSLICCompositer::SafeDownCast(this->Compositer);
  if (!slic || !slic->GetOrderedCompositing() || slic->GetFootprintCheck() || slic->DrawsOutsideLocalBounds())
  {
    return false;
  }
  const double* bounds = slic->GetLocalBounds();
  if (!(bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5]))
  {
    return false;
  }
  // The matrix and size the compositer schedules with: under a magnified screenshot's tiles the
  // camera is the tile's, and the window's display coordinates are the whole magnified image's,
  // so the renderer's WorldToDisplay would put the rectangle elsewhere.
  const double size[2] = { double(viewport[2] - viewport[0] + 1), double(viewport[3] - viewport[1] + 1) };
  vtkMatrix4x4* viewProjection =
    this->Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(this->Renderer->GetTiledAspectRatio(), -1, 1);
  double low[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, high[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double point[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)], bounds[4 + (corner >> 2)], 1.0 };
    double clip[4];
    viewProjection->MultiplyPoint(point, clip);
    if (!(clip[3] > 0.0))
    {
      return false; // at or behind the eye: the box's projection is not bounded by its corners'
    }
    for (int axis = 0; axis < 2; ++axis)
    {
      const double pixel = (clip[axis] / clip[3] + 1.0) * 0.5 * size[axis];
      low[axis] = std::min(low[axis], pixel);
      high[axis] = std::max(high[axis], pixel);
    }
  }
  const double pad = std::max(slic->GetMarginPixels(), 0) + RectanglePadding;
  for (int axis = 0; axis < 2; ++axis)
  {
    rectangle[2 * axis] = int(std::min(std::max(std::floor(low[axis]) - pad, 0.0), size[axis]));
    rectangle[2 * axis + 1] = int(std::min(std::max(std::ceil(high[axis]) + pad, 0.0), size[axis]));
  }
  return true;
}

// Background (transparent black) everywhere but the rectangle, which is read back from the window;
// each pixel is written once.
void vtkSLICSynchronizedRenderers::CaptureRectangle(const int viewport[4], const int rectangle[4])
{
  const int width = viewport[2] - viewport[0] + 1, height = viewport[3] - viewport[1] + 1;
  this->Image.Resize(width, height, 4);
  // Resize keeps a larger array when the image shrinks; the compositer counts the array's pixels.
  this->Image.GetRawPtr()->SetNumberOfTuples(vtkIdType(width) * height);
  unsigned char* image = this->Image.GetRawPtr()->GetPointer(0);
  const int columns = std::max(rectangle[1] - rectangle[0], 0);
  const int first = columns > 0 ? rectangle[2] : height, last = columns > 0 ? std::max(rectangle[3], first) : height;
  const unsigned char* read = nullptr;
  if (last > first)
  {
    // front 0: the buffer the frame was drawn into, which is also the one vtkRawImage::Capture
    // reads (byte for byte the same image, in pvbatch's offscreen windows and in on-screen ones).
    this->Renderer->GetRenderWindow()->GetRGBACharPixelData(viewport[0] + rectangle[0], viewport[1] + first,
      viewport[0] + rectangle[1] - 1, viewport[1] + last - 1, 0, this->Rectangle);
    read = this->Rectangle->GetPointer(0);
  }
  const size_t rowBytes = 4 * size_t(width);
  std::memset(image, 0, rowBytes * size_t(first));
  for (int row = first; row < last; ++row)
  {
    unsigned char* out = image + rowBytes * size_t(row);
    std::memset(out, 0, 4 * size_t(rectangle[0]));
    std::memcpy(out + 4 * size_t(rectangle[0]), read + 4 * size_t(row - first) * columns, 4 * size_t(columns));
    std::memset(out + 4 * size_t(rectangle[1]), 0, 4 * size_t(width - rectangle[1]));
  }
  std::memset(image + rowBytes * size_t(last), 0, rowBytes * size_t(height - last));
  this->Image.MarkValid();
}

void vtkSLICSynchronizedRenderers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
