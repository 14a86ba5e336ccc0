#include "vtkSLICRenderView.h"

#include "vtkBinarySwapCompositer.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkMatrix4x4.h"
#include "vtkCompositedSynchronizedRenderers.h"
#include "vtkDirectSendCompositer.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLogger.h"
#include "vtkPVRenderViewDataDeliveryManager.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkSLICPVSynchronizedRenderer.h"
#include "vtkRadixKCompositer.h"
#include "vtkRenderer.h"
#include "vtkSLICCompositer.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
vtkSmartPointer<vtkSLICStrategyCompositer> newCompositer(int algorithm)
{
  switch (algorithm)
  {
    case vtkSLICRenderView::BINARY_SWAP:
      return vtkSmartPointer<vtkBinarySwapCompositer>::New();
    case vtkSLICRenderView::DIRECT_SEND:
      return vtkSmartPointer<vtkDirectSendCompositer>::New();
    case vtkSLICRenderView::RADIX_K:
      return vtkSmartPointer<vtkRadixKCompositer>::New();
    default:
      return vtkSmartPointer<vtkSLICCompositer>::New();
  }
}

const char* algorithmName(int algorithm)
{
  switch (algorithm)
  {
    case vtkSLICRenderView::SLIC: return "SLIC";
    case vtkSLICRenderView::BINARY_SWAP: return "BinarySwap";
    case vtkSLICRenderView::DIRECT_SEND: return "DirectSend";
    case vtkSLICRenderView::RADIX_K: return "RadixK";
    default: return nullptr;
  }
}

const char* assignmentRuleName(int rule)
{
  switch (rule)
  {
    case vtkSLICRenderView::PAPER: return "Paper";
    case vtkSLICRenderView::HOST_AWARE: return "HostAware";
    default: return nullptr;
  }
}

const char* compressionName(int compression)
{
  switch (compression)
  {
    case vtkSLICStrategyCompositer::COMPRESSION_OFF: return "Off";
    case vtkSLICStrategyCompositer::COMPRESSION_LZ4: return "LZ4";
    case vtkSLICStrategyCompositer::COMPRESSION_ZSTD: return "Zstd";
    case vtkSLICStrategyCompositer::COMPRESSION_AUTO: return "Auto";
    default: return nullptr;
  }
}

// The Timer Log's and the log's name of the compositing, and of its scope in the log; and of its
// phases, in vtkSLICStrategyCompositer::Phases order.
const char* const CompositeEvent = "SLIC composite";
const char* const PhaseEvents[vtkSLICStrategyCompositer::NUMBER_OF_PHASES] = { "SLIC schedule", "SLIC exchange",
  "SLIC blend", "SLIC collect" };
}

vtkSLICRenderView* vtkSLICRenderView::New()
{
  auto* view = new vtkSLICRenderView(true);
  view->InitializeObjectBase();
  return view;
}

vtkSLICRenderView::vtkSLICRenderView(bool compositeWithSLIC)
{
  // A tiled display or a CAVE shows each rank's part of the image on its own screen, which IceT's
  // tiles make and SLIC's single host image does not: such a view composites with IceT. Every
  // rank reads the same server information, so all of them decide alike.
  if (compositeWithSLIC && (this->InTileDisplayMode() || this->InCaveDisplayMode()))
  {
    vtkWarningMacro("SLICRenderView composites with IceT in tile-display and CAVE modes: SLIC "
                    "composites one image on one rank, not a tile per display");
    compositeWithSLIC = false;
  }
  if (compositeWithSLIC)
  {
    this->ReplaceIceT();
  }
  this->InstallCompositer();
  vtkSynchronizedRenderers* parallel = this->SynchronizedRenderers->GetParallelSynchronizer();
  if (compositeWithSLIC && parallel && !this->GetParallelCompositing())
  {
    vtkErrorMacro("SLICRenderView expected a vtkCompositedSynchronizedRenderers but ParaView made a "
      << parallel->GetClassName() << "; this rank will not composite with SLIC");
  }
}

// vtkPVRenderView's constructor ends by initializing its synchronizer, with IceT on a parallel
// server unless ParaView's process-wide DisableIceT setting is on. This view makes its own with
// IceT disabled for it alone; nothing has used the first one yet, so nothing refers to it.
void vtkSLICRenderView::ReplaceIceT()
{
  vtkSLICPVSynchronizedRenderer* synchronizer = vtkSLICPVSynchronizedRenderer::New();
  synchronizer->InitializeWithoutIceT(this->GetSession());
  this->SynchronizedRenderers->Delete();
  this->SynchronizedRenderers = synchronizer;
  this->SynchronizedRenderers->SetRenderer(this->GetRenderer());
}

