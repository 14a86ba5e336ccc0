#include "vtkSLICStrategyCompositer.h"

#include "strategy/Strategy.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSetMapper.h"
#include "vtkFloatArray.h"
#include "vtkGlyph3DMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindow.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cstring>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <vector>

namespace
{
// Problems only this layer can see, agreed by all ranks in the strategy's own agreement.
const slic::Problem UnsupportedArray = slic::callerProblem(0);
const slic::Problem SizeMismatch = slic::callerProblem(1);
const slic::Problem NoRenderer = slic::callerProblem(2);
const slic::Problem MissingDepth = slic::callerProblem(3);
const slic::Problem VolumeWithoutDepth = slic::callerProblem(4); // found in the summary, after the exchange
const slic::Problem BadOption = slic::callerProblem(5);
static_assert(int(slic::Compression::LZ4) == vtkSLICStrategyCompositer::COMPRESSION_LZ4 &&
    int(slic::Compression::Zstd) == vtkSLICStrategyCompositer::COMPRESSION_ZSTD &&
    int(slic::Compression::Auto) == vtkSLICStrategyCompositer::COMPRESSION_AUTO,
  "the compositer's compression values are slic's");
const slic::Problem OutOfMemory = slic::callerProblem(6);
const slic::Problem DrawnOutsideBounds = slic::callerProblem(7);
const slic::Problem NoMemoryForRGBA = slic::callerProblem(8);
const slic::Problem WiderThanMargin = slic::callerProblem(9);
const slic::Problem BackgroundNotTransparentBlack = slic::callerProblem(10);

const char* describe(slic::Problem problem)
{
  // In the order of the problems above.
  static const char* const texts[] = {
    "pBuf must be an RGBA vtkUnsignedCharArray or vtkFloatArray (RGB unsigned char in z-buffer mode)",
    "pBuf's pixel count differs from the renderer's size",
    "ordered compositing, and LocalBounds, need SetRenderer (its camera and size describe the images)",
    "z-buffer compositing needs zBuf with one depth per pixel",
    "the image has colour where it has no depth, as a volume does (or a multisampled window's edges): "
    "nearest-depth compositing would drop it; turn OrderedCompositing on, with SetRenderer and "
    "SetLocalBounds, or the window's multisampling off (SetMultiSamples(0))",
    "an option of the compositer is out of range (radix-k's RadixK must be at least 2; Compression is "
    "0 to 3)",
    "the host could not allocate the final image",
    "a rank drew data that its bounds do not hold (a visible prop outside LocalBounds, or SetDrawsOutsideBounds)",
    "a rank could not allocate the RGBA copy of its RGB pBuf",
    "a rank draws points or lines that reach more than MarginPixels past their vertices, and so past "
    "its footprint (raise MarginPixels to half the widest PointSize or LineWidth, or to "
    "LineWidth * (1/2 + sqrt(1 + a^2) / 4) in a view of aspect a for lines VTK widens itself: tubes, "
    "or lines wider than the hardware draws)",
    "ordered compositing blends every rank's background into the image: render on transparent black "
    "(SetBackground(0, 0, 0) and SetBackgroundAlpha(0), no gradient, texture or skybox, on the "
    "renderer and on any layer-0 renderer beneath it, as vtkSynchronizedRenderers' FixBackground "
    "does) and put the background under the composited image",
  };
  const int index = int(problem) - int(slic::Problem::FirstCaller);
  return index >= 0 && index < int(std::size(texts)) ? texts[index] : nullptr;
}

// What the reference strategy composites just as well: the frame itself is sound.
slic::ProblemSet problemsTheReferenceAvoids()
{
  slic::ProblemSet set = slic::problemsAnotherStrategyAvoids();
  set.report(BadOption);
  set.report(DrawnOutsideBounds);
  set.report(WiderThanMargin);
  return set;
}

// Whether data holds any cells, and cells drawn as points (vertices) or as lines whatever the
// representation.
struct PointAndLineCells
{
  bool any = false;
  bool points = false;
  bool lines = false;
};

void addPointAndLineCells(vtkDataObject* data, PointAndLineCells& cells)
{
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    cells.any = cells.any || poly->GetNumberOfCells() > 0;
    cells.points = cells.points || poly->GetNumberOfVerts() > 0;
    cells.lines = cells.lines || poly->GetNumberOfLines() > 0;
  }
  else if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> leaf;
    leaf.TakeReference(composite->NewIterator());
    for (leaf->InitTraversal(); !leaf->IsDoneWithTraversal(); leaf->GoToNextItem())
    {
      addPointAndLineCells(leaf->GetCurrentDataObject(), cells);
    }
  }
  else if (auto* dataset = vtkDataSet::SafeDownCast(data))
  {
    cells.any = cells.any || dataset->GetNumberOfCells() > 0;
    vtkNew<vtkCellTypes> types; // a dataset mapper draws 0-D and 1-D cells as points and lines
    dataset->GetCellTypes(types);
    for (vtkIdType i = 0; i < types->GetNumberOfTypes(); ++i)
    {
      const unsigned char type = types->GetCellType(i);
      cells.points = cells.points || type == VTK_VERTEX || type == VTK_POLY_VERTEX;
      cells.lines = cells.lines || type == VTK_LINE || type == VTK_POLY_LINE || type == VTK_QUADRATIC_EDGE ||
        type == VTK_CUBIC_LINE || type == VTK_LAGRANGE_CURVE || type == VTK_BEZIER_CURVE;
    }
  }
}

