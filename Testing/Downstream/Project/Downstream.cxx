// A downstream program on SLIC's core: two ranks, each with one block of a scene, composite their
// premultiplied RGBA32F images with every strategy, and the host compares the result with the
// front-to-back blend it computes serially from both ranks' images.
#include <slic/geometry/Camera.h>
#include <slic/strategy/Strategy.h>
#include <slic/transport/Communicator.h>

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace
{

constexpr int Width = 64;
constexpr int Height = 48;

// Two blocks side by side in x that overlap on screen, rank 0's nearer the eye (larger z).
std::vector<slic::Box> blocks()
{
  slic::Box near, far;
  near.min = { -0.75, -0.5, 0.0 };
  near.max = { 0.25, 0.5, 0.5 };
  far.min = { -0.25, -0.5, -0.5 };
  far.max = { 0.75, 0.5, 0.0 };
  return { near, far };
}

// An orthographic view down -z in which world x and y in [-1, 1] fill the image.
Eigen::Matrix4d camera()
{
  return slic::orthographic(1.0, 1.0, 1.0, 5.0) *
    slic::lookAt(Eigen::Vector3d(0.0, 0.0, 3.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
}

int toPixel(double ndc, int size)
{
  return int((ndc + 1.0) / 2.0 * size);
}

// What a rank renders: its block's rectangle, two pixels inside the footprint, in translucent
// premultiplied colour whose alpha varies across it; transparent black elsewhere.
void render(const slic::Box& block, int rank, slic::Image& image)
{
  image.resize(slic::PixelFormat::RGBA32F, Width, Height);
  image.clear();
  const slic::ImageView view = image.view();
  const float base[2][3] = { { 1.0f, 0.5f, 0.2f }, { 0.1f, 0.6f, 1.0f } };
  for (int y = toPixel(block.min.y(), Height) + 2; y < toPixel(block.max.y(), Height) - 2; ++y)
  {
    for (int x = toPixel(block.min.x(), Width) + 2; x < toPixel(block.max.x(), Width) - 2; ++x)
    {
      float* pixel = reinterpret_cast<float*>(view.colorAt(x, y));
      const float alpha = 0.3f + 0.1f * float((x + 2 * y + rank) % 5);
      for (int c = 0; c < 3; ++c)
      {
        pixel[c] = alpha * base[rank][c];
      }
      pixel[3] = alpha;
    }
  }
}

// The serial reference: front over back, premultiplied, pixel by pixel.
void blendSerially(const slic::ConstImageView& front, const slic::ConstImageView& back, slic::Image& out)
{
  out.resize(slic::PixelFormat::RGBA32F, Width, Height);
  const slic::ImageView view = out.view();
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const float* f = reinterpret_cast<const float*>(front.colorAt(x, y));
      const float* b = reinterpret_cast<const float*>(back.colorAt(x, y));
      float* o = reinterpret_cast<float*>(view.colorAt(x, y));
      for (int c = 0; c < 4; ++c)
      {
        o[c] = f[c] + (1.0f - f[3]) * b[c];
      }
    }
  }
}

// Pixels where both ranks drew: the compositing had something to blend.
int overlapPixels(const slic::ConstImageView& a, const slic::ConstImageView& b)
{
  int count = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      count += reinterpret_cast<const float*>(a.colorAt(x, y))[3] > 0.0f &&
        reinterpret_cast<const float*>(b.colorAt(x, y))[3] > 0.0f;
    }
  }
  return count;
}

} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int ranks = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks != 2)
  {
    std::fprintf(stderr, "slic-downstream: error: run on 2 ranks, not %d\n", ranks);
    MPI_Finalize();
    return 1;
  }
  uint64_t failed = 0;
  {
    slic::Communicator comm(MPI_COMM_WORLD);
    slic::FrameDescription frame;
    frame.width = Width;
    frame.height = Height;
    frame.viewProjection = camera();
    frame.bounds = blocks();
    frame.mode = slic::CompositeMode::Over;
    frame.hostRank = 0;

    slic::Image local;
    render(frame.bounds[comm.rank()], comm.rank(), local);
    slic::Image result;
    slic::Image expected;
    if (comm.rank() == frame.hostRank)
    {
      result.resize(slic::PixelFormat::RGBA32F, Width, Height);
      slic::Image front, back;
      render(frame.bounds[0], 0, front);
      render(frame.bounds[1], 1, back);
      blendSerially(front.view(), back.view(), expected);
      const int overlap = overlapPixels(front.view(), back.view());
      if (overlap == 0)
      {
        std::fprintf(stderr, "slic-downstream: error: the blocks' images do not overlap\n");
        failed = 1;
      }
      std::printf("slic-downstream: %dx%d, 2 ranks, %d pixels drawn by both\n", Width, Height, overlap);
    }

    for (const char* name : { "slic", "direct-send", "binary-swap", "radix-k", "reference" })
    {
      slic::StrategyOptions options;
      options.checkFootprints = std::strcmp(name, "slic") == 0;
      const auto strategy = slic::createStrategy(name, comm, options);
      try
      {
        strategy->composite(frame, local.view(), result.view());
      }
      catch (const std::exception& error)
      {
        std::fprintf(stderr, "slic-downstream: error: rank %d, %s: %s\n", comm.rank(), name, error.what());
        failed = 1;
        continue;
      }
      if (strategy->summary().pixelsOutsideFootprintTotal != 0)
      {
        std::fprintf(stderr, "slic-downstream: error: %s: drawn pixels outside the footprints\n", name);
        failed = 1;
      }
      if (comm.rank() == frame.hostRank)
      {
        const double difference = slic::maxAbsDifference(result.view(), expected.view());
        const bool matches = difference <= 1e-6;
        std::printf("slic-downstream: %-12s %s the serial blend (max difference %g, %llu bytes sent)\n", name,
          matches ? "matches" : "DIFFERS FROM", difference,
          static_cast<unsigned long long>(strategy->summary().bytesSentTotal));
        failed |= matches ? 0 : 1;
      }
    }
    comm.allReduceMax(&failed, 1);
    if (comm.rank() == 0)
    {
      std::printf(failed ? "slic-downstream: FAILED\n" : "slic-downstream: every strategy matches the serial blend\n");
    }
  }
  MPI_Finalize();
  return failed ? 1 : 0;
}
