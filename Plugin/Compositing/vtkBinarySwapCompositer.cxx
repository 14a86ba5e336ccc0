#include "vtkBinarySwapCompositer.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBinarySwapCompositer);

vtkBinarySwapCompositer::vtkBinarySwapCompositer()
  : vtkSLICStrategyCompositer("binary-swap")
{
}