// Whether VTK draws the property's lines as quads of its own (vtkPolyDataWideLineGS.glsl) rather
// than OpenGL's wide lines: tubes, and lines wider than the hardware draws, as vtkOpenGLPolyDataMapper
// decides. A window that has not rendered yet reports 1 pixel, its default.
bool widensLinesItself(vtkProperty* property, vtkRenderer* renderer)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  return property->GetLineWidth() > 1.0 &&
    (property->GetRenderLinesAsTubes() ||
      !(window && window->GetMaximumHardwareLineWidth() >= property->GetLineWidth()));
}

// How far past its vertices, in pixels and in the maximum norm, a point or line the actor draws
// reaches; 0 where it draws only surfaces. A polydata or dataset mapper draws its input's 0-D and
// 1-D cells as points and lines, a glyph mapper its glyph sources'; other mappers (point
// Gaussians, volumes) draw neither. A point sprite or sphere reaches half its PointSize, an
// OpenGL line half its LineWidth. The quads VTK draws itself also lengthen a segment shorter
// than the width by a quarter of the width in normalized device coordinates at each end: in a
// viewport of aspect a >= 1 that reaches LineWidth * (1/2 + sqrt(1 + a^2) / 4).
double reachPastVertices(vtkActor* actor, vtkRenderer* renderer)
{
  vtkMapper* mapper = actor->GetMapper();
  auto* glyphs = vtkGlyph3DMapper::SafeDownCast(mapper);
  const bool drawsInput = vtkPolyDataMapper::SafeDownCast(mapper) || vtkDataSetMapper::SafeDownCast(mapper);
  if (!drawsInput && !glyphs)
  {
    return 0.0;
  }
  vtkProperty* property = actor->GetProperty();
  PointAndLineCells cells;
  if (drawsInput)
  {
    addPointAndLineCells(mapper->GetInputDataObject(0, 0), cells);
  }
  for (int source = 0; glyphs && source < glyphs->GetNumberOfInputConnections(1); ++source)
  {
    addPointAndLineCells(glyphs->GetSource(source), cells);
  }
  if (!cells.any)
  {
    return 0.0; // an empty input (ParaView's selection actor, with no selection) draws nothing
  }
  const int representation = property->GetRepresentation();
  const bool points = cells.points || representation == VTK_POINTS || property->GetVertexVisibility();
  const bool lines = cells.lines || representation == VTK_WIREFRAME || property->GetEdgeVisibility();
  const double width = property->GetLineWidth();
  double lineReach = width / 2.0;
  if (lines && widensLinesItself(property, renderer))
  {
    int size[2], origin[2];
    renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
    const double aspect = double(std::max(size[0], size[1])) / std::max(std::min(size[0], size[1]), 1);
    lineReach = width * (0.5 + 0.25 * std::sqrt(1.0 + aspect * aspect));
  }
  return std::max(points ? property->GetPointSize() / 2.0 : 0.0, lines ? lineReach : 0.0);
}

// Whether test holds for some visible prop of the renderer.
template <typename Test>
bool anyVisibleProp(vtkRenderer* renderer, Test&& test)
{
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator next;
  props->InitTraversal(next);
  while (vtkProp* prop = props->GetNextProp(next))
  {
    if (prop->GetVisibility() && test(prop))
    {
      return true;
    }
  }
  return false;
}

