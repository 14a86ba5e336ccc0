#include "IceTStrategy.h"

#include <IceT.h>
#include <IceTMPI.h>

#include <cstring>
#include <stdexcept>
#include <map>

namespace slic::bench
{
namespace
{
const std::map<std::string, IceTEnum>& iceTStrategies()
{
  static const std::map<std::string, IceTEnum> strategies = {
    { "icet-automatic", ICET_SINGLE_IMAGE_STRATEGY_AUTOMATIC },
    { "icet-bswap", ICET_SINGLE_IMAGE_STRATEGY_BSWAP },
    { "icet-radixk", ICET_SINGLE_IMAGE_STRATEGY_RADIXK },
    { "icet-radixkr", ICET_SINGLE_IMAGE_STRATEGY_RADIXKR },
    { "icet-tree", ICET_SINGLE_IMAGE_STRATEGY_TREE },
  };
  return strategies;
}

class IceTStrategy final : public Strategy
{
public:
  IceTStrategy(Communicator& communicator, IceTEnum singleImageStrategy, std::string name)
    : Strategy(communicator)
    , singleImageStrategy_(singleImageStrategy)
    , name_(std::move(name))
  {
    iceTCommunicator_ = icetCreateMPICommunicator(communicator.handle());
    context_ = icetCreateContext(iceTCommunicator_);
  }
  ~IceTStrategy() override
  {
    icetDestroyContext(context_);
    icetDestroyMPICommunicator(iceTCommunicator_);
  }
  StrategySupport support() const override { return { name_.c_str(), true, true, true }; }

protected:
  void compositeFrame(
    const PreparedFrame& frame, const ConstImageView& local, const ImageView& result, Statistics& statistics) override
  {
    const FrameDescription& d = frame.description;
    const bool ordered = d.mode == CompositeMode::Over;
    icetSetContext(context_);
    icetResetTiles();
    icetAddTile(0, 0, d.width, d.height, d.hostRank);
    icetPhysicalRenderSize(d.width, d.height);
    icetStrategy(ICET_STRATEGY_SEQUENTIAL);
    icetSingleImageStrategy(singleImageStrategy_);
    icetSetColorFormat(local.format == PixelFormat::RGBA8 ? ICET_IMAGE_COLOR_RGBA_UBYTE : ICET_IMAGE_COLOR_RGBA_FLOAT);
    icetSetDepthFormat(ordered ? ICET_IMAGE_DEPTH_NONE : ICET_IMAGE_DEPTH_FLOAT);
    icetCompositeMode(ordered ? ICET_COMPOSITE_MODE_BLEND : ICET_COMPOSITE_MODE_Z_BUFFER);
    icetDisable(ICET_CORRECT_COLORED_BACKGROUND);
    icetDisable(ICET_COMPOSITE_ONE_BUFFER); // keep depth in the final image, as the others do
    if (ordered)
    {
      icetEnable(ICET_ORDERED_COMPOSITE);
      icetCompositeOrder(frame.visibilityOrder.data());
    }
    else
    {
      icetDisable(ICET_ORDERED_COMPOSITE);
    }
    const Box& box = d.bounds[size_t(communicator().rank())];
    if (box.isEmpty())
    {
      icetBoundingVertices(0, ICET_DOUBLE, 0, 0, nullptr); // nothing here
    }
    else
    {
      icetBoundingBoxd(box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z());
    }
    // IceT takes OpenGL's column-major matrices; Eigen's default storage is column-major too.
    const Eigen::Matrix4d identity = Eigen::Matrix4d::Identity();
    const IceTInt viewport[4] = { 0, 0, d.width, d.height };
    const IceTFloat background[4] = { 0, 0, 0, 0 };
    const double start = communicator().now();
    IceTImage image = icetCompositeImage(local.color, ordered ? nullptr : local.depth, viewport,
      d.viewProjection.data(), identity.data(), background);
    statistics.seconds.exchange = communicator().now() - start;
    IceTInt bytes = 0;
    icetGetIntegerv(ICET_BYTES_SENT, &bytes);
    statistics.traffic.bytesSent = uint64_t(bytes);
    statistics.traffic.payloadBytesSent = uint64_t(bytes);
    if (communicator().rank() == d.hostRank)
    {
      std::memcpy(result.color, icetImageGetColorcub(image), result.colorBytes);
      if (!ordered)
      {
        std::memcpy(result.depth, icetImageGetDepthcf(image), size_t(result.pixelCount()) * sizeof(float));
      }
    }
  }

  // IceT's composite is one collective call that cannot be joined part-way, so a rank that failed
  // before it ends the job (Strategy aborts when this throws) rather than leave its peers inside it.
  void finishAfterFailure(const PreparedFrame&, const ConstImageView&, const ImageView&, Statistics&) override
  {
    throw std::logic_error("IceT cannot join a composite that its peers have begun without it");
  }

private:
  IceTEnum singleImageStrategy_;
  std::string name_;
  IceTCommunicator iceTCommunicator_ = nullptr;
  IceTContext context_ = nullptr;
};
} // namespace

std::unique_ptr<Strategy> createIceTStrategy(const std::string& name, Communicator& communicator)
{
  const auto found = iceTStrategies().find(name);
  if (found == iceTStrategies().end())
  {
    return nullptr;
  }
  return std::make_unique<IceTStrategy>(communicator, found->second, name);
}

std::vector<std::string> iceTStrategyNames()
{
  std::vector<std::string> names;
  for (const auto& entry : iceTStrategies())
  {
    names.push_back(entry.first);
  }
  return names;
}

} // namespace slic::bench
