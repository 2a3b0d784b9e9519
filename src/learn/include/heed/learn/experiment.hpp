#pragma once
// The paper's Section 5.1 experiment: all knowledge before learning starts, fully constrained
// by the reference order, several seeded runs per method spread over threads.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/defaults.hpp"
#include "heed/diagnostic.hpp"
#include "heed/learn/hyperparameters.hpp"

namespace heed::learn {

struct ExperimentConfig {
  std::vector<Method> methods{Method::IrlPbrs, Method::IrlFb, Method::IrlFbws, Method::Improved};
  std::uint32_t runs = defaults::kRuns;
  std::uint32_t episodes = defaults::kExperimentEpisodes;
  std::uint64_t seed = defaults::kSeed;
  std::uint32_t threads = 1;
  Hyperparameters hyper;
  /// No advice at all (only the physics, which a cost-aware learner keeps): with costs, the
  /// setting in which the order still has time to win. Default: the reference's constraints.
  bool no_advice = false;
  /// Called on the calling thread, about ten times a second, with (runs done, runs total).
  std::function<void(std::size_t, std::size_t)> progress;
};

/// Per method, per episode e (1-based: after e training episodes), over the runs.
struct MethodSeries {
  Method method = Method::IrlPbrs;
  std::vector<double> violations_mean, violations_std;
  std::vector<double> greedy_mean, greedy_std;
  std::vector<double> valid_share;  ///< share of runs whose greedy plan is complete and violation-free
  std::vector<double> interactions_mean;
  /// First episode from which >= 90% of runs have a valid greedy plan (to the end).
  std::optional<std::uint32_t> convergence;
  double interactions_per_episode = 0.0;  ///< mean over runs and episodes
  double interactions_total = 0.0;        ///< mean over runs of the run's total
  /// With costs: share of runs whose greedy plan is valid and within 1% of the optimum, the
  /// mean optimality gap (invalid plans count as 100%), and the first episode from which
  /// >= 90% of runs are within 1% (to the end).
  std::vector<double> optimal_share, gap_mean;
  std::optional<std::uint32_t> optimal_convergence;
};

struct ExperimentResult {
  std::string assembly;
  std::uint32_t runs = 0, episodes = 0;
  std::uint64_t seed = 0;
  std::size_t constraints = 0;
  bool costed = false;
  std::optional<double> optimum_seconds;  ///< with costs: run 0's optimum under the advice
  std::vector<MethodSeries> series;
};

/// Fails when the assembly has no full reference sequence or a method cannot run on it.
Expected<ExperimentResult> run_experiment(const Assembly& assembly, const ExperimentConfig& config);

/// Header: method,episode,violations_mean,violations_std,greedy_violations_mean,
/// greedy_violations_std,valid_share,interactions_mean
std::string experiment_csv(const ExperimentResult& r);
/// Convergence episode, interactions per episode and in total, per method.
std::string experiment_summary(const ExperimentResult& r);
/// A self-contained gnuplot script (data inline) drawing Figures 4 and 5 into `output`,
/// SVG or PNG by its extension.
std::string experiment_gnuplot(const ExperimentResult& r, const std::string& output);

}  // namespace heed::learn
