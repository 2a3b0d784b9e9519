#pragma once
// The cost model of an assembly (seconds per action, tool changes, travel between feeders,
// failed insertions) and the exact optimum under it: a dynamic programme over the downsets of
// the hard precedence, with the last finished part's tool and feeder as the context
// (docs/learning.md, "Costs").
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/partset.hpp"

namespace heed {

/// Seconds, precomputed per part and per context. A context is what the cost of the next part
/// depends on: the tool in hand and the arm's position, i.e. the tool and feeder of the last
/// finished part; context 0 is the start (at home, no tool yet: the first tool is free).
class CostModel {
 public:
  CostModel() = default;
  /// The file's estimates (an empty model when the assembly has no costs).
  explicit CostModel(const Assembly& assembly);
  /// The "true" durations of one simulated cell: every action duration, the tool change and
  /// the speed multiplied by its own draw, uniform in [1 - noise, 1 + noise], from `seed`.
  CostModel drawn(std::uint64_t seed) const;
  /// The same cell with other figures (what a learner that measured them believes).
  CostModel with_figures(const std::array<double, kActionCount>& durations, double tool_change, double speed) const;

  bool present() const { return present_; }
  std::size_t parts() const { return part_context_.size(); }
  std::size_t contexts() const { return contexts_; }
  /// The context after finishing part t (1 .. contexts()-1).
  std::uint16_t context_after(PartIndex t) const { return part_context_[t]; }
  /// Seconds before part t can be grasped, in context c: travel to its feeder and a tool change.
  double setup(std::uint16_t c, PartIndex t) const { return setup_[std::size_t{c} * parts() + t]; }
  /// The travel part of setup().
  double travel(std::uint16_t c, PartIndex t) const { return travel_[std::size_t{c} * parts() + t]; }
  /// Metres from context c's position to part t's feeder.
  double distance(std::uint16_t c, PartIndex t) const { return distance_[std::size_t{c} * parts() + t]; }
  double speed() const { return speed_; }
  /// Does part t need another tool than the one in hand in context c?
  bool tool_change(std::uint16_t c, PartIndex t) const { return c != 0 && context_tool_[c] != tools_[t]; }
  double tool_change_seconds() const { return tool_change_; }
  /// The name of part t's tool ("" for the default tool).
  const std::string& tool_name(PartIndex t) const { return tool_names_[tools_[t]]; }
  /// Seconds of one primitive action (the same for every part).
  double action(Action a) const { return duration_[static_cast<std::size_t>(a)]; }
  double failure(PartIndex t) const { return failure_[t]; }
  /// Expected seconds of part t's recipe, a failed Assemble repeated until it holds.
  double manipulation(PartIndex t) const { return manipulation_[t]; }
  /// Expected seconds of a (complete or partial) part order, from the start.
  double sequence_seconds(const std::vector<PartIndex>& order) const;
  /// An upper bound on how much any order can save against another (for the penalty of
  /// hard advice, which must outweigh every saving).
  double max_saving() const { return max_saving_; }

 private:
  void compile(std::size_t parts);

  bool present_ = false;
  std::size_t contexts_ = 1;
  std::array<double, kActionCount> duration_{};
  double tool_change_ = 0.0, speed_ = 0.0, noise_ = 0.0;
  std::array<double, 2> home_{};
  std::vector<std::uint16_t> part_context_;
  std::vector<std::uint16_t> tools_;         // per part
  std::vector<std::string> tool_names_;
  std::vector<std::uint16_t> context_tool_;  // per context
  std::vector<std::array<double, 2>> context_pos_;
  std::vector<std::array<double, 2>> feeder_;
  std::vector<std::vector<Action>> recipes_;
  std::vector<double> failure_, manipulation_, setup_, travel_, distance_;
  double max_saving_ = 0.0;
};

struct OptimumOptions {
  /// Work budget: downsets times contexts stored (each a double).
  std::size_t max_states = 4'000'000;
  /// Seconds a violated soft wish of weight 1 costs (the learner's w).
  double weight = 10.0;
};

/// The minimal expected time of a complete sequence that meets the hard precedence, soft
/// wishes traded off at `weight` seconds per unit of weight.
struct Optimum {
  enum class Kind : std::uint8_t { Exact, OverBudget, NoCosts };
  Kind kind = Kind::NoCosts;
  double seconds = 0.0;    ///< expected seconds of `sequence`
  double objective = 0.0;  ///< seconds plus the soft penalty: what is minimised
  std::vector<PartIndex> sequence;
  std::size_t states = 0;  ///< downsets x contexts evaluated (when over budget: when it stopped)
  bool exact() const { return kind == Kind::Exact; }
};

/// `before[x]`: the parts that must precede x (physics and hard advice, e.g.
/// KnowledgeBase::predecessors(true, true)); `soft`: the soft wishes that steer.
Optimum optimal_sequence(const CostModel& model, const std::vector<PartSet>& before,
                         const std::vector<Constraint>& soft, const OptimumOptions& options = {});
/// The same for a knowledge base: its hard advice and the physics, its steering soft wishes.
Optimum optimal_sequence(const CostModel& model, const KnowledgeBase& kb, const OptimumOptions& options = {});
/// Soft penalty of an order: weight x the soft wishes it violates.
double soft_penalty(const std::vector<PartIndex>& order, const std::vector<Constraint>& soft, double weight);

/// A plan's expected time beside the optimum under the same advice (what the REPL and heed
/// plan show): `gap` is (objective - optimum) / optimum when the optimum is known.
struct PlanCost {
  double seconds = 0.0;    ///< expected seconds of the plan
  double objective = 0.0;  ///< seconds plus the soft penalty of the wishes it misses
  Optimum optimum;
  bool has_gap = false;
  double gap = 0.0;
  std::string text;        ///< describe_seconds(), or why there is no figure
};
PlanCost plan_cost(const CostModel& model, const KnowledgeBase& kb, const std::vector<PartIndex>& order,
                   double plan_seconds, bool complete, const OptimumOptions& options = {});

/// "42.5 s, optimal" or "44.0 s, 3.5% above the optimum 42.5 s" (the optimum is known), or
/// "44.0 s" (it is not).
std::string describe_seconds(double seconds, const Optimum* optimum, double objective);

}  // namespace heed
