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
 * With a vtkSLICCompositer in ordered mode it reads back only the rectangle that holds this
 * rank's footprint (its LocalBounds projected by its own camera, dilated by MarginPixels and two
 * more), and the rest of the image is background: SLIC composites no pixel outside the
 * footprints, and its fallback, the reference strategy, then finds there what a rank that drew
 * only inside its bounds has there. It reads the whole image back when that premise is not taken
 * on trust or cannot hold: with FootprintCheck on (which counts drawn pixels outside the
 * footprints), a rank that draws outside its LocalBounds (a visible prop they do not hold, or
 * DrawsOutsideBounds), no LocalBounds, or a corner of them behind the camera.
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
  vtkRawImage& CaptureRenderedImage() override;

private:
  vtkSLICSynchronizedRenderers(const vtkSLICSynchronizedRenderers&) = delete;
  void operator=(const vtkSLICSynchronizedRenderers&) = delete;

  bool CompositeInPlace();
  bool FootprintRectangle(const int viewport[4], int rectangle[4]);
  void CaptureRectangle(const int viewport[4], const int rectangle[4]);

  vtkNew<vtkFloatArray> Depth;                // kept between frames, resized only when the image is
  vtkNew<vtkUnsignedCharArray> NoScratchColor; // vtkCompositer's scratch, which SLIC's compositers
  vtkNew<vtkFloatArray> NoScratchDepth;        // never touch
  vtkNew<vtkUnsignedCharArray> Rectangle;      // the footprint's pixels as read back, kept
};

#endif
