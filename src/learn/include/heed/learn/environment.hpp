#pragma once
// The simulated environment of the paper (Section 4): the exact transition rules are in
// docs/learning.md. Everything here is precomputed per recipe so that a step is a few loads.
#include <array>
#include <concepts>
#include <cstdint>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/costs.hpp"
#include "heed/diagnostic.hpp"
#include "heed/partset.hpp"
#include "heed/potential.hpp"

namespace heed::learn {

inline constexpr std::uint8_t kNoAction = 0xff;

/// One low-level state of one recipe: what may be done there.
struct LowInfo {
  std::uint8_t next = kNoAction;  ///< the recipe's next action (kNoAction: the part is finished)
  std::uint8_t legal = 0;         ///< bit a: action a is allowed (action_allowed with holding)
  std::uint8_t after = 0;         ///< low state after applying `next`
  bool holding = false;           ///< Grasp applied and Release not yet
  bool finishes = false;          ///< applying `next` finishes the part
};

/// What one primitive step did.
struct LowStep {
  std::uint8_t low = 0;   ///< next low-level state
  bool applied = false;   ///< the action was the recipe's next one (else: wasted, state kept)
  bool finished = false;  ///< the part is now finished
  double reward = -1.0;   ///< -1 per action, +1 more when the part is finished
};

class Environment {
 public:
  /// Precomputes the recipes. Fails when the assembly has no parts or more than kMaxParts,
  /// or a recipe that cannot be executed (the assembly parser already refuses those).
  static Expected<Environment> create(const Assembly& assembly, std::uint32_t step_cap = 0);

  std::size_t parts() const { return parts_; }
  PartSet all() const { return all_; }
  /// Parts with the same recipe share a recipe class (and a low-level value table).
  std::uint16_t recipe_class(PartIndex t) const { return class_of_[t]; }
  std::size_t recipe_classes() const { return classes_; }
  const LowInfo& low(PartIndex t, std::uint8_t s) const { return info_[class_of_[t] * kLowStates + s]; }
  const LowInfo& class_low(std::size_t c, std::uint8_t s) const { return info_[c * kLowStates + s]; }
  /// The transition rule: a (legal) action that is the recipe's next one is applied.
  LowStep step(PartIndex t, std::uint8_t s, Action a) const {
    const LowInfo& i = low(t, s);
    LowStep r;
    if (static_cast<std::uint8_t>(a) == i.next) {
      r.low = i.after;
      r.applied = true;
      r.finished = i.finishes;
      r.reward = i.finishes ? 0.0 : -1.0;
    } else {
      r.low = s;
    }
    return r;
  }
  std::size_t recipe_length(PartIndex t) const { return length_[t]; }
  /// The return of finishing part t with no wasted action: -(length - 1).
  double optimal_return(PartIndex t) const { return -static_cast<double>(length_[t]) + 1.0; }
  std::uint32_t step_cap() const { return step_cap_; }
  /// Primitive steps of a shortest complete episode.
  std::uint32_t shortest_episode() const { return shortest_; }

  // ---- costs (docs/learning.md, "Costs"): only when the assembly has a [costs] table ----
  /// Rewards are minus the seconds taken, and the top-level state carries the context.
  bool costed() const { return costed_; }
  /// The file's figures (what a learner may plan with).
  const CostModel& estimates() const { return estimates_; }
  /// What the simulated cell really takes: the estimates, or a draw around them.
  const CostModel& truth() const { return truth_; }
  /// Draws the cell's true durations around the estimates (costs.noise; no-op without noise).
  void draw_true_costs(std::uint64_t seed);
  /// True seconds of one primitive action.
  double seconds(Action a) const { return seconds_[static_cast<std::size_t>(a)]; }
  /// Rng::chance() threshold of part t's Assemble failing (0: never fails).
  std::uint64_t failure_threshold(PartIndex t) const { return failure_[t]; }

 private:
  void use_truth(CostModel truth);
  std::size_t parts_ = 0;
  PartSet all_;
  std::vector<std::uint16_t> class_of_;
  std::size_t classes_ = 0;
  std::vector<LowInfo> info_;  // classes x kLowStates
  std::vector<std::uint32_t> length_;
  std::uint32_t step_cap_ = 0;
  std::uint32_t shortest_ = 0;
  bool costed_ = false;
  CostModel estimates_, truth_;
  std::array<double, kActionCount> seconds_{};
  std::vector<std::uint64_t> failure_;
};

/// What a learner needs from an environment (Environment is the one model of it).
template <class E>
concept LowLevelEnvironment = requires(const E& e, PartIndex t, std::uint8_t s, Action a) {
  { e.parts() } -> std::convertible_to<std::size_t>;
  { e.low(t, s) } -> std::same_as<const LowInfo&>;
  { e.step(t, s, a) } -> std::same_as<LowStep>;
  { e.step_cap() } -> std::convertible_to<std::uint32_t>;
  { e.optimal_return(t) } -> std::convertible_to<double>;
};
static_assert(LowLevelEnvironment<Environment>);

/// The top-level state: the finished parts and the sticky violation record (docs/learning.md,
/// "Policy invariance"): a part-level constraint before(a, b) is recorded as violated when b
/// is finished while a is not, and stays violated for the rest of the episode.
struct TopState {
  PartSet finished;
  double violated_weight = 0.0;  ///< w x sum of the recorded constraints' weights
  std::uint32_t violated = 0;    ///< number of recorded constraints
  /// With costs: the tool in hand and the arm's position, as CostModel's context (0: start).
  std::uint16_t context = 0;
  /// The potential of the state: Phi(s) = -violated_weight.
  double phi() const { return -violated_weight; }
};

/// The cost model of the cell a learner with this seed simulates: the file's estimates, or
/// (costs.noise > 0) the durations drawn around them from the seed (Environment::draw_true_costs).
CostModel simulated_costs(const Assembly& assembly, std::uint64_t seed);

/// The part-level constraints of the fully constrained reference order: before(ref[i], ref[i+1]).
std::vector<Constraint> reference_constraints(const Assembly& assembly);
/// The assembly's physical precedence as part-level constraints (for callers that want the
/// learner to respect physics as well as advice).
std::vector<Constraint> physical_constraints(const Assembly& assembly);

}  // namespace heed::learn
