#include "strategy/SLICStrategy.h"
#include "strategy/MessageTags.h"

#include "blend/Accumulate.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <type_traits>
#include <stdexcept>

namespace slic
{
namespace
{

void exclusivePrefixSum(const std::vector<size_t>& counts, std::vector<size_t>& offsets)
{
  offsets.resize(counts.size());
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), size_t{ 0 });
}

size_t total(const std::vector<size_t>& counts)
{
  return std::accumulate(counts.begin(), counts.end(), size_t{ 0 });
}

// Pixels in [begin, end) whose colour is not all zero bits, read as whole words (one of 4 bytes, or
// two of 8) so that the loop vectorises.
template <size_t PixelBytes>
uint64_t countNonZero(const uint8_t* color, int64_t begin, int64_t end)
{
  using Word = std::conditional_t<PixelBytes == 4, uint32_t, uint64_t>;
  constexpr size_t Words = PixelBytes / sizeof(Word);
  uint64_t count = 0;
  for (int64_t pixel = begin; pixel < end; ++pixel)
  {
    Word words[Words];
    std::memcpy(words, color + size_t(pixel) * PixelBytes, PixelBytes);
    Word any = 0;
    for (size_t w = 0; w < Words; ++w)
    {
      any |= words[w];
    }
    count += any != 0 ? 1 : 0;
  }
  return count;
}

uint64_t countNonZeroColor(const uint8_t* color, size_t pixelBytes, int64_t begin, int64_t end)
{
  return pixelBytes == 4 ? countNonZero<4>(color, begin, end) : countNonZero<16>(color, begin, end);
}

uint64_t countNearerThanFar(const float* depth, int64_t begin, int64_t end)
{
  uint64_t count = 0;
  for (int64_t pixel = begin; pixel < end; ++pixel)
  {
    count += depth[pixel] < 1.0f ? 1 : 0;
  }
  return count;
}

// The background wherever the schedule has no span. The host writes every span's pixels itself
// (a copy or a first blend), so clearing the whole image first wrote those twice.
void clearOutsideSpans(const ImageView& result, const Schedule& schedule, bool depth)
{
  const size_t colorBytes = colorBytesPerPixel(result.format);
  const auto clear = [&](int32_t y, int32_t x0, int32_t x1)
  {
    if (x0 < x1)
    {
      std::memset(result.colorAt(x0, y), 0, size_t(x1 - x0) * colorBytes);
      if (depth)
      {
        std::fill(result.depthAt(x0, y), result.depthAt(x1, y), 1.0f);
      }
    }
  };
  size_t next = 0;
  for (int32_t y = 0; y < result.height; ++y)
  {
    int32_t x = 0;
    for (; next < schedule.spans.size() && schedule.spans[next].y == y; ++next)
    {
      clear(y, x, schedule.spans[next].x0);
      x = schedule.spans[next].x1;
    }
    clear(y, x, result.width);
  }
}

// A received slice that did not decode is recorded and skipped: every message still completes,
// and the statistics' collective tells every rank.
void recordDecode(const uint8_t* end, Statistics& statistics)
{
  if (!end)
  {
    statistics.faults.report(Problem::DecodeFailure);
  }
}
} // namespace

SLICStrategy::SLICStrategy(Communicator& communicator, const StrategyOptions& options)
  : Strategy(communicator, options.compression)
  , options_(options)
{
  agreeOnOptions({ int64_t(options.assignment), options.activePixels, options.trimSpanEnds, options.checkFootprints,
    options.checkAgreement, options.clipToDrawnRegion, int64_t(options.compression) });
}

// The paper's compositing step: plan from the schedule, post every receive, pack and post the
// pieces, blend the overlap spans, send their results to the host, which assembles the image.
void SLICStrategy::compositeFrame(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  Communicator& comm = communicator();
  const bool isHost = comm.rank() == frame.description.hostRank;
  const double start = comm.now();
  progress_ = {};
  computeSchedule(frame);
  statistics.spans = schedule().spans.size();
  if (options_.checkAgreement && !geometryAgrees(frame, false, statistics))
  {
    return; // every rank skips the exchange together
  }
  if (options_.checkFootprints)
  {
    countPixelsOutsideFootprint(frame, local, statistics);
  }
  const double scheduled = comm.now();
  statistics.seconds.schedule = scheduled - start;

  planExchange(frame);
  postReceives();
  pack(frame, local, statistics);
  postPieces(Payload::Packed);
  if (isHost)
  {
    clearOutsideSpans(result, schedule(), frame.layout.hasDepth());
  }
  receivePiecesAndBlend(frame, local, result, statistics);
  postResult(frame, Payload::Packed);
  const double blended = comm.now();
  statistics.seconds.exchange = blended - scheduled - statistics.seconds.blend;

  comm.waitAll(resultReceives_);
  if (isHost)
  {
    locate(plan_.resultSlots, resultReceiveBuffer_, resultReceiveOffset_, resultReceived_, statistics);
    assemble(frame, local, result, statistics);
  }
  comm.waitAll(sends_);
  statistics.seconds.collect = comm.now() - blended;
}

