/**
 * @class   vtkSLICCompositer
 * @brief   A vtkCompositer that composites with SLIC, Scheduled Linear Image Compositing
 * (Stompel, Ma, Lum, Ahrens, Patchett, PVG 2003).
 *
 * Every rank projects every rank's bounds and computes the same schedule of spans; background
 * never travels, spans one rank covers go straight to the host, and each overlap span is blended
 * by one rank that covers it. See vtkSLICStrategyCompositer for the modes and statistics.
 */
#ifndef vtkSLICCompositer_h
#define vtkSLICCompositer_h

#include "SLICCompositingModule.h" // for the export macro
#include "vtkSLICStrategyCompositer.h"

class SLICCOMPOSITING_EXPORT vtkSLICCompositer : public vtkSLICStrategyCompositer
{
public:
  static vtkSLICCompositer* New();
  vtkTypeMacro(vtkSLICCompositer, vtkSLICStrategyCompositer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Let the host composite every two-rank overlap span it covers, and no larger one, though it
   * blends its own piece behind the result of a larger one where it lies behind the others:
   * never more bytes into the host than the paper's rule, for a little more in total. Default
   * on; off is the paper's assignment rule.
   */
  vtkSetMacro(HostAware, bool);
  vtkGetMacro(HostAware, bool);
  vtkBooleanMacro(HostAware, bool);
  ///@}

protected:
  vtkSLICCompositer();
  ~vtkSLICCompositer() override = default;
  bool GetHostAwareAssignment() const override { return this->HostAware; }

  bool HostAware = true;

private:
  vtkSLICCompositer(const vtkSLICCompositer&) = delete;
  void operator=(const vtkSLICCompositer&) = delete;
};

#endif