// Whether the renderer clears its viewport to transparent black (vtkOpenGLRenderer::Clear).
bool clearsToTransparentBlack(vtkRenderer* renderer)
{
  const double* color = renderer->GetBackground();
  return color[0] == 0.0 && color[1] == 0.0 && color[2] == 0.0 && renderer->GetBackgroundAlpha() == 0.0 &&
    !renderer->GetGradientBackground() && !(renderer->GetTexturedBackground() && renderer->GetBackgroundTexture());
}

bool viewportsOverlap(vtkRenderer* a, vtkRenderer* b)
{
  const double* u = a->GetViewport();
  const double* v = b->GetViewport();
  return u[0] < v[2] && v[0] < u[2] && u[1] < v[3] && v[1] < u[3];
}

// Whether the renderer's image lies on transparent black, the identity of the over operator: any
// other background is in every rank's image and would be blended once per rank. The background is
// cleared by the window's renderers that do not preserve the colour buffer (layer 0) where they
// overlap this one, and a skybox draws one of its own.
bool drawsOnTransparentBlack(vtkRenderer* renderer)
{
  if (anyVisibleProp(renderer, [](vtkProp* prop) { return prop->IsA("vtkSkybox") != 0; }))
  {
    return false;
  }
  vtkRenderWindow* window = renderer->GetRenderWindow();
  if (!window)
  {
    return renderer->Transparent() || clearsToTransparentBlack(renderer);
  }
  vtkRendererCollection* renderers = window->GetRenderers();
  vtkCollectionSimpleIterator next;
  renderers->InitTraversal(next);
  while (vtkRenderer* other = renderers->GetNextRenderer(next))
  {
    if (!other->Transparent() && viewportsOverlap(other, renderer) && !clearsToTransparentBlack(other))
    {
      return false;
    }
  }
  return true;
}

bool boundsSet(const double* b)
{
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}

// Whether bounds hold drawn, to rounding (a millionth of the bounds' diagonal).
bool boundsHold(const double* bounds, const double* drawn)
{
  if (!boundsSet(bounds))
  {
    return false;
  }
  vtkBoundingBox rounded(bounds);
  rounded.Inflate(1e-6 * rounded.GetDiagonalLength());
  return rounded.Contains(vtkBoundingBox(drawn)) != 0;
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

// The box a rank stands for in z-buffer mode when it gives no bounds: the whole view frustum,
// whose footprint is the whole image, since it may have drawn anywhere.
slic::Box frustumBox(const Eigen::Matrix4d& viewProjection)
{
  const Eigen::Matrix4d clipToWorld = viewProjection.inverse();
  slic::Box box;
  box.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  for (int corner = 0; corner < 8; ++corner)
  {
    const Eigen::Vector4d clip((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1, 1);
    const Eigen::Vector4d world = clipToWorld * clip;
    box.min = box.min.cwiseMin(world.head<3>() / world.w());
    box.max = box.max.cwiseMax(world.head<3>() / world.w());
  }
  return box;
}

// An image no one could take for a rendering: 16-pixel magenta and black squares.
void writeErrorPattern(vtkDataArray* pBuf, int width)
{
  const int components = pBuf->GetNumberOfComponents();
  const vtkIdType pixels = pBuf->GetNumberOfTuples();
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    const bool magenta = ((i % std::max(width, 1)) / 16 + (i / std::max(width, 1)) / 16) % 2 == 0;
    const double rgba[4] = { magenta ? 1.0 : 0.0, 0.0, magenta ? 1.0 : 0.0, 1.0 };
    for (int c = 0; c < components; ++c)
    {
      pBuf->SetComponent(i, c, vtkUnsignedCharArray::SafeDownCast(pBuf) ? 255 * rgba[c] : rgba[c]);
    }
  }
}
} // namespace

struct vtkSLICStrategyCompositer::Internals
{
  vtkMultiProcessController* Controller = nullptr; // the communicator's source
  std::unique_ptr<slic::Communicator> Communicator;
  std::unique_ptr<slic::Strategy> Strategy;  // null when the options are out of range
  std::unique_ptr<slic::Strategy> Reference; // the fallback: gathers and blends every image
  slic::StrategyOptions StrategyOptions; // what Strategy was made with, while HasStrategyOptions
  bool HasStrategyOptions = false;
  slic::FrameDescription Frame;
  std::vector<uint8_t> Expanded;   // RGB input as RGBA
  slic::Image Result;              // the host's final image before it goes into pBuf

