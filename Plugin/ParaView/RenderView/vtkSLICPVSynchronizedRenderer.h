/**
 * @class   vtkSLICPVSynchronizedRenderer
 * @brief   vtkPVSynchronizedRenderer that composites through vtkSLICSynchronizedRenderers.
 *
 * Private to vtkSLICRenderView, which makes one in place of the synchronizer vtkPVRenderView's
 * constructor made. Initialize disables IceT for this instance alone, then puts a
 * vtkSLICSynchronizedRenderers where vtkPVSynchronizedRenderer made its
 * vtkCompositedSynchronizedRenderers, configured alike (ParaView gives the latter no setter).
 */
#ifndef vtkSLICPVSynchronizedRenderer_h
#define vtkSLICPVSynchronizedRenderer_h

#include "vtkPVSynchronizedRenderer.h"

class vtkSLICPVSynchronizedRenderer : public vtkPVSynchronizedRenderer
{
public:
  static vtkSLICPVSynchronizedRenderer* New();
  vtkTypeMacro(vtkSLICPVSynchronizedRenderer, vtkPVSynchronizedRenderer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void InitializeWithoutIceT(vtkPVSession* session);

protected:
  vtkSLICPVSynchronizedRenderer();
  ~vtkSLICPVSynchronizedRenderer() override;

private:
  vtkSLICPVSynchronizedRenderer(const vtkSLICPVSynchronizedRenderer&) = delete;
  void operator=(const vtkSLICPVSynchronizedRenderer&) = delete;

  void UseSLICSynchronizedRenderers();
};

#endif
