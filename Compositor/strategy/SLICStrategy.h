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

  void computeSchedule(const PreparedFrame& frame);
  void sizeMessages(const PreparedFrame& frame);
  void planAndPack(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result);
  void addBlendJob(uint32_t spanIndex, const PreparedFrame& frame, const ConstImageView& local,
    const ImageView& result, std::vector<size_t>& receiveCursor, size_t& resultCursor);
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

  std::vector<Piece> pieces_;
  std::vector<BlendJob> blendJobs_;
  std::vector<AssemblyJob> assemblyJobs_;
  std::vector<int32_t> orderedCover_; // scratch

  RequestSet pieceReceives_, resultReceives_, sends_;
};

} // namespace slic
