#include "vtkSLICStrategyCompositer.h"

#include "strategy/Strategy.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkMPICommunicator.h"
#include "vtkMPI.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindow.h"

#include <array>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace
{
// Problems only this layer can see, agreed by all ranks like the strategies' own validation.
enum Problem
{
  UnsupportedArray,
  SizeMismatch,
  NoRenderer,
  MissingDepth,
  VolumeWithoutDepth,
  BadOption,
  ProblemCount
};

const char* describe(Problem problem)
{
  switch (problem)
  {
    case UnsupportedArray:
      return "pBuf must be an RGBA vtkUnsignedCharArray or vtkFloatArray (RGB unsigned char in z-buffer mode)";
    case SizeMismatch: return "pBuf's pixel count differs from the renderer's size";
    case NoRenderer: return "ordered compositing needs SetRenderer (its camera and size describe the images)";
    case MissingDepth: return "z-buffer compositing needs zBuf with one depth per pixel";
    case VolumeWithoutDepth:
      return "the image has colour where it has no depth, as a volume does: nearest-depth compositing would "
             "drop it; turn OrderedCompositing on, with SetRenderer and SetLocalBounds";
    case BadOption: return "an option of the compositer is out of range (radix-k's RadixK must be at least 2)";
    case ProblemCount: break;
  }
  return "unknown problem";
}

bool boundsSet(const double* b)
{
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}

// Colour where the depth says nothing was drawn: what a volume leaves in an RGBA image.
bool colorWithoutDepth(const vtkUnsignedCharArray* colors, const vtkFloatArray* depths)
{
  const unsigned char* rgba = const_cast<vtkUnsignedCharArray*>(colors)->GetPointer(0);
  const float* depth = const_cast<vtkFloatArray*>(depths)->GetPointer(0);
  const vtkIdType pixels = const_cast<vtkUnsignedCharArray*>(colors)->GetNumberOfTuples();
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    if (rgba[4 * i + 3] != 0 && depth[i] >= 1.0f)
    {
      return true;
    }
  }
  return false;
}
// The size of the image vtkSynchronizedRenderers captures from the renderer: its viewport in
// whole window pixels, truncated as vtkRawImage::Capture truncates. vtkViewport::GetSize rounds
// instead, so with an image reduction factor (a viewport of a third, say) the two can differ by
// a pixel; the image is what the pixels were read from.
std::array<int, 2> capturedSize(vtkRenderer* renderer)
{
  vtkWindow* window = renderer->GetVTKWindow();
  if (!window)
  {
    return { renderer->GetSize()[0], renderer->GetSize()[1] };
  }
  const int* pixels = window->GetActualSize();
  const double* viewport = renderer->GetViewport();
  return { int(pixels[0] * viewport[2]) - int(pixels[0] * viewport[0]),
    int(pixels[1] * viewport[3]) - int(pixels[1] * viewport[1]) };
}

// The renderer's image size that matches the buffer's pixel count, preferring GetSize; the
// renderer's own size when neither matches (the caller reports the mismatch).
std::array<int, 2> imageSize(vtkRenderer* renderer, vtkIdType pixelCount)
{
  const std::array<int, 2> rounded{ renderer->GetSize()[0], renderer->GetSize()[1] };
  const std::array<int, 2> captured = capturedSize(renderer);
  const bool capturedMatches = vtkIdType(captured[0]) * captured[1] == pixelCount;
  return vtkIdType(rounded[0]) * rounded[1] != pixelCount && capturedMatches ? captured : rounded;
}
} // namespace

struct vtkSLICStrategyCompositer::Internals
{
  vtkMultiProcessController* Controller = nullptr; // the communicator's source
  std::unique_ptr<slic::Communicator> Communicator;
  std::unique_ptr<slic::Strategy> Strategy;
  vtkMTimeType StrategyTime = 0;
  slic::FrameDescription Frame;
  std::vector<double> Bounds;      // every rank's six
  std::vector<uint8_t> Expanded;   // RGB input as RGBA
  slic::Image Result;              // the host's final image before it goes into pBuf
};

vtkSLICStrategyCompositer::vtkSLICStrategyCompositer(const char* algorithm)
  : Internal(new Internals)
  , Algorithm(algorithm)
{
}

vtkSLICStrategyCompositer::~vtkSLICStrategyCompositer()
{
  this->SetRenderer(nullptr);
}

void vtkSLICStrategyCompositer::SetRenderer(vtkRenderer* renderer)
{
  if (this->Renderer == renderer)
  {
    return;
  }
  if (this->Renderer)
  {
    this->Renderer->UnRegister(this);
  }
  this->Renderer = renderer;
  if (renderer)
  {
    renderer->Register(this);
  }
  this->Modified();
}

