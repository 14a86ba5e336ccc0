/**
 * @class   vtkSLICRenderView
 * @brief   ParaView's render view, with its parallel images composited by SLIC's strategies.
 *
 * A vtkPVRenderView whose parallel synchronizer is a vtkCompositedSynchronizedRenderers driving
 * one of the SLIC::Compositing compositers instead of IceT. Opaque scenes composite by depth;
 * when the view needs ordered compositing (volumes, translucency) the compositer blends in
 * visibility order, using this rank's cut from the view's data delivery manager as its bounds.
 *
 * On one rank, and on the client, there is nothing to composite: the view renders as
 * vtkPVRenderView does and the statistics stay zero.
 *
 * The server-manager proxy is SLICRenderView (Plugin/ParaView/SLICRenderView.xml). Its subclass
 * vtkSLICOrIceTRenderView is ParaView's RenderView while the plugin is loaded.
 */
#ifndef vtkSLICRenderView_h
#define vtkSLICRenderView_h

#include "SLICRenderViewModule.h" // for the export macro
#include "vtkPVRenderView.h"
#include "vtkCamera.h"       // for vtkNew<vtkCamera>
#include "vtkNew.h"          // for the rebuilt camera
#include "vtkSmartPointer.h" // for the compositer

#include <string> // for the refused property

class vtkCompositedSynchronizedRenderers;
class vtkSLICStrategyCompositer;

