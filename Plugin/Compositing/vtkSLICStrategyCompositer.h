/**
 * @class   vtkSLICStrategyCompositer
 * @brief   A vtkCompositer that composites with one of SLIC's strategies.
 *
 * The base of vtkSLICCompositer, vtkDirectSendCompositer, vtkBinarySwapCompositer and
 * vtkRadixKCompositer. CompositeBuffer keeps vtkCompositer's contract: every rank calls it with
 * its image, and the final image is left in pBuf (and zBuf) on the host rank (0 by default).
 *
 * Two modes:
 * - z-buffer (the default, what vtkCompositedSynchronizedRenderers and
 *   vtkCompositeRenderManager expect): colour and depth, the nearest pixel wins. Without a
 *   renderer and every rank's bounds, every rank is taken to cover the whole image.
 * - ordered (OrderedCompositing on, for volumes, which write no depth): premultiplied RGBA
 *   blended front to back in visibility order. It needs the renderer (camera and image size) and
 *   this rank's LocalBounds; the compositer gathers every rank's bounds and orders them itself.
 *   An image with colour but no depth in z-buffer mode is refused with an error, since nearest-
 *   depth compositing would silently drop the volume.
 *
 * One camera for every rank: each rank passes its own renderer's camera, and the host's is the
 * one every rank schedules with, so cameras that agree only to rounding (as ParaView delivers
 * them after vtkCamera::Elevation) composite correctly. A rank whose camera is really different
 * (a block's corner more than 0.01 pixel away) rendered another view: that is an error.
 *
 * Every call ends in one of three states (GetLastFrameStatus), the same on every rank:
 * - COMPOSITED: the chosen strategy composited the frame.
 * - FELL_BACK: it could not (an option out of range, a message that did not decode), but the
 *   frame was sound, so the reference strategy (gather and blend in visibility order)
 *   composited it; the image is correct. GetLastFallbackReason says why; the first fallback of a
 *   compositer is also a warning, and GetFallbackCount counts them.
 * - FAILED: no correct image exists (a bad array, sizes that differ between ranks, a missing
 *   renderer, overlapping bounds, a stale camera...). Every rank reports the same message
 *   through vtkErrorMacro and GetLastError, and the host's pBuf is overwritten with a magenta
 *   and black checkerboard, so a failed frame can never pass for a rendering.
 * Problems are agreed in the collective the frame makes anyway; nothing thrown inside escapes.
 * Before that collective nothing throws (an allocation that fails there is a problem like the
 * others); what the strategy throws after it fails the frame on the ranks that threw it.
 *
 * With FootprintCheck on, SLIC counts the drawn pixels that lie outside their rank's footprint
 * (GetPixelsOutsideFootprint), which it would not composite; when there are any, the frame falls
 * back to the reference strategy, so that no drawn pixel is lost.
 *
 * After each call the last frame's statistics are readable on every rank. Each call is bracketed
 * by vtkCommand::StartEvent and vtkCommand::EndEvent on every rank, the end after the statistics
 * are read, whether the frame composited, fell back or failed: observers time and log it there.
 */
#ifndef vtkSLICStrategyCompositer_h
#define vtkSLICStrategyCompositer_h

#include "SLICCompositingModule.h" // for the export macro
#include "vtkCompositer.h"

#include <array>  // for std::array
#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkRenderer;

