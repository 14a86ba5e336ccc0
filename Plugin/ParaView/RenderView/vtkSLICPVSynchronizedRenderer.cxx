#include "vtkSLICPVSynchronizedRenderer.h"

#include "vtkCompositedSynchronizedRenderers.h"
#include "vtkObjectFactory.h"
#include "vtkSLICSynchronizedRenderers.h"

vtkStandardNewMacro(vtkSLICPVSynchronizedRenderer);

vtkSLICPVSynchronizedRenderer::vtkSLICPVSynchronizedRenderer() = default;

vtkSLICPVSynchronizedRenderer::~vtkSLICPVSynchronizedRenderer() = default;

void vtkSLICPVSynchronizedRenderer::InitializeWithoutIceT(vtkPVSession* session)
{
  this->SetDisableIceT(true);
  this->Initialize(session);
  this->UseSLICSynchronizedRenderers();
}

// Called before the renderer is set, so the one made has no observer on it yet. Everything
// Initialize configured is copied, including the client-server synchronizer's capture delegate
// on a server's root.
void vtkSLICPVSynchronizedRenderer::UseSLICSynchronizedRenderers()
{
  auto* made = vtkCompositedSynchronizedRenderers::SafeDownCast(this->ParallelSynchronizer);
  if (!made)
  {
    return; // one rank, or the client: nothing to composite
  }
  vtkSLICSynchronizedRenderers* slic = vtkSLICSynchronizedRenderers::New();
  slic->SetParallelController(made->GetParallelController());
  slic->SetRootProcessId(made->GetRootProcessId());
  slic->SetWriteBackImages(made->GetWriteBackImages());
  slic->SetFixBackground(made->GetFixBackground());
  slic->SetAutomaticEventHandling(made->GetAutomaticEventHandling());
  slic->SetParallelRendering(made->GetParallelRendering());
  slic->SetImageReductionFactor(made->GetImageReductionFactor());
  if (this->CSSynchronizer && this->CSSynchronizer->GetCaptureDelegate() == made)
  {
    this->CSSynchronizer->SetCaptureDelegate(slic);
  }
  this->ParallelSynchronizer = slic;
  made->Delete();
}

void vtkSLICPVSynchronizedRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