vtkSLICRenderView::~vtkSLICRenderView() = default;

vtkCompositedSynchronizedRenderers* vtkSLICRenderView::GetParallelCompositing()
{
  return vtkCompositedSynchronizedRenderers::SafeDownCast(
    this->SynchronizedRenderers->GetParallelSynchronizer());
}

bool vtkSLICRenderView::GetCompositesInParallel()
{
  return this->GetParallelCompositing() != nullptr;
}

void vtkSLICRenderView::InstallCompositer()
{
  this->Compositer = newCompositer(this->CompositingAlgorithm);
  this->ConfigureCompositer();
  this->Compositer->AddObserver(vtkCommand::StartEvent, this, &vtkSLICRenderView::CompositingStarted);
  this->Compositer->AddObserver(vtkCommand::EndEvent, this, &vtkSLICRenderView::CompositingEnded);
  if (vtkCompositedSynchronizedRenderers* compositing = this->GetParallelCompositing())
  {
    compositing->SetCompositer(this->Compositer);
  }
}

// Every option, on whichever compositer is installed; the compositer rebuilds its strategy only
// when one of them changed.
void vtkSLICRenderView::ConfigureCompositer()
{
  this->Compositer->SetActivePixelEncoding(this->ActivePixelEncoding);
  this->Compositer->SetFootprintCheck(this->FootprintCheck);
  this->Compositer->SetMarginPixels(this->MarginPixels);
  this->Compositer->SetCompression(this->Compression);
  if (auto* slic = vtkSLICCompositer::SafeDownCast(this->Compositer))
  {
    slic->SetHostAware(this->AssignmentRule == HOST_AWARE);
  }
  if (auto* radixK = vtkRadixKCompositer::SafeDownCast(this->Compositer))
  {
    radixK->SetRadixK(this->RadixK);
  }
}

// A value Accepts let through: kept, and handed to the compositer.
template <typename Setting>
void vtkSLICRenderView::Change(Setting& setting, int value)
{
  if (Setting(value) != setting)
  {
    setting = Setting(value);
    this->ConfigureCompositer();
    this->Modified();
  }
}

// Properties reach every process with the same value, so every rank refuses a value alike, and
// none waits for another: the error is on every rank, and the setting is what it was.
bool vtkSLICRenderView::Accepts(const char* property, int value, bool valid, const char* accepted)
{
  if (valid)
  {
    if (this->RefusedProperty == property)
    {
      this->LastPropertyError.clear();
      this->RefusedProperty.clear();
    }
    return true;
  }
  this->LastPropertyError =
    std::string(property) + " " + std::to_string(value) + " is not one of " + accepted + "; unchanged";
  this->RefusedProperty = property;
  vtkErrorMacro(<< this->LastPropertyError);
  return false;
}

void vtkSLICRenderView::SetCompositingAlgorithm(int algorithm)
{
  if (!this->Accepts("CompositingAlgorithm", algorithm, algorithmName(algorithm) != nullptr,
        "SLIC (0), BinarySwap (1), DirectSend (2), RadixK (3)"))
  {
    return;
  }
  if (algorithm != this->CompositingAlgorithm)
  {
    this->CompositingAlgorithm = algorithm;
    this->InstallCompositer();
    this->Modified();
  }
}

void vtkSLICRenderView::SetAssignmentRule(int rule)
{
  if (this->Accepts("AssignmentRule", rule, assignmentRuleName(rule) != nullptr, "Paper (0), HostAware (1)"))
  {
    this->Change(this->AssignmentRule, rule);
  }
}

// The compositer would fail every frame with k below 2; refused here instead, on every rank.
void vtkSLICRenderView::SetRadixK(int k)
{
  if (this->Accepts("RadixK", k, k >= 2, "2, 3, 4, ..."))
  {
    this->Change(this->RadixK, k);
  }
}

void vtkSLICRenderView::SetMarginPixels(int pixels)
{
  if (this->Accepts("MarginPixels", pixels, pixels >= 0, "0, 1, 2, ..."))
  {
    this->Change(this->MarginPixels, pixels);
  }
}

void vtkSLICRenderView::SetCompression(int compression)
{
  if (this->Accepts("Compression", compression, compressionName(compression) != nullptr,
        "Off (0), LZ4 (1), Zstd (2), Auto (3)"))
  {
    this->Change(this->Compression, compression);
  }
}

