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
    text += name == "slic" && options.assignment == AssignmentRule::Paper ? "+paper" : "";
    text += options.checkFootprints ? "+footprint-check" : "";
    text += name == "radix-k" && options.radixK != StrategyOptions().radixK ? "+k" + std::to_string(options.radixK) : "";
    text += options.compression != Compression::Off ? std::string("+") + nameOf(options.compression) : "";
    return text;
  }
};

// Every compositing strategy, dense and active-pixel encoded; radix-k also at k = 2 and k = 3;
// SLIC with each codec and direct send with LZ4 (the codecs sit below every strategy alike, so
// one baseline stands for the others). Tests count pixels outside the footprints always.
inline std::vector<StrategyConfig> allStrategyConfigs()
{
  std::vector<StrategyConfig> configs;
  for (const bool activePixels : { false, true })
  {
    for (const char* name : { "slic", "direct-send", "binary-swap", "radix-k" })
    {
      StrategyOptions options;
      options.activePixels = activePixels;
      options.checkFootprints = true;
      options.checkAgreement = true;
      configs.push_back({ name, options });
    }
    StrategyOptions paper;
    paper.activePixels = activePixels;
    paper.checkFootprints = true;
    paper.checkAgreement = true;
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
      StrategyOptions compressed;
      compressed.activePixels = activePixels;
      compressed.checkFootprints = true;
      compressed.checkAgreement = true;
      compressed.compression = compression;
      configs.push_back({ "slic", compressed });
    }
    StrategyOptions directLZ4;
    directLZ4.activePixels = activePixels;
    directLZ4.compression = Compression::LZ4;
    configs.push_back({ "direct-send", directLZ4 });
  }
  return configs;
}

} // namespace slic::testing
