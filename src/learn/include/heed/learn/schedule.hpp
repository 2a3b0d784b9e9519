#pragma once
// Runs of a learner under a schedule of advice: each entry replaces the constraints in force
// at a given episode (the paper's user study, Section 5.2, Figure 8 and Table 1).
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/defaults.hpp"
#include "heed/diagnostic.hpp"
#include "heed/learn/hyperparameters.hpp"

namespace heed::learn {

struct ScheduledAdvice {
  std::uint32_t episode = 0;             ///< advice enters before this (0-based) training episode
  std::vector<Constraint> constraints;   ///< all constraints in force from then on
};

struct ScheduleConfig {
  Method method = Method::Improved;
  std::uint32_t runs = defaults::kRuns;
  std::uint32_t episodes = 0;  ///< total training episodes per run
  std::uint64_t seed = defaults::kSeed;
  std::uint32_t threads = 1;
  Hyperparameters hyper;
  std::function<void(std::size_t, std::size_t)> progress;  ///< (runs done, runs), on the calling thread
};

struct ScheduleResult {
  /// Per training episode e (0-based), over the runs.
  std::vector<double> violations_mean, violations_std;
  std::vector<double> valid_share;  ///< runs whose greedy plan after episode e is complete and violation-free
  std::vector<double> clean_share;  ///< runs whose training episode e had no violation (the paper's Fig. 8 c, d)
  std::vector<double> greedy_mean, greedy_std;  ///< violations of the greedy plan after episode e
  std::vector<double> interactions_mean;        ///< simulated-human interactions (feedback baselines)
  /// With costs (docs/experiments.md, "Costs"): the runs whose greedy plan is valid and within
  /// 1% of the exact optimum under the advice in force, and the mean optimality gap (a plan
  /// that is not valid counts as 100%).
  bool costed = false;
  std::vector<double> optimal_share, gap_mean;
  struct PerAdvice {
    std::uint32_t episode = 0;
    /// Episodes from the advice until the first episode from which >= 90% of runs have a
    /// valid greedy plan up to the next advice (0: already valid at once); nullopt: never.
    std::optional<std::uint32_t> converged_after;
    std::optional<std::uint32_t> episodes_until_next;  ///< nullopt for the last advice
    /// The next advice arrived at the same episode: this one was never in force alone, so it
    /// has no convergence of its own (the learner took both as one change).
    bool superseded = false;
    /// With costs: as converged_after, for plans within 1% of the optimum.
    std::optional<std::uint32_t> optimal_after;
    /// With costs: the optimum's expected seconds (nullopt when beyond the DP's budget).
    std::optional<double> optimum_seconds;
  };
  std::vector<PerAdvice> advice;
};

/// The share of the optimum a plan may be above it and still count as optimal.
inline constexpr double kOptimalWithin = 0.01;

/// Entries must be in non-decreasing episode order and within `episodes`. Runs use
/// run_seed(seed, run); the result does not depend on the thread count.
Expected<ScheduleResult> run_schedule(const Assembly& assembly, const std::vector<ScheduledAdvice>& schedule,
                                      const ScheduleConfig& config);

}  // namespace heed::learn
