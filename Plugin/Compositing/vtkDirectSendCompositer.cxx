#include "vtkDirectSendCompositer.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkDirectSendCompositer);

vtkDirectSendCompositer::vtkDirectSendCompositer()
  : vtkSLICStrategyCompositer("direct-send")
{
}
