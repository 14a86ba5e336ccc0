/**
 * @class   vtkBinarySwapCompositer
 * @brief   A vtkCompositer that composites with binary swap (Ma et al. 1994), folding for any rank count.
 *
 * See vtkSLICStrategyCompositer for the modes, the properties and the statistics.
 */
#ifndef vtkBinarySwapCompositer_h
#define vtkBinarySwapCompositer_h

#include "SLICCompositingModule.h" // for the export macro
#include "vtkSLICStrategyCompositer.h"

class SLICCOMPOSITING_EXPORT vtkBinarySwapCompositer : public vtkSLICStrategyCompositer
{
public:
  static vtkBinarySwapCompositer* New();
  vtkTypeMacro(vtkBinarySwapCompositer, vtkSLICStrategyCompositer);

protected:
  vtkBinarySwapCompositer();
  ~vtkBinarySwapCompositer() override = default;

private:
  vtkBinarySwapCompositer(const vtkBinarySwapCompositer&) = delete;
  void operator=(const vtkBinarySwapCompositer&) = delete;
};

#endif
