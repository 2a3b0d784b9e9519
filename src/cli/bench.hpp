#pragma once
// heed bench's options and its two studies: the throughput, latency and memory figures
// (bench.cpp) and the scale study on generated assemblies (bench_scale.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "heed/defaults.hpp"

namespace heed::cli {

/// Episodes the trainer needs stable before it idles (TrainerSettings::stable_episodes).
constexpr std::uint32_t kStable = defaults::kStableEpisodes;
/// Episodes after which an advice step counts as not converging (TrainerSettings::budget_episodes).
constexpr std::uint64_t kBudget = defaults::kBudgetEpisodes;

struct BenchOptions {
  std::string assembly = defaults::kAssembly;
  bool json = false;
  double seconds = 1.0;
  std::uint32_t repetitions = 5;
  std::uint64_t seed = defaults::kSeed;
  std::vector<std::string> transcripts;
  double advice = 1.5;
  // --scale
  bool scale = false;
  std::string sizes = "10,20,40,80";
  std::string methods = defaults::kMethod;
  std::uint32_t runs = 5;
  double cap_seconds = 10.0;
  std::string csv, plot;
};

/// heed bench --scale: time and table memory against the number of parts (bench_scale.cpp).
int run_scale(const BenchOptions& o, Io& io);

}  // namespace heed::cli