void vtkSLICStrategyCompositer::CompositeBuffer(
  vtkDataArray* pBuf, vtkFloatArray* zBuf, vtkDataArray* vtkNotUsed(pTmp), vtkFloatArray* vtkNotUsed(zTmp))
{
  this->LastError.clear();
  Internals& in = *this->Internal;
  vtkMPICommunicator* mpi =
    this->Controller ? vtkMPICommunicator::SafeDownCast(this->Controller->GetCommunicator()) : nullptr;
  if (!mpi)
  {
    if (!this->Controller || this->Controller->GetNumberOfProcesses() > 1)
    {
      this->LastError = "SLIC compositers need a vtkMPIController (SetController, or the global controller)";
      vtkErrorMacro(<< this->LastError);
    }
    return; // one process: its image is already the final one
  }
  if (in.Controller != this->Controller || !in.Communicator)
  {
    in.Communicator = std::make_unique<slic::Communicator>(*mpi->GetMPIComm()->GetHandle());
    in.Controller = this->Controller;
    in.Strategy.reset();
  }
  slic::Communicator& comm = *in.Communicator;
  bool badOption = false;
  if (!in.Strategy || in.StrategyTime < this->GetMTime())
  {
    slic::StrategyOptions options;
    options.activePixels = this->ActivePixelEncoding;
    options.radixK = this->GetRadixK();
    options.assignment = this->GetHostAwareAssignment() ? slic::AssignmentRule::HostAware : slic::AssignmentRule::Paper;
    try
    {
      in.Strategy = slic::createStrategy(this->Algorithm, comm, options);
      in.StrategyTime = this->GetMTime();
    }
    catch (const std::invalid_argument&)
    {
      in.Strategy.reset();
      badOption = true;
    }
  }

  // Local checks, then one allreduce so that every rank fails together or not at all.
  const bool ordered = this->OrderedCompositing;
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(pBuf);
  auto* floats = vtkFloatArray::SafeDownCast(pBuf);
  const int components = pBuf ? pBuf->GetNumberOfComponents() : 0;
  const vtkIdType pixels = pBuf ? pBuf->GetNumberOfTuples() : 0;
  const bool rgb = bytes && components == 3 && !ordered;
  std::array<uint64_t, ProblemCount> problems{};
  const uint64_t mark = std::numeric_limits<uint64_t>::max() - uint64_t(comm.rank());
  if (!(bytes || floats) || !(components == 4 || rgb))
  {
    problems[UnsupportedArray] = mark;
  }
  int width = 0, height = 0;
  if (this->Renderer)
  {
    const std::array<int, 2> size = imageSize(this->Renderer, pixels);
    width = size[0];
    height = size[1];
    problems[SizeMismatch] = vtkIdType(width) * height == pixels ? 0 : mark;
  }
  else
  {
    // Any shape will do when every rank covers the whole image: rows as near square as divide.
    height = 1;
    for (vtkIdType rows = 1; rows * rows <= pixels; ++rows)
    {
      height = pixels % rows == 0 ? int(rows) : height;
    }
    width = int(pixels / std::max(height, 1));
  }
  problems[NoRenderer] = ordered && !this->Renderer ? mark : 0;
  const bool depthUsable = zBuf && zBuf->GetNumberOfTuples() >= pixels;
  problems[MissingDepth] = !ordered && !depthUsable ? mark : 0;
  if (!ordered && depthUsable && bytes && components == 4 && colorWithoutDepth(bytes, zBuf))
  {
    problems[VolumeWithoutDepth] = mark;
  }
  problems[BadOption] = badOption ? mark : 0;
  comm.allReduceMax(problems.data(), ProblemCount);

  // Every rank's bounds, in every mode, so that the collectives match even when ranks disagree
  // about the mode (the strategy's validation then reports it).
  in.Bounds.resize(6 * size_t(comm.size()));
  comm.allGather(this->LocalBounds, 6 * sizeof(double), in.Bounds.data());

  for (int p = 0; p < ProblemCount; ++p)
  {
    if (problems[p] != 0)
    {
      this->LastError += this->LastError.empty() ? "SLIC (" + this->Algorithm + "): " : "; ";
      this->LastError += std::string(describe(Problem(p))) + " (first on rank " +
        std::to_string(std::numeric_limits<uint64_t>::max() - problems[p]) + ")";
    }
  }
  if (!this->LastError.empty())
  {
    vtkErrorMacro(<< this->LastError);
    return;
  }

  slic::FrameDescription& frame = in.Frame;
  frame.width = width;
  frame.height = height;
  frame.mode = ordered ? slic::CompositeMode::Over : slic::CompositeMode::ZBuffer;
  frame.hostRank = this->HostRank;
  frame.marginPixels = this->MarginPixels;
  frame.bounds.assign(size_t(comm.size()), slic::Box{});
  bool everyRankHasBounds = true;
  for (int rank = 0; rank < comm.size(); ++rank)
  {
    const double* b = in.Bounds.data() + 6 * rank;
    everyRankHasBounds = everyRankHasBounds && boundsSet(b);
    if (boundsSet(b))
    {
      frame.bounds[rank].min = Eigen::Vector3d(b[0], b[2], b[4]);
      frame.bounds[rank].max = Eigen::Vector3d(b[1], b[3], b[5]);
    }
  }
  if (this->Renderer && (ordered || everyRankHasBounds))
  {
    vtkMatrix4x4* m = this->Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      this->Renderer->GetTiledAspectRatio(), -1, 1);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        frame.viewProjection(i, j) = m->GetElement(i, j);
      }
    }
  }
  else
  {
    // Without a camera, or without every rank's bounds, each rank may have drawn anywhere.
    frame.viewProjection.setIdentity();
    for (slic::Box& box : frame.bounds)
    {
      box.min = Eigen::Vector3d::Constant(-1.0);
      box.max = Eigen::Vector3d::Constant(1.0);
    }
  }

  slic::ConstImageView local;
  local.format = floats ? slic::PixelFormat::RGBA32F : slic::PixelFormat::RGBA8;
  local.width = width;
  local.height = height;
  if (rgb)
  {
    in.Expanded.resize(size_t(pixels) * 4);
    const unsigned char* source = bytes->GetPointer(0);
    for (vtkIdType i = 0; i < pixels; ++i)
    {
      std::memcpy(&in.Expanded[4 * i], source + 3 * i, 3);
      in.Expanded[4 * i + 3] = 255;
    }
    local.color = in.Expanded.data();
  }
  else
  {
    local.color = static_cast<const uint8_t*>(pBuf->GetVoidPointer(0));
  }
  local.colorBytes = size_t(pixels) * slic::colorBytesPerPixel(local.format);
  if (!ordered)
  {
    local.depth = zBuf->GetPointer(0);
    local.depthCount = size_t(zBuf->GetNumberOfTuples());
  }
  const bool isHost = comm.rank() == this->HostRank;
  in.Result.resize(local.format, isHost ? width : 0, isHost ? height : 0, !ordered);

  try
  {
    const slic::Statistics& statistics = in.Strategy->composite(frame, local, in.Result.view());
    const slic::FrameSummary summary = slic::summarize(comm, statistics, this->HostRank);
    this->CompositeTime = summary.maxSeconds.total;
    this->ScheduleTime = summary.maxSeconds.schedule;
    this->ExchangeTime = summary.maxSeconds.exchange;
    this->BlendTime = summary.maxSeconds.blend;
    this->CollectTime = summary.maxSeconds.collect;
    this->BytesSent = statistics.traffic.bytesSent;
    this->MessagesSent = statistics.traffic.messagesSent;
    this->BytesSentTotal = summary.bytesSentTotal;
    this->MessagesTotal = summary.messagesTotal;
    this->BytesIntoHost = summary.bytesIntoHost;
    this->InvalidPixels = summary.invalidPixelsTotal;
  }
  catch (const slic::FrameError& error)
  {
    this->LastError = error.what();
    vtkErrorMacro(<< this->LastError);
    return;
  }
  if (!isHost)
  {
    return;
  }
  this->WriteResult(pBuf, zBuf, rgb);
}

