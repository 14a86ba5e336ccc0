#include "vtkSLICCompositer.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSLICCompositer);

vtkSLICCompositer::vtkSLICCompositer()
  : vtkSLICStrategyCompositer("slic")
{
}

void vtkSLICCompositer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HostAware: " << this->HostAware << "\n";
}
