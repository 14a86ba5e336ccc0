/**
 * @class   vtkDirectSendCompositer
 * @brief   A vtkCompositer that composites with direct send with interleaved rows, the paper's first baseline.
 *
 * See vtkSLICStrategyCompositer for the modes, the properties and the statistics.
 */
#ifndef vtkDirectSendCompositer_h
#define vtkDirectSendCompositer_h

#include "SLICCompositingModule.h" // for the export macro
#include "vtkSLICStrategyCompositer.h"

class SLICCOMPOSITING_EXPORT vtkDirectSendCompositer : public vtkSLICStrategyCompositer
{
public:
  static vtkDirectSendCompositer* New();
  vtkTypeMacro(vtkDirectSendCompositer, vtkSLICStrategyCompositer);

protected:
  vtkDirectSendCompositer();
  ~vtkDirectSendCompositer() override = default;

private:
  vtkDirectSendCompositer(const vtkDirectSendCompositer&) = delete;
  void operator=(const vtkDirectSendCompositer&) = delete;
};

#endif
