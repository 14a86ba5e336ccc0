/**
 * @class   vtkSLICSettings
 * @brief   The SLIC settings of this process: whether every render view composites with SLIC, and
 *          the options such views composite with.
 *
 * One instance per process, as vtkPVRenderViewSettings is: New() returns it, with a reference.
 * The settings proxy SLIC (Edit > Settings > SLIC) sets it on the client and on every server
 * rank, so a render view made on any rank reads the same values.
 *
 * CompositeEveryRenderView is read when a render view is made (vtkSLICOrIceTRenderView); the
 * options are read before each frame such a view composites. SLIC Render Views take their
 * options from their own properties instead.
 */
#ifndef vtkSLICSettings_h
#define vtkSLICSettings_h

#include "SLICRenderViewModule.h" // for the export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the instance

class SLICRENDERVIEW_EXPORT vtkSLICSettings : public vtkObject
{
public:
  static vtkSLICSettings* New();
  static vtkSLICSettings* GetInstance();
  vtkTypeMacro(vtkSLICSettings, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Whether ParaView's RenderView, made while this is on, composites with SLIC instead of IceT.
   * Default off. Views already made keep what they were made with.
   */
  vtkSetMacro(CompositeEveryRenderView, bool);
  vtkGetMacro(CompositeEveryRenderView, bool);
  vtkBooleanMacro(CompositeEveryRenderView, bool);
  ///@}

  ///@{
  /**
   * The options of render views composited with SLIC, as vtkSLICRenderView's setters take them
   * (which refuse a value outside their domain, with an error, on every rank).
   */
  vtkSetMacro(CompositingAlgorithm, int);
  vtkGetMacro(CompositingAlgorithm, int);
  vtkSetMacro(ActivePixelEncoding, int);
  vtkGetMacro(ActivePixelEncoding, int);
  vtkSetMacro(AssignmentRule, int);
  vtkGetMacro(AssignmentRule, int);
  vtkSetMacro(RadixK, int);
  vtkGetMacro(RadixK, int);
  vtkSetMacro(Compression, int);
  vtkGetMacro(Compression, int);
  vtkSetMacro(MarginPixels, int);
  vtkGetMacro(MarginPixels, int);
  vtkSetMacro(FootprintCheck, int);
  vtkGetMacro(FootprintCheck, int);
  ///@}

protected:
  vtkSLICSettings();
  ~vtkSLICSettings() override;

private:
  vtkSLICSettings(const vtkSLICSettings&) = delete;
  void operator=(const vtkSLICSettings&) = delete;

  bool CompositeEveryRenderView = false;
  int CompositingAlgorithm;
  int ActivePixelEncoding;
  int AssignmentRule;
  int RadixK;
  int Compression;
  int MarginPixels;
  int FootprintCheck;
  static vtkSmartPointer<vtkSLICSettings> Instance;
};

#endif
