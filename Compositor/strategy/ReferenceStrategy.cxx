#include "strategy/ReferenceStrategy.h"

#include "blend/Blend.h"

#include <cstring>

namespace slic
{
namespace
{
constexpr int ImageTag = 201;
}

void ReferenceStrategy::compositeFrame(
  const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics)
{
  Communicator& comm = communicator();
  const FrameDescription& description = *frame.description;
  const size_t imageBytes = size_t(local.pixelCount()) * frame.layout.wireBytes();
  const int host = description.hostRank;
  const double start = comm.now();
  RequestSet requests;
  if (comm.rank() == host)
  {
    gathered_.resize(imageBytes * size_t(comm.size()));
    for (int rank = 0; rank < comm.size(); ++rank)
    {
      if (rank != host)
      {
        comm.postReceive(requests, rank, ImageTag, gathered_.data() + imageBytes * rank, imageBytes);
      }
    }
  }
  else
  {
    // Send the wire image: colour, then depth in z-buffer mode.
    gathered_.resize(imageBytes);
    const size_t colorBytes = size_t(local.pixelCount()) * frame.layout.colorBytes();
    std::memcpy(gathered_.data(), local.color, colorBytes);
    if (frame.layout.hasDepth())
    {
      std::memcpy(gathered_.data() + colorBytes, local.depth, size_t(local.pixelCount()) * sizeof(float));
    }
    comm.postSend(requests, host, ImageTag, gathered_.data(), imageBytes);
  }
  comm.waitAll(requests);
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
  if (rank == frame.description->hostRank)
  {
    return nullptr;
  }
  return gathered_.data() + size_t(local.pixelCount()) * frame.layout.wireBytes() * rank;
}

void ReferenceStrategy::blendImages(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result)
{
  const size_t pixels = size_t(local.pixelCount());
  const size_t colorBytes = pixels * frame.layout.colorBytes();
  const int host = frame.description->hostRank;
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