// The peers' messages are still received, and this rank's go out empty: their contents may be lost.
void SLICStrategy::finishAfterFailure(
  const PreparedFrame& frame, const ConstImageView&, const ImageView&, Statistics& statistics)
{
  if (options_.checkAgreement && !progress_.geometryChecked)
  {
    geometryAgrees(frame, true, statistics); // every rank learns of the failure and skips the exchange
    return;
  }
  Communicator& comm = communicator();
  const int receiveSlots = 2 * comm.size();
  if (progress_.receivesPostedTo == 0)
  {
    // No request points into any buffer yet (sends are posted after every receive): the buffers
    // may be what failed, and empty messages need none, so what was allocated goes back, and the
    // peers' messages can be received and dropped. Once a receive is posted, every buffer stays
    // until the requests into it complete.
    for (std::vector<uint8_t>* buffer :
      { &pieceSendBuffer_, &pieceReceiveBuffer_, &resultSendBuffer_, &resultReceiveBuffer_, &blendScratch_ })
    {
      std::vector<uint8_t>().swap(*buffer);
    }
    computeSchedule(frame); // only the plan: the failure may have come before it
    hostRank_ = frame.description.hostRank;
    planSLICExchange(
      schedule(), comm.rank(), hostRank_, comm.size(), options_.assignment, codec_, frame.orderPosition, plan_);
  }
  postPieces(Payload::Empty);
  postResult(frame, Payload::Empty);
  // The peers' messages whose receives were not posted are received and dropped; the others are
  // waited for below, into the buffers they were posted with.
  for (int slot = progress_.receivesPostedTo; slot < receiveSlots; ++slot)
  {
    const int rank = slot / 2;
    const bool pieces = slot % 2 == 0;
    const size_t capacity = (pieces ? plan_.pieceReceiveCapacity : plan_.resultReceiveCapacity)[size_t(rank)];
    if (capacity > 0)
    {
      comm.discardReceiveUpTo(rank, pieces ? tags::SLICPieces : tags::SLICResults, capacity, compressor_);
    }
  }
  comm.waitAll(pieceReceives_);
  comm.waitAll(resultReceives_);
  comm.waitAll(sends_);
}

void SLICStrategy::computeSchedule(const PreparedFrame& frame)
{
  const FrameDescription& d = frame.description;
  const int me = communicator().rank();
  const ViewGeometry view{ d.width, d.height, d.viewProjection, d.marginPixels };
  const AssignmentPolicy policy(options_.assignment, d.hostRank);
  codec_ = RangeCodec(frame.layout, spanEncoding(options_, frameCompression()));
  if (compressor_.compression() != frameCompression())
  {
    compressor_ = MessageCompressor(frameCompression());
  }
  // A time series played with a fixed camera: the same inputs give the same schedule.
  const FrameDescription& had = scheduledFor_;
  const bool sameInputs = options_.reuseSchedule && hasSchedule_ && had.width == d.width && had.height == d.height &&
    had.marginPixels == d.marginPixels && had.hostRank == d.hostRank && had.viewProjection == d.viewProjection &&
    had.bounds == d.bounds && scheduledForClipping_ == frame.clipping;
  if (sameInputs)
  {
    return;
  }
  hasSchedule_ = false;
  scheduler_.compute(d.bounds, view, me, me == d.hostRank, policy, frame.clipping);
  scheduledFor_ = d;
  scheduledForClipping_ = frame.clipping;
  hasSchedule_ = true;
}

