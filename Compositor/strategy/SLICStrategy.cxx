#include "strategy/SLICStrategy.h"

#include "blend/Blend.h"
#include "image/SpanPacking.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace slic
{
namespace
{
constexpr int PieceTag = 101;
constexpr int ResultTag = 102;

void exclusivePrefixSum(const std::vector<size_t>& counts, std::vector<size_t>& offsets)
{
  offsets.resize(counts.size());
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), size_t{ 0 });
}

size_t total(const std::vector<size_t>& counts)
{
  return std::accumulate(counts.begin(), counts.end(), size_t{ 0 });
}
} // namespace

SLICStrategy::SLICStrategy(Communicator& communicator, const StrategyOptions& /*options*/)
  : Strategy(communicator)
  , policy_(std::make_unique<PaperAssignment>())
{
}

void SLICStrategy::compositeFrame(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  Communicator& comm = communicator();
  const bool isHost = comm.rank() == frame.description->hostRank;
  const double start = comm.now();
  computeSchedule(frame);
  statistics.spans = schedule().spans.size();
  const double scheduled = comm.now();
  statistics.seconds.schedule = scheduled - start;

  sizeMessages(frame);
  postReceives();
  planAndPack(frame, local, result);
  postSends();
  if (isHost)
  {
    clearToBackground(result, frame.description->mode);
  }
  comm.waitAll(pieceReceives_);
  const double exchanged = comm.now();
  statistics.seconds.exchange = exchanged - scheduled;

  blendSpans(frame, statistics);
  if (resultSendBytes_ > 0)
  {
    comm.postSend(sends_, frame.description->hostRank, ResultTag, resultSendBuffer_.data(), resultSendBytes_);
  }
  const double blended = comm.now();
  statistics.seconds.blend = blended - exchanged;

  comm.waitAll(resultReceives_);
  if (isHost)
  {
    assemble(frame, local, result);
  }
  comm.waitAll(sends_);
  statistics.seconds.collect = comm.now() - blended;
}

void SLICStrategy::computeSchedule(const PreparedFrame& frame)
{
  const FrameDescription& d = *frame.description;
  const int me = communicator().rank();
  scheduler_.compute(d.bounds, { d.width, d.height, d.viewProjection, d.marginPixels }, me, me == d.hostRank, *policy_);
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
  const int host = frame.description->hostRank;
  const size_t ranks = size_t(communicator().size());
  const size_t pixelBytes = frame.layout.wireBytes();
  pieceSendBytes_.assign(ranks, 0);
  pieceReceiveBytes_.assign(ranks, 0);
  resultReceiveBytes_.assign(ranks, 0);
  resultSendBytes_ = 0;
  for (const Span& span : schedule().spans)
  {
    const size_t bytes = size_t(span.length()) * pixelBytes;
    const SpanRole role = roleOf(span, me, host);
    if (role.sendTo >= 0)
    {
      pieceSendBytes_[role.sendTo] += bytes;
    }
    if (role.blends)
    {
      const int32_t* cover = schedule().cover(span);
      for (uint32_t i = 0; i < span.coverCount; ++i)
      {
        pieceReceiveBytes_[cover[i]] += cover[i] == me ? 0 : bytes;
      }
      resultSendBytes_ += me == host ? 0 : bytes;
    }
    if (role.hostSource >= 0 && role.hostSource != host)
    {
      (role.hostSourceSendsResult ? resultReceiveBytes_ : pieceReceiveBytes_)[role.hostSource] += bytes;
    }
  }
  exclusivePrefixSum(pieceSendBytes_, pieceSendOffset_);
  exclusivePrefixSum(pieceReceiveBytes_, pieceReceiveOffset_);
  exclusivePrefixSum(resultReceiveBytes_, resultReceiveOffset_);
  pieceSendBuffer_.resize(total(pieceSendBytes_));
  pieceReceiveBuffer_.resize(total(pieceReceiveBytes_));
  resultReceiveBuffer_.resize(total(resultReceiveBytes_));
  resultSendBuffer_.resize(resultSendBytes_);
}

void SLICStrategy::postReceives()
{
  Communicator& comm = communicator();
  for (int rank = 0; rank < comm.size(); ++rank)
  {
    if (pieceReceiveBytes_[rank] > 0)
    {
      comm.postReceive(pieceReceives_, rank, PieceTag, pieceReceiveBuffer_.data() + pieceReceiveOffset_[rank],
        pieceReceiveBytes_[rank]);
    }
    if (resultReceiveBytes_[rank] > 0)
    {
      comm.postReceive(resultReceives_, rank, ResultTag,
        resultReceiveBuffer_.data() + resultReceiveOffset_[rank], resultReceiveBytes_[rank]);
    }
  }
}

void SLICStrategy::postSends()
{
  Communicator& comm = communicator();
  for (int rank = 0; rank < comm.size(); ++rank)
  {
    if (pieceSendBytes_[rank] > 0)
    {
      comm.postSend(
        sends_, rank, PieceTag, pieceSendBuffer_.data() + pieceSendOffset_[rank], pieceSendBytes_[rank]);
    }
  }
}