  slic::Strategy* CurrentStrategy(vtkSLICStrategyCompositer& self);
  const slic::FrameDescription& DescribeFrame(const vtkSLICStrategyCompositer& self, const std::array<int, 2>& size);
  slic::ConstImageView LocalImage(bool ordered, vtkDataArray* pBuf, vtkFloatArray* zBuf,
    const std::array<int, 2>& size, bool rgb, slic::ProblemSet& problems);
  const uint8_t* ExpandedRGB(vtkDataArray* pBuf);
  slic::Strategy* CompositeByReference(vtkSLICStrategyCompositer& self, const slic::PreparedFrame& prepared,
    const slic::ConstImageView& local, const std::string& reason);
  void ReadStatistics(vtkSLICStrategyCompositer& self, const slic::Strategy& strategy);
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

// Nothing thrown below VTK's API escapes into VTK, ParaView or Python: whatever it is, every rank
// that sees it reports it, and the host's image says so.
void vtkSLICStrategyCompositer::CompositeBuffer(
  vtkDataArray* pBuf, vtkFloatArray* zBuf, vtkDataArray* vtkNotUsed(pTmp), vtkFloatArray* vtkNotUsed(zTmp))
{
  this->InvokeEvent(vtkCommand::StartEvent);
  this->LastError.clear();
  this->LastFallbackReason.clear();
  this->LastFrameStatus = COMPOSITED;
  try
  {
    this->Composite(pBuf, zBuf);
  }
  catch (const slic::FrameError& error)
  {
    if (!error.detail().empty())
    {
      vtkWarningMacro(<< "this rank's own failure: " << error.detail()); // LastError stays alike on every rank
    }
    this->Fail(pBuf, error.what());
  }
  catch (const std::exception& error)
  {
    this->Fail(pBuf, "SLIC (" + this->Algorithm + "): " + error.what());
  }
  this->InvokeEvent(vtkCommand::EndEvent);
}

const char* vtkSLICStrategyCompositer::GetPhaseName(int phase)
{
  static const char* const names[NUMBER_OF_PHASES] = { "schedule", "exchange", "blend", "collect" };
  return phase >= 0 && phase < NUMBER_OF_PHASES ? names[phase] : nullptr;
}

double vtkSLICStrategyCompositer::GetPhaseTime(int phase) const
{
  return phase >= 0 && phase < NUMBER_OF_PHASES ? this->PhaseTimes[phase] : 0.0;
}

double vtkSLICStrategyCompositer::GetSlowestRankPhaseTime(int phase) const
{
  return phase >= 0 && phase < NUMBER_OF_PHASES ? this->SlowestRankPhaseTimes[phase] : 0.0;
}

bool vtkSLICStrategyCompositer::MakeCommunicator(vtkDataArray* pBuf)
{
  Internals& in = *this->Internal;
  vtkMPICommunicator* mpi =
    this->Controller ? vtkMPICommunicator::SafeDownCast(this->Controller->GetCommunicator()) : nullptr;
  if (!mpi)
  {
    if (!this->Controller || this->Controller->GetNumberOfProcesses() > 1)
    {
      this->Fail(pBuf, "SLIC compositers need a vtkMPIController (SetController, or the global controller)");
    }
    return false; // one process: its image is already the final one
  }
  if (in.Controller != this->Controller || !in.Communicator)
  {
    in.Strategy.reset();
    in.HasStrategyOptions = false; // made anew on the new communicator
    in.Reference.reset();
    in.Communicator = std::make_unique<slic::Communicator>(*mpi->GetMPIComm()->GetHandle());
    in.Controller = this->Controller;
    in.Reference = slic::createStrategy(slic::Algorithm::Reference, *in.Communicator);
  }
  return true;
}

// A strategy for the current options, or null (BadOption) when they are out of range. Made anew
// only when an option it depends on changes, so that it keeps its buffers and schedule otherwise.
slic::Strategy* vtkSLICStrategyCompositer::Internals::CurrentStrategy(vtkSLICStrategyCompositer& self)
{
  slic::StrategyOptions options;
  options.activePixels = self.ActivePixelEncoding;
  options.trimSpanEnds = true; // SLIC's dense spans: the same image, without their ends' background
  options.clipToDrawnRegion = true; // SLIC: no spans where a block drew nothing, the same image
  options.radixK = self.GetRadixK();
  options.assignment = self.GetHostAwareAssignment() ? slic::AssignmentRule::HostAware : slic::AssignmentRule::Paper;
  options.checkFootprints = self.FootprintCheck;
  options.checkAgreement = self.FootprintCheck;
  const bool knownCompression =
    self.Compression >= COMPRESSION_OFF && self.Compression <= COMPRESSION_AUTO;
  options.compression = knownCompression ? slic::Compression(self.Compression) : slic::Compression::Off;
  const slic::StrategyOptions& had = this->StrategyOptions;
  const bool same = this->HasStrategyOptions && had.activePixels == options.activePixels &&
    had.radixK == options.radixK && had.assignment == options.assignment &&
    had.checkFootprints == options.checkFootprints && had.checkAgreement == options.checkAgreement &&
    had.compression == options.compression;
  if (!knownCompression)
  {
    this->HasStrategyOptions = false; // so that a valid value later rebuilds it
    this->Strategy.reset();
    return nullptr;
  }
  if (!same)
  {
    this->StrategyOptions = options;
    this->HasStrategyOptions = true;
    try
    {
      this->Strategy = slic::createStrategy(slic::algorithmNamed(self.Algorithm), *this->Communicator, options);
    }
    catch (const std::invalid_argument&)
    {
      this->Strategy.reset();
    }
  }
  return this->Strategy.get();
}

bool vtkSLICStrategyCompositer::DrawsOutsideLocalBounds()
{
  return this->DrawsOutsideBounds || this->PropsOutsideLocalBounds() || this->DrawsWiderThanMargin();
}

// Whether the footprints rest on LocalBounds: without bounds, z-buffer mode stands for the whole
// view frustum.
bool vtkSLICStrategyCompositer::FootprintsRestOnBounds() const
{
  return this->Renderer && (this->OrderedCompositing || boundsSet(this->LocalBounds));
}

bool vtkSLICStrategyCompositer::PropsOutsideLocalBounds()
{
  if (!this->FootprintsRestOnBounds())
  {
    return false;
  }
  double drawn[6];
  this->Renderer->ComputeVisiblePropBounds(drawn);
  if (vtkMath::AreBoundsInitialized(drawn) && !boundsHold(this->LocalBounds, drawn))
  {
    return true;
  }
  // What ComputeVisiblePropBounds leaves out: props that do not count in bounds (UseBounds off),
  // whose own bounds still say where they draw, and props without bounds (2D actors: text, scalar
  // bars), which draw wherever they are placed on the image.
  return anyVisibleProp(this->Renderer, [&](vtkProp* prop) {
    const double* bounds = prop->GetBounds();
    return !bounds ||
      (!prop->GetUseBounds() && vtkMath::AreBoundsInitialized(bounds) && !boundsHold(this->LocalBounds, bounds));
  });
}

bool vtkSLICStrategyCompositer::DrawsWiderThanMargin()
{
  if (!this->FootprintsRestOnBounds())
  {
    return false;
  }
  // A magnified screenshot's tiles may draw widths scaled up by the tile scale: count them so.
  int tileScale[2] = { 1, 1 };
  if (vtkWindow* window = this->Renderer->GetVTKWindow())
  {
    window->GetTileScale(tileScale);
  }
  const double reachHeld = std::max(this->MarginPixels, 0) / double(std::max({ tileScale[0], tileScale[1], 1 }));
  return anyVisibleProp(this->Renderer, [&](vtkProp* prop) {
    auto* actor = vtkActor::SafeDownCast(prop);
    return actor && reachPastVertices(actor, this->Renderer) > reachHeld;
  });
}

void vtkSLICStrategyCompositer::Composite(vtkDataArray* pBuf, vtkFloatArray* zBuf)
{
  if (!this->MakeCommunicator(pBuf))
  {
    return;
  }
  Internals& in = *this->Internal;
  slic::Strategy* strategy = in.CurrentStrategy(*this);
  slic::ProblemSet problems;
  if (!strategy)
  {
    problems.report(BadOption);
  }
  const bool ordered = this->OrderedCompositing;
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(pBuf);
  auto* floats = vtkFloatArray::SafeDownCast(pBuf);
  const int components = pBuf ? pBuf->GetNumberOfComponents() : 0;
  const vtkIdType pixels = pBuf ? pBuf->GetNumberOfTuples() : 0;
  const bool rgb = bytes && components == 3 && !ordered;
  if (!(bytes || floats) || !(components == 4 || rgb))
  {
    problems.report(UnsupportedArray);
  }
  const std::array<int, 2> size = this->ImageSize(pixels);
  if (this->Renderer && vtkIdType(size[0]) * size[1] != pixels)
  {
    problems.report(SizeMismatch);
  }
  // Bounds without a camera cannot be projected: SLIC's footprints would come from the identity.
  const bool slicFootprints = slic::algorithmNamed(this->Algorithm) == slic::Algorithm::SLIC;
  if ((ordered || (slicFootprints && boundsSet(this->LocalBounds))) && !this->Renderer)
  {
    problems.report(NoRenderer);
  }
  if (ordered && this->Renderer && !drawsOnTransparentBlack(this->Renderer))
  {
    problems.report(BackgroundNotTransparentBlack);
  }
  const bool depthUsable = zBuf && zBuf->GetNumberOfComponents() == 1 && zBuf->GetNumberOfTuples() >= pixels;
  if (!ordered && !depthUsable)
  {
    problems.report(MissingDepth);
  }
  // Only SLIC's footprints rest on the bounds; the other strategies send every pixel.
  if (slicFootprints)
  {
    if (this->DrawsOutsideBounds || this->PropsOutsideLocalBounds())
    {
      problems.report(DrawnOutsideBounds);
    }
    if (this->DrawsWiderThanMargin())
    {
      problems.report(WiderThanMargin);
    }
  }

  const slic::FrameDescription& frame = in.DescribeFrame(*this, size);
  const bool usable = !problems.has(UnsupportedArray) && !problems.has(SizeMismatch) && !problems.has(MissingDepth);
  const slic::ConstImageView local = in.LocalImage(ordered, usable ? pBuf : nullptr, zBuf, size, rgb, problems);
  // Sized only for a usable pBuf, and never thrown: a rank that failed alone before the agreement
  // would leave the others waiting in it.
  const bool isHost = in.Communicator->rank() == this->HostRank;
  try
  {
    in.Result.resize(local.format, isHost && usable ? size[0] : 0, isHost && usable ? size[1] : 0, !ordered);
  }
  catch (const std::bad_alloc&)
  {
    problems.report(OutOfMemory);
  }

  slic::Strategy& agreeing = strategy ? *strategy : *in.Reference;
  const slic::PreparedFrame& prepared = agreeing.agree(frame, local, in.Result.view(), problems);
  slic::Strategy* composited = &agreeing;
  if (!prepared.verdict.isClean())
  {
    if (!prepared.verdict.problems().isWithin(problemsTheReferenceAvoids()))
    {
      this->Fail(pBuf, slic::FrameError(this->Algorithm, prepared.verdict, describe).what());
      return;
    }
    composited = in.CompositeByReference(*this, prepared, local, prepared.verdict.describe(describe));
  }
  else
  {
    try
    {
      strategy->compositeAgreed(prepared, local, in.Result.view());
    }
    catch (const slic::FrameError& error)
    {
      if (!error.verdict().problems().isWithin(problemsTheReferenceAvoids()))
      {
        throw;
      }
      composited = in.CompositeByReference(*this, prepared, local, error.verdict().describe(describe));
    }
  }
  // Pixels the footprint check found outside the footprints were not composited: the reference
  // sends whole images, so with the check on no drawn pixel is ever lost.
  const uint64_t outside = composited->summary().pixelsOutsideFootprintTotal;
  if (outside > 0)
  {
    composited = in.CompositeByReference(*this, prepared, local,
      std::to_string(outside) + " drawn pixels lay outside their rank's footprint (the bounds do not hold what was "
                                "rendered; raise MarginPixels or fix the bounds)");
  }
  in.ReadStatistics(*this, *composited);
  this->PixelsOutsideFootprint = outside;
  // Alpha where the depth says nothing was drawn, as a volume leaves it, counted by the strategy's
  // audit on its way through the pixels rather than by a pass of its own; RGB's alpha is made here.
  const uint64_t alphaWithoutDepth = rgb ? 0 : composited->summary().alphaAtFarDepthTotal;
  if (alphaWithoutDepth > 0)
  {
    this->Fail(pBuf, "SLIC (" + this->Algorithm + "): " + std::to_string(alphaWithoutDepth) + " pixels: " +
        describe(VolumeWithoutDepth));
    return;
  }
  if (isHost)
  {
    this->WriteResult(pBuf, zBuf, rgb);
  }
}

// The chosen strategy could not composite a sound frame: the reference can, from the same
// agreement (the host's camera and every rank's bounds). Warned once per compositer.
slic::Strategy* vtkSLICStrategyCompositer::Internals::CompositeByReference(vtkSLICStrategyCompositer& self,
  const slic::PreparedFrame& prepared, const slic::ConstImageView& local, const std::string& reason)
{
  this->Reference->compositeAgreed(prepared, local, this->Result.view(), problemsTheReferenceAvoids());
  self.LastFrameStatus = FELL_BACK;
  self.LastFallbackReason = "SLIC (" + self.Algorithm + "): composited by the reference strategy instead: " + reason;
  ++self.FallbackCount;
  if (!self.WarnedOfFallback)
  {
    self.WarnedOfFallback = true;
    vtkWarningWithObjectMacro(&self, << self.LastFallbackReason);
  }
  return this->Reference.get();
}

void vtkSLICStrategyCompositer::Fail(vtkDataArray* pBuf, const std::string& error)
{
  this->LastError = error;
  this->LastFrameStatus = FAILED;
  vtkErrorMacro(<< this->LastError);
  // Without a controller no rank knows whether it is the host, so every rank marks its image.
  const bool isHost = this->Internal->Communicator ? this->Internal->Communicator->rank() == this->HostRank
    : this->Controller                             ? this->Controller->GetLocalProcessId() == this->HostRank
                                                   : true;
  if (isHost && pBuf && pBuf->GetNumberOfComponents() >= 3 &&
    (vtkUnsignedCharArray::SafeDownCast(pBuf) || vtkFloatArray::SafeDownCast(pBuf)))
  {
    writeErrorPattern(pBuf, this->ImageSize(pBuf->GetNumberOfTuples())[0]);
  }
}

std::array<int, 2> vtkSLICStrategyCompositer::ImageSize(vtkIdType pixels) const
{
  if (this->Renderer)
  {
    return imageSize(this->Renderer, pixels);
  }
  // Any shape will do when every rank covers the whole image: rows as near square as divide.
  int height = 1;
  for (vtkIdType rows = 1; rows * rows <= pixels; ++rows)
  {
    height = pixels % rows == 0 ? int(rows) : height;
  }
  return { int(pixels / std::max(height, 1)), height };
}

// This rank's description: its own camera and box; the agreement makes the host's camera the
// frame's and gathers every box.
const slic::FrameDescription& vtkSLICStrategyCompositer::Internals::DescribeFrame(
  const vtkSLICStrategyCompositer& self, const std::array<int, 2>& size)
{
  slic::FrameDescription& frame = this->Frame;
  frame.width = size[0];
  frame.height = size[1];
  frame.mode = self.OrderedCompositing ? slic::CompositeMode::Over : slic::CompositeMode::ZBuffer;
  frame.hostRank = self.HostRank;
  frame.marginPixels = self.MarginPixels;
  frame.boundsScope = slic::FrameDescription::BoundsScope::ThisRank;
  frame.viewProjection.setIdentity();
  if (self.Renderer)
  {
    vtkMatrix4x4* m = self.Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      self.Renderer->GetTiledAspectRatio(), -1, 1);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        frame.viewProjection(i, j) = m->GetElement(i, j);
      }
    }
  }
  const double* b = self.LocalBounds;
  slic::Box box;
  if (boundsSet(b))
  {
    box.min = Eigen::Vector3d(b[0], b[2], b[4]);
    box.max = Eigen::Vector3d(b[1], b[3], b[5]);
  }
  else if (!self.OrderedCompositing && frame.viewProjection.allFinite() && frame.viewProjection.determinant() != 0.0)
  {
    box = frustumBox(frame.viewProjection);
  }
  frame.bounds.assign(1, box);
  return frame;
}