void vtkSLICRenderView::SetActivePixelEncoding(int encode)
{
  if (this->Accepts("ActivePixelEncoding", encode, encode == 0 || encode == 1, "0, 1"))
  {
    this->Change(this->ActivePixelEncoding, encode);
  }
}

void vtkSLICRenderView::SetFootprintCheck(int check)
{
  if (this->Accepts("FootprintCheck", check, check == 0 || check == 1, "0, 1"))
  {
    this->Change(this->FootprintCheck, check);
  }
}

vtkIdType vtkSLICRenderView::GetLastPixelsOutsideFootprint()
{
  return vtkIdType(this->Compositer->GetPixelsOutsideFootprint());
}

int vtkSLICRenderView::GetLastFrameStatus()
{
  return this->Compositer->GetLastFrameStatus();
}

vtkIdType vtkSLICRenderView::GetFallbackCount()
{
  return vtkIdType(this->Compositer->GetFallbackCount());
}

// vtkCamera::Elevation and Pitch make the view transform from a rotated view-up and then restore
// the old one, which is what vtkSynchronizedRenderers sends the other ranks. Usually they rebuild
// the root's view to rounding, which the compositer forgives. Once the moves pass the pole they
// rebuild a view rolled by 180 degrees, and every rank renders another view (RenderView composites
// them regardless). Only then the root sends the view-up its transform was made from (its second
// row): ordinary cameras keep the view-up their script gave them, and with it what Azimuth does.
void vtkSLICRenderView::SendTheViewUpTheRootRendersWith()
{
  vtkCamera* camera = this->GetActiveCamera();
  this->RebuiltCamera->SetPosition(camera->GetPosition());
  this->RebuiltCamera->SetFocalPoint(camera->GetFocalPoint());
  this->RebuiltCamera->SetViewUp(camera->GetViewUp());
  vtkMatrix4x4* root = camera->GetViewTransformMatrix();
  vtkMatrix4x4* rebuilt = this->RebuiltCamera->GetViewTransformMatrix();
  double turned = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      turned = std::max(turned, std::abs(root->GetElement(i, j) - rebuilt->GetElement(i, j)));
    }
  }
  if (turned > 1e-6)
  {
    camera->OrthogonalizeViewUp();
  }
}

void vtkSLICRenderView::AboutToRenderOnLocalProcess(bool interactive)
{
  this->Superclass::AboutToRenderOnLocalProcess(interactive);
  if (!this->GetParallelCompositing())
  {
    return;
  }
  vtkMultiProcessController* controller = this->GetParallelCompositing()->GetParallelController();
  if (controller && controller->GetLocalProcessId() == 0)
  {
    this->SendTheViewUpTheRootRendersWith();
  }
  const bool ordered = this->GetUseOrderedCompositing();
  this->Compositer->SetOrderedCompositing(ordered);
  // Interactive renders draw LOD geometry, which the data delivery does not always keep inside the
  // cuts; at a reduced size the check is cheap, and pixels it finds fall back, not lost.
  this->Compositer->SetFootprintCheck(this->FootprintCheck || interactive);
  this->Compositer->SetRenderer(this->GetRenderer());
  this->SetCompositerBounds(ordered);
}

// Ordered compositing needs each rank's region of space: ParaView's cuts, one per rank, the same
// boxes IceT orders by. A rank without a cut holds no data. Opaque geometry is composited by
// depth with every rank covering the whole image, since nothing bounds what it drew.
void vtkSLICRenderView::SetCompositerBounds(bool ordered)
{
  double bounds[6] = { 1, -1, 1, -1, 1, -1 };
  auto* delivery = vtkPVRenderViewDataDeliveryManager::SafeDownCast(this->GetDeliveryManager());
  vtkMultiProcessController* controller = this->GetParallelCompositing()->GetParallelController();
  vtkBoundingBox cut;
  if (ordered && delivery && controller)
  {
    const std::vector<vtkBoundingBox>& cuts = delivery->GetCuts();
    const size_t rank = size_t(controller->GetLocalProcessId());
    if (rank < cuts.size() && cuts[rank].IsValid())
    {
      cut = cuts[rank];
      cut.GetBounds(bounds);
    }
  }
  // ParaView does not keep everything a rank draws inside its cut: data it kept on fewer ranks
  // beside data it distributed (a rank without a cut, or a cut that does not hold the rank's
  // share), or props every rank draws whole (the data axes grid). The compositer finds such props
  // itself (DrawsOutsideLocalBounds): the frame falls back to sending whole images, and this rank
  // reads its whole image back.
  this->Compositer->SetLocalBounds(bounds);
}

