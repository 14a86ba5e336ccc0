// slic-soak: a long run of frames of random views through each strategy, under mpiexec. Every
// 100th frame is checked against the serial reference; resident memory after frame 100 and after
// the last frame must agree within 1%, or the run fails.
#include "StrategyConfig.h"
#include "SyntheticScene.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <unistd.h>

using namespace slic;
using namespace slic::testing;

namespace
{
struct SoakOptions
{
  int frames = 10000;
  int size = 256;
  int pool = 64; // distinct pre-rendered views the frames draw from
};

double residentBytes()
{
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * double(sysconf(_SC_PAGESIZE));
}

struct View
{
  FrameDescription frame;
  Image local;
};

std::vector<View> renderPool(Communicator& comm, const SoakOptions& options)
{
  Box cube;
  cube.min = Eigen::Vector3d::Zero();
  cube.max = Eigen::Vector3d::Ones();
  const auto directions = sphereDirections(options.pool);
  std::vector<View> pool(size_t(options.pool));
  for (int v = 0; v < options.pool; ++v)
  {
    FrameDescription& frame = pool[size_t(v)].frame;
    frame.width = frame.height = options.size;
    frame.bounds = cubeBlocks(comm.size(), v % 5 == 4 ? 1 : 0);
    frame.hostRank = v % comm.size();
    frame.viewProjection = orbitCamera(cube, directions[size_t(v)], options.size, options.size);
    pool[size_t(v)].local.resize(PixelFormat::RGBA32F, options.size, options.size);
    renderBlock(frame.bounds[comm.rank()], comm.rank(), frame.viewProjection, frame.mode, pool[size_t(v)].local);
  }
  return pool;
}

struct SoakResult
{
  double residentAt100 = 0, residentAtEnd = 0; // the largest rank's
  double worstError = 0;
  int checks = 0;
};

SoakResult soak(Communicator& comm, const StrategyConfig& config, const std::vector<View>& pool,
  const SoakOptions& options)
{
  auto strategy = createStrategy(config.name, comm, config.options);
  auto reference = createStrategy("reference", comm);
  Image result(PixelFormat::RGBA32F, options.size, options.size), expected = result;
  std::mt19937 random(12345); // the same sequence on every rank
  SoakResult out;
  for (int frame = 1; frame <= options.frames; ++frame)
  {
    const View& view = pool[random() % pool.size()];
    strategy->composite(view.frame, view.local.view(), result.view());
    if (frame % 100 == 0)
    {
      reference->composite(view.frame, view.local.view(), expected.view());
      double error = comm.rank() == view.frame.hostRank ? maxAbsDifference(result.view(), expected.view()) : 0.0;
      comm.allReduceMax(&error, 1);
      out.worstError = std::max(out.worstError, error);
      ++out.checks;
    }
    if (frame == 100 || frame == options.frames)
    {
      double resident = residentBytes();
      comm.allReduceMax(&resident, 1);
      (frame == 100 ? out.residentAt100 : out.residentAtEnd) = resident;
    }
    if (comm.rank() == 0 && frame % 1000 == 0)
    {
      std::printf("[%s] frame %d/%d\n", config.label().c_str(), frame, options.frames);
      std::fflush(stdout);
    }
  }
  return out;
}

bool parse(int argc, char** argv, SoakOptions& options)
{
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string flag = argv[i];
    const int value = std::atoi(argv[i + 1]);
    int* target = flag == "--frames" ? &options.frames : flag == "--size" ? &options.size
      : flag == "--pool"                                                  ? &options.pool
                                                                          : nullptr;
    if (!target || value < 1)
    {
      return false;
    }
    *target = value;
  }
  return argc % 2 == 1 && options.frames >= 100;
}
} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int status = 0;
  {
    Communicator comm(MPI_COMM_WORLD);
    SoakOptions options;
    if (!parse(argc, argv, options))
    {
      if (comm.rank() == 0)
      {
        std::fprintf(stderr, "slic-soak: error: usage: slic-soak [--frames F >= 100] [--size S] [--pool P]\n");
      }
      MPI_Finalize();
      return 2;
    }
    const std::vector<View> pool = renderPool(comm, options);
    if (comm.rank() == 0)
    {
      std::printf("%d ranks, %dx%d rgba32f, %d frames per strategy from %d views\n", comm.size(), options.size,
        options.size, options.frames, options.pool);
      std::printf("%-24s %14s %14s %10s %8s %12s\n", "algorithm", "RSS @100 (MB)", "RSS @end (MB)", "growth", "checks",
        "max error");
    }
    for (const StrategyConfig& config : allStrategyConfigs())
    {
      const SoakResult r = soak(comm, config, pool, options);
      const double growth = r.residentAtEnd / r.residentAt100 - 1.0;
      const bool failed = std::abs(growth) >= 0.01 || r.worstError > 1e-5;
      status |= failed ? 1 : 0;
      if (comm.rank() == 0)
      {
        std::printf("%-24s %14.1f %14.1f %9.3f%% %8d %12.3g%s\n", config.label().c_str(), r.residentAt100 / 1e6,
          r.residentAtEnd / 1e6, 100.0 * growth, r.checks, r.worstError, failed ? "  error: FAILED" : "");
        std::fflush(stdout);
      }
    }
  }
  MPI_Finalize();
  return status;
}