// One allgather, before any message is posted: every rank learns whether all computed the same
// geometry and none has failed, and so whether every rank goes on to the exchange. A rank that
// differs from the first sound rank reports the disagreement; a failed rank reports its own failure.
bool SLICStrategy::geometryAgrees(const PreparedFrame& frame, bool failed, Statistics& statistics)
{
  GeometryRecord mine{ 0, failed ? 1u : 0u };
  if (!failed)
  {
    const FrameDescription& d = frame.description;
    const ViewGeometry view{ d.width, d.height, d.viewProjection, d.marginPixels };
    mine.checksum = scheduler_.geometryChecksum(d.bounds, view, frame.visibilityOrder, frame.clipping.nearPlanes);
  }
  geometryRecords_.resize(size_t(communicator().size()));
  communicator().allGather(&mine, sizeof(mine), geometryRecords_.data());
  progress_.geometryChecked = true;
  const auto sound = std::find_if(
    geometryRecords_.begin(), geometryRecords_.end(), [](const GeometryRecord& r) { return r.failed == 0; });
  bool agree = true;
  for (const GeometryRecord& record : geometryRecords_)
  {
    agree = agree && record.failed == 0 && record.checksum == sound->checksum;
  }
  if (!failed && mine.checksum != sound->checksum)
  {
    statistics.faults.report(Problem::GeometryDisagreement);
  }
  return agree;
}

// SLIC's premise: a rank drew nothing outside its footprint, so nothing there is lost. Background
// is transparent black in over mode and the far depth in z-buffer mode.
void SLICStrategy::countPixelsOutsideFootprint(
  const PreparedFrame& frame, const ConstImageView& local, Statistics& statistics) const
{
  const Footprint& own = footprints()[size_t(communicator().rank())];
  const auto countDrawn = [&](int64_t begin, int64_t end) {
    return frame.layout.hasDepth() ? countNearerThanFar(local.depth, begin, end)
                                   : countNonZeroColor(local.color, frame.layout.colorBytes(), begin, end);
  };
  uint64_t outside = 0;
  for (int32_t y = 0; y < local.height; ++y)
  {
    const int64_t row = int64_t{ y } * local.width;
    const RowInterval inside = own.row(y);
    if (inside.isEmpty())
    {
      outside += countDrawn(row, row + local.width);
      continue;
    }
    outside += countDrawn(row, row + inside.x0) + countDrawn(row + inside.x1, row + local.width);
  }
  statistics.pixelsOutsideFootprint = outside;
}

// The plan, and buffers for every message it sizes.
void SLICStrategy::planExchange(const PreparedFrame& frame)
{
  const Communicator& comm = communicator();
  planSLICExchange(schedule(), comm.rank(), frame.description.hostRank, comm.size(), options_.assignment, codec_,
    frame.orderPosition, plan_);
  hostRank_ = frame.description.hostRank;
  pieceMessageSender_.clear();
  exclusivePrefixSum(plan_.pieceSendCapacity, pieceSendOffset_);
  exclusivePrefixSum(plan_.pieceReceiveCapacity, pieceReceiveOffset_);
  exclusivePrefixSum(plan_.resultReceiveCapacity, resultReceiveOffset_);
  pieceSendBuffer_.resize(total(plan_.pieceSendCapacity));
  pieceReceiveBuffer_.resize(total(plan_.pieceReceiveCapacity));
  resultReceiveBuffer_.resize(total(plan_.resultReceiveCapacity));
  resultSendBuffer_.resize(plan_.resultSendCapacity);
  blendScratch_.resize(codec_.sendsRecords() ? plan_.resultBlendBytes : 0);
  pieceReceived_.assign(size_t(comm.size()), 0);
  resultReceived_.assign(size_t(comm.size()), 0);
  slices_.assign(plan_.sliceCount, {});
}

// Slot by slot, each recorded once posted, so that a rank failing part-way drops only the
// messages it has no receive for (finishAfterFailure).
void SLICStrategy::postReceives()
{
  Communicator& comm = communicator();
  pieceMessageSender_.reserve(size_t(comm.size())); // no allocation once a receive is posted
  for (int rank = 0; rank < comm.size(); ++rank)
  {
    if (plan_.pieceReceiveCapacity[rank] > 0)
    {
      const int message = comm.postCompressedReceiveUpTo(pieceReceives_, rank, tags::SLICPieces,
        pieceReceiveBuffer_.data() + pieceReceiveOffset_[rank], plan_.pieceReceiveCapacity[rank],
        &pieceReceived_[rank], compressor_);
      pieceMessageSender_.resize(size_t(message) + 1);
      pieceMessageSender_[size_t(message)] = rank;
    }
    progress_.receivesPostedTo = 2 * rank + 1;
    if (plan_.resultReceiveCapacity[rank] > 0)
    {
      comm.postCompressedReceiveUpTo(resultReceives_, rank, tags::SLICResults,
        resultReceiveBuffer_.data() + resultReceiveOffset_[rank], plan_.resultReceiveCapacity[rank],
        &resultReceived_[rank], compressor_);
    }
    progress_.receivesPostedTo = 2 * rank + 2;
  }
}

