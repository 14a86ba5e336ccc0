#include "vtkSMSLICRenderViewProxy.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVSession.h"
#include "vtkSLICCompositingInformation.h"
#include "vtkSMPropertyHelper.h"

vtkStandardNewMacro(vtkSMSLICRenderViewProxy);

void vtkSMSLICRenderViewProxy::UpdatePropertyInformationInternal(vtkSMProperty* property)
{
  this->Superclass::UpdatePropertyInformationInternal(property);
  if (!this->ObjectsCreated)
  {
    return;
  }
  vtkNew<vtkSLICCompositingInformation> statistics;
  this->GatherInformation(statistics, vtkPVSession::RENDER_SERVER);
  vtkSMPropertyHelper(this, "LastCompositeTime").Set(statistics->GetCompositeTime());
  vtkSMPropertyHelper(this, "LastBytesSent").Set(statistics->GetBytesSent());
  vtkSMPropertyHelper(this, "LastBytesIntoHost").Set(statistics->GetBytesIntoHost());
  vtkSMPropertyHelper(this, "CompositesInParallel").Set(statistics->GetCompositesInParallel());
  vtkSMPropertyHelper(this, "LastCompositingError").Set(statistics->GetCompositingError());
  vtkSMPropertyHelper(this, "LastFrameStatus").Set(statistics->GetFrameStatus());
  vtkSMPropertyHelper(this, "FallbackCount").Set(statistics->GetFallbackCount());
  vtkSMPropertyHelper(this, "LastPixelsOutsideFootprint").Set(statistics->GetPixelsOutsideFootprint());
  vtkSMPropertyHelper(this, "LastPropertyError").Set(statistics->GetPropertyError());
  vtkSMPropertyHelper(this, "CompositingAlgorithmInfo").Set(statistics->GetCompositingAlgorithm());
  vtkSMPropertyHelper(this, "ActivePixelEncodingInfo").Set(statistics->GetActivePixelEncoding());
  vtkSMPropertyHelper(this, "FootprintCheckInfo").Set(statistics->GetFootprintCheck());
  vtkSMPropertyHelper(this, "LastScheduleTime").Set(statistics->GetScheduleTime());
  vtkSMPropertyHelper(this, "LastExchangeTime").Set(statistics->GetExchangeTime());
  vtkSMPropertyHelper(this, "LastBlendTime").Set(statistics->GetBlendTime());
  vtkSMPropertyHelper(this, "LastCollectTime").Set(statistics->GetCollectTime());
  vtkSMPropertyHelper(this, "AssignmentRuleInfo").Set(statistics->GetAssignmentRule());
  vtkSMPropertyHelper(this, "RadixKInfo").Set(statistics->GetRadixK());
  vtkSMPropertyHelper(this, "MarginPixelsInfo").Set(statistics->GetMarginPixels());
  vtkSMPropertyHelper(this, "CompressionInfo").Set(statistics->GetCompression());
}

void vtkSMSLICRenderViewProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
