#pragma once
// What the REPL says about time when the assembly has costs (docs/repl.md, "Costs"): the
// plan's expected seconds beside the exact optimum under the advice, in the plan line and in
// JSON, and the time reasons of a part's place for :why. Without costs every function here
// adds nothing.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "heed/asking.hpp"
#include "heed/costs.hpp"
#include "heed/learn/learner.hpp"

namespace heed::repl {

struct Session;

/// The cost preference of :ask (heed/asking.hpp) under the session's simulated cell: fills
/// `model` and `out` and returns &out, or nullptr without costs.
const AskCosts* ask_costs(const Session& s, CostModel& model, AskCosts& out);
/// The cost of `plan` under the session's simulated cell, or nullopt without costs.
std::optional<PlanCost> session_plan_cost(const Session& s, const learn::Plan& plan);
/// "      expected time: 44.0 s, 3.5% above the optimum 42.5 s" (with a leading newline), or "".
std::string cost_line(const Session& s, const learn::Plan& plan);
/// Adds "expected_seconds", "optimum_seconds", "optimality_gap" and "optimum_plan" (costs only).
void add_cost_json(const Session& s, const learn::Plan& plan, nlohmann::json& j);
/// Why part p sits where it is in the plan as far as time goes: what its best other place
/// would cost more (tool changes, travel), or "" without costs or a complete plan.
std::string why_time(const Session& s, const learn::Plan& plan, PartIndex p, nlohmann::json& j);

/// A soft wish the plan trades for time, and what meeting it would cost: the optimum with the
/// wish made binding, beside the optimum without it (nullopt when either is beyond the budget).
struct TradedWish {
  Constraint wish;
  std::optional<double> extra_seconds;
};
/// The soft wishes a plan that violates nothing else misses (Plan::tradeoff_only), at most
/// `limit` of them; empty without costs.
std::vector<TradedWish> traded_wishes(const Session& s, const learn::Plan& plan, std::size_t limit = 8);
/// "1 soft wish not met, to save time: meeting it takes 3.1 s more", or "" (none).
std::string traded_text(const std::vector<TradedWish>& traded, std::size_t total);

/// The same reasons on a model, a precedence and an order (for tests and heed plan).
struct TimeReason {
  bool movable = false;          ///< p has another place the hard precedence allows
  std::size_t best_position = 0; ///< 0-based index of p in the best other order
  double extra_seconds = 0.0;    ///< how much longer the best other place takes
  int extra_tool_changes = 0;    ///< tool changes it adds
  double extra_travel = 0.0;     ///< seconds of travel it adds
  std::vector<PartIndex> order;  ///< the best other order
};
TimeReason time_reason(const CostModel& model, const std::vector<PartSet>& before,
                       const std::vector<PartIndex>& order, PartIndex p);

}  // namespace heed::repl
