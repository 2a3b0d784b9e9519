// heed plan --db FILE: the Greedy Action Selector of the paper's Figure 2. It reads the
// fitness values that a session stored (also while a REPL is still training into the same
// file: WAL readers see the last committed checkpoint) and prints the part order and the
// primitive actions for the cobot, with the constraints the plan violates.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>

#include "stored_session.hpp"

namespace heed::cli {

namespace {

struct PlanOptions {
  std::string db;
  bool json = false;
};

int run_plan(const PlanOptions& o, Io& io) {
  auto s = read_stored_session(o.db, io, "plan");
  if (!s) return 2;
  const Assembly& a = s->db->assembly();
  const auto active = s->kb->active().size();
  if (o.json) {
    nlohmann::json j = plan_json(a, s->plan);
    j["db"] = o.db;
    j["assembly"] = a.name;
    j["episodes"] = s->episodes;
    j["advice_in_force"] = active;
    j["checkpoint"] = s->checkpoint.has_value();
    j["checkpoint_current"] = s->current;
    add_plan_cost(*s, j);
    io.out << j.dump() << '\n';
    return 0;
  }
  fmt::print(io.out, "{}: assembly {}, {} piece{} of advice in force, {} training episodes\n", o.db, a.name, active,
             active == 1 ? "" : "s", s->episodes);
  if (!s->checkpoint)
    fmt::print(io.out, "no checkpoint of the fitness values yet: this is the untrained agent's plan\n");
  else if (!s->current)
    fmt::print(io.out, "note: advice arrived after the newest checkpoint; the values were learned before it\n");
  std::vector<std::string_view> ids;
  for (auto p : s->plan.parts) ids.push_back(a.parts[p].id);
  fmt::print(io.out, "plan: {}{}\n", ids.empty() ? std::string("(no part finished)") : fmt::format("{}", fmt::join(ids, " → ")),
             s->plan.complete ? "" : "  (incomplete)");
  std::size_t step = 0;
  std::size_t i = 0;
  const auto& acts = s->plan.actions;
  while (i < acts.size()) {
    const PartIndex part = acts[i].first;
    std::vector<std::string_view> names;
    for (; i < acts.size() && acts[i].first == part; ++i) names.push_back(to_string(acts[i].second));
    fmt::print(io.out, "  {:>2}. {:<14} {}\n", ++step, a.parts[part].id, fmt::join(names, ", "));
  }
  fmt::print(io.out, "{} violation{}\n", s->plan.violations, s->plan.violations == 1 ? "" : "s");
  if (const auto c = stored_plan_cost(*s)) fmt::print(io.out, "expected time: {}\n", c->text);
  for (const auto& c : s->plan.violated) fmt::print(io.out, "  violates {}\n", describe(a, c));
  for (const auto& b : describe_physics_broken(a, s->plan.physics_violated))
    fmt::print(io.out, "  breaks the physics: {}\n", b);
  if (!s->plan.physics_violated.empty())
    fmt::print(io.out, "not valid: the cell cannot build this order ({})\n",
               s->db->settings().hyper.physics_known ? "the learner has not learned the physics yet: train longer"
                                                     : "the session was trained with --physics told");
  return 0;
}

}  // namespace

Runner register_plan(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  app.add_option("--db", o->db, "The session database (heed --db FILE writes it)")->required();
  app.add_flag("--json", o->json, "Print one JSON object: plan, actions, violations");
  return [o](Io& io) { return run_plan(*o, io); };
}

}  // namespace heed::cli
