#pragma once
// Command-line options shared by the benchmarks.
#include "image/Image.h"
#include "image/MessageCompression.h"

#include <string>
#include <vector>

namespace slic::bench
{

struct BenchOptions
{
  std::vector<std::string> algorithms{ "slic", "reference" };
  std::vector<bool> activePixels{ false }; // --rle: on, off or both
  std::vector<std::string> policies{ "host-aware" }; // slic's assignment: host-aware, paper
  std::vector<bool> footprintChecks{ false };   // slic: --footprint-check on, off or both
  std::vector<bool> trimSpanEnds{ false };      // slic's dense spans: --trim on, off or both
  std::vector<bool> clipToDrawnRegion{ false }; // slic: --clip-drawn on, off or both
  std::vector<Compression> compressions{ Compression::Off }; // --compression off,lz4,zstd,auto
  // slic: keep the schedule from frame to frame of a view (--reuse-schedule). Off by default, so
  // that a view's repeated frames time what a moving camera costs.
  bool reuseSchedule = false;
  int radixK = 8;
  CompositeMode mode = CompositeMode::Over;
  int width = 512;
  int height = 512;
  int views = 1;
  int frames = 5;
  int blocks = 64; // slic-schedule-bench only: ranks are simulated
  int emptyRanks = 0;
  int margin = -1; // footprint margin in pixels; -1: the scene's own (0 for boxes, 1 for volumes)
  PixelFormat format = PixelFormat::RGBA8;
  std::string scene = "boxes"; // or ct, mri: real volumes rendered with VTK (Data/README.md)
  std::string dataDirectory;   // of ct.vti and mri.vti; default the build's Data
  std::string csvPath;
  std::string frameCsvPath; // one row per frame, each checked against the reference
  std::string rankCsvPath;  // one row per rank: its phase times (the paper's Figure 13)
  std::string pngDirectory;
  std::string picturePath; // slic-schedule-bench: the first view's schedule as a PNG (--picture)
  bool readableSweep = false; // slic-schedule-bench: time the readable row sweep (--sweep readable)
  std::string imageCache; // directory of pre-rendered views (ImageCache.h); empty: render each run
  bool prerender = false; // only fill imageCache, composite nothing
};

// Returns false with a message in error when the arguments are bad; help sets wantsHelp.
bool parseOptions(int argc, char** argv, BenchOptions& options, std::string& error, bool& wantsHelp);
const char* usage();

// The .vti of a volume scene: in --data DIR, else $SLIC_DATA, else the build's Data.
std::string volumePath(const BenchOptions& options);

} // namespace slic::bench
