/**
 * @class   vtkSLICSynchronizedRenderers
 * @brief   vtkCompositedSynchronizedRenderers for SLIC's compositers: no per-frame allocation,
 *          and depth read back only for z-buffer compositing.
 *
 * A drop-in vtkCompositedSynchronizedRenderers whose compositer is a vtkSLICCompositer by
 * default. On every rank, each frame, the base class reads back the depth buffer and allocates
 * three full-frame arrays: the depth, and the two scratch buffers vtkCompositer's contract
 * passes. SLIC's compositers composite in place and need no scratch, and in ordered mode
 * (volumes, which write no depth) they need no depth either. This class reads back the colour,
 * and the depth only in z-buffer mode, into an array it keeps, and passes empty scratch.
 *
 * With any other vtkCompositer it composites exactly as vtkCompositedSynchronizedRenderers.
 */
#ifndef vtkSLICSynchronizedRenderers_h
#define vtkSLICSynchronizedRenderers_h

#include "SLICCompositingModule.h" // for the export macro
#include "vtkCompositedSynchronizedRenderers.h"
#include "vtkNew.h" // for the kept arrays

class vtkFloatArray;
class vtkUnsignedCharArray;

class SLICCOMPOSITING_EXPORT vtkSLICSynchronizedRenderers : public vtkCompositedSynchronizedRenderers
{
public:
  static vtkSLICSynchronizedRenderers* New();
  vtkTypeMacro(vtkSLICSynchronizedRenderers, vtkCompositedSynchronizedRenderers);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSLICSynchronizedRenderers();
  ~vtkSLICSynchronizedRenderers() override;

  void MasterEndRender() override;
  void SlaveEndRender() override;

private:
  vtkSLICSynchronizedRenderers(const vtkSLICSynchronizedRenderers&) = delete;
  void operator=(const vtkSLICSynchronizedRenderers&) = delete;

  bool CompositeInPlace();

  vtkNew<vtkFloatArray> Depth;                // kept between frames, resized only when the image is
  vtkNew<vtkUnsignedCharArray> NoScratchColor; // vtkCompositer's scratch, which SLIC's compositers
  vtkNew<vtkFloatArray> NoScratchDepth;        // never touch
};

#endif
