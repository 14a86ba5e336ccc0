#pragma once
// Scheduled Linear Image Compositing (Stompel, Ma, Lum, Ahrens, Patchett, PVG 2003).
//
// Every rank projects every rank's bounds, scan-converts them into spans with cover sets and
// computes the same schedule. Background is never sent; a span one rank covers goes straight to
// the host; an overlap span is blended by one rank of its cover set, which sends the result on.
// Two messages at most per pair of ranks per frame: pieces (and no-overlap spans), then results.
#include "geometry/Footprint.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"
#include "strategy/Strategy.h"

#include <memory>

namespace slic
{

class SLICStrategy final : public Strategy
{
public:
  SLICStrategy(Communicator& communicator, const StrategyOptions& options);
  StrategySupport support() const override { return { "slic", true, true, true }; }

  // The last frame's schedule on this rank: its own spans, or every span on the host.
  const Schedule& schedule() const { return scheduler_.schedule(); }
  const std::vector<Footprint>& footprints() const { return scheduler_.footprints(); }

protected:
  void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;

private:
  struct Piece
  {
    const uint8_t* color;
    const float* depth;
  };
  // An overlap span this rank blends: its pieces in visibility order, and where the result goes.
  struct BlendJob
  {
    uint32_t span;
    uint32_t firstPiece;
    uint8_t* color;
    float* depth;
  };
  // A span the host writes into the final image from a wire buffer (null: from its own image).
  struct AssemblyJob
  {
    uint32_t span;
    const uint8_t* wire;
  };

  // What this rank does with one span. sizeMessages and planAndPack both read it, so the bytes
  // sized and the bytes packed cannot disagree.
  struct SpanRole
  {
    int32_t sendTo = -1;     // send this rank's piece there: the compositor, or the host when k = 1
    bool blends = false;     // this rank composites the span
    int32_t hostSource = -1; // host only: whose bytes fill the span in the final image
    bool hostSourceSendsResult = false; // ... a blended result rather than its own piece
  };
  SpanRole roleOf(const Span& span, int32_t me, int32_t host) const;

  void computeSchedule(const PreparedFrame& frame);
  void sizeMessages(const PreparedFrame& frame);
  void planAndPack(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result);
  void addBlendJob(uint32_t spanIndex, const PreparedFrame& frame, const ConstImageView& local, const ImageView& result);
  void postReceives();
  void postSends();
  void blendSpans(const PreparedFrame& frame, Statistics& statistics);
  void assemble(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result);

  std::unique_ptr<AssignmentPolicy> policy_;
  FrameScheduler scheduler_;

  // Per peer byte counts and offsets into the matching buffer; reused across frames.
  std::vector<size_t> pieceSendBytes_, pieceSendOffset_;
  std::vector<size_t> pieceReceiveBytes_, pieceReceiveOffset_;
  std::vector<size_t> resultReceiveBytes_, resultReceiveOffset_;
  size_t resultSendBytes_ = 0;
  std::vector<uint8_t> pieceSendBuffer_, pieceReceiveBuffer_, resultSendBuffer_, resultReceiveBuffer_;
  // Where planAndPack writes or reads next, per peer.
  std::vector<size_t> sendCursor_, receiveCursor_, resultReceiveCursor_;
  size_t resultSendCursor_ = 0;

  std::vector<Piece> pieces_;
  std::vector<BlendJob> blendJobs_;
  std::vector<AssemblyJob> assemblyJobs_;
  std::vector<int32_t> orderedCover_; // scratch

  RequestSet pieceReceives_, resultReceives_, sends_;
};

} // namespace slic
