/**
 * @class   vtkSLICCompositingInformation
 * @brief   The last composited frame's statistics of a vtkSLICRenderView, from the server's root.
 *
 * vtkSMSLICRenderViewProxy gathers it from the root rank of the server, where the host rank
 * composited, so that a client reads the frame the server's ranks composited rather than its
 * own view's zeros. With them come the settings the server's view holds and the last property
 * value it refused, which the client's proxy may not know (a raw property it pushed).
 */
#ifndef vtkSLICCompositingInformation_h
#define vtkSLICCompositingInformation_h

#include "SLICRenderViewModule.h" // for the export macro
#include "vtkPVInformation.h"

#include <string> // for the error text

class SLICRENDERVIEW_EXPORT vtkSLICCompositingInformation : public vtkPVInformation
{
public:
  static vtkSLICCompositingInformation* New();
  vtkTypeMacro(vtkSLICCompositingInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Reads the statistics of a vtkSLICRenderView; anything else leaves them zero.
   */
  void CopyFromObject(vtkObject* view) override;
  void CopyToStream(vtkClientServerStream* stream) override;
  void CopyFromStream(const vtkClientServerStream* stream) override;

  vtkGetMacro(CompositeTime, double);
  vtkGetMacro(ScheduleTime, double);
  vtkGetMacro(ExchangeTime, double);
  vtkGetMacro(BlendTime, double);
  vtkGetMacro(CollectTime, double);
  vtkGetMacro(BytesSent, vtkIdType);
  vtkGetMacro(BytesIntoHost, vtkIdType);
  vtkGetMacro(CompositesInParallel, int);
  vtkGetMacro(FrameStatus, int);
  vtkGetMacro(FallbackCount, vtkIdType);
  vtkGetMacro(PixelsOutsideFootprint, vtkIdType);
  const char* GetCompositingError() const { return this->CompositingError.c_str(); }
  vtkGetMacro(CompositingAlgorithm, int);
  vtkGetMacro(ActivePixelEncoding, int);
  vtkGetMacro(FootprintCheck, int);
  vtkGetMacro(AssignmentRule, int);
  vtkGetMacro(RadixK, int);
  vtkGetMacro(MarginPixels, int);
  vtkGetMacro(Compression, int);
  const char* GetPropertyError() const { return this->PropertyError.c_str(); }

protected:
  vtkSLICCompositingInformation();
  ~vtkSLICCompositingInformation() override = default;

private:
  vtkSLICCompositingInformation(const vtkSLICCompositingInformation&) = delete;
  void operator=(const vtkSLICCompositingInformation&) = delete;

  double CompositeTime = 0, ScheduleTime = 0, ExchangeTime = 0, BlendTime = 0, CollectTime = 0;
  vtkIdType BytesSent = 0;
  vtkIdType BytesIntoHost = 0;
  int CompositesInParallel = 0;
  int FrameStatus = 0;
  vtkIdType FallbackCount = 0;
  vtkIdType PixelsOutsideFootprint = 0;
  std::string CompositingError;
  int CompositingAlgorithm = 0;
  int ActivePixelEncoding = 0;
  int FootprintCheck = 0;
  int AssignmentRule = 0, RadixK = 0, MarginPixels = 0, Compression = 0;
  std::string PropertyError;
};

#endif
