#include "vtkRadixKCompositer.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkRadixKCompositer);

vtkRadixKCompositer::vtkRadixKCompositer()
  : vtkSLICStrategyCompositer("radix-k")
{
}

void vtkRadixKCompositer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadixK: " << this->RadixK << "\n";
}
