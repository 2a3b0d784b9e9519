#pragma once
// heed bench's options and its two studies: the throughput, latency and memory figures
// (bench.cpp) and the scale study on generated assemblies (bench_scale.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "heed/defaults.hpp"

namespace heed::cli {

/// Episodes the trainer needs stable before it idles (TrainerSettings::stable_episodes).
constexpr std::uint32_t kStable = defaults::kStableEpisodes;
/// Episodes after which an advice step counts as not converging (TrainerSettings::budget_episodes).
constexpr std::uint64_t kBudget = defaults::kBudgetEpisodes;

// The paper's participant 2 and 5 dialogues on Cranfield (Table 2), as in
// assemblies/transcripts/cranfield-participant{2,5}.txt: the default advice-latency input.
inline constexpr const char* kParticipant2 =
    "0: Start with one yellow block\n"
    "155: Place all red, blue and white objects before the green, purple and yellow block\n"
    "203: End with a yellow block\n";
inline constexpr const char* kParticipant5 =
    "0: Start with yellow\n"
    "56: Yellow after red\n"
    "113: Blue before yellow\n"
    "147: White before yellow\n"
    "179: Green before yellow\n"
    "200: Purple before yellow\n"
    "283: Green after blue\n"
    "322: Purple after white\n";

struct BenchOptions {
  std::string assembly = defaults::kAssembly;
  bool json = false;
  double seconds = 1.0;
  std::uint32_t repetitions = 5;
  std::uint64_t seed = defaults::kSeed;
  std::vector<std::string> transcripts;
  double advice = 1.5;
  // --ask
  bool ask = false;
  std::uint32_t targets = 200;          ///< total orders per assembly
  std::uint32_t partial_targets = 50;   ///< random partial orders per generated assembly
  std::string ask_sizes = "20,40";      ///< generated assemblies, beside Cranfield
  // --scale
  bool scale = false;
  std::string sizes = "10,20,40,80";
  std::string methods = defaults::kMethod;
  std::uint32_t runs = 5;
  double cap_seconds = 10.0;
  std::string csv, plot;
};

/// "10,20,40": part counts between 2 and kMaxParts, or nothing.
std::optional<std::vector<std::size_t>> parse_sizes(const std::string& text);

/// heed bench --scale: time and table memory against the number of parts (bench_scale.cpp).
int run_scale(const BenchOptions& o, Io& io);
/// heed bench --ask: questions a simulated worker is asked until the advice is the target (bench_ask.cpp).
int run_ask_bench(const BenchOptions& o, Io& io);

}  // namespace heed::cli
