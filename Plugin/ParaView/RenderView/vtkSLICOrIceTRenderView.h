/**
 * @class   vtkSLICOrIceTRenderView
 * @brief   ParaView's RenderView while the SLIC plugin is loaded: composited by SLIC when the
 *          SLIC settings said so as it was made, by IceT otherwise.
 *
 * The plugin redefines the proxy RenderView with this class (the rest of its definition is
 * ParaView's own, copied at build time), so that state files, traces and Catalyst scripts that
 * create RenderView composite with SLIC once vtkSLICSettings' CompositeEveryRenderView is on.
 * A view made while it is off is vtkPVRenderView in all but its class name. The environment
 * variable SLIC_COMPOSITE_EVERY_RENDER_VIEW=1 turns it on too, for runs that read no settings
 * (Catalyst). The ranks agree as the view is made: unless every rank would composite with SLIC,
 * every rank warns and all of them composite with IceT.
 *
 * A view composited by SLIC takes its options from vtkSLICSettings before each frame in which
 * they changed; the Timer Log and the rendering log show its phases as a SLIC Render View's.
 */
#ifndef vtkSLICOrIceTRenderView_h
#define vtkSLICOrIceTRenderView_h

#include "SLICRenderViewModule.h" // for the export macro
#include "vtkSLICRenderView.h"

class SLICRENDERVIEW_EXPORT vtkSLICOrIceTRenderView : public vtkSLICRenderView
{
public:
  static vtkSLICOrIceTRenderView* New();
  vtkTypeMacro(vtkSLICOrIceTRenderView, vtkSLICRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  explicit vtkSLICOrIceTRenderView(bool compositeWithSLIC);
  ~vtkSLICOrIceTRenderView() override;

  void AboutToRenderOnLocalProcess(bool interactive) override;

private:
  vtkSLICOrIceTRenderView(const vtkSLICOrIceTRenderView&) = delete;
  void operator=(const vtkSLICOrIceTRenderView&) = delete;

  void FollowTheSettings();

  vtkMTimeType SettingsFollowed = 0;
};

#endif
