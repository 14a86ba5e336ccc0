#include "vtkSLICSynchronizedRenderers.h"

#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkSLICCompositer.h"
#include "vtkUnsignedCharArray.h"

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

void vtkSLICSynchronizedRenderers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
