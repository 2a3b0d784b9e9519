#pragma once
// What heed plan and heed export read from a session database: the stored assembly, the
// knowledge base rebuilt from the advice, and the Greedy Action Selector's plan from the
// newest checkpoint of the fitness tables (docs/persistence.md).
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>

#include "cli/cli.hpp"
#include "heed/costs.hpp"
#include "heed/learn/learner.hpp"
#include "heed/store.hpp"

namespace heed::cli {

struct StoredSession {
  std::unique_ptr<store::Database> db;  ///< opened read-only
  std::unique_ptr<KnowledgeBase> kb;    ///< refers to db->assembly()
  std::optional<store::Checkpoint> checkpoint;
  learn::Plan plan;
  std::uint64_t episodes = 0;
  /// The checkpoint was trained for the knowledge base as it is now (false: advice arrived
  /// after the newest checkpoint, or there is none).
  bool current = false;
};

/// Opens `path` read-only and computes the greedy plan; prints the error and returns nullopt.
std::optional<StoredSession> read_stored_session(const std::string& path, Io& io, const char* command);

/// The plan as JSON: "plan", "actions", "violations", "violated", "complete".
nlohmann::json plan_json(const Assembly& a, const learn::Plan& p);

/// With costs: the plan's expected time and the optimum under the stored advice, in the
/// session's simulated cell (nullopt without costs).
std::optional<PlanCost> stored_plan_cost(const StoredSession& s);
/// Adds "expected_seconds", "optimum_seconds", "optimality_gap" and "optimum_plan" (costs only).
void add_plan_cost(const StoredSession& s, nlohmann::json& j);

}  // namespace heed::cli