class SLICRENDERVIEW_EXPORT vtkSLICRenderView : public vtkPVRenderView
{
public:
  static vtkSLICRenderView* New();
  vtkTypeMacro(vtkSLICRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CompositingAlgorithms
  {
    SLIC = 0,
    BINARY_SWAP = 1,
    DIRECT_SEND = 2,
    RADIX_K = 3
  };

  ///@{
  /**
   * The compositing strategy, one of CompositingAlgorithms. Default SLIC. Any other value is
   * refused with an error and leaves the algorithm unchanged.
   */
  void SetCompositingAlgorithm(int algorithm);
  vtkGetMacro(CompositingAlgorithm, int);
  ///@}

  enum AssignmentRules
  {
    PAPER = 0,
    HOST_AWARE = 1
  };

  ///@{
  /**
   * SLIC's rule for which rank blends each overlap span, one of AssignmentRules: the paper's
   * (a covering rank by position), or host-aware (the default: the host keeps the two-rank
   * overlaps it covers, and finishes a larger one it lies behind by blending its own piece
   * behind the result; never more bytes into the host, in total not always fewer, see
   * Documentation/ParaView.md). Only SLIC uses it.
   * Any other value is refused with an error and leaves the rule unchanged.
   */
  void SetAssignmentRule(int rule);
  vtkGetMacro(AssignmentRule, int);
  ///@}

  ///@{
  /**
   * Radix-k's largest round, at least 2: the ranks are factored into rounds of at most k (a
   * prime factor above k is a round of its own). Default 8. Only RadixK uses it. A value below 2
   * is refused with an error and leaves k unchanged.
   */
  void SetRadixK(int k);
  vtkGetMacro(RadixK, int);
  ///@}

  ///@{
  /**
   * Whole pixels by which each rank's footprint is dilated, for renderers that draw past their
   * bounds. Default 1 (VTK's GPU ray caster draws up to a pixel beyond a block's footprint). A
   * negative value is refused with an error and leaves the margin unchanged.
   */
  void SetMarginPixels(int pixels);
  vtkGetMacro(MarginPixels, int);
  ///@}

  ///@{
  /**
   * Lossless compression of every message, one of vtkSLICStrategyCompositer's
   * CompressionValues: off, LZ4, Zstd, or auto (the default: chosen per frame from the
   * measured link and codec, a codec on links slower than it, none on shared memory). Any other
   * value is refused with an error and leaves the setting unchanged.
   */
  void SetCompression(int compression);
  vtkGetMacro(Compression, int);
  ///@}

  ///@{
  /**
   * Send only non-background pixels, run-length encoded, as IceT always does. Default off:
   * with Compression auto, dense spans (SLIC's without their ends' background) were the faster
   * on most links measured.
   * 0 or 1: any other value is refused with an error and leaves the setting unchanged (an int,
   * so that a raw property value is seen as it was sent rather than converted to true).
   */
  void SetActivePixelEncoding(int encode);
  vtkGetMacro(ActivePixelEncoding, bool);
  ///@}

  /**
   * The last property value this view refused (which property, the value, and what it accepts),
   * the same on every rank; empty until one is refused, and again once that property is given a
   * value it accepts.
   */
  const char* GetLastPropertyError() const { return this->LastPropertyError.c_str(); }

  ///@{
  /**
   * The last frame this view composited: its compositing time (the slowest rank's, seconds),
   * the bytes all ranks sent, the bytes that entered the host, and the compositer's error (empty
   * after a success). Zero, and empty, before the first composited frame.
   */
  double GetLastCompositeTime();
  vtkIdType GetLastBytesSent();
  vtkIdType GetLastBytesIntoHost();
  const char* GetLastCompositingError();
  ///@}

  ///@{
  /**
   * The last composited frame's phases on its slowest rank (the one whose compositing took
   * longest), seconds: computing the schedule, exchanging pieces, blending them, and collecting
   * the results on the host. They add up to at most GetLastCompositeTime (which also holds the
   * frame's agreement). Zero before the first composited frame.
   */
  double GetLastScheduleTime();
  double GetLastExchangeTime();
  double GetLastBlendTime();
  double GetLastCollectTime();
  ///@}

  ///@{
  /**
   * Count, in every frame, the drawn pixels outside each rank's footprint, which SLIC would not
   * composite (a full pass over each rank's image); the count of the last frame, and a warning
   * the first time one is found. Default off. 0 or 1, as for SetActivePixelEncoding.
   */
  void SetFootprintCheck(int check);
  vtkGetMacro(FootprintCheck, bool);
  vtkIdType GetLastPixelsOutsideFootprint();
  ///@}

  ///@{
  /**
   * How the last frame ended: 0 composited, 1 composited by the reference strategy because the
   * chosen one could not (the image is right; a warning says why, once), 2 failed (the image is a
   * magenta and black checkerboard, and LastCompositingError says why). The same on every rank.
   * And how many frames this view has fallen back on so far.
   */
  int GetLastFrameStatus();
  vtkIdType GetFallbackCount();
  ///@}

  /**
   * Whether this process composites with SLIC: true on every rendering rank of a parallel
   * server or pvbatch, false on the client and on one rank.
   */
  bool GetCompositesInParallel();

protected:
  /**
   * With compositeWithSLIC false the view composites with IceT exactly as vtkPVRenderView, and
   * its compositer stays idle.
   */
  explicit vtkSLICRenderView(bool compositeWithSLIC);
  ~vtkSLICRenderView() override;

  void AboutToRenderOnLocalProcess(bool interactive) override;

private:
  vtkSLICRenderView(const vtkSLICRenderView&) = delete;
  void operator=(const vtkSLICRenderView&) = delete;

  vtkCompositedSynchronizedRenderers* GetParallelCompositing();
  void ReplaceIceT();
  void InstallCompositer();
  void ConfigureCompositer();
  template <typename Setting>
  void Change(Setting& setting, int value);
  void SetCompositerBounds(bool ordered);
  void SendTheViewUpTheRootRendersWith();
  bool Accepts(const char* property, int value, bool valid, const char* accepted);
  void CompositingStarted();
  void CompositingEnded();

  int CompositingAlgorithm = SLIC;
  bool ActivePixelEncoding = false;
  bool FootprintCheck = false;
  int AssignmentRule = HOST_AWARE;
  int RadixK = 8;
  int MarginPixels = 1;
  int Compression = 3; // vtkSLICStrategyCompositer::COMPRESSION_AUTO
  std::string LastPropertyError, RefusedProperty;
  vtkSmartPointer<vtkSLICStrategyCompositer> Compositer;
  vtkNew<vtkCamera> RebuiltCamera; // the root's camera as the other ranks rebuild it
};

#endif
