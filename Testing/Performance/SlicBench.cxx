// slic-bench: composites the same pre-rendered per-rank images with each algorithm, for a set of
// views, and reports time, traffic and the lower bounds. Run under mpiexec.
#include "BenchOptions.h"
#include "ImageCache.h"
#include "LowerBounds.h"
#include "StrategyConfig.h"
#include "schedule/AssignmentPolicy.h"
#include "strategy/Strategy.h"
#include "ViewSource.h"
#ifdef SLIC_BENCH_PNG
#include "PNGOutput.h"
#endif
#ifdef SLIC_BENCH_ICET
#include "IceTStrategy.h"
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>

using namespace slic;
using namespace slic::bench;

namespace
{
constexpr int Host = 0;

struct Measurement
{
  double seconds = 0.0;         // median over frames of the max over ranks
  double scheduleSeconds = 0.0; // the same for the schedule phase
  FrameSummary summary;
  std::vector<PhaseSeconds> rankSeconds; // each rank's phases, each the median over frames
  // Besides the summary's, for the cluster model (cluster_model.py): the most any rank received.
  uint64_t bytesReceivedMaxRank = 0;
  uint64_t messagesReceivedMaxRank = 0;
  double maxAbsError = 0.0;
  uint64_t resultChecksum = 0; // of the host's final image, colour and depth
  // The codec of the last frame, whose summary (bytes, codec time) the row reports: under auto it
  // is the one Auto chose, or probed, for that frame.
  Compression codec = Compression::Off;
};

// IceT's strategies, whose names are IceT's (icet-tree, icet-radixk, ...).
bool isIceT(const std::string& name)
{
  return name.rfind("icet-", 0) == 0;
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Each rank's phases, each phase's median over the frames on its own.
std::vector<PhaseSeconds> medianPerRank(const std::vector<std::vector<PhaseSeconds>>& frames)
{
  std::vector<PhaseSeconds> medians(frames.empty() ? 0 : frames.front().size());
  for (size_t rank = 0; rank < medians.size(); ++rank)
  {
    for (double PhaseSeconds::*phase : { &PhaseSeconds::validate, &PhaseSeconds::schedule, &PhaseSeconds::exchange,
           &PhaseSeconds::blend, &PhaseSeconds::collect, &PhaseSeconds::total })
    {
      std::vector<double> values;
      for (const std::vector<PhaseSeconds>& frame : frames)
      {
        values.push_back(frame[rank].*phase);
      }
      medians[rank].*phase = median(values);
    }
  }
  return medians;
}

// Seconds since the epoch on this machine's clock, which the fault runs' logs share (netemu --flap).
double wallClock()
{
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Frame 0 is the warm-up (buffers reach their size); it is not in the median. afterFrame sees
// every frame, the warm-up included, with its time and the earliest rank's start on the wall
// clock: ranks leave the barrier at different times, and the slowest may have started first.
Measurement measure(Strategy& strategy, const FrameDescription& frame, const Image& local, Image& result,
  int frames, const std::function<void(int, double, double)>& afterFrame)
{
  Communicator& comm = strategy.communicator();
  std::vector<double> times, scheduleTimes;
  std::vector<std::vector<PhaseSeconds>> rankTimes; // [frame][rank]
  for (int f = 0; f <= frames; ++f)
  {
    comm.barrier();
    const double wallStart = wallClock(), start = comm.now();
    const Statistics& statistics = strategy.composite(frame, local.view(), result.view());
    double elapsed[3] = { comm.now() - start, statistics.seconds.schedule, -wallStart };
    comm.allReduceMax(elapsed, 3);
    afterFrame(f, -elapsed[2], elapsed[0]);
    if (f > 0)
    {
      times.push_back(elapsed[0]);
      scheduleTimes.push_back(elapsed[1]);
      rankTimes.emplace_back();
      for (const RankFigures& rank : strategy.summary().perRank)
      {
        rankTimes.back().push_back(rank.seconds);
      }
    }
  }
  Measurement m;
  m.seconds = median(times);
  m.scheduleSeconds = median(scheduleTimes);
  m.summary = strategy.summary();
  m.codec = strategy.frameCompression();
  m.rankSeconds = medianPerRank(rankTimes);
  const TrafficCounters& traffic = strategy.statistics().traffic;
  uint64_t received[2] = { traffic.bytesReceived, traffic.messagesReceived };
  comm.allReduceMax(received, 2);
  m.bytesReceivedMaxRank = received[0];
  m.messagesReceivedMaxRank = received[1];
  return m;
}

const char* CsvHeader = "algorithm,rle,mode,policy,ranks,width,height,format,view,time_s,schedule_s,bytes_sent_total,"
                        "bytes_sent_max_rank,bytes_into_host,messages_total,messages_max_rank,spans_total,"
                        "lower_bound_bytes,host_lower_bound_bytes,max_abs_error,bytes_received_max_rank,"
                        "messages_received_max_rank,blended_pixels_max_rank,result_checksum,footprint_check,"
                        "compression,payload_bytes_sent_total,codec_s_max_rank,codec,trim,clip_drawn\n";
// --frame-csv: every frame checked, for the fault runs, where one frame can differ from the rest,
// and with its codec and bytes into the host, for auto's choice frame by frame.
const char* FrameCsvHeader =
  "algorithm,view,frame,wall_start_s,time_s,max_abs_error,result_checksum,codec,bytes_into_host\n";
// --rank-csv: where each rank's time goes (the paper's Figure 13).
const char* RankCsvHeader =
  "algorithm,ranks,width,height,view,rank,validate_s,schedule_s,exchange_s,blend_s,collect_s,total_s\n";

void writeRankRows(std::FILE* out, const std::string& name, const FrameDescription& frame, int view,
  const Measurement& m)
{
  for (size_t rank = 0; rank < m.rankSeconds.size(); ++rank)
  {
    const PhaseSeconds& t = m.rankSeconds[rank];
    std::fprintf(out, "%s,%zu,%d,%d,%d,%zu,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", name.c_str(), m.rankSeconds.size(),
      frame.width, frame.height, view, rank, t.validate, t.schedule, t.exchange, t.blend, t.collect, t.total);
  }
}

void writeRow(std::FILE* out, const testing::StrategyConfig& config, int ranks, const FrameDescription& frame,
  PixelFormat format, int view, const Measurement& m, const LowerBounds& bounds)
{
  const FrameSummary& s = m.summary;
  const char* policy = config.name != "slic" ? ""
    : config.options.assignment == AssignmentRule::HostAware ? "host-aware"
                                                              : "paper";
  // IceT reports only the bytes each rank sent: what it received, its messages and blends stay empty.
  const bool iceT = isIceT(config.name);
  const std::string intoHost = iceT ? "" : std::to_string(s.bytesIntoHost);
  const std::string messagesTotal = iceT ? "" : std::to_string(s.messagesTotal);
  const std::string messagesMaxRank = iceT ? "" : std::to_string(s.messagesMaxRank);
  const std::string bytesReceived = iceT ? "" : std::to_string(m.bytesReceivedMaxRank);
  const std::string messagesReceived = iceT ? "" : std::to_string(m.messagesReceivedMaxRank);
  const std::string blended = iceT ? "" : std::to_string(s.blendedPixelsMaxRank);
  std::fprintf(out,
    "%s,%d,%s,%s,%d,%d,%d,%s,%d,%.6e,%.6e,%llu,%llu,%s,%s,%s,%llu,%llu,%llu,%.6g,%s,%s,%s,%016llx,%d,%s,%llu,%.6e,%s,%d,%d\n",
    config.name.c_str(), config.options.activePixels ? 1 : 0, toString(frame.mode), policy, ranks, frame.width,
    frame.height, toString(format), view, m.seconds, m.scheduleSeconds, (unsigned long long)s.bytesSentTotal,
    (unsigned long long)s.bytesSentMaxRank, intoHost.c_str(), messagesTotal.c_str(), messagesMaxRank.c_str(),
    (unsigned long long)s.spansTotal, (unsigned long long)bounds.frameBytes, (unsigned long long)bounds.hostBytes,
    m.maxAbsError, bytesReceived.c_str(), messagesReceived.c_str(), blended.c_str(),
    (unsigned long long)m.resultChecksum, config.options.checkFootprints ? 1 : 0, nameOf(config.options.compression),
    (unsigned long long)s.payloadBytesSentTotal, s.codecSecondsMaxRank, nameOf(m.codec),
    spanEncoding(config.options, Compression::Off) == RangeEncoding::TrimmedEnds ? 1 : 0, // the option
    config.options.clipToDrawnRegion ? 1 : 0);
}

struct Totals
{
  double seconds = 0, bytesSent = 0, bytesIntoHost = 0, frameBound = 0, hostBound = 0, worstError = 0;
  int views = 0;
};

void printSummary(const BenchOptions& options, int ranks, const std::vector<testing::StrategyConfig>& configs,
  const std::map<std::string, Totals>& totals)
{
  std::printf("\n%d ranks, %dx%d %s %s, %d view(s), median of %d frame(s) per view; means over views:\n", ranks,
    options.width, options.height, toString(options.format), toString(options.mode), options.views, options.frames);
  std::printf("%-24s %12s %14s %14s %14s %14s %10s\n", "algorithm", "time (s)", "bytes sent", "into host",
    "sent / bound", "host / bound", "max error");
  for (const testing::StrategyConfig& config : configs)
  {
    const std::string name = config.label();
    const Totals& t = totals.at(name);
    const double n = std::max(t.views, 1);
    char intoHost[32] = "n/a", hostRatio[32] = "n/a"; // IceT does not say what entered the host
    if (!isIceT(config.name))
    {
      std::snprintf(intoHost, sizeof(intoHost), "%.0f", t.bytesIntoHost / n);
      std::snprintf(hostRatio, sizeof(hostRatio), "%.3f", t.hostBound > 0 ? t.bytesIntoHost / t.hostBound : 0.0);
    }
    std::printf("%-24s %12.5f %14.0f %14s %14.3f %14s %10.3g\n", name.c_str(), t.seconds / n, t.bytesSent / n,
      intoHost, t.frameBound > 0 ? t.bytesSent / t.frameBound : 0.0, hostRatio, t.worstError);
  }
}

std::unique_ptr<Strategy> makeStrategy(const testing::StrategyConfig& config, Communicator& comm)
{
#ifdef SLIC_BENCH_ICET
  if (auto iceT = createIceTStrategy(config.name, comm))
  {
    return iceT;
  }
#endif
  return createStrategy(config.name, comm, config.options);
}

template <typename A, typename B>
std::vector<std::pair<A, B>> pairsOf(const std::vector<A>& as, const std::vector<B>& bs)
{
  std::vector<std::pair<A, B>> pairs;
  for (const A& a : as)
  {
    for (const B& b : bs)
    {
      pairs.emplace_back(a, b);
    }
  }
  return pairs;
}

// Each algorithm with each encoding and compression asked for; slic also with each assignment
// policy, with its footprints clipped to the drawn regions or not and, dense, with its spans' ends
// trimmed or not. The reference has no options.
std::vector<testing::StrategyConfig> configsOf(const BenchOptions& options)
{
  std::vector<testing::StrategyConfig> configs;
  for (const std::string& name : options.algorithms)
  {
    if (name == "reference" || isIceT(name))
    {
      configs.push_back({ name, {} }); // no options: IceT always sends sparse images
      continue;
    }
    const bool slic = name == "slic";
    const std::vector<std::string> policies = slic ? options.policies : std::vector<std::string>{ "paper" };
    const std::vector<bool> checks = slic ? options.footprintChecks : std::vector<bool>{ false };
    const std::vector<bool> clips = slic ? options.clipToDrawnRegion : std::vector<bool>{ false };
    for (const bool activePixels : options.activePixels)
    {
      const std::vector<bool> trims = slic && !activePixels ? options.trimSpanEnds : std::vector<bool>{ false };
      for (const auto& [policy, trim] : pairsOf(policies, trims))
      {
        for (const auto& [check, clip] : pairsOf(checks, clips))
        {
          for (const Compression compression : options.compressions)
          {
            StrategyOptions strategyOptions;
            strategyOptions.trimSpanEnds = trim;
            strategyOptions.clipToDrawnRegion = clip;
            strategyOptions.compression = compression;
            strategyOptions.activePixels = activePixels;
            strategyOptions.radixK = options.radixK;
            strategyOptions.assignment = policy == "host-aware" ? AssignmentRule::HostAware : AssignmentRule::Paper;
            strategyOptions.checkFootprints = check; // with the agreement check, as the VTK layer ties them
            strategyOptions.checkAgreement = check;
            strategyOptions.reuseSchedule = options.reuseSchedule;
            configs.push_back({ name, strategyOptions });
          }
        }
      }
    }
  }
  return configs;
}

uint64_t imageChecksum(const ConstImageView& image)
{
  const uint64_t color = digestBytes(image.color, image.colorBytes);
  return image.depth ? digestBytes(image.depth, image.depthCount * sizeof(float), color) : color;
}

FrameDescription frameOf(const BenchOptions& options)
{
  FrameDescription frame;
  frame.width = options.width;
  frame.height = options.height;
  frame.hostRank = Host;
  // VTK's GPU ray caster draws up to a pixel past a block's projected bounds (Design.md).
  frame.marginPixels = options.margin >= 0 ? options.margin : options.scene == "boxes" ? 0 : 1;
  frame.mode = options.mode;
  return frame;
}

// Opens path for writing on the host with its header (nothing when path is empty). Every rank
// returns false when the host could not.
bool openOnHost(Communicator& comm, const std::string& path, const char* header, std::FILE*& file)
{
  file = nullptr;
  const bool wanted = comm.rank() == Host && !path.empty();
  if (wanted && (file = std::fopen(path.c_str(), "w")))
  {
    std::fputs(header, file);
  }
  else if (wanted)
  {
    std::fprintf(stderr, "slic-bench: error: cannot write %s\n", path.c_str());
  }
  uint64_t failed = wanted && !file;
  comm.allReduceMax(&failed, 1);
  return !failed;
}

// --prerender: fills the image cache and composites nothing. Rendering a volume takes seconds per
// view, so the host reports each view as it is done.
int prerender(Communicator& comm, const BenchOptions& options)
{
  FrameDescription frame = frameOf(options);
  Image local(options.format, options.width, options.height, options.mode == CompositeMode::ZBuffer);
  ViewSource source(comm, options, frame.marginPixels);
  const double start = comm.now();
  int rendered = 0;
  for (int view = 0; view < options.views; ++view)
  {
    ViewOrigin origin = ViewOrigin::Loaded;
    if (!source.obtain(view, frame, local, origin))
    {
      return 2;
    }
    rendered += origin == ViewOrigin::Loaded ? 0 : 1;
    const double elapsed = comm.now() - start;
    if (comm.rank() == Host)
    {
      std::printf("[prerender] view %d/%d on %d ranks: %s; %.1f s so far, about %.0f s to go\n", view + 1,
        options.views, comm.size(), origin == ViewOrigin::Loaded ? "already cached (checked)" : "rendered and cached",
        elapsed, elapsed / (view + 1) * (options.views - view - 1));
      std::fflush(stdout);
    }
  }
  if (comm.rank() == Host)
  {
    std::printf("[prerender] %s: %d of %d view(s) rendered, %d already there, %d ranks\n", options.imageCache.c_str(),
      rendered, options.views, options.views - rendered, comm.size());
  }
  return 0;
}

int run(Communicator& comm, const BenchOptions& options)
{
  if (options.prerender)
  {
    return prerender(comm, options);
  }
  const bool isHost = comm.rank() == Host;
  const std::vector<testing::StrategyConfig> configs = configsOf(options);
  std::vector<std::unique_ptr<Strategy>> strategies;
  for (const testing::StrategyConfig& config : configs)
  {
    try
    {
      strategies.push_back(makeStrategy(config, comm));
    }
    catch (const std::invalid_argument& error) // the same names and options on every rank
    {
      if (isHost)
      {
        std::fprintf(stderr, "slic-bench: error: %s\n", error.what());
      }
      return 2;
    }
  }
  std::FILE* csv = nullptr;
  std::FILE* frameCsv = nullptr;
  std::FILE* rankCsv = nullptr;
  if (!openOnHost(comm, options.csvPath, CsvHeader, csv) ||
    !openOnHost(comm, options.frameCsvPath, FrameCsvHeader, frameCsv) ||
    !openOnHost(comm, options.rankCsvPath, RankCsvHeader, rankCsv))
  {
    return 2;
  }

  auto reference = createStrategy("reference", comm);
  FrameDescription frame = frameOf(options);
  const bool depth = options.mode == CompositeMode::ZBuffer;
  const size_t pixelBytes = wireBytesPerPixel(options.format, options.mode);
  Image local(options.format, options.width, options.height, depth);
  Image expected, result;
  if (isHost)
  {
    expected.resize(options.format, options.width, options.height, depth);
    result.resize(options.format, options.width, options.height, depth);
  }
  ViewSource source(comm, options, frame.marginPixels);
  std::map<std::string, Totals> totals;
  FrameScheduler boundsScheduler;
  for (int view = 0; view < options.views; ++view)
  {
    ViewOrigin origin = ViewOrigin::Rendered;
    if (!source.obtain(view, frame, local, origin)) // outside every timed frame
    {
      return 2;
    }
    reference->composite(frame, local.view(), expected.view());
    LowerBounds bounds;
    if (isHost)
    {
      boundsScheduler.compute(frame.bounds, { frame.width, frame.height, frame.viewProjection, frame.marginPixels },
        Host, true, AssignmentPolicy::paper());
      bounds = lowerBounds(boundsScheduler.footprints(), frame.height, Host, pixelBytes);
    }
    for (size_t a = 0; a < strategies.size(); ++a)
    {
      const std::string name = configs[a].label();
      const auto checkFrame = [&](int f, double wallStart, double seconds)
      {
        if (frameCsv)
        {
          const Strategy& strategy = *strategies[a];
          const std::string intoHost = isIceT(configs[a].name) ? "" : std::to_string(strategy.summary().bytesIntoHost);
          std::fprintf(frameCsv, "%s,%d,%d,%.6f,%.6e,%.6g,%016llx,%s,%s\n", name.c_str(), view, f, wallStart, seconds,
            maxAbsDifference(result.view(), expected.view()), (unsigned long long)imageChecksum(result.view()),
            nameOf(strategy.frameCompression()), intoHost.c_str());
          std::fflush(frameCsv);
        }
      };
      Measurement m = measure(*strategies[a], frame, local, result, options.frames, checkFrame);
      if (!isHost)
      {
        continue;
      }
      m.maxAbsError = maxAbsDifference(result.view(), expected.view());
      m.resultChecksum = imageChecksum(result.view());
      if (csv)
      {
        writeRow(csv, configs[a], comm.size(), frame, options.format, view, m, bounds);
      }
      if (rankCsv)
      {
        writeRankRows(rankCsv, name, frame, view, m);
      }
      std::printf("[view %d/%d] %-24s %9.5f s  sent %11llu B  into host %11llu B  bound %11llu B  host bound %11llu B"
                  "  error %.3g\n",
        view + 1, options.views, name.c_str(), m.seconds, (unsigned long long)m.summary.bytesSentTotal,
        (unsigned long long)m.summary.bytesIntoHost, (unsigned long long)bounds.frameBytes,
        (unsigned long long)bounds.hostBytes, m.maxAbsError);
      std::fflush(stdout);
      Totals& t = totals[name];
      t.seconds += m.seconds;
      t.bytesSent += double(m.summary.bytesSentTotal);
      t.bytesIntoHost += double(m.summary.bytesIntoHost);
      t.frameBound += double(bounds.frameBytes);
      t.hostBound += double(bounds.hostBytes);
      t.worstError = std::max(t.worstError, m.maxAbsError);
      ++t.views;
#ifdef SLIC_BENCH_PNG
      if (!options.pngDirectory.empty() && view == 0)
      {
        const std::string path = options.pngDirectory + "/" + name + ".png";
        if (!writePNG(result.view(), path))
        {
          std::fprintf(stderr, "slic-bench: error: cannot write %s\n", path.c_str());
        }
      }
#endif
    }
  }
  for (std::FILE* file : { csv, frameCsv, rankCsv })
  {
    if (file)
    {
      std::fclose(file);
    }
  }
  if (isHost)
  {
    printSummary(options, comm.size(), configs, totals);
  }
  return 0;
}
} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int status = 0;
  {
    Communicator comm(MPI_COMM_WORLD);
    BenchOptions options;
    std::string error;
    bool help = false;
    if (!parseOptions(argc, argv, options, error, help) || help)
    {
      if (comm.rank() == 0)
      {
        std::fprintf(help ? stdout : stderr, "%s%s%s", help ? "" : "slic-bench: error: ", help ? "" : (error + "\n").c_str(), usage());
      }
      status = help ? 0 : 2;
    }
    else
    {
      try
      {
        status = run(comm, options);
      }
      catch (const FrameError& frameError)
      {
        if (comm.rank() == 0)
        {
          std::fprintf(stderr, "slic-bench: error: %s\n", frameError.what());
        }
        status = 1;
      }
    }
  }
  MPI_Finalize();
  return status;
}