double vtkSLICRenderView::GetLastCompositeTime()
{
  return this->Compositer->GetCompositeTime();
}

vtkIdType vtkSLICRenderView::GetLastBytesSent()
{
  return vtkIdType(this->Compositer->GetBytesSentTotal());
}

vtkIdType vtkSLICRenderView::GetLastBytesIntoHost()
{
  return vtkIdType(this->Compositer->GetBytesIntoHost());
}

const char* vtkSLICRenderView::GetLastCompositingError()
{
  return this->Compositer->GetLastError();
}

double vtkSLICRenderView::GetLastScheduleTime()
{
  return this->Compositer->GetSlowestRankPhaseTime(vtkSLICStrategyCompositer::SCHEDULE_PHASE);
}

double vtkSLICRenderView::GetLastExchangeTime()
{
  return this->Compositer->GetSlowestRankPhaseTime(vtkSLICStrategyCompositer::EXCHANGE_PHASE);
}

double vtkSLICRenderView::GetLastBlendTime()
{
  return this->Compositer->GetSlowestRankPhaseTime(vtkSLICStrategyCompositer::BLEND_PHASE);
}

double vtkSLICRenderView::GetLastCollectTime()
{
  return this->Compositer->GetSlowestRankPhaseTime(vtkSLICStrategyCompositer::COLLECT_PHASE);
}

// The compositing runs inside vtkCompositedSynchronizedRenderers, out of this view's reach: the
// compositer's start and end events bracket it, for the Timer Log and for ParaView's rendering log.
void vtkSLICRenderView::CompositingStarted()
{
  vtkTimerLog::MarkStartEvent(CompositeEvent);
  vtkVLogStartScopeF(PARAVIEW_LOG_RENDERING_VERBOSITY(), CompositeEvent, "%s: %s (%s)", this->GetLogName().c_str(),
    CompositeEvent, algorithmName(this->CompositingAlgorithm));
}

// The phases interleave inside the strategy (SLIC blends between receives), so they are entered
// afterwards with their measured times, this rank's own, inside the compositing's entry.
void vtkSLICRenderView::CompositingEnded()
{
  const int status = this->Compositer->GetLastFrameStatus();
  if (status != vtkSLICStrategyCompositer::FAILED)
  {
    for (int phase = 0; phase < vtkSLICStrategyCompositer::NUMBER_OF_PHASES; ++phase)
    {
      const double seconds = this->Compositer->GetPhaseTime(phase);
      vtkTimerLog::InsertTimedEvent(PhaseEvents[phase], seconds, 0);
      vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "%s: %s %.6f s on this rank, %.6f s on the slowest (rank %d)",
        this->GetLogName().c_str(), PhaseEvents[phase], seconds, this->Compositer->GetSlowestRankPhaseTime(phase),
        this->Compositer->GetSlowestRank());
    }
  }
  vtkVLogF(PARAVIEW_LOG_RENDERING_VERBOSITY(), "%s: %s status %d, %llu bytes sent by all ranks, %.6f s",
    this->GetLogName().c_str(), CompositeEvent, status,
    static_cast<unsigned long long>(this->Compositer->GetBytesSentTotal()), this->Compositer->GetCompositeTime());
  vtkLogEndScope(CompositeEvent);
  vtkTimerLog::MarkEndEvent(CompositeEvent);
}

void vtkSLICRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CompositingAlgorithm: " << algorithmName(this->CompositingAlgorithm) << "\n";
  os << indent << "ActivePixelEncoding: " << this->ActivePixelEncoding << "\n";
  os << indent << "FootprintCheck: " << this->FootprintCheck << "\n";
  os << indent << "AssignmentRule: " << assignmentRuleName(this->AssignmentRule) << "\n";
  os << indent << "RadixK: " << this->RadixK << "\n";
  os << indent << "MarginPixels: " << this->MarginPixels << "\n";
  os << indent << "Compression: " << compressionName(this->Compression) << "\n";
  vtkSynchronizedRenderers* parallel = this->SynchronizedRenderers->GetParallelSynchronizer();
  os << indent << "ParallelSynchronizer: " << (parallel ? parallel->GetClassName() : "(none)") << "\n";
  os << indent << "CompositesInParallel: " << this->GetCompositesInParallel() << "\n";
}
