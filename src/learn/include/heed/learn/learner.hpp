#pragma once
// The learner: MAXQ-0 on Root -> ChooseObject(t) -> Manipulate(t) -> primitives with dynamic
// potential-based reward shaping at both levels (PBRS-MAXQ-0), the paper's feedback
// baselines, and the improved method. One object is one single-threaded learning run; the
// REPL wraps it in a thread. Equations as implemented: docs/learning.md.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/costs.hpp"
#include "heed/diagnostic.hpp"
#include "heed/learn/hyperparameters.hpp"

namespace heed::learn {

/// One training episode.
struct EpisodeStats {
  std::uint32_t steps = 0;         ///< primitive actions taken
  std::uint32_t violations = 0;    ///< steps whose next state violates >= 1 constraint
  std::uint32_t interactions = 0;  ///< simulated-human interactions (feedback baselines only)
  double ret = 0.0;                ///< environment return: -1 per action, +1 per finished part
  bool complete = false;           ///< every part finished before the step cap
};

/// The Greedy Action Selector's plan: an epsilon = 0 rollout from the current values.
struct Plan {
  std::vector<PartIndex> parts;                       ///< the part order
  std::vector<std::pair<PartIndex, Action>> actions;  ///< the primitive actions, in order
  std::uint32_t steps = 0;                            ///< primitive steps, counting a stuck loop up to the cap
  std::uint32_t violations = 0;                       ///< steps whose next state violates >= 1 constraint
  std::vector<Constraint> violated;                   ///< the constraints the plan violates
  bool complete = false;                              ///< every part finished
  bool shortest = false;                              ///< complete with no wasted action
  /// With costs: the expected seconds of the plan in the simulated cell (0 without costs).
  double seconds = 0.0;
  /// With costs: every violation is of a soft wish, which the plan trades for time (the
  /// optimum may do so: a wish weighs less than the seconds it costs).
  bool tradeoff_only = false;
  /// The assembly's physical precedences (its [[physics]] pairs) the order breaks: empty
  /// when the learner knows the physics and has converged; with `--physics told`, what the
  /// worker has not told yet.
  std::vector<Constraint> physics_violated;
  /// Meets the hard advice the learner is shaped by (soft wishes too, unless traded for time).
  bool valid() const { return complete && (violations == 0 || tradeoff_only); }
  /// valid(), and the cell can build it.
  bool buildable() const { return valid() && physics_violated.empty(); }
};

/// Allocation-free summary of the greedy plan (for per-episode metrics and idling).
struct PlanSummary {
  std::uint32_t steps = 0;
  std::uint32_t violations = 0;
  bool complete = false;
  bool shortest = false;
  std::uint64_t signature = 0;  ///< hash of the primitive action sequence
  double seconds = 0.0;         ///< with costs: expected seconds of the plan (see Plan)
  double penalty = 0.0;         ///< with costs: w x the weight of what the plan violates
  bool tradeoff_only = false;   ///< see Plan
  bool valid() const { return complete && (violations == 0 || tradeoff_only); }
};

/// Every fitness table and visit count as plain data (what a session database checkpoints).
struct LearnerState {
  Method method = Method::Improved;
  Hyperparameters hyper;
  std::uint64_t episodes = 0;
  std::array<std::uint64_t, 4> rng{};
  std::uint32_t parts = 0;
  /// Top level, per slot: keys (3 words: finished bits 0-63, 64-127, record), then
  /// `parts` values and `parts` visit counts per slot.
  std::vector<std::uint64_t> top_keys;
  std::vector<double> top_values;
  std::vector<std::uint32_t> top_counts;
  /// Low level: contexts x classes x 6 low states x 5 actions; part_class maps part -> class.
  std::uint32_t low_contexts = 0, low_classes = 0;
  std::vector<std::uint16_t> part_class;
  std::vector<double> low_values;
  std::vector<std::uint32_t> low_counts;
};

class Learner {
 public:
  /// Validates everything; the error explains a bad hyperparameter, a method the assembly
  /// cannot support (the feedback baselines need a reference sequence), or a bad assembly.
  static Expected<Learner> create(const Assembly& assembly, const Hyperparameters& hyper, Method method,
                                  std::uint64_t seed);
  /// As create(), throwing std::invalid_argument with the diagnostic's text.
  Learner(const Assembly& assembly, const Hyperparameters& hyper, Method method, std::uint64_t seed);
  ~Learner();
  Learner(Learner&&) noexcept;
  Learner& operator=(Learner&&) noexcept;
  Learner(const Learner&);
  Learner& operator=(const Learner&);

  /// New dynamic potential from the effective constraints: visit counts reset, values kept.
  /// Takes effect from the next episode (call it between episodes).
  void set_constraints(const KnowledgeBase& kb);
  void set_constraints(const std::vector<Constraint>& constraints);
  const std::vector<Constraint>& constraints() const;

  /// One epsilon-greedy training episode (allocation-free once the tables have grown).
  EpisodeStats train_episode();
  /// The greedy plan (epsilon = 0, no learning) from the current values.
  Plan greedy_plan() const;
  /// The summary of greedy_plan(); when no value has changed since the last training
  /// episode's own rollout, that rollout's result (O(1)).
  PlanSummary greedy_summary() const;
  /// greedy_summary() always computed by a rollout (benchmarks, tests).
  PlanSummary greedy_rollout() const;

  std::uint64_t episodes() const;
  /// True when the greedy plan has been the same, complete and violation-free after each of
  /// the last k training episodes (and the constraints have not changed since): time to idle.
  bool converged(std::uint32_t k) const;
  /// Consecutive training episodes after which the greedy plan was the same and valid.
  std::uint64_t stable_episodes() const;

  Method method() const;
  const Hyperparameters& hyperparameters() const;
  /// The assembly has costs: rewards are minus seconds, plans have an expected time.
  bool costed() const;
  /// The simulated cell's cost model: the file's estimates, or the durations this run drew
  /// around them (costs.noise). Empty (present() false) without costs.
  const CostModel& true_costs() const;
  /// Changes epsilon / omega mid-run; a bad value leaves the learner unchanged.
  std::optional<Diagnostic> set_epsilon(double epsilon);
  std::optional<Diagnostic> set_omega(double omega);
  /// The learning rate of the greedy first decision in the initial state (for :status).
  double current_alpha() const;
  /// Top-level states stored (2^parts for a dense table).
  std::size_t top_states() const;
  bool dense() const;
  /// Bytes held by the fitness tables and visit counts (both levels).
  std::size_t table_bytes() const;

  LearnerState export_state() const;
  /// Restores tables, counts, episode count and engine state. Call set_constraints() first
  /// (it resets counts). Fails when the shape does not match this learner.
  std::optional<Diagnostic> import_state(const LearnerState& state);

  struct Impl;

 private:
  explicit Learner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Rebuilds the learner of a stored session from its decoded checkpoint: the stored method,
/// hyperparameters and seed; set_constraints(trained_for), then import_state(*state); then
/// the `current` constraints when they differ from `trained_for` (advice given after the
/// checkpoint: values kept, visit counts reset). Without a state, a fresh learner on
/// `current`. Errors name `source` (the session file).
Expected<Learner> restore_learner(const Assembly& assembly, Method method, const Hyperparameters& hyper,
                                  std::uint64_t seed, const LearnerState* state,
                                  const std::vector<Constraint>& trained_for,
                                  const std::vector<Constraint>& current, const std::string& source);

}  // namespace heed::learn
