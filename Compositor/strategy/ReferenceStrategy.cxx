#include "strategy/ReferenceStrategy.h"
#include "strategy/MessageTags.h"

#include "blend/Blend.h"

#include <cstring>

namespace slic
{
void ReferenceStrategy::compositeFrame(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  Communicator& comm = communicator();
  auditPixels(local, frame.layout, { 0, local.pixelCount() }, statistics.invalidInput);
  const double start = comm.now();
  posted_ = 0;
  postImages(frame, local, Arrival::Kept);
  comm.waitAll(requests_);
  const double exchanged = comm.now();
  statistics.seconds.exchange = exchanged - start;
  if (comm.rank() == frame.description.hostRank)
  {
    blendImages(frame, local, result);
    statistics.blendedPixels = uint64_t(local.pixelCount()) * uint64_t(comm.size() - 1);
  }
  statistics.seconds.blend = comm.now() - exchanged;
}

// The images are whole and in the caller's buffers, so a failed rank still sends its own; a failed
// host discards the images it had not yet posted for, since their buffer may be what failed.
void ReferenceStrategy::finishAfterFailure(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView&, Statistics&)
{
  postImages(frame, local, Arrival::Discarded);
  communicator().waitAll(requests_);
}

// Images travel straight from the caller's buffers; the host lays each out as colour then depth.
void ReferenceStrategy::postImages(const PreparedFrame& frame, const ConstImageView& local, Arrival arrival)
{
  Communicator& comm = communicator();
  const size_t pixels = size_t(local.pixelCount());
  const size_t colorBytes = pixels * frame.layout.colorBytes();
  const size_t depthBytes = frame.layout.hasDepth() ? pixels * sizeof(float) : 0;
  const size_t imageBytes = colorBytes + depthBytes;
  const int host = frame.description.hostRank;
  int post = 0;
  const auto once = [&](auto&& postIt) {
    if (post++ >= posted_)
    {
      postIt();
      ++posted_;
    }
  };
  if (comm.rank() != host)
  {
    once([&] { comm.postSend(requests_, host, tags::ReferenceColor, local.color, colorBytes); });
    once([&] { comm.postSend(requests_, host, tags::ReferenceDepth, local.depth, depthBytes); });
    return;
  }
  if (arrival == Arrival::Discarded)
  {
    const MessageCompressor uncompressed;
    for (int rank = 0; rank < comm.size(); ++rank)
    {
      if (rank != host)
      {
        once([&] { comm.discardReceiveUpTo(rank, tags::ReferenceColor, colorBytes, uncompressed); });
        once([&] { comm.discardReceiveUpTo(rank, tags::ReferenceDepth, depthBytes, uncompressed); });
      }
    }
    return;
  }
  gathered_.resize(imageBytes * size_t(comm.size()));
  for (int rank = 0; rank < comm.size(); ++rank)
  {
    uint8_t* image = gathered_.data() + imageBytes * rank;
    if (rank != host)
    {
      once([&] { comm.postReceive(requests_, rank, tags::ReferenceColor, image, colorBytes); });
      once([&] { comm.postReceive(requests_, rank, tags::ReferenceDepth, image + colorBytes, depthBytes); });
    }
  }
}

const uint8_t* ReferenceStrategy::imageOf(int rank, const PreparedFrame& frame, const ConstImageView& local) const
{
  if (rank == frame.description.hostRank)
  {
    return nullptr;
  }
  return gathered_.data() + size_t(local.pixelCount()) * frame.layout.wireBytes() * rank;
}

void ReferenceStrategy::blendImages(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result)
{
  const size_t pixels = size_t(local.pixelCount());
  const size_t colorBytes = pixels * frame.layout.colorBytes();
  const int host = frame.description.hostRank;
  bool first = true;
  for (int rank : frame.visibilityOrder)
  {
    const uint8_t* wire = imageOf(rank, frame, local);
    const uint8_t* color = rank == host ? local.color : wire;
    const float* depth = rank == host ? local.depth : reinterpret_cast<const float*>(wire + colorBytes);
    if (first)
    {
      std::memcpy(result.color, color, colorBytes);
      if (frame.layout.hasDepth())
      {
        std::memcpy(result.depth, depth, pixels * sizeof(float));
      }
      first = false;
    }
    else if (frame.layout.hasDepth())
    {
      keepNearest(frame.layout.format, result.color, result.depth, color, depth, pixels);
    }
    else
    {
      blendOver(frame.layout.format, result.color, color, result.color, pixels);
    }
  }
}

} // namespace slic