class SLICCOMPOSITING_EXPORT vtkSLICStrategyCompositer : public vtkCompositer
{
public:
  vtkTypeMacro(vtkSLICStrategyCompositer, vtkCompositer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void CompositeBuffer(vtkDataArray* pBuf, vtkFloatArray* zBuf, vtkDataArray* pTmp, vtkFloatArray* zTmp) override;

  /**
   * The strategy's name, as slic-bench spells it: slic, direct-send, binary-swap or radix-k.
   */
  const char* GetAlgorithm() const { return this->Algorithm.c_str(); }

  ///@{
  /**
   * The renderer whose active camera and size describe the images (needed in ordered mode, and
   * by SLIC wherever LocalBounds are set).
   */
  virtual void SetRenderer(vtkRenderer* renderer);
  vtkGetObjectMacro(Renderer, vtkRenderer);
  ///@}

  ///@{
  /**
   * This rank's data bounds (xmin, xmax, ymin, ymax, zmin, zmax). Uninitialized bounds (min
   * above max, the default) mean the rank holds no data.
   */
  vtkSetVector6Macro(LocalBounds, double);
  vtkGetVector6Macro(LocalBounds, double);
  ///@}

  ///@{
  /**
   * Blend premultiplied RGBA front to back in visibility order instead of by depth. Default off.
   */
  vtkSetMacro(OrderedCompositing, bool);
  vtkGetMacro(OrderedCompositing, bool);
  vtkBooleanMacro(OrderedCompositing, bool);
  ///@}

  ///@{
  /**
   * Send only non-background pixels, run-length encoded. Default off: then SLIC sends its spans
   * dense, each without the background at its two ends (the image is the same either way).
   */
  vtkSetMacro(ActivePixelEncoding, bool);
  vtkGetMacro(ActivePixelEncoding, bool);
  vtkBooleanMacro(ActivePixelEncoding, bool);
  ///@}

  ///@{
  /**
   * Lossless compression of every message after packing: COMPRESSION_OFF, COMPRESSION_LZ4,
   * COMPRESSION_ZSTD, or COMPRESSION_AUTO (the default), which chooses per frame from the
   * measured link and codec, the same on every rank: a codec on links slower than it, none on
   * shared memory. The reference strategy never compresses. Any other value is refused on every
   * rank: the frame falls back to the reference strategy (LastFrameStatus FELL_BACK, the reason
   * in GetLastFallbackReason, warned once), which composites it right.
   */
  enum CompressionValues
  {
    COMPRESSION_OFF = 0,
    COMPRESSION_LZ4 = 1,
    COMPRESSION_ZSTD = 2,
    COMPRESSION_AUTO = 3
  };
  vtkSetMacro(Compression, int);
  vtkGetMacro(Compression, int);
  void SetCompressionToOff() { this->SetCompression(COMPRESSION_OFF); }
  void SetCompressionToLZ4() { this->SetCompression(COMPRESSION_LZ4); }
  void SetCompressionToZstd() { this->SetCompression(COMPRESSION_ZSTD); }
  void SetCompressionToAuto() { this->SetCompression(COMPRESSION_AUTO); }
  ///@}

  ///@{
  /**
   * Whole pixels by which each rank's footprint is dilated, for renderers that draw past their
   * bounds. Must not be negative. Default 1: VTK's GPU volume ray caster draws up to one pixel
   * beyond the pixel-centre footprint of a block's bounds.
   */
  vtkSetMacro(MarginPixels, int);
  vtkGetMacro(MarginPixels, int);
  ///@}

  ///@{
  /**
   * Count, in every frame, the drawn pixels of each rank's image outside the footprint of its
   * bounds (SLIC only: the other strategies send every pixel). A full pass over the image; it
   * proves the bounds hold what was rendered. Default off.
   */
  vtkSetMacro(FootprintCheck, bool);
  vtkGetMacro(FootprintCheck, bool);
  vtkBooleanMacro(FootprintCheck, bool);
  ///@}

  ///@{
  /**
   * This rank drew data that its LocalBounds do not hold, beyond what its renderer's props show
   * (DrawsOutsideLocalBounds checks those itself). Agreed by every rank: a SLIC frame then falls
   * back to the reference strategy, which sends whole images, instead of losing what lies
   * outside the footprint (the other strategies send every pixel anyway). Default off.
   */
  vtkSetMacro(DrawsOutsideBounds, bool);
  vtkGetMacro(DrawsOutsideBounds, bool);
  ///@}

  /**
   * Whether this rank draws outside its LocalBounds now: DrawsOutsideBounds, a visible prop of
   * the renderer whose bounds LocalBounds do not hold to rounding (geometry beside the volume,
   * such as an outline of the whole data on one rank, or a prop moved by its own transform, with
   * UseBounds on or off), a visible prop without bounds (a 2D actor), or points or lines drawn
   * wider than the margin holds (DrawsWiderThanMargin), in ordered mode or
   * wherever LocalBounds are set. Checked on every frame; such a frame falls back as
   * DrawsOutsideBounds says.
   */
  bool DrawsOutsideLocalBounds();

  /**
   * Whether a visible actor draws points or lines that reach more than MarginPixels past their
   * vertices, and so past the footprint: half the PointSize where it draws points, as sprites or
   * spheres; half the LineWidth where OpenGL draws its lines, and LineWidth * (1/2 + sqrt(1 +
   * a^2) / 4) in a view of aspect a where VTK widens them itself (tubes, or lines wider than the
   * hardware draws), in pixels whatever the camera (times the window's tile scale, in a
   * magnified screenshot's tiles). Raising MarginPixels to the reach brings SLIC back.
   */
  bool DrawsWiderThanMargin();

  ///@{
  /**
   * The rank that receives the final image. Default 0, as vtkCompositer's contract has it.
   */
  vtkSetMacro(HostRank, int);
  vtkGetMacro(HostRank, int);
  ///@}

  ///@{
  /**
   * The last frame, the same on every rank: seconds of each phase (the largest over ranks).
   */
  vtkGetMacro(CompositeTime, double);
  vtkGetMacro(ScheduleTime, double);
  vtkGetMacro(ExchangeTime, double);
  vtkGetMacro(BlendTime, double);
  vtkGetMacro(CollectTime, double);
  ///@}

  enum Phases
  {
    SCHEDULE_PHASE = 0,
    EXCHANGE_PHASE = 1,
    BLEND_PHASE = 2,
    COLLECT_PHASE = 3,
    NUMBER_OF_PHASES = 4
  };

  ///@{
  /**
   * The last frame's phases, one of Phases: "schedule", "exchange", "blend", "collect" (nullptr
   * for any other value); this rank's seconds in each; and the seconds of the slowest rank (the
   * largest total, GetSlowestRank), the same on every rank. The slowest rank's phases add up to at
   * most CompositeTime, which the maxima above, each perhaps another rank's, need not. A phase the
   * strategy does not have (the reference schedules nothing) is 0. Phases interleave in time
   * (SLIC blends between receives), so each is a sum of intervals, not one interval.
   */
  static const char* GetPhaseName(int phase);
  double GetPhaseTime(int phase) const;
  double GetSlowestRankPhaseTime(int phase) const;
  vtkGetMacro(SlowestRank, int);
  ///@}

  ///@{
  /**
   * The last frame's traffic: bytes and messages this rank sent, their totals over ranks, the
   * bytes that entered the host, and pixels that broke the premultiplied contract (all ranks).
   */
  vtkGetMacro(BytesSent, vtkTypeUInt64);
  vtkGetMacro(BytesSentTotal, vtkTypeUInt64);
  vtkGetMacro(BytesIntoHost, vtkTypeUInt64);
  vtkGetMacro(MessagesSent, vtkTypeUInt64);
  vtkGetMacro(MessagesTotal, vtkTypeUInt64);
  vtkGetMacro(InvalidPixels, vtkTypeUInt64);
  vtkGetMacro(PixelsOutsideFootprint, vtkTypeUInt64);
  ///@}

  enum FrameStatus
  {
    COMPOSITED = 0,
    FELL_BACK = 1,
    FAILED = 2
  };

  ///@{
  /**
   * How the last call ended (one of FrameStatus), its error (empty unless FAILED) and why it fell
   * back (empty unless FELL_BACK), the same on every rank; and how many calls fell back so far.
   */
  vtkGetMacro(LastFrameStatus, int);
  const char* GetLastError() const { return this->LastError.c_str(); }
  const char* GetLastFallbackReason() const { return this->LastFallbackReason.c_str(); }
  vtkGetMacro(FallbackCount, vtkTypeUInt64);
  ///@}

protected:
  explicit vtkSLICStrategyCompositer(const char* algorithm);
  ~vtkSLICStrategyCompositer() override;

  // The options a subclass adds: slic's assignment rule, radix-k's k. Read every frame; the
  // strategy is rebuilt when one changes.
  virtual int GetRadixK() const { return 8; }
  virtual bool GetHostAwareAssignment() const { return false; }

  vtkRenderer* Renderer = nullptr;
  double LocalBounds[6] = { 1, -1, 1, -1, 1, -1 };
  bool OrderedCompositing = false;
  bool ActivePixelEncoding = false;
  int Compression = COMPRESSION_AUTO;
  int MarginPixels = 1;
  int HostRank = 0;
  bool FootprintCheck = false;
  bool DrawsOutsideBounds = false;

  double CompositeTime = 0, ScheduleTime = 0, ExchangeTime = 0, BlendTime = 0, CollectTime = 0;
  double PhaseTimes[NUMBER_OF_PHASES] = {}, SlowestRankPhaseTimes[NUMBER_OF_PHASES] = {};
  int SlowestRank = 0;
  vtkTypeUInt64 BytesSent = 0, BytesSentTotal = 0, BytesIntoHost = 0, MessagesSent = 0, MessagesTotal = 0;
  vtkTypeUInt64 InvalidPixels = 0, PixelsOutsideFootprint = 0, FallbackCount = 0;
  int LastFrameStatus = COMPOSITED;

private:
  vtkSLICStrategyCompositer(const vtkSLICStrategyCompositer&) = delete;
  void operator=(const vtkSLICStrategyCompositer&) = delete;

  bool MakeCommunicator(vtkDataArray* pBuf);
  bool FootprintsRestOnBounds() const;
  bool PropsOutsideLocalBounds();
  void Composite(vtkDataArray* pBuf, vtkFloatArray* zBuf);
  std::array<int, 2> ImageSize(vtkIdType pixels) const;
  void Fail(vtkDataArray* pBuf, const std::string& error);
  void WriteResult(vtkDataArray* pBuf, vtkFloatArray* zBuf, bool rgb);

  struct Internals;
  std::unique_ptr<Internals> Internal;
  std::string Algorithm;
  std::string LastError, LastFallbackReason;
  bool WarnedOfFallback = false;
};

#endif