// Walks the spans in the same order as sizeMessages, so that every sender packs a peer's spans in
// the order that peer reads them: no span headers travel.
void SLICStrategy::planAndPack(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result)
{
  const int me = communicator().rank();
  const int host = frame.description->hostRank;
  const size_t pixelBytes = frame.layout.wireBytes();
  sendCursor_ = pieceSendOffset_;
  receiveCursor_ = pieceReceiveOffset_;
  resultReceiveCursor_ = resultReceiveOffset_;
  resultSendCursor_ = 0;
  pieces_.clear();
  blendJobs_.clear();
  assemblyJobs_.clear();
  for (uint32_t index = 0; index < schedule().spans.size(); ++index)
  {
    const Span& span = schedule().spans[index];
    const size_t bytes = size_t(span.length()) * pixelBytes;
    const SpanRole role = roleOf(span, me, host);
    if (role.sendTo >= 0)
    {
      packSegment(local, frame.layout, span.y, span.x0, span.x1, pieceSendBuffer_.data() + sendCursor_[role.sendTo]);
      sendCursor_[role.sendTo] += bytes;
    }
    if (role.blends)
    {
      addBlendJob(index, frame, local, result);
    }
    if (role.hostSource == host)
    {
      assemblyJobs_.push_back({ index, nullptr });
    }
    else if (role.hostSource >= 0)
    {
      std::vector<size_t>& cursor = role.hostSourceSendsResult ? resultReceiveCursor_ : receiveCursor_;
      const uint8_t* buffer = role.hostSourceSendsResult ? resultReceiveBuffer_.data() : pieceReceiveBuffer_.data();
      assemblyJobs_.push_back({ index, buffer + cursor[role.hostSource] });
      cursor[role.hostSource] += bytes;
    }
  }
}

void SLICStrategy::addBlendJob(
  uint32_t spanIndex, const PreparedFrame& frame, const ConstImageView& local, const ImageView& result)
{
  const Span& span = schedule().spans[spanIndex];
  const int me = communicator().rank();
  const size_t colorBytes = size_t(span.length()) * frame.layout.colorBytes();
  const size_t bytes = size_t(span.length()) * frame.layout.wireBytes();
  const bool depth = frame.layout.hasDepth();
  const int32_t* cover = schedule().cover(span);
  orderedCover_.assign(cover, cover + span.coverCount);
  std::sort(orderedCover_.begin(), orderedCover_.end(),
    [&](int32_t a, int32_t b) { return frame.orderPosition[a] < frame.orderPosition[b]; });

  BlendJob job{ spanIndex, uint32_t(pieces_.size()), nullptr, nullptr };
  for (int32_t rank : orderedCover_)
  {
    if (rank == me)
    {
      pieces_.push_back({ local.colorAt(span.x0, span.y), depth ? local.depthAt(span.x0, span.y) : nullptr });
      continue;
    }
    const uint8_t* wire = pieceReceiveBuffer_.data() + receiveCursor_[rank];
    pieces_.push_back({ wire, depth ? reinterpret_cast<const float*>(wire + colorBytes) : nullptr });
    receiveCursor_[rank] += bytes;
  }
  if (me == frame.description->hostRank)
  {
    job.color = result.colorAt(span.x0, span.y);
    job.depth = depth ? result.depthAt(span.x0, span.y) : nullptr;
  }
  else
  {
    job.color = resultSendBuffer_.data() + resultSendCursor_;
    job.depth = depth ? reinterpret_cast<float*>(job.color + colorBytes) : nullptr;
    resultSendCursor_ += bytes;
  }
  blendJobs_.push_back(job);
}

void SLICStrategy::blendSpans(const PreparedFrame& frame, Statistics& statistics)
{
  const PixelLayout& layout = frame.layout;
  for (const BlendJob& job : blendJobs_)
  {
    const Span& span = schedule().spans[job.span];
    const size_t count = size_t(span.length());
    const Piece* piece = pieces_.data() + job.firstPiece;
    std::memcpy(job.color, piece[0].color, count * layout.colorBytes());
    if (layout.hasDepth())
    {
      std::memcpy(job.depth, piece[0].depth, count * sizeof(float));
    }
    for (uint32_t i = 1; i < span.coverCount; ++i)
    {
      if (layout.hasDepth())
      {
        keepNearest(layout.format, job.color, job.depth, piece[i].color, piece[i].depth, count);
      }
      else
      {
        blendOver(layout.format, job.color, piece[i].color, job.color, count);
      }
    }
    statistics.blendedPixels += count * (span.coverCount - 1);
  }
}

void SLICStrategy::assemble(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result)
{
  for (const AssemblyJob& job : assemblyJobs_)
  {
    const Span& span = schedule().spans[job.span];
    if (job.wire)
    {
      unpackSegment(job.wire, frame.layout, span.y, span.x0, span.x1, result);
    }
    else
    {
      copySegment(local, frame.layout, span.y, span.x0, span.x1, result);
    }
  }
}

} // namespace slic
