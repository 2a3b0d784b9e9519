#include "stored_session.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "heed/learn/environment.hpp"

namespace heed::cli {

std::optional<StoredSession> read_stored_session(const std::string& path, Io& io, const char* command) {
  auto fail = [&](const Diagnostic& d) {
    fmt::print(io.err, "heed {}: {}\n", command, format_as(d));
    return std::nullopt;
  };
  auto db = store::Database::open(path, store::Mode::ReadOnly);
  if (!db) return fail(db.error());
  StoredSession s;
  s.db = std::make_unique<store::Database>(std::move(db).value());
  s.kb = std::make_unique<KnowledgeBase>(s.db->assembly());
  if (auto e = s.db->restore_into(*s.kb)) return fail(*e);
  auto ck = s.db->checkpoint();
  if (!ck) return fail(ck.error());
  s.checkpoint = std::move(ck).value();
  auto learner = store::restore_learner(s.db->assembly(), s.db->settings(), s.checkpoint, s.kb->steering(), path);
  if (!learner) return fail(learner.error());
  s.plan = learner->greedy_plan();
  s.episodes = learner->episodes();
  s.current = s.checkpoint && s.checkpoint->constraints_hash == store::constraints_fingerprint(s.kb->steering());
  return s;
}

nlohmann::json plan_json(const Assembly& a, const learn::Plan& p) {
  nlohmann::json j;
  j["plan"] = nlohmann::json::array();
  for (auto x : p.parts) j["plan"].push_back(a.parts[x].id);
  j["actions"] = nlohmann::json::array();
  for (auto [part, act] : p.actions) j["actions"].push_back({{"part", a.parts[part].id}, {"action", std::string(to_string(act))}});
  j["violations"] = p.violations;
  j["violated"] = nlohmann::json::array();
  for (const auto& c : p.violated) j["violated"].push_back(describe(a, c));
  j["physics_violated"] = nlohmann::json::array();
  for (const auto& c : p.physics_violated) j["physics_violated"].push_back(describe(a, c));
  j["complete"] = p.complete;
  j["valid"] = p.buildable();  // the advice and the physics met: what the cell can build
  return j;
}

std::optional<PlanCost> stored_plan_cost(const StoredSession& s) {
  const Assembly& a = s.db->assembly();
  if (!a.costs.present) return std::nullopt;
  OptimumOptions o;
  o.weight = s.db->settings().hyper.weight;
  return plan_cost(learn::simulated_costs(a, s.db->settings().seed), *s.kb, s.plan.parts, s.plan.seconds, s.plan.complete, o);
}

void add_plan_cost(const StoredSession& s, nlohmann::json& j) {
  const auto c = stored_plan_cost(s);
  if (!c) return;
  j["expected_seconds"] = s.plan.complete ? nlohmann::json(c->seconds) : nlohmann::json(nullptr);
  j["optimum_seconds"] = c->optimum.exact() ? nlohmann::json(c->optimum.seconds) : nlohmann::json(nullptr);
  j["optimality_gap"] = c->has_gap ? nlohmann::json(c->gap) : nlohmann::json(nullptr);
  nlohmann::json opt = nlohmann::json::array();
  for (PartIndex t : c->optimum.sequence) opt.push_back(s.db->assembly().parts[t].id);
  j["optimum_plan"] = opt;
}

}  // namespace heed::cli