// pBuf as the strategies see it; an empty image when pBuf is unusable (the agreement reports it).
slic::ConstImageView vtkSLICStrategyCompositer::Internals::LocalImage(bool ordered, vtkDataArray* pBuf,
  vtkFloatArray* zBuf, const std::array<int, 2>& size, bool rgb, slic::ProblemSet& problems)
{
  slic::ConstImageView local;
  local.format = vtkFloatArray::SafeDownCast(pBuf) ? slic::PixelFormat::RGBA32F : slic::PixelFormat::RGBA8;
  if (!pBuf)
  {
    return local;
  }
  local.width = size[0];
  local.height = size[1];
  local.color = rgb ? this->ExpandedRGB(pBuf) : static_cast<const uint8_t*>(pBuf->GetVoidPointer(0));
  if (rgb && !local.color)
  {
    problems.report(NoMemoryForRGBA);
  }
  const vtkIdType pixels = pBuf->GetNumberOfTuples();
  local.colorBytes = local.color ? size_t(pixels) * slic::colorBytesPerPixel(local.format) : 0;
  if (!ordered)
  {
    local.depth = zBuf->GetPointer(0);
    local.depthCount = size_t(zBuf->GetNumberOfTuples());
  }
  return local;
}

// An RGB pBuf as RGBA, or null when the copy cannot be allocated: reported, never thrown, since
// before the agreement a rank that failed alone would leave the others waiting in it.
const uint8_t* vtkSLICStrategyCompositer::Internals::ExpandedRGB(vtkDataArray* pBuf)
{
  const vtkIdType pixels = pBuf->GetNumberOfTuples();
  try
  {
    this->Expanded.resize(size_t(pixels) * 4);
  }
  catch (const std::bad_alloc&)
  {
    return nullptr;
  }
  const unsigned char* source = static_cast<unsigned char*>(pBuf->GetVoidPointer(0));
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    std::memcpy(&this->Expanded[4 * i], source + 3 * i, 3);
    this->Expanded[4 * i + 3] = 255;
  }
  return this->Expanded.data();
}