// The host's message first, so that the spans with no overlap travel while compositors blend. From
// the first peer not yet posted to, so that a rank finishing after a failure posts each once.
void SLICStrategy::postPieces(Payload payload)
{
  Communicator& comm = communicator();
  for (int i = progress_.piecesPostedTo; i < comm.size(); ++i)
  {
    const int rank = (hostRank_ + i) % comm.size();
    if (plan_.pieceSendCapacity[rank] > 0)
    {
      const bool packed = payload == Payload::Packed;
      comm.postCompressedSendUpTo(sends_, rank, tags::SLICPieces,
        packed ? pieceSendBuffer_.data() + pieceSendOffset_[rank] : nullptr, packed ? packedBytes_[rank] : 0,
        plan_.pieceSendCapacity[rank], compressor_);
    }
    progress_.piecesPostedTo = i + 1;
  }
}

// Each peer's spans in the order the peer's plan expects them: no span headers travel. Every span
// this rank contributes is audited and packed in one visit, so its pixels are read from memory once.
void SLICStrategy::pack(const PreparedFrame& frame, const ConstImageView& local, Statistics& statistics)
{
  const size_t peers = pieceSendOffset_.size();
  packedBytes_.assign(peers, 0);
  for (const SLICPlan::OwnSpan& own : plan_.ownSpans)
  {
    const Span& span = schedule().spans[own.span];
    const PixelRange range = rowSegment(local, span.y, span.x0, span.x1);
    auditPixels(local, frame.layout, range, statistics.invalidInput);
    if (own.sendTo >= 0)
    {
      const size_t peer = size_t(own.sendTo);
      uint8_t* const begin = pieceSendBuffer_.data() + pieceSendOffset_[peer];
      packedBytes_[peer] = size_t(codec_.pack(local, range, begin + packedBytes_[peer]) - begin);
    }
  }
}

void SLICStrategy::locate(const std::vector<std::vector<SLICPlan::Slot>>& slots, const std::vector<uint8_t>& buffer,
  const std::vector<size_t>& offsets, const std::vector<size_t>& received, Statistics& statistics)
{
  for (size_t peer = 0; peer < slots.size(); ++peer)
  {
    locatePeer(slots[peer], buffer.data() + offsets[peer], received[peer], statistics);
  }
}

// A slice that does not decode, and every later one from that peer, stays null.
void SLICStrategy::locatePeer(
  const std::vector<SLICPlan::Slot>& slots, const uint8_t* message, size_t bytes, Statistics& statistics)
{
  const auto skip = [](size_t, size_t, const uint8_t*, const float*) {};
  const uint8_t* cursor = message;
  const uint8_t* end = message + bytes;
  for (const SLICPlan::Slot& slot : slots)
  {
    const uint8_t* next = cursor ? codec_.forEachRun(cursor, end, slot.pixels, skip) : nullptr;
    recordDecode(next, statistics);
    slices_[slot.slice] = { next ? cursor : nullptr, next };
    cursor = next;
  }
}

// Blend on arrival: each overlap span as soon as its last piece is in, while the others travel.
// Each span still blends its pieces in visibility order, so the bits do not depend on arrival.
void SLICStrategy::receivePiecesAndBlend(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  Communicator& comm = communicator();
  const size_t ranks = size_t(comm.size());
  jobsWaitingOn_.resize(ranks);
  for (auto& jobs : jobsWaitingOn_)
  {
    jobs.clear();
  }
  piecesMissing_.assign(plan_.blendJobs.size(), 0);
  for (uint32_t j = 0; j < plan_.blendJobs.size(); ++j)
  {
    const SLICPlan::BlendJob& job = plan_.blendJobs[j];
    for (uint32_t i = 0; i < job.pieceCount; ++i)
    {
      const uint32_t piece = plan_.pieces[job.firstPiece + i];
      if (piece != SLICPlan::LocalImage)
      {
        ++piecesMissing_[j];
        jobsWaitingOn_[size_t(plan_.sliceSender[piece])].push_back(j);
      }
    }
  }
  for (int message; (message = comm.waitAnyMessage(pieceReceives_)) >= 0;)
  {
    const int peer = pieceMessageSender_[size_t(message)];
    locatePeer(plan_.pieceSlots[size_t(peer)], pieceReceiveBuffer_.data() + pieceReceiveOffset_[size_t(peer)],
      pieceReceived_[size_t(peer)], statistics);
    for (const uint32_t j : jobsWaitingOn_[size_t(peer)])
    {
      if (--piecesMissing_[j] == 0)
      {
        const double start = comm.now();
        blend(plan_.blendJobs[j], frame, local, result, statistics);
        statistics.seconds.blend += comm.now() - start;
      }
    }
  }
}

