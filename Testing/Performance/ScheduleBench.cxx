// slic-schedule-bench: the time one rank takes to compute its SLIC schedule (footprints, spans,
// assignment by --policy's rule: host-aware, as in slic-bench, unless it says paper), for every
// rank of a simulated decomposition, without MPI traffic. Single process, so that the figure is
// the computation alone. The decomposition is the boxes' cube, or a volume scene's k-d blocks seen
// by slic-bench's own cameras; a schedule needs only that geometry, so the volume is never
// rendered and no X display is needed (the paper's Figures 11 and 12 at 120 views).
#include "BenchOptions.h"
#include "LowerBounds.h"
#include "SchedulePicture.h"
#include "SyntheticScene.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"
#ifdef SLIC_BENCH_VOLUMES
#include "PNGOutput.h"
#include "VolumeScene.h"
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>

using namespace slic;
using namespace slic::bench;

namespace
{
double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The rule --policy names, aware of rank 0 as the host (slic-bench's default: host-aware).
bool policyOf(const BenchOptions& options, AssignmentPolicy& policy, std::string& error)
{
  if (options.policies.size() != 1)
  {
    error = "--policy takes one rule here (paper or host-aware): each run times one";
    return false;
  }
  policy = options.policies[0] == "paper" ? AssignmentPolicy::paper() : AssignmentPolicy::hostAware(0);
  return true;
}

// The fastest of a few repetitions: the schedule's own cost, not the machine's noise.
double secondsToSchedule(FrameScheduler& scheduler, const std::vector<Box>& bounds, const ViewGeometry& view, int rank,
  bool wholeFrame, const AssignmentPolicy& policy)
{
  double best = 1e30;
  for (int repeat = 0; repeat < 5; ++repeat)
  {
    const auto start = std::chrono::steady_clock::now();
    scheduler.compute(bounds, view, rank, wholeFrame, policy);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

// The blocks of a decomposition and the world-to-clip matrix of each view direction.
struct SceneGeometry
{
  std::vector<Box> blocks;
  std::function<Eigen::Matrix4d(const Eigen::Vector3d&)> aim;
};

bool openGeometry(const BenchOptions& options, SceneGeometry& geometry, std::string& error)
{
  if (options.scene == "boxes")
  {
    geometry.blocks = testing::cubeBlocks(options.blocks);
    geometry.aim = [&options](const Eigen::Vector3d& direction)
    {
      Box cube;
      cube.min = Eigen::Vector3d::Zero();
      cube.max = Eigen::Vector3d::Ones();
      return testing::orbitCamera(cube, direction, options.width, options.height);
    };
    return true;
  }
#ifdef SLIC_BENCH_VOLUMES
  try
  {
    // Rank 0's view of the split: every rank's blocks and cameras are the same.
    auto scene = std::make_shared<VolumeScene>(
      volumePath(options), options.scene, 0, options.blocks, options.width, options.height);
    geometry.blocks = scene->blocks();
    geometry.aim = [scene](const Eigen::Vector3d& direction) { return scene->aim(direction); };
    return true;
  }
  catch (const std::exception& failure)
  {
    error = failure.what();
    return false;
  }
#else
  error = "this build has no VTK (SLIC_ENABLE_VTK is off), so no " + options.scene + " scene";
  return false;
#endif
}

// The scene's own footprint margin unless --margin says otherwise, as slic-bench chooses it.
int marginOf(const BenchOptions& options)
{
  return options.margin >= 0 ? options.margin : options.scene == "boxes" ? 0 : 1;
}

std::FILE* openCsv(const std::string& path, std::string& error)
{
  if (path.empty())
  {
    return nullptr;
  }
  std::FILE* csv = std::fopen(path.c_str(), "w");
  if (!csv)
  {
    error = "cannot write " + path;
    return nullptr;
  }
  std::fputs("scene,blocks,width,height,view,spans_total,spans_max_rank,host_schedule_s,"
             "slowest_rank_schedule_s,mean_rank_schedule_s\n",
    csv);
  return csv;
}
// The host's schedule (every span) with every footprint outlined.
bool writePicture(const FrameScheduler& scheduler, const BenchOptions& options)
{
#ifdef SLIC_BENCH_VOLUMES
  const Image picture =
    drawSchedulePicture(scheduler.schedule(), scheduler.footprints(), options.width, options.height);
  if (writePNG(picture.view(), options.picturePath))
  {
    std::printf("wrote %s\n", options.picturePath.c_str());
    return true;
  }
  std::fprintf(stderr, "slic-schedule-bench: error: cannot write %s\n", options.picturePath.c_str());
#else
  std::fprintf(stderr, "slic-schedule-bench: error: --picture writes PNG through VTK, which this build lacks\n");
#endif
  return false;
}
} // namespace

int main(int argc, char** argv)
{
  BenchOptions options;
  std::string error;
  bool help = false;
  if (!parseOptions(argc, argv, options, error, help) || help)
  {
    const std::string message = help ? "" : "slic-schedule-bench: error: " + error + "\n";
    std::fprintf(help ? stdout : stderr, "%s%s", message.c_str(), usage());
    return help ? 0 : 2;
  }
  AssignmentPolicy policy = AssignmentPolicy::paper();
  SceneGeometry geometry;
  std::FILE* csv = policyOf(options, policy, error) && openGeometry(options, geometry, error)
    ? openCsv(options.csvPath, error)
    : nullptr;
  if (!error.empty())
  {
    std::fprintf(stderr, "slic-schedule-bench: error: %s\n", error.c_str());
    return 2;
  }
  const std::vector<Box>& bounds = geometry.blocks;
  const auto directions = testing::sphereDirections(options.views);
  FrameScheduler scheduler(options.readableSweep ? ScheduleBuilder::Sweep::Readable : ScheduleBuilder::Sweep::Fast);
  std::vector<double> hostTimes, worstRankTimes, meanRankTimes, spans, maxSpans;
  std::vector<std::vector<double>> perRank(options.blocks);
  for (int v = 0; v < options.views; ++v)
  {
    const ViewGeometry view{ options.width, options.height, geometry.aim(directions[v]), marginOf(options) };
    double worst = 0.0, sum = 0.0, mostSpans = 0.0;
    for (int rank = 1; rank < options.blocks; ++rank)
    {
      const double seconds = secondsToSchedule(scheduler, bounds, view, rank, false, policy);
      perRank[rank].push_back(seconds);
      worst = std::max(worst, seconds);
      sum += seconds;
      mostSpans = std::max(mostSpans, double(scheduler.schedule().spans.size()));
    }
    hostTimes.push_back(secondsToSchedule(scheduler, bounds, view, 0, true, policy));
    if (v == 0 && !options.picturePath.empty() && !writePicture(scheduler, options))
    {
      return 2;
    }
    spans.push_back(double(scheduler.schedule().spans.size()));
    worstRankTimes.push_back(worst);
    meanRankTimes.push_back(options.blocks > 1 ? sum / (options.blocks - 1) : 0.0);
    maxSpans.push_back(mostSpans);
    std::printf("[view %d/%d] host %.3f ms, slowest other rank %.3f ms, mean other rank %.3f ms, spans %0.f\n", v + 1,
      options.views, 1e3 * hostTimes.back(), 1e3 * worst, 1e3 * meanRankTimes.back(), spans.back());
    std::fflush(stdout);
    if (csv)
    {
      std::fprintf(csv, "%s,%d,%d,%d,%d,%.0f,%.0f,%.9f,%.9f,%.9f\n", options.scene.c_str(), options.blocks,
        options.width, options.height, v, spans.back(), mostSpans, hostTimes.back(), worst, meanRankTimes.back());
    }
  }
  if (csv && std::fclose(csv) != 0)
  {
    std::fprintf(stderr, "slic-schedule-bench: error: cannot write %s\n", options.csvPath.c_str());
    return 2;
  }
  double worstMedian = 0.0;
  for (int rank = 1; rank < options.blocks; ++rank)
  {
    worstMedian = std::max(worstMedian, median(perRank[rank]));
  }
  std::printf("\n%d blocks (%s), %dx%d, %d views, %s rule (medians over views):\n", options.blocks,
    options.scene.c_str(), options.width, options.height, options.views, options.policies[0].c_str());
  std::printf("  host (builds every span):          %.3f ms\n", 1e3 * median(hostTimes));
  std::printf("  slowest non-host rank, its median: %.3f ms\n", 1e3 * worstMedian);
  std::printf("  mean non-host rank:                %.3f ms\n", 1e3 * median(meanRankTimes));
  std::printf("  spans in total: %.0f, most on one non-host rank: %.0f\n", median(spans), median(maxSpans));
  return 0;
}
