#pragma once
// Scheduled Linear Image Compositing (Stompel, Ma, Lum, Ahrens, Patchett, PVG 2003).
//
// Every rank projects every rank's bounds, scan-converts them into spans with cover sets and
// computes the same schedule. Background is never sent; a span one rank covers goes straight to
// the host; an overlap span is blended by one rank of its cover set, which sends the result on.
// Two messages at most per pair of ranks per frame: pieces (and no-overlap spans), then results.
// With active-pixel encoding, the background inside spans stays home too.
#include "geometry/Footprint.h"
#include "image/RangeCodec.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"
#include "strategy/Strategy.h"

#include <limits>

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
  void finishAfterFailure(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;

private:
  // Pieces and assembly sources name a slice of a receive buffer, or this rank's own image.
  static constexpr uint32_t LocalImage = std::numeric_limits<uint32_t>::max();
  struct WireSlice
  {
    const uint8_t* begin = nullptr;
    const uint8_t* end = nullptr;
  };
  // A slice still to be found in a peer's message: which one, and how many pixels it packs.
  struct Slot
  {
    uint32_t slice;
    uint32_t pixels;
  };
  // An overlap span this rank blends: its pieces in visibility order, and where the result goes.
  struct BlendJob
  {
    uint32_t span;
    uint32_t firstPiece;
    uint8_t* color;
    float* depth;
    bool sendsResult;
  };
  // A span the host writes into the final image.
  struct AssemblyJob
  {
    uint32_t span;
    uint32_t source; // a slice, or LocalImage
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

  // What a rank sends: what it packed, or nothing once it has failed.
  enum class Payload
  {
    Packed,
    Empty
  };
  // How far this frame's exchange got on this rank: after a failure, what the peers still wait for.
  struct Progress
  {
    bool geometryChecked = false;
    bool receivesPosted = false;
    int piecesPostedTo = 0; // pieces to every rank below this one are posted
    bool resultPosted = false;
  };
  struct GeometryRecord
  {
    uint64_t checksum;
    uint64_t failed;
  };

  void computeSchedule(const PreparedFrame& frame);
  bool geometryAgrees(const PreparedFrame& frame, bool failed, Statistics& statistics);
  void sizeMessages(const PreparedFrame& frame);
  void postReceives();
  void planAndPack(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics);
  uint32_t expectSlice(std::vector<Slot>& slots, const Span& span);
  void addBlendJob(uint32_t spanIndex, const PreparedFrame& frame, const ImageView& result);
  void postPieces(Payload payload);
  void locate(const std::vector<std::vector<Slot>>& slots, const std::vector<uint8_t>& buffer,
    const std::vector<size_t>& offsets, const std::vector<size_t>& received, Statistics& statistics);
  void blendSpans(const PreparedFrame& frame, const ConstImageView& local, Statistics& statistics);
  void postResult(const PreparedFrame& frame, Payload payload);
  void assemble(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics);
  void countPixelsOutsideFootprint(const PreparedFrame& frame, const ConstImageView& local, Statistics& statistics) const;

  StrategyOptions options_;
  FrameScheduler scheduler_;
  FrameDescription scheduledFor_; // what the schedule was computed for, while hasSchedule_
  bool hasSchedule_ = false;
  RangeCodec codec_;
  MessageCompressor compressor_; // this frame's codec for every message

  // Per peer: capacities, offsets into the matching buffer, and the bytes that travelled.
  std::vector<size_t> pieceSendCapacity_, pieceSendOffset_;
  std::vector<size_t> pieceReceiveCapacity_, pieceReceiveOffset_, pieceReceived_;
  std::vector<size_t> resultReceiveCapacity_, resultReceiveOffset_, resultReceived_;
  size_t resultSendCapacity_ = 0;
  size_t resultBlendBytes_ = 0; // the blended results, dense
  std::vector<uint8_t> pieceSendBuffer_, pieceReceiveBuffer_, resultSendBuffer_, resultReceiveBuffer_;
  std::vector<uint8_t> blendScratch_; // active-pixel mode: results before they are encoded
  std::vector<size_t> sendCursor_;    // where planAndPack writes next, per peer
  size_t resultCursor_ = 0;

  // Per peer, the slices its messages hold, in the order it packs them.
  std::vector<std::vector<Slot>> pieceSlots_, resultSlots_;
  std::vector<WireSlice> slices_;
  std::vector<uint32_t> pieces_; // blend jobs' contributors: a slice, or LocalImage
  std::vector<BlendJob> blendJobs_;
  std::vector<AssemblyJob> assemblyJobs_;
  std::vector<int32_t> orderedCover_; // scratch
  std::vector<GeometryRecord> geometryRecords_; // every rank's (checkAgreement)
  Progress progress_;

  RequestSet pieceReceives_, resultReceives_, sends_;
};

} // namespace slic
