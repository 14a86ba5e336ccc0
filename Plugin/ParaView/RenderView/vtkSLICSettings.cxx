#include "vtkSLICSettings.h"

#include "vtkObjectFactory.h"
#include "vtkSLICRenderView.h"
#include "vtkSLICStrategyCompositer.h"

vtkSmartPointer<vtkSLICSettings> vtkSLICSettings::Instance;

// The settings proxy makes its object with New(): it must be the one instance the views read.
vtkSLICSettings* vtkSLICSettings::New()
{
  vtkSLICSettings* instance = vtkSLICSettings::GetInstance();
  instance->Register(nullptr);
  return instance;
}

vtkSLICSettings* vtkSLICSettings::GetInstance()
{
  if (!vtkSLICSettings::Instance)
  {
    auto* instance = new vtkSLICSettings;
    instance->InitializeObjectBase();
    vtkSLICSettings::Instance.TakeReference(instance);
  }
  return vtkSLICSettings::Instance;
}

// The same defaults as a new SLIC Render View's (SLICRenderView.xml).
vtkSLICSettings::vtkSLICSettings()
  : CompositingAlgorithm(vtkSLICRenderView::SLIC)
  , ActivePixelEncoding(0)
  , AssignmentRule(vtkSLICRenderView::HOST_AWARE)
  , RadixK(8)
  , Compression(vtkSLICStrategyCompositer::COMPRESSION_AUTO)
  , MarginPixels(1)
  , FootprintCheck(0)
{
}

vtkSLICSettings::~vtkSLICSettings() = default;

void vtkSLICSettings::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompositeEveryRenderView: " << this->CompositeEveryRenderView << "\n";
  os << indent << "CompositingAlgorithm: " << this->CompositingAlgorithm << "\n";
  os << indent << "ActivePixelEncoding: " << this->ActivePixelEncoding << "\n";
  os << indent << "AssignmentRule: " << this->AssignmentRule << "\n";
  os << indent << "RadixK: " << this->RadixK << "\n";
  os << indent << "Compression: " << this->Compression << "\n";
  os << indent << "MarginPixels: " << this->MarginPixels << "\n";
  os << indent << "FootprintCheck: " << this->FootprintCheck << "\n";
}
