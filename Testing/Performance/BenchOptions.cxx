#include "BenchOptions.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace slic::bench
{
namespace
{
std::vector<std::string> splitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');)
  {
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

bool parseInt(const std::string& text, int lowest, int& value)
{
  try
  {
    size_t used = 0;
    value = std::stoi(text, &used);
    return used == text.size() && value >= lowest;
  }
  catch (...)
  {
    return false;
  }
}

bool parseSize(const std::string& text, int& width, int& height)
{
  const size_t x = text.find('x');
  return x != std::string::npos && parseInt(text.substr(0, x), 1, width) && parseInt(text.substr(x + 1), 1, height);
}
} // namespace

const char* usage()
{
  return "usage: slic-bench [--algorithm slic,direct-send,binary-swap,radix-k,reference,icet-bswap,icet-radixk,\n"
         "                               icet-radixkr,icet-tree,icet-automatic] [--size WxH]\n"
         "                  [--views N] [--frames F] [--format rgba8|rgba32f] [--mode over|zbuffer]\n"
         "                  [--rle [on|off|both]] [--radix-k K] [--policy paper,host-aware]\n"
         "                  [--footprint-check [on|off|both]] [--trim [on|off|both]] [--reuse-schedule]\n"
         "                  [--clip-drawn [on|off|both]]\n"
         "                  [--compression off,lz4,zstd,auto]\n"
         "                  [--scene boxes|ct|mri] [--data DIR] [--empty-ranks E] [--margin M]\n"
         "                  [--csv PATH] [--frame-csv PATH] [--rank-csv PATH] [--png-dir DIR]\n"
         "                  [--image-cache DIR [--prerender]]\n"
         "       slic-schedule-bench [--blocks B] [--size WxH] [--views N] [--margin M] [--scene boxes|ct|mri]\n"
         "                           [--data DIR] [--csv PATH] [--picture PNG] [--sweep fast|readable]\n"
         "                           [--policy paper|host-aware]\n";
}

std::string volumePath(const BenchOptions& options)
{
  const char* environment = std::getenv("SLIC_DATA");
#ifdef SLIC_DEFAULT_DATA_DIRECTORY
  const std::string fallback = SLIC_DEFAULT_DATA_DIRECTORY;
#else
  const std::string fallback = "Data";
#endif
  const std::string directory = !options.dataDirectory.empty() ? options.dataDirectory
    : environment                                             ? environment
                                                              : fallback;
  return directory + "/" + options.scene + ".vti";
}

bool parseOptions(int argc, char** argv, BenchOptions& options, std::string& error, bool& wantsHelp)
{
  wantsHelp = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h")
    {
      wantsHelp = true;
      return true;
    }
    if (flag == "--rle" || flag == "--footprint-check" || flag == "--trim" || flag == "--clip-drawn")
    {
      // A bare switch turns it on; a value after it says on, off or both.
      const std::string value = i + 1 < argc ? argv[i + 1] : "";
      const bool hasValue = value == "on" || value == "off" || value == "both";
      std::vector<bool>& switches = flag == "--rle" ? options.activePixels
        : flag == "--trim"                          ? options.trimSpanEnds
        : flag == "--clip-drawn"                    ? options.clipToDrawnRegion
                                                    : options.footprintChecks;
      switches = value == "off" ? std::vector<bool>{ false }
        : value == "both"       ? std::vector<bool>{ false, true }
                                : std::vector<bool>{ true };
      i += hasValue ? 1 : 0;
      continue;
    }
    if (flag == "--reuse-schedule")
    {
      options.reuseSchedule = true;
      continue;
    }
    if (flag == "--prerender")
    {
      options.prerender = true;
      continue;
    }
    if (i + 1 >= argc)
    {
      error = "missing value after " + flag;
      return false;
    }
    const std::string value = argv[++i];
    bool ok = true;
    if (flag == "--algorithm")
    {
      options.algorithms = splitList(value);
      ok = !options.algorithms.empty();
    }
    else if (flag == "--size")
    {
      ok = parseSize(value, options.width, options.height);
    }
    else if (flag == "--views")
    {
      ok = parseInt(value, 1, options.views);
    }
    else if (flag == "--frames")
    {
      ok = parseInt(value, 1, options.frames);
    }
    else if (flag == "--blocks")
    {
      ok = parseInt(value, 1, options.blocks);
    }
    else if (flag == "--empty-ranks")
    {
      ok = parseInt(value, 0, options.emptyRanks);
    }
    else if (flag == "--margin")
    {
      ok = parseInt(value, 0, options.margin);
    }
    else if (flag == "--radix-k")
    {
      ok = parseInt(value, 2, options.radixK);
    }
    else if (flag == "--mode")
    {
      ok = parseCompositeMode(value, options.mode);
    }
    else if (flag == "--policy")
    {
      options.policies = splitList(value);
      ok = !options.policies.empty() && std::all_of(options.policies.begin(), options.policies.end(),
        [](const std::string& policy) { return policy == "paper" || policy == "host-aware"; });
    }
    else if (flag == "--compression")
    {
      options.compressions.clear();
      for (const std::string& name : splitList(value))
      {
        try
        {
          options.compressions.push_back(compressionNamed(name.c_str()));
        }
        catch (const std::invalid_argument&)
        {
          ok = false;
        }
      }
      ok = ok && !options.compressions.empty();
    }
    else if (flag == "--format")
    {
      ok = parsePixelFormat(value, options.format);
    }
    else if (flag == "--scene")
    {
      options.scene = value;
      ok = value == "boxes" || value == "ct" || value == "mri";
    }
    else if (flag == "--data")
    {
      options.dataDirectory = value;
    }
    else if (flag == "--csv")
    {
      options.csvPath = value;
    }
    else if (flag == "--picture")
    {
      options.picturePath = value;
    }
    else if (flag == "--sweep")
    {
      ok = value == "fast" || value == "readable";
      options.readableSweep = value == "readable";
    }
    else if (flag == "--frame-csv")
    {
      options.frameCsvPath = value;
    }
    else if (flag == "--rank-csv")
    {
      options.rankCsvPath = value;
    }
    else if (flag == "--png-dir")
    {
      options.pngDirectory = value;
    }
    else if (flag == "--image-cache")
    {
      options.imageCache = value;
      ok = !value.empty();
    }
    else
    {
      error = "unknown option " + flag;
      return false;
    }
    if (!ok)
    {
      error = "bad value '" + value + "' for " + flag;
      return false;
    }
  }
  if (options.prerender && options.imageCache.empty())
  {
    error = "--prerender fills the image cache: it needs --image-cache DIR";
    return false;
  }
  return true;
}

} // namespace slic::bench
