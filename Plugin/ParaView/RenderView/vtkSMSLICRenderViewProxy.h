/**
 * @class   vtkSMSLICRenderViewProxy
 * @brief   The server-manager proxy of SLICRenderView.
 *
 * A view's proxy lives on the client as well as the server, and ParaView reads information
 * properties from the client's object when there is one: the client's view composites nothing,
 * so its statistics would read zero. This proxy gathers them from the server's root instead
 * (vtkSLICCompositingInformation) and writes them into the information properties.
 */
#ifndef vtkSMSLICRenderViewProxy_h
#define vtkSMSLICRenderViewProxy_h

#include "SLICRenderViewModule.h" // for the export macro
#include "vtkSMRenderViewProxy.h"

class SLICRENDERVIEW_EXPORT vtkSMSLICRenderViewProxy : public vtkSMRenderViewProxy
{
public:
  static vtkSMSLICRenderViewProxy* New();
  vtkTypeMacro(vtkSMSLICRenderViewProxy, vtkSMRenderViewProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSMSLICRenderViewProxy() = default;
  ~vtkSMSLICRenderViewProxy() override = default;

  void UpdatePropertyInformationInternal(vtkSMProperty* property = nullptr) override;

private:
  vtkSMSLICRenderViewProxy(const vtkSMSLICRenderViewProxy&) = delete;
  void operator=(const vtkSMSLICRenderViewProxy&) = delete;
};

#endif
