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
  const FrameDescription& description = frame.description;
  const size_t pixels = size_t(local.pixelCount());
  const size_t colorBytes = pixels * frame.layout.colorBytes();
  const size_t depthBytes = frame.layout.hasDepth() ? pixels * sizeof(float) : 0;
  const size_t imageBytes = colorBytes + depthBytes;
  const int host = description.hostRank;
  auditPixels(local, frame.layout, { 0, local.pixelCount() }, statistics.invalidInput);
  const double start = comm.now();
  // Images travel straight from the caller's buffers; the host lays each out as colour then depth.
  if (comm.rank() == host)
  {
    gathered_.resize(imageBytes * size_t(comm.size()));
    for (int rank = 0; rank < comm.size(); ++rank)
    {
      if (rank != host)
      {
        uint8_t* image = gathered_.data() + imageBytes * rank;
        comm.postReceive(requests_, rank, tags::ReferenceColor, image, colorBytes);
        comm.postReceive(requests_, rank, tags::ReferenceDepth, image + colorBytes, depthBytes);
      }
    }
  }
  else
  {
    comm.postSend(requests_, host, tags::ReferenceColor, local.color, colorBytes);
    comm.postSend(requests_, host, tags::ReferenceDepth, local.depth, depthBytes);
  }
  comm.waitAll(requests_);
  const double exchanged = comm.now();
  statistics.seconds.exchange = exchanged - start;
  if (comm.rank() == host)
  {
    blendImages(frame, local, result);
    statistics.blendedPixels = uint64_t(local.pixelCount()) * uint64_t(comm.size() - 1);
  }
  statistics.seconds.blend = comm.now() - exchanged;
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