// In z-buffer mode a pixel no rank drew on (SLIC sends nothing there) keeps the host's own pixel:
// the renderer's background, which need not be transparent black.
void vtkSLICStrategyCompositer::WriteResult(vtkDataArray* pBuf, vtkFloatArray* zBuf, bool rgb)
{
  const slic::ConstImageView result = this->Internal->Result.view();
  const vtkIdType pixels = pBuf->GetNumberOfTuples();
  const size_t pixelBytes = slic::colorBytesPerPixel(result.format);
  const size_t targetBytes = rgb ? 3 : pixelBytes;
  uint8_t* target = static_cast<uint8_t*>(pBuf->GetVoidPointer(0));
  float* depth = zBuf && !this->OrderedCompositing ? zBuf->GetPointer(0) : nullptr;
  static constexpr uint8_t Zero[16] = {};
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    const uint8_t* color = result.color + size_t(i) * pixelBytes;
    if (depth && result.depth[i] == 1.0f && std::memcmp(color, Zero, pixelBytes) == 0)
    {
      continue;
    }
    std::memcpy(target + size_t(i) * targetBytes, color, targetBytes);
    if (depth)
    {
      depth[i] = result.depth[i];
    }
  }
}

void vtkSLICStrategyCompositer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Algorithm: " << this->Algorithm << "\n";
  os << indent << "OrderedCompositing: " << this->OrderedCompositing << "\n";
  os << indent << "ActivePixelEncoding: " << this->ActivePixelEncoding << "\n";
  os << indent << "MarginPixels: " << this->MarginPixels << "\n";
  os << indent << "HostRank: " << this->HostRank << "\n";
  os << indent << "LocalBounds: " << this->LocalBounds[0] << " " << this->LocalBounds[1] << " "
     << this->LocalBounds[2] << " " << this->LocalBounds[3] << " " << this->LocalBounds[4] << " "
     << this->LocalBounds[5] << "\n";
  os << indent << "CompositeTime: " << this->CompositeTime << "\n";
  os << indent << "BytesSentTotal: " << this->BytesSentTotal << "\n";
  os << indent << "BytesIntoHost: " << this->BytesIntoHost << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