void vtkSLICStrategyCompositer::Internals::ReadStatistics(
  vtkSLICStrategyCompositer& self, const slic::Strategy& strategy)
{
  const slic::FrameSummary& summary = strategy.summary();
  self.CompositeTime = summary.maxSeconds.total;
  self.ScheduleTime = summary.maxSeconds.schedule;
  self.ExchangeTime = summary.maxSeconds.exchange;
  self.BlendTime = summary.maxSeconds.blend;
  self.CollectTime = summary.maxSeconds.collect;
  const auto phases = [](const slic::PhaseSeconds& seconds, double* times) {
    times[SCHEDULE_PHASE] = seconds.schedule;
    times[EXCHANGE_PHASE] = seconds.exchange;
    times[BLEND_PHASE] = seconds.blend;
    times[COLLECT_PHASE] = seconds.collect;
  };
  phases(strategy.statistics().seconds, self.PhaseTimes);
  const auto slowest = std::max_element(summary.perRank.begin(), summary.perRank.end(),
    [](const slic::RankFigures& a, const slic::RankFigures& b) { return a.seconds.total < b.seconds.total; });
  self.SlowestRank = slowest != summary.perRank.end() ? int(slowest - summary.perRank.begin()) : 0;
  phases(slowest != summary.perRank.end() ? slowest->seconds : slic::PhaseSeconds{}, self.SlowestRankPhaseTimes);
  self.BytesSent = strategy.statistics().traffic.bytesSent;
  self.MessagesSent = strategy.statistics().traffic.messagesSent;
  self.BytesSentTotal = summary.bytesSentTotal;
  self.MessagesTotal = summary.messagesTotal;
  self.BytesIntoHost = summary.bytesIntoHost;
  self.InvalidPixels = summary.invalidPixelsTotal;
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
  os << indent << "Compression: " << this->Compression << "\n";
  os << indent << "MarginPixels: " << this->MarginPixels << "\n";
  os << indent << "HostRank: " << this->HostRank << "\n";
  os << indent << "LocalBounds: " << this->LocalBounds[0] << " " << this->LocalBounds[1] << " "
     << this->LocalBounds[2] << " " << this->LocalBounds[3] << " " << this->LocalBounds[4] << " "
     << this->LocalBounds[5] << "\n";
  os << indent << "CompositeTime: " << this->CompositeTime << "\n";
  os << indent << "SlowestRank: " << this->SlowestRank << "\n";
  for (int phase = 0; phase < NUMBER_OF_PHASES; ++phase)
  {
    os << indent << "PhaseTime " << GetPhaseName(phase) << ": " << this->PhaseTimes[phase]
       << " (slowest rank " << this->SlowestRankPhaseTimes[phase] << ")\n";
  }
  os << indent << "BytesSentTotal: " << this->BytesSentTotal << "\n";
  os << indent << "BytesIntoHost: " << this->BytesIntoHost << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
