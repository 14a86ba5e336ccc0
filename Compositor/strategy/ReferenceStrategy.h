#pragma once
// The serial reference: every rank sends its whole image to the host, which blends them pixel by
// pixel in visibility order (or keeps the nearest depth). Slow and simple, so it is the yardstick.
#include "strategy/Strategy.h"

namespace slic
{

class ReferenceStrategy final : public Strategy
{
public:
  explicit ReferenceStrategy(Communicator& communicator) : Strategy(communicator) {}
  StrategySupport support() const override { return { "reference", true, true, true }; }

protected:
  void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;
  void finishAfterFailure(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override;

private:
  // What the host does with an image: keeps it, or, after a failure, receives and drops it.
  enum class Arrival
  {
    Kept,
    Discarded
  };
  void postImages(const PreparedFrame& frame, const ConstImageView& local, Arrival arrival);
  void blendImages(const PreparedFrame& frame, const ConstImageView& local, const ImageView& result);
  const uint8_t* imageOf(int rank, const PreparedFrame& frame, const ConstImageView& local) const;

  std::vector<uint8_t> gathered_; // every other rank's wire image, in rank order (host only)
  RequestSet requests_;
  int posted_ = 0; // this frame's posts so far, so that a rank finishing after a failure posts each once
};

} // namespace slic
