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
#include "strategy/SLICPlan.h"
#include "strategy/Strategy.h"


namespace slic
{

class SLICStrategy final : public Strategy
{
public:
  SLICStrategy(Communicator& communicator, const StrategyOptions& options);
  StrategySupport support() const override { return { "slic", true, true, true, options_.clipToDrawnRegion }; }

  // The last frame's schedule on this rank: its own spans, or every span on the host.
  const Schedule& schedule() const { return scheduler_.schedule(); }
  const std::vector<Footprint>& footprints() const { return scheduler_.footprints(); }

protected:
  void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;
  void finishAfterFailure(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;

private:
  // Where a received slice lies in its receive buffer; null when it did not decode.
  struct WireSlice
  {
    const uint8_t* begin = nullptr;
    const uint8_t* end = nullptr;
  };
  struct BlendTarget
  {
    uint8_t* color;
    float* depth;
  };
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
    int receivesPostedTo = 0; // receive slots (2 * rank + 0 for pieces, + 1 for results) below are posted
    int piecesPostedTo = 0;   // pieces to every rank below this one are posted
    bool resultPosted = false;
  };
  struct GeometryRecord
  {
    uint64_t checksum;
    uint64_t failed;
  };

  void computeSchedule(const PreparedFrame& frame);
  bool geometryAgrees(const PreparedFrame& frame, bool failed, Statistics& statistics);
  void countPixelsOutsideFootprint(const PreparedFrame& frame, const ConstImageView& local, Statistics& statistics) const;
  void planExchange(const PreparedFrame& frame);
  void postReceives();
  void pack(const PreparedFrame& frame, const ConstImageView& local, Statistics& statistics);
  void postPieces(Payload payload);
  void locate(const std::vector<std::vector<SLICPlan::Slot>>& slots, const std::vector<uint8_t>& buffer,
    const std::vector<size_t>& offsets, const std::vector<size_t>& received, Statistics& statistics);
  void locatePeer(const std::vector<SLICPlan::Slot>& slots, const uint8_t* message, size_t bytes, Statistics& statistics);
  void receivePiecesAndBlend(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics);
  BlendTarget targetOf(const SLICPlan::BlendJob& job, const PreparedFrame& frame, const ImageView& result);
  void blend(const SLICPlan::BlendJob& job, const PreparedFrame& frame, const ConstImageView& local,
    const ImageView& result, Statistics& statistics);
  void postResult(const PreparedFrame& frame, Payload payload);
  void assemble(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics);

  StrategyOptions options_;
  FrameScheduler scheduler_;
  FrameDescription scheduledFor_; // what the schedule was computed for, while hasSchedule_
  FootprintClipping scheduledForClipping_;
  bool hasSchedule_ = false;
  RangeCodec codec_;
  MessageCompressor compressor_; // this frame's codec for every message

  SLICPlan plan_;
  int hostRank_ = 0;

  // Blend on arrival: who sent each piece message, and what each blend still lacks.
  std::vector<int> pieceMessageSender_; // by message index in pieceReceives_
  std::vector<std::vector<uint32_t>> jobsWaitingOn_; // per peer
  std::vector<uint32_t> piecesMissing_;              // per blend job

  // Per peer: offsets into the matching buffer, and the bytes packed or that travelled.
  std::vector<size_t> pieceSendOffset_, packedBytes_;
  std::vector<size_t> pieceReceiveOffset_, pieceReceived_;
  std::vector<size_t> resultReceiveOffset_, resultReceived_;
  std::vector<uint8_t> pieceSendBuffer_, pieceReceiveBuffer_, resultSendBuffer_, resultReceiveBuffer_;
  std::vector<uint8_t> blendScratch_; // active-pixel mode: results before they are encoded
  std::vector<WireSlice> slices_;     // the plan's slices, found in the receive buffers
  std::vector<GeometryRecord> geometryRecords_; // every rank's (checkAgreement)
  Progress progress_;

  RequestSet pieceReceives_, resultReceives_, sends_;
};

} // namespace slic
