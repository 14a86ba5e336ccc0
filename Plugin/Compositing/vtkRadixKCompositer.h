/**
 * @class   vtkRadixKCompositer
 * @brief   A vtkCompositer that composites with radix-k (Peterka et al., SC 2009).
 *
 * The rank count is factored into rounds of at most RadixK ranks (a prime factor above it is a
 * round of its own). See vtkSLICStrategyCompositer for the modes and statistics.
 */
#ifndef vtkRadixKCompositer_h
#define vtkRadixKCompositer_h

#include "SLICCompositingModule.h" // for the export macro
#include "vtkSLICStrategyCompositer.h"

class SLICCOMPOSITING_EXPORT vtkRadixKCompositer : public vtkSLICStrategyCompositer
{
public:
  static vtkRadixKCompositer* New();
  vtkTypeMacro(vtkRadixKCompositer, vtkSLICStrategyCompositer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The largest round, at least 2: with a smaller value every rank's frame falls back to the
   * reference strategy (FELL_BACK, the reason in GetLastFallbackReason). Default 8.
   */
  vtkSetMacro(RadixK, int);
  int GetRadixK() const override { return this->RadixK; }
  ///@}

protected:
  vtkRadixKCompositer();
  ~vtkRadixKCompositer() override = default;

  int RadixK = 8;

private:
  vtkRadixKCompositer(const vtkRadixKCompositer&) = delete;
  void operator=(const vtkRadixKCompositer&) = delete;
};

#endif
