// slic-schedule-bench: the time one rank takes to compute its SLIC schedule (footprints, spans,
// assignment), for every rank of a simulated decomposition, without MPI traffic. Single process,
// so that the figure is the computation alone.
#include "BenchOptions.h"
#include "LowerBounds.h"
#include "SyntheticScene.h"
#include "schedule/AssignmentPolicy.h"
#include "schedule/FrameScheduler.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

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

// The fastest of a few repetitions: the schedule's own cost, not the machine's noise.
double secondsToSchedule(FrameScheduler& scheduler, const std::vector<Box>& bounds, const ViewGeometry& view, int rank,
  bool wholeFrame)
{
  const PaperAssignment policy;
  double best = 1e30;
  for (int repeat = 0; repeat < 5; ++repeat)
  {
    const auto start = std::chrono::steady_clock::now();
    scheduler.compute(bounds, view, rank, wholeFrame, policy);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}
} // namespace

int main(int argc, char** argv)
{
  BenchOptions options;
  std::string error;
  bool help = false;
  if (!parseOptions(argc, argv, options, error, help) || help)
  {
    std::fprintf(help ? stdout : stderr, "%s%s", help ? "" : ("slic-schedule-bench: error: " + error + "\n").c_str(), usage());
    return help ? 0 : 2;
  }
  const std::vector<Box> bounds = testing::cubeBlocks(options.blocks);
  Box cube;
  cube.min = Eigen::Vector3d::Zero();
  cube.max = Eigen::Vector3d::Ones();
  const auto directions = testing::sphereDirections(options.views);
  FrameScheduler scheduler;
  std::vector<double> hostTimes, worstRankTimes, meanRankTimes, spans, maxSpans;
  std::vector<std::vector<double>> perRank(options.blocks);
  for (int v = 0; v < options.views; ++v)
  {
    const ViewGeometry view{ options.width, options.height,
      testing::orbitCamera(cube, directions[v], options.width, options.height), std::max(options.margin, 0) };
    double worst = 0.0, sum = 0.0, mostSpans = 0.0;
    for (int rank = 1; rank < options.blocks; ++rank)
    {
      const double seconds = secondsToSchedule(scheduler, bounds, view, rank, false);
      perRank[rank].push_back(seconds);
      worst = std::max(worst, seconds);
      sum += seconds;
      mostSpans = std::max(mostSpans, double(scheduler.schedule().spans.size()));
    }
    hostTimes.push_back(secondsToSchedule(scheduler, bounds, view, 0, true));
    spans.push_back(double(scheduler.schedule().spans.size()));
    worstRankTimes.push_back(worst);
    meanRankTimes.push_back(options.blocks > 1 ? sum / (options.blocks - 1) : 0.0);
    maxSpans.push_back(mostSpans);
    std::printf("[view %d/%d] host %.3f ms, slowest other rank %.3f ms, mean other rank %.3f ms, spans %0.f\n", v + 1,
      options.views, 1e3 * hostTimes.back(), 1e3 * worst, 1e3 * meanRankTimes.back(), spans.back());
    std::fflush(stdout);
  }
  double worstMedian = 0.0;
  for (int rank = 1; rank < options.blocks; ++rank)
  {
    worstMedian = std::max(worstMedian, median(perRank[rank]));
  }
  std::printf("\n%d blocks, %dx%d, %d views (medians over views):\n", options.blocks, options.width, options.height,
    options.views);
  std::printf("  host (builds every span):          %.3f ms\n", 1e3 * median(hostTimes));
  std::printf("  slowest non-host rank, its median: %.3f ms\n", 1e3 * worstMedian);
  std::printf("  mean non-host rank:                %.3f ms\n", 1e3 * median(meanRankTimes));
  std::printf("  spans in total: %.0f, most on one non-host rank: %.0f\n", median(spans), median(maxSpans));
  return 0;
}
