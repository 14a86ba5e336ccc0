// A downstream program on SLIC's VTK module: two ranks composite colour and depth with
// vtkSLICCompositer (z-buffer mode), and the host compares the result with the nearest-depth
// merge it computes from both ranks' images.
#include <vtkCommunicator.h>
#include <vtkFloatArray.h>
#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkSLICCompositer.h>
#include <vtkUnsignedCharArray.h>

#include <cstdio>

namespace
{

constexpr int Width = 40;
constexpr int Height = 30;

// Rank r covers a disc of its own colour at depths that cross the other rank's (never equal).
void synthetic(int rank, vtkUnsignedCharArray* color, vtkFloatArray* depth)
{
  color->SetNumberOfComponents(4);
  color->SetNumberOfTuples(Width * Height);
  depth->SetNumberOfTuples(Width * Height);
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const vtkIdType i = vtkIdType(y) * Width + x;
      const int dx = x - 14 - 12 * rank, dy = y - 15;
      const bool inside = dx * dx + dy * dy < 100;
      const unsigned char rgba[4] = { static_cast<unsigned char>(inside ? 60 + 120 * rank : 0),
        static_cast<unsigned char>(inside ? 200 - 100 * rank : 0), static_cast<unsigned char>(inside ? 90 : 0),
        static_cast<unsigned char>(inside ? 255 : 0) };
      for (int c = 0; c < 4; ++c)
      {
        color->SetTypedComponent(i, c, rgba[c]);
      }
      depth->SetValue(i, inside ? float(rank ? 0.305 + 0.01 * (Width - x) : 0.3 + 0.01 * x) : 1.0f);
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  const int rank = controller->GetLocalProcessId();
  int failed = 0;
  if (controller->GetNumberOfProcesses() != 2)
  {
    std::fprintf(stderr, "slic-downstream-vtk: error: run on 2 ranks\n");
    failed = 1;
  }
  else
  {
    vtkNew<vtkUnsignedCharArray> color;
    vtkNew<vtkFloatArray> depth;
    synthetic(rank, color, depth);
    vtkNew<vtkUnsignedCharArray> expectedColor[2];
    vtkNew<vtkFloatArray> expectedDepth[2];
    for (int r = 0; r < 2; ++r)
    {
      synthetic(r, expectedColor[r], expectedDepth[r]);
    }

    vtkNew<vtkSLICCompositer> compositer;
    compositer->SetController(controller);
    vtkNew<vtkUnsignedCharArray> colorScratch;
    vtkNew<vtkFloatArray> depthScratch;
    compositer->CompositeBuffer(color, depth, colorScratch, depthScratch);
    if (compositer->GetLastFrameStatus() != vtkSLICStrategyCompositer::COMPOSITED)
    {
      std::fprintf(stderr, "slic-downstream-vtk: error: rank %d: status %d, %s\n", rank,
        compositer->GetLastFrameStatus(), compositer->GetLastError());
      failed = 1;
    }
    if (rank == 0 && !failed)
    {
      vtkIdType wrong = 0;
      for (vtkIdType i = 0; i < Width * Height; ++i)
      {
        const int nearest = expectedDepth[1]->GetValue(i) < expectedDepth[0]->GetValue(i) ? 1 : 0;
        wrong += depth->GetValue(i) != expectedDepth[nearest]->GetValue(i);
        for (int c = 0; c < 4; ++c)
        {
          wrong += color->GetTypedComponent(i, c) != expectedColor[nearest]->GetTypedComponent(i, c);
        }
      }
      std::printf("slic-downstream-vtk: %s (%s), %d values differ from the nearest-depth merge\n",
        compositer->GetClassName(), compositer->GetAlgorithm(), int(wrong));
      failed = wrong != 0;
    }
    int anyFailed = 0;
    controller->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
    failed = anyFailed;
    if (rank == 0)
    {
      std::printf(failed ? "slic-downstream-vtk: FAILED\n" : "slic-downstream-vtk: the composite matches\n");
    }
  }
  controller->Finalize();
  return failed;
}
