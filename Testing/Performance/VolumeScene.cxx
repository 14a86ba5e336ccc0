#include "VolumeScene.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkExtractVOI.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkXMLImageDataReader.h>

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace slic::bench
{
namespace
{
using Extent = std::array<int, 6>;

void split(const Extent& extent, int blocks, std::vector<Extent>& out)
{
  if (blocks == 1)
  {
    out.push_back(extent);
    return;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    axis = extent[2 * a + 1] - extent[2 * a] > extent[2 * axis + 1] - extent[2 * axis] ? a : axis;
  }
  const int lower = blocks / 2;
  const int cut = extent[2 * axis] + (extent[2 * axis + 1] - extent[2 * axis]) * lower / blocks;
  Extent first = extent, second = extent;
  first[2 * axis + 1] = cut;
  second[2 * axis] = cut; // blocks share the plane of points at the cut
  split(first, lower, out);
  split(second, blocks - lower, out);
}

void addTransferFunction(const std::string& kind, const double range[2], vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  struct Point
  {
    double value, r, g, b, alpha;
  };
  // CT in Hounsfield units: soft tissue faint, bone bright. MRI over its range.
  const std::vector<Point> ct = { { -1024, 0, 0, 0, 0 }, { -300, 0.55, 0.25, 0.15, 0 }, { 100, 0.88, 0.6, 0.5, 0.08 },
    { 400, 1, 0.95, 0.85, 0.4 }, { 2986, 1, 1, 1, 0.9 } };
  const std::vector<Point> mri = { { 0, 0, 0, 0, 0 }, { 0.25, 0.6, 0.3, 0.2, 0.02 }, { 0.6, 0.9, 0.8, 0.7, 0.15 },
    { 1, 1, 1, 1, 0.5 } };
  for (const Point& p : kind == "ct" ? ct : mri)
  {
    const double value = kind == "ct" ? p.value : range[0] + p.value * (range[1] - range[0]);
    color->AddRGBPoint(value, p.r, p.g, p.b);
    opacity->AddPoint(value, p.alpha);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
}
} // namespace

struct VolumeScene::Pipeline
{
  vtkSmartPointer<vtkImageData> whole;
  vtkNew<vtkImageData> piece;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkSmartVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkUnsignedCharArray> bytes;
  vtkNew<vtkFloatArray> floats;
};

VolumeScene::VolumeScene(const std::string& path, const std::string& kind, int rank, int ranks, int width, int height)
  : pipeline_(std::make_unique<Pipeline>())
  , width_(width)
  , height_(height)
{
  Pipeline& p = *pipeline_;
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    throw std::runtime_error(path + " is missing or not a .vti file: ./slic build extracts it");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  p.whole = reader->GetOutput();
  Extent whole;
  p.whole->GetExtent(whole.data());
  std::vector<Extent> extents;
  split(whole, ranks, extents);
  for (const Extent& e : extents)
  {
    Box box;
    for (int a = 0; a < 3; ++a)
    {
      box.min[a] = p.whole->GetOrigin()[a] + e[2 * a] * p.whole->GetSpacing()[a];
      box.max[a] = p.whole->GetOrigin()[a] + e[2 * a + 1] * p.whole->GetSpacing()[a];
    }
    blocks_.push_back(box);
  }
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(p.whole);
  voi->SetVOI(extents[size_t(rank)].data());
  voi->Update();
  p.piece->ShallowCopy(voi->GetOutput());

  p.window->SetOffScreenRendering(1);
  p.window->SetAlphaBitPlanes(1);
  p.window->SetMultiSamples(0);
  p.window->SetSize(width, height);
  p.renderer->SetBackground(0, 0, 0);
  p.renderer->SetBackgroundAlpha(0.0);
  p.window->AddRenderer(p.renderer);
  p.mapper->SetInputData(p.piece);
  p.mapper->SetSampleDistance(0.5);
  p.mapper->SetAutoAdjustSampleDistances(0);
  addTransferFunction(kind, p.whole->GetScalarRange(), p.property);
  p.volume->SetMapper(p.mapper);
  p.volume->SetProperty(p.property);
  p.renderer->AddVolume(p.volume);
}

VolumeScene::~VolumeScene() = default;

Eigen::Matrix4d VolumeScene::render(const Eigen::Vector3d& direction, Image& local)
{
  Pipeline& p = *pipeline_;
  aim(direction);
  p.window->Render();

  ImageView view = local.view();
  if (view.format == PixelFormat::RGBA8)
  {
    p.window->GetRGBACharPixelData(0, 0, width_ - 1, height_ - 1, 0, p.bytes);
    std::memcpy(view.color, p.bytes->GetPointer(0), view.colorBytes);
  }
  else
  {
    p.window->GetRGBAPixelData(0, 0, width_ - 1, height_ - 1, 0, p.floats);
    std::memcpy(view.color, p.floats->GetPointer(0), view.colorBytes);
  }
  return viewProjection();
}

Eigen::Matrix4d VolumeScene::aim(const Eigen::Vector3d& direction)
{
  Pipeline& p = *pipeline_;
  double bounds[6];
  p.whole->GetBounds(bounds);
  const Eigen::Vector3d centre(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  const double radius =
    0.5 * Eigen::Vector3d(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]).norm();
  const Eigen::Vector3d eye = centre - direction.normalized() * (radius / std::sin(M_PI / 12) * 1.05);
  vtkCamera* camera = p.renderer->GetActiveCamera();
  camera->SetViewAngle(30);
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(eye.data());
  const bool vertical = std::abs(direction.normalized().z()) > 0.9;
  camera->SetViewUp(0, vertical ? 1 : 0, vertical ? 0 : 1);
  p.renderer->ResetCameraClippingRange(bounds); // the whole volume's, the same on every rank
  return viewProjection();
}

Eigen::Matrix4d VolumeScene::viewProjection() const
{
  Pipeline& p = *pipeline_;
  vtkMatrix4x4* m =
    p.renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(p.renderer->GetTiledAspectRatio(), -1, 1);
  Eigen::Matrix4d matrix;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      matrix(i, j) = m->GetElement(i, j);
    }
  }
  return matrix;
}

} // namespace slic::bench
