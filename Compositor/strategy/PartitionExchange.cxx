#include "strategy/PartitionExchange.h"
#include "strategy/MessageTags.h"

#include "blend/Accumulate.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace slic
{
namespace
{

uint8_t* colorOf(const ImageView& image, const PixelLayout& layout, int64_t pixel)
{
  return image.color + size_t(pixel) * layout.colorBytes();
}

float* depthOf(const ImageView& image, const PixelLayout& layout, int64_t pixel)
{
  return layout.hasDepth() ? image.depth + pixel : nullptr;
}

size_t indexOf(const std::vector<int32_t>& members, int32_t rank)
{
  const auto found = std::find(members.begin(), members.end(), rank);
  if (found == members.end())
  {
    throw std::logic_error("SLIC: a rank joined a round it is not a member of");
  }
  return size_t(found - members.begin());
}
} // namespace

int64_t pixelCount(const Piece& piece)
{
  int64_t pixels = 0;
  for (const PixelRange& range : piece)
  {
    pixels += range.count();
  }
  return pixels;
}

PixelRange partOf(PixelRange range, int parts, int index)
{
  const int64_t base = range.count() / parts, extra = range.count() % parts;
  const int64_t begin = range.begin + base * index + std::min<int64_t>(index, extra);
  return { begin, begin + base + (index < extra ? 1 : 0) };
}

void PartitionExchange::begin(
  const PreparedFrame& frame, const ConstImageView& local, bool activePixels, Compression compression)
{
  frame_ = &frame;
  local_ = local;
  codec_ = RangeCodec(frame.layout, activePixels);
  if (compressor_.compression() != compression)
  {
    compressor_ = MessageCompressor(compression);
  }
  step_ = 0;
  if (finishing_)
  {
    return;
  }
  progress_ = {};
  working_.resize(local.format, local.width, local.height, frame.layout.hasDepth());
  inWorking_ = false;
}

void PartitionExchange::finishAfterFailure(const std::function<void()>& runFrameAgain)
{
  if (progress_.receivesPosted == 0 && progress_.sendsPosted == 0)
  {
    // No request of the step in flight points into them: room to receive and drop the peers' pieces.
    std::vector<uint8_t>().swap(sendBuffer_);
    std::vector<uint8_t>().swap(receiveBuffer_);
    std::vector<uint8_t>().swap(ownPiece_);
  }
  finishing_ = true;
  try
  {
    runFrameAgain();
  }
  catch (...)
  {
    finishing_ = false;
    throw;
  }
  finishing_ = false;
}

// After a failure: the sends not yet posted go out empty, the receives not yet posted are
// discarded as they arrive, so that nothing needs the image-sized buffers that may have failed.
void PartitionExchange::finishRound(const GroupRound& round, int tag, size_t mine, size_t receiveCapacity)
{
  Communicator& comm = communicator_;
  const size_t members = round.members.size();
  for (size_t m = progress_.sendsPosted; m < members; ++m)
  {
    const size_t sendCapacity = sendOffset_[m + 1] - sendOffset_[m];
    if (m != mine && sendCapacity > 0)
    {
      comm.postCompressedSendUpTo(sends_, round.members[m], tag, nullptr, 0, sendCapacity, compressor_);
    }
  }
  for (size_t m = progress_.receivesPosted; m < members; ++m)
  {
    if (m != mine && receiveCapacity > 0)
    {
      comm.discardReceiveUpTo(round.members[m], tag, receiveCapacity, compressor_);
    }
  }
  comm.waitAll(receives_);
  comm.waitAll(sends_);
  completeStep();
}

// Only a run that finishes after a failure meets steps the failed run completed.
bool PartitionExchange::skipsCompletedStep()
{
  if (step_ < progress_.stepsDone)
  {
    ++step_;
    return true;
  }
  return false;
}

void PartitionExchange::completeStep()
{
  progress_ = { progress_.stepsDone + 1, 0, 0 };
  ++step_;
}

ConstImageView PartitionExchange::current() const
{
  return inWorking_ ? working_.view() : local_;
}

size_t PartitionExchange::capacity(const Piece& piece) const
{
  size_t bytes = 0;
  for (const PixelRange& range : piece)
  {
    bytes += codec_.capacity(range.count());
  }
  return bytes;
}

void PartitionExchange::auditOwnPixels(const Piece& piece, Statistics& statistics) const
{
  if (inWorking_)
  {
    return;
  }
  for (const PixelRange& range : piece)
  {
    auditPixels(local_, codec_.layout(), range, statistics.invalidInput);
  }
}

uint8_t* PartitionExchange::pack(const ConstImageView& image, const Piece& piece, uint8_t* out) const
{
  for (const PixelRange& range : piece)
  {
    out = codec_.pack(image, range, out);
  }
  return out;
}

void PartitionExchange::accumulateImage(const ConstImageView& from, const Piece& piece, const ImageView& to,
  bool first, Statistics& statistics) const
{
  const PixelLayout& layout = codec_.layout();
  for (const PixelRange& range : piece)
  {
    statistics.blendedPixels += accumulateBehind(layout, colorOf(to, layout, range.begin),
      depthOf(to, layout, range.begin), from.color + size_t(range.begin) * layout.colorBytes(),
      layout.hasDepth() ? from.depth + range.begin : nullptr, size_t(range.count()), first);
  }
}

void PartitionExchange::accumulateWire(const RangeCodec& codec, const uint8_t* wire, const uint8_t* end,
  const Piece& piece, const ImageView& to, bool first, Statistics& statistics) const
{
  const PixelLayout& layout = codec.layout();
  for (const PixelRange& range : piece)
  {
    if (range.isEmpty())
    {
      continue; // an empty receive buffer may have no address at all
    }
    wire = accumulatePacked(codec, wire, end, size_t(range.count()), colorOf(to, layout, range.begin),
      depthOf(to, layout, range.begin), first, &statistics.blendedPixels);
    if (!wire)
    {
      // Recorded, not thrown: every message of the round still completes, and the statistics'
      // collective tells every rank.
      statistics.faults.report(Problem::DecodeFailure);
      return;
    }
  }
}

void PartitionExchange::exchange(const GroupRound& round, int tag, Statistics& statistics)
{
  if (skipsCompletedStep())
  {
    return;
  }
  Communicator& comm = communicator_;
  const size_t members = round.members.size();
  const size_t mine = indexOf(round.members, comm.rank());
  const Piece& myPiece = round.pieces[mine];
  const size_t receiveCapacity = capacity(myPiece);
  sendOffset_.assign(members + 1, 0);
  for (size_t m = 0; m < members; ++m)
  {
    sendOffset_[m + 1] = sendOffset_[m] + (m == mine ? 0 : capacity(round.pieces[m]));
  }
  if (finishing_)
  {
    finishRound(round, tag, mine, receiveCapacity);
    return;
  }
  sendBuffer_.resize(sendOffset_[members]);
  receiveBuffer_.resize(receiveCapacity * members);
  received_.assign(members, 0);
  // A member whose piece needs no message (this rank, or an empty piece) has arrived already.
  arrived_.assign(members, 0);
  arrived_[mine] = 1;
  memberOfMessage_.clear();
  const double start = comm.now();
  for (size_t m = progress_.receivesPosted; m < members; ++m)
  {
    if (m != mine && receiveCapacity > 0)
    {
      const int message = comm.postCompressedReceiveUpTo(receives_, round.members[m], tag,
        receiveBuffer_.data() + m * receiveCapacity, receiveCapacity, &received_[m], compressor_);
      memberOfMessage_.resize(size_t(message) + 1);
      memberOfMessage_[size_t(message)] = m;
    }
    else
    {
      arrived_[m] = 1;
    }
    progress_.receivesPosted = m + 1;
  }
  const ConstImageView source = current();
  for (size_t m = progress_.sendsPosted; m < members; ++m)
  {
    const size_t sendCapacity = sendOffset_[m + 1] - sendOffset_[m];
    if (m != mine && sendCapacity > 0)
    {
      uint8_t* begin = sendBuffer_.data() + sendOffset_[m];
      auditOwnPixels(round.pieces[m], statistics);
      const uint8_t* end = pack(source, round.pieces[m], begin);
      comm.postCompressedSendUpTo(
        sends_, round.members[m], tag, begin, size_t(end - begin), sendCapacity, compressor_);
    }
    progress_.sendsPosted = m + 1;
  }
  // The blend writes this rank's piece in place, so a piece already there is set aside first.
  const RangeCodec dense(codec_.layout(), false);
  if (inWorking_)
  {
    ownPiece_.resize(size_t(pixelCount(myPiece)) * codec_.layout().wireBytes());
    uint8_t* cursor = ownPiece_.data();
    for (const PixelRange& range : myPiece)
    {
      cursor = dense.pack(source, range, cursor);
    }
  }
  // Blend on arrival: front to back, each member's piece as soon as it and every piece in front
  // of it are in, while the rest travel. The order of blending is that of waiting for them all,
  // so the bits are too.
  const ImageView to = working_.view();
  size_t blendedMembers = 0;
  double blendSeconds = 0.0;
  const auto blendArrived = [&]
  {
    const double blendStart = comm.now();
    for (; blendedMembers < members && arrived_[blendedMembers]; ++blendedMembers)
    {
      const size_t m = blendedMembers;
      if (m != mine)
      {
        const uint8_t* wire = receiveBuffer_.data() + m * receiveCapacity;
        accumulateWire(codec_, wire, wire + received_[m], myPiece, to, m == 0, statistics);
      }
      else if (inWorking_)
      {
        accumulateWire(dense, ownPiece_.data(), ownPiece_.data() + ownPiece_.size(), myPiece, to, m == 0, statistics);
      }
      else
      {
        auditOwnPixels(myPiece, statistics);
        accumulateImage(local_, myPiece, to, m == 0, statistics);
      }
    }
    blendSeconds += comm.now() - blendStart;
  };
  blendArrived();
  for (int message; (message = comm.waitAnyMessage(receives_)) >= 0;)
  {
    arrived_[memberOfMessage_[size_t(message)]] = 1;
    blendArrived();
  }
  const double blended = comm.now();
  statistics.seconds.blend += blendSeconds;
  statistics.seconds.exchange += blended - start - blendSeconds;
  comm.waitAll(sends_);
  statistics.seconds.exchange += comm.now() - blended;
  inWorking_ = true;
  completeStep();
}

void PartitionExchange::collect(const std::vector<Piece>& owned, const ImageView& result, Statistics& statistics)
{
  if (skipsCompletedStep())
  {
    return;
  }
  Communicator& comm = communicator_;
  const int me = comm.rank(), host = frame_->description.hostRank;
  const double start = comm.now();
  if (me != host)
  {
    sendOwnPiece(owned[me], statistics);
    comm.waitAll(sends_);
    statistics.seconds.collect += comm.now() - start;
    completeStep();
    return;
  }
  receiveOffset_.assign(owned.size() + 1, 0);
  for (size_t rank = 0; rank < owned.size(); ++rank)
  {
    receiveOffset_[rank + 1] = receiveOffset_[rank] + (int(rank) == host ? 0 : capacity(owned[rank]));
  }
  if (finishing_)
  {
    discardUnposted(tags::Collect);
    completeStep();
    return;
  }
  receiveBuffer_.resize(receiveOffset_.back());
  received_.assign(owned.size(), 0);
  for (size_t rank = progress_.receivesPosted; rank < owned.size(); ++rank)
  {
    const size_t bytes = receiveOffset_[rank + 1] - receiveOffset_[rank];
    if (bytes > 0)
    {
      comm.postCompressedReceiveUpTo(receives_, int(rank), tags::Collect,
        receiveBuffer_.data() + receiveOffset_[rank], bytes, &received_[rank], compressor_);
    }
    progress_.receivesPosted = rank + 1;
  }
  const ConstImageView source = current();
  auditOwnPixels(owned[host], statistics);
  for (const PixelRange& range : owned[host])
  {
    copyRange(source, codec_.layout(), range, result);
  }
  comm.waitAll(receives_);
  for (size_t rank = 0; rank < owned.size(); ++rank)
  {
    if (int(rank) != host)
    {
      // As a first contributor each piece is copied, not blended: no blended pixels are counted.
      const uint8_t* wire = receiveBuffer_.data() + receiveOffset_[rank];
      accumulateWire(codec_, wire, wire + received_[rank], owned[rank], result, true, statistics);
    }
  }
  statistics.seconds.collect += comm.now() - start;
  completeStep();
}

// Empty once this rank has failed: the buffer to pack into may be what failed.
void PartitionExchange::sendOwnPiece(const Piece& piece, Statistics& statistics)
{
  if (progress_.sendsPosted > 0)
  {
    return;
  }
  const int host = frame_->description.hostRank;
  const size_t sendCapacity = capacity(piece);
  if (finishing_)
  {
    communicator_.postCompressedSendUpTo(sends_, host, tags::Collect, nullptr, 0, sendCapacity, compressor_);
  }
  else
  {
    sendBuffer_.resize(sendCapacity);
    auditOwnPixels(piece, statistics);
    const uint8_t* end = pack(current(), piece, sendBuffer_.data());
    communicator_.postCompressedSendUpTo(
      sends_, host, tags::Collect, sendBuffer_.data(), size_t(end - sendBuffer_.data()), sendCapacity, compressor_);
  }
  progress_.sendsPosted = 1;
}

// The host after a failure: what was posted completes, the rest is discarded as it arrives.
void PartitionExchange::discardUnposted(int tag)
{
  for (size_t rank = progress_.receivesPosted; rank + 1 < receiveOffset_.size(); ++rank)
  {
    const size_t bytes = receiveOffset_[rank + 1] - receiveOffset_[rank];
    if (bytes > 0)
    {
      communicator_.discardReceiveUpTo(int(rank), tag, bytes, compressor_);
    }
  }
  communicator_.waitAll(receives_);
}

void exchangeRadixRounds(PartitionExchange& exchange, const std::vector<int32_t>& participants,
  const std::vector<int>& factors, PixelRange whole, int firstTag, GroupRound& scratch, Statistics& statistics)
{
  const auto found = std::find(participants.begin(), participants.end(), exchange.rank());
  if (found == participants.end())
  {
    return;
  }
  const int index = int(found - participants.begin());
  PixelRange range = whole;
  int stride = 1;
  for (size_t round = 0; round < factors.size(); ++round)
  {
    const int k = factors[round];
    const int digit = (index / stride) % k;
    const int groupBase = index - digit * stride;
    scratch.members.resize(size_t(k));
    scratch.pieces.resize(size_t(k));
    for (int d = 0; d < k; ++d)
    {
      scratch.members[d] = participants[size_t(groupBase + d * stride)];
      scratch.pieces[d].assign(1, partOf(range, k, d));
    }
    exchange.exchange(scratch, firstTag + int(round), statistics);
    range = partOf(range, k, digit);
    stride *= k;
  }
}

PixelRange radixPiece(PixelRange whole, const std::vector<int>& factors, int index)
{
  PixelRange range = whole;
  int stride = 1;
  for (const int k : factors)
  {
    range = partOf(range, k, (index / stride) % k);
    stride *= k;
  }
  return range;
}

} // namespace slic