// Where a blend job's result goes: the host's final image, or this rank's results for the host
// (dense results go out as they are; those sent as records are blended aside and encoded after).
SLICStrategy::BlendTarget SLICStrategy::targetOf(
  const SLICPlan::BlendJob& job, const PreparedFrame& frame, const ImageView& result)
{
  const Span& span = schedule().spans[job.span];
  const bool depth = frame.layout.hasDepth();
  if (!job.sendsResult)
  {
    return { result.colorAt(span.x0, span.y), depth ? result.depthAt(span.x0, span.y) : nullptr };
  }
  uint8_t* color = (codec_.sendsRecords() ? blendScratch_.data() : resultSendBuffer_.data()) + job.resultOffset;
  const size_t colorBytes = size_t(span.length()) * frame.layout.colorBytes();
  return { color, depth ? reinterpret_cast<float*>(color + colorBytes) : nullptr };
}

// Front to back: the span's first piece is copied, the others accumulated behind it.
void SLICStrategy::blend(const SLICPlan::BlendJob& job, const PreparedFrame& frame, const ConstImageView& local,
  const ImageView& result, Statistics& statistics)
{
  const PixelLayout& layout = frame.layout;
  const Span& span = schedule().spans[job.span];
  const size_t count = size_t(span.length());
  const BlendTarget to = targetOf(job, frame, result);
  for (uint32_t i = 0; i < job.pieceCount; ++i)
  {
    const uint32_t piece = plan_.pieces[job.firstPiece + i];
    if (piece == SLICPlan::LocalImage)
    {
      statistics.blendedPixels += accumulateBehind(layout, to.color, to.depth, local.colorAt(span.x0, span.y),
        layout.hasDepth() ? local.depthAt(span.x0, span.y) : nullptr, count, i == 0);
      continue;
    }
    const WireSlice& slice = slices_[piece];
    if (slice.begin)
    {
      recordDecode(accumulatePacked(
        codec_, slice.begin, slice.end, count, to.color, to.depth, i == 0, &statistics.blendedPixels), statistics);
    }
  }
}

void SLICStrategy::postResult(const PreparedFrame& frame, Payload payload)
{
  if (plan_.resultSendCapacity == 0 || progress_.resultPosted)
  {
    return;
  }
  size_t bytes = payload == Payload::Packed ? plan_.resultBlendBytes : 0;
  if (payload == Payload::Packed && codec_.sendsRecords())
  {
    uint8_t* out = resultSendBuffer_.data();
    for (const SLICPlan::BlendJob& job : plan_.blendJobs)
    {
      if (job.sendsResult)
      {
        const BlendTarget blended = targetOf(job, frame, ImageView{});
        out = codec_.encode(blended.color, blended.depth, size_t(schedule().spans[job.span].length()), out);
      }
    }
    bytes = size_t(out - resultSendBuffer_.data());
  }
  communicator().postCompressedSendUpTo(sends_, frame.description.hostRank, tags::SLICResults,
    payload == Payload::Packed ? resultSendBuffer_.data() : nullptr, bytes, plan_.resultSendCapacity, compressor_);
  progress_.resultPosted = true;
}

// Every span of the final image: the host's own pixels, or a slice, with the host's own piece
// blended behind a result where the host finishes the span.
void SLICStrategy::assemble(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  const PixelLayout& layout = frame.layout;
  const bool depth = layout.hasDepth();
  for (const SLICPlan::AssemblyJob& job : plan_.assemblyJobs)
  {
    const Span& span = schedule().spans[job.span];
    if (job.source == SLICPlan::LocalImage)
    {
      copySegment(local, layout, span.y, span.x0, span.x1, result);
      continue;
    }
    const WireSlice& slice = slices_[job.source];
    if (!slice.begin)
    {
      continue;
    }
    uint8_t* const color = result.colorAt(span.x0, span.y);
    float* const spanDepth = depth ? result.depthAt(span.x0, span.y) : nullptr;
    const size_t count = size_t(span.length());
    recordDecode(accumulatePacked(codec_, slice.begin, slice.end, count, color, spanDepth, true), statistics);
    if (job.ownPieceBehind)
    {
      statistics.blendedPixels += accumulateBehind(layout, color, spanDepth, local.colorAt(span.x0, span.y),
        depth ? local.depthAt(span.x0, span.y) : nullptr, count, false);
    }
  }
}

} // namespace slic
