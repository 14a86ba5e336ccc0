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
}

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

  sizeMessages(frame);
  postReceives();
  planAndPack(frame, local, result, statistics);
  postPieces(Payload::Packed);
  if (isHost)
  {
    clearToBackground(result, frame.description.mode);
  }
  comm.waitAll(pieceReceives_);
  locate(pieceSlots_, pieceReceiveBuffer_, pieceReceiveOffset_, pieceReceived_, statistics);
  const double exchanged = comm.now();
  statistics.seconds.exchange = exchanged - scheduled;

  blendSpans(frame, local, statistics);
  postResult(frame, Payload::Packed);
  const double blended = comm.now();
  statistics.seconds.blend = blended - exchanged;

  comm.waitAll(resultReceives_);
  if (isHost)
  {
    locate(resultSlots_, resultReceiveBuffer_, resultReceiveOffset_, resultReceived_, statistics);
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
  if (!progress_.receivesPosted)
  {
    computeSchedule(frame);
    sizeMessages(frame);
    postReceives();
  }
  postPieces(Payload::Empty);
  postResult(frame, Payload::Empty);
  Communicator& comm = communicator();
  comm.waitAll(pieceReceives_);
  comm.waitAll(resultReceives_);
  comm.waitAll(sends_);
}

void SLICStrategy::computeSchedule(const PreparedFrame& frame)
{
  const FrameDescription& d = frame.description;
  const int me = communicator().rank();
  const ViewGeometry view{ d.width, d.height, d.viewProjection, d.marginPixels };
  const PaperAssignment paper;
  const HostAwareAssignment hostAware(d.hostRank);
  const AssignmentPolicy& policy =
    options_.assignment == AssignmentRule::HostAware ? static_cast<const AssignmentPolicy&>(hostAware) : paper;
  codec_ = RangeCodec(frame.layout, options_.activePixels);
  if (compressor_.compression() != frameCompression())
  {
    compressor_ = MessageCompressor(frameCompression());
  }
  // A time series played with a fixed camera: the same inputs give the same schedule.
  const FrameDescription& had = scheduledFor_;
  const bool sameInputs = options_.reuseSchedule && hasSchedule_ && had.width == d.width && had.height == d.height &&
    had.marginPixels == d.marginPixels && had.hostRank == d.hostRank && had.viewProjection == d.viewProjection &&
    had.bounds == d.bounds;
  if (sameInputs)
  {
    return;
  }
  hasSchedule_ = false;
  scheduler_.compute(d.bounds, view, me, me == d.hostRank, policy);
  scheduledFor_ = d;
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
    mine.checksum = scheduler_.geometryChecksum(d.bounds, view, frame.visibilityOrder);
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

SLICStrategy::SpanRole SLICStrategy::roleOf(const Span& span, int32_t me, int32_t host) const
{
  SpanRole role;
  const int32_t* cover = schedule().cover(span);
  const bool mine = me != host || schedule().covers(span, me);
  if (mine && span.coverCount == 1)
  {
    role.sendTo = me == host ? -1 : host;
  }
  else if (mine)
  {
    role.sendTo = span.compositor == me ? -1 : span.compositor;
    role.blends = span.compositor == me;
  }
  if (me == host && span.coverCount == 1)
  {
    role.hostSource = cover[0];
  }
  else if (me == host && span.compositor != host)
  {
    role.hostSource = span.compositor;
    role.hostSourceSendsResult = true;
  }
  return role;
}

void SLICStrategy::sizeMessages(const PreparedFrame& frame)
{
  const int me = communicator().rank();
  const int host = frame.description.hostRank;
  const size_t ranks = size_t(communicator().size());
  pieceSendCapacity_.assign(ranks, 0);
  pieceReceiveCapacity_.assign(ranks, 0);
  resultReceiveCapacity_.assign(ranks, 0);
  resultSendCapacity_ = 0;
  resultBlendBytes_ = 0;
  for (const Span& span : schedule().spans)
  {
    const size_t bytes = codec_.capacity(span.length());
    const SpanRole role = roleOf(span, me, host);
    if (role.sendTo >= 0)
    {
      pieceSendCapacity_[role.sendTo] += bytes;
    }
    if (role.blends)
    {
      const int32_t* cover = schedule().cover(span);
      for (uint32_t i = 0; i < span.coverCount; ++i)
      {
        pieceReceiveCapacity_[cover[i]] += cover[i] == me ? 0 : bytes;
      }
      resultSendCapacity_ += me == host ? 0 : bytes;
      resultBlendBytes_ += me == host ? 0 : size_t(span.length()) * frame.layout.wireBytes();
    }
    if (role.hostSource >= 0 && role.hostSource != host)
    {
      (role.hostSourceSendsResult ? resultReceiveCapacity_ : pieceReceiveCapacity_)[role.hostSource] += bytes;
    }
  }
  exclusivePrefixSum(pieceSendCapacity_, pieceSendOffset_);
  exclusivePrefixSum(pieceReceiveCapacity_, pieceReceiveOffset_);
  exclusivePrefixSum(resultReceiveCapacity_, resultReceiveOffset_);
  pieceSendBuffer_.resize(total(pieceSendCapacity_));
  pieceReceiveBuffer_.resize(total(pieceReceiveCapacity_));
  resultReceiveBuffer_.resize(total(resultReceiveCapacity_));
  resultSendBuffer_.resize(resultSendCapacity_);
  blendScratch_.resize(codec_.activePixels() ? resultBlendBytes_ : 0);
  pieceReceived_.assign(ranks, 0);
  resultReceived_.assign(ranks, 0);
}

void SLICStrategy::postReceives()
{
  Communicator& comm = communicator();
  for (int rank = 0; rank < comm.size(); ++rank)
  {
    if (pieceReceiveCapacity_[rank] > 0)
    {
      comm.postCompressedReceiveUpTo(pieceReceives_, rank, tags::SLICPieces,
        pieceReceiveBuffer_.data() + pieceReceiveOffset_[rank], pieceReceiveCapacity_[rank], &pieceReceived_[rank],
        compressor_);
    }
    if (resultReceiveCapacity_[rank] > 0)
    {
      comm.postCompressedReceiveUpTo(resultReceives_, rank, tags::SLICResults,
        resultReceiveBuffer_.data() + resultReceiveOffset_[rank], resultReceiveCapacity_[rank],
        &resultReceived_[rank], compressor_);
    }
  }
  progress_.receivesPosted = true;
}

// From the first peer not yet posted to, so that a rank finishing after a failure posts each once.
void SLICStrategy::postPieces(Payload payload)
{
  Communicator& comm = communicator();
  for (int rank = progress_.piecesPostedTo; rank < comm.size(); ++rank)
  {
    if (pieceSendCapacity_[rank] > 0)
    {
      const size_t bytes = payload == Payload::Packed ? sendCursor_[rank] - pieceSendOffset_[rank] : 0;
      comm.postCompressedSendUpTo(sends_, rank, tags::SLICPieces, pieceSendBuffer_.data() + pieceSendOffset_[rank],
        bytes, pieceSendCapacity_[rank], compressor_);
    }
    progress_.piecesPostedTo = rank + 1;
  }
}

// Walks the spans in the same order as sizeMessages, so that every sender packs a peer's spans in
// the order that peer reads them: no span headers travel.
void SLICStrategy::planAndPack(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  const int me = communicator().rank();
  const int host = frame.description.hostRank;
  const size_t ranks = size_t(communicator().size());
  sendCursor_ = pieceSendOffset_;
  resultCursor_ = 0;
  pieceSlots_.resize(ranks);
  resultSlots_.resize(ranks);
  for (size_t rank = 0; rank < ranks; ++rank)
  {
    pieceSlots_[rank].clear();
    resultSlots_[rank].clear();
  }
  slices_.clear();
  pieces_.clear();
  blendJobs_.clear();
  assemblyJobs_.clear();
  for (uint32_t index = 0; index < schedule().spans.size(); ++index)
  {
    const Span& span = schedule().spans[index];
    const SpanRole role = roleOf(span, me, host);
    const PixelRange segment = rowSegment(local, span.y, span.x0, span.x1);
    if (role.sendTo >= 0 || role.blends || role.hostSource == host)
    {
      auditPixels(local, frame.layout, segment, statistics.invalidInput); // this rank's pixels go into the image
    }
    if (role.sendTo >= 0)
    {
      uint8_t* out = pieceSendBuffer_.data() + sendCursor_[role.sendTo];
      sendCursor_[role.sendTo] = size_t(codec_.pack(local, segment, out) - pieceSendBuffer_.data());
    }
    if (role.blends)
    {
      addBlendJob(index, frame, result);
    }
    if (role.hostSource == host)
    {
      assemblyJobs_.push_back({ index, LocalImage });
    }
    else if (role.hostSource >= 0)
    {
      auto& slots = role.hostSourceSendsResult ? resultSlots_ : pieceSlots_;
      assemblyJobs_.push_back({ index, expectSlice(slots[role.hostSource], span) });
    }
  }
}

uint32_t SLICStrategy::expectSlice(std::vector<Slot>& slots, const Span& span)
{
  const uint32_t slice = uint32_t(slices_.size());
  slices_.emplace_back();
  slots.push_back({ slice, uint32_t(span.length()) });
  return slice;
}

void SLICStrategy::addBlendJob(uint32_t spanIndex, const PreparedFrame& frame, const ImageView& result)
{
  const Span& span = schedule().spans[spanIndex];
  const int me = communicator().rank();
  const int32_t* cover = schedule().cover(span);
  orderedCover_.assign(cover, cover + span.coverCount);
  std::sort(orderedCover_.begin(), orderedCover_.end(),
    [&](int32_t a, int32_t b) { return frame.orderPosition[a] < frame.orderPosition[b]; });

  BlendJob job{ spanIndex, uint32_t(pieces_.size()), nullptr, nullptr, me != frame.description.hostRank };
  for (int32_t rank : orderedCover_)
  {
    pieces_.push_back(rank == me ? LocalImage : expectSlice(pieceSlots_[rank], span));
  }
  const bool depth = frame.layout.hasDepth();
  if (job.sendsResult)
  {
    // Dense results go out as they are; encoded ones are blended aside and encoded after.
    uint8_t* base = codec_.activePixels() ? blendScratch_.data() : resultSendBuffer_.data();
    job.color = base + resultCursor_;
    job.depth = depth ? reinterpret_cast<float*>(job.color + size_t(span.length()) * frame.layout.colorBytes()) : nullptr;
    resultCursor_ += size_t(span.length()) * frame.layout.wireBytes();
  }
  else
  {
    job.color = result.colorAt(span.x0, span.y);
    job.depth = depth ? result.depthAt(span.x0, span.y) : nullptr;
  }
  blendJobs_.push_back(job);
}

// A slice that does not decode, and every later one from that peer, stays null.
void SLICStrategy::locate(const std::vector<std::vector<Slot>>& slots, const std::vector<uint8_t>& buffer,
  const std::vector<size_t>& offsets, const std::vector<size_t>& received, Statistics& statistics)
{
  const auto skip = [](size_t, size_t, const uint8_t*, const float*) {};
  for (size_t peer = 0; peer < slots.size(); ++peer)
  {
    const uint8_t* cursor = buffer.data() + offsets[peer];
    const uint8_t* end = cursor + received[peer];
    for (const Slot& slot : slots[peer])
    {
      const uint8_t* next = cursor ? codec_.forEachRun(cursor, end, slot.pixels, skip) : nullptr;
      recordDecode(next, statistics);
      slices_[slot.slice] = { next ? cursor : nullptr, next };
      cursor = next;
    }
  }
}

void SLICStrategy::blendSpans(const PreparedFrame& frame, const ConstImageView& local, Statistics& statistics)
{
  const PixelLayout& layout = frame.layout;
  for (const BlendJob& job : blendJobs_)
  {
    const Span& span = schedule().spans[job.span];
    const size_t count = size_t(span.length());
    for (uint32_t i = 0; i < span.coverCount; ++i)
    {
      const uint32_t piece = pieces_[job.firstPiece + i];
      if (piece == LocalImage)
      {
        statistics.blendedPixels += accumulateBehind(layout, job.color, job.depth, local.colorAt(span.x0, span.y),
          layout.hasDepth() ? local.depthAt(span.x0, span.y) : nullptr, count, i == 0);
        continue;
      }
      const WireSlice& slice = slices_[piece];
      if (slice.begin)
      {
        recordDecode(accumulatePacked(
          codec_, slice.begin, slice.end, count, job.color, job.depth, i == 0, &statistics.blendedPixels), statistics);
      }
    }
  }
}

void SLICStrategy::postResult(const PreparedFrame& frame, Payload payload)
{
  if (resultSendCapacity_ == 0 || progress_.resultPosted)
  {
    return;
  }
  size_t bytes = payload == Payload::Packed ? resultBlendBytes_ : 0;
  if (payload == Payload::Packed && codec_.activePixels())
  {
    uint8_t* out = resultSendBuffer_.data();
    for (const BlendJob& job : blendJobs_)
    {
      if (job.sendsResult)
      {
        out = encodeActivePixels(job.color, job.depth, size_t(schedule().spans[job.span].length()), frame.layout, out);
      }
    }
    bytes = size_t(out - resultSendBuffer_.data());
  }
  communicator().postCompressedSendUpTo(sends_, frame.description.hostRank, tags::SLICResults,
    resultSendBuffer_.data(), bytes, resultSendCapacity_, compressor_);
  progress_.resultPosted = true;
}

void SLICStrategy::assemble(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  const bool depth = frame.layout.hasDepth();
  for (const AssemblyJob& job : assemblyJobs_)
  {
    const Span& span = schedule().spans[job.span];
    if (job.source == LocalImage)
    {
      copySegment(local, frame.layout, span.y, span.x0, span.x1, result);
      continue;
    }
    const WireSlice& slice = slices_[job.source];
    if (slice.begin)
    {
      recordDecode(accumulatePacked(codec_, slice.begin, slice.end, size_t(span.length()),
                     result.colorAt(span.x0, span.y), depth ? result.depthAt(span.x0, span.y) : nullptr, true),
        statistics);
    }
  }
}

} // namespace slic
