#pragma once
// A strategy by name with its options, labelled the same way by the tests and the benchmarks.
#include "strategy/Strategy.h"

#include <string>
#include <vector>

namespace slic::testing
{

struct StrategyConfig
{
  std::string name;
  StrategyOptions options;
  std::string label() const
  {
    std::string text = name;
    text += options.activePixels ? "+rle" : "";
    text += spanEncoding(options, Compression::Off) == RangeEncoding::TrimmedEnds ? "+trim" : ""; // the option
    text += name == "slic" && options.assignment == AssignmentRule::Paper ? "+paper" : "";
    text += options.clipToDrawnRegion ? "+clip" : "";
    text += options.checkFootprints ? "+footprint-check" : "";
    text += name == "radix-k" && options.radixK != StrategyOptions().radixK ? "+k" + std::to_string(options.radixK) : "";
    text += options.compression != Compression::Off ? std::string("+") + nameOf(options.compression) : "";
    return text;
  }
};

// Options with the footprint count and the geometry agreement on, as most test configs run.
inline StrategyOptions checkedOptions(bool activePixels, Compression compression = Compression::Off)
{
  StrategyOptions options;
  options.activePixels = activePixels;
  options.checkFootprints = true;
  options.checkAgreement = true;
  options.compression = compression;
  return options;
}

// Every compositing strategy, dense and active-pixel encoded; radix-k also at k = 2 and k = 3;
// SLIC with each codec and direct send with LZ4 (the codecs sit below every strategy alike, so
// one baseline stands for the others), with its dense spans' ends trimmed, and with its footprints
// clipped to the drawn regions. Tests count pixels outside the footprints always.
inline std::vector<StrategyConfig> allStrategyConfigs()
{
  std::vector<StrategyConfig> configs;
  for (const bool activePixels : { false, true })
  {
    for (const char* name : { "slic", "direct-send", "binary-swap", "radix-k" })
    {
      configs.push_back({ name, checkedOptions(activePixels) });
    }
    StrategyOptions paper = checkedOptions(activePixels);
    paper.assignment = AssignmentRule::Paper;
    configs.push_back({ "slic", paper });
    for (const int k : { 2, 3 })
    {
      StrategyOptions radix;
      radix.activePixels = activePixels;
      radix.radixK = k;
      configs.push_back({ "radix-k", radix });
    }
    for (const Compression compression : { Compression::LZ4, Compression::Zstd, Compression::Auto })
    {
      configs.push_back({ "slic", checkedOptions(activePixels, compression) });
    }
    StrategyOptions directLZ4;
    directLZ4.activePixels = activePixels;
    directLZ4.compression = Compression::LZ4;
    configs.push_back({ "direct-send", directLZ4 });
  }
  // SLIC's dense spans with their ends trimmed, alone and as the VTK layer runs them (Auto).
  for (const Compression compression : { Compression::Off, Compression::Auto })
  {
    StrategyOptions trimmed = checkedOptions(false, compression);
    trimmed.trimSpanEnds = true;
    configs.push_back({ "slic", trimmed });
    trimmed.clipToDrawnRegion = true;
    configs.push_back({ "slic", trimmed });
  }
  // And with footprints clipped to what each rank drew, as the VTK layer runs them, encoded too.
  StrategyOptions clippedEncoded = checkedOptions(true);
  clippedEncoded.clipToDrawnRegion = true;
  configs.push_back({ "slic", clippedEncoded });
  return configs;
}

} // namespace slic::testing
