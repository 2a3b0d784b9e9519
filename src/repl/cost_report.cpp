#include "cost_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "heed/learn/environment.hpp"
#include "session.hpp"

namespace heed::repl {

namespace {
/// The REPL's work budget for the optimum: small enough to answer at once.
constexpr std::size_t kReplOptimumStates = 1'000'000;

OptimumOptions options_of(const Session& s) {
  OptimumOptions o;
  o.max_states = kReplOptimumStates;
  o.weight = s.hyper.weight;
  return o;
}

int tool_changes(const CostModel& m, const std::vector<PartIndex>& order) {
  int n = 0;
  std::uint16_t c = 0;
  for (PartIndex t : order) {
    n += m.tool_change(c, t) ? 1 : 0;
    c = m.context_after(t);
  }
  return n;
}
double travel(const CostModel& m, const std::vector<PartIndex>& order) {
  double d = 0.0;
  std::uint16_t c = 0;
  for (PartIndex t : order) {
    d += m.travel(c, t);
    c = m.context_after(t);
  }
  return d;
}
bool respects(const std::vector<PartSet>& before, const std::vector<PartIndex>& order) {
  PartSet done;
  for (PartIndex t : order) {
    if (!before[t].subset_of(done)) return false;
    done.insert(t);
  }
  return true;
}
}  // namespace

TimeReason time_reason(const CostModel& model, const std::vector<PartSet>& before, const std::vector<PartIndex>& order,
                       PartIndex p) {
  TimeReason r;
  const auto at = std::find(order.begin(), order.end(), p);
  if (at == order.end() || !model.present()) return r;
  const double here = model.sequence_seconds(order);
  std::vector<PartIndex> rest(order.begin(), order.end());
  rest.erase(rest.begin() + (at - order.begin()));
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j <= rest.size(); ++j) {
    if (j == static_cast<std::size_t>(at - order.begin())) continue;
    std::vector<PartIndex> alt = rest;
    alt.insert(alt.begin() + static_cast<std::ptrdiff_t>(j), p);
    if (!respects(before, alt)) continue;
    const double v = model.sequence_seconds(alt);
    if (v < best) {
      best = v;
      r.order = alt;
      r.best_position = j;
      r.movable = true;
    }
  }
  if (!r.movable) return r;
  r.extra_seconds = best - here;
  r.extra_tool_changes = tool_changes(model, r.order) - tool_changes(model, order);
  r.extra_travel = travel(model, r.order) - travel(model, order);
  return r;
}

const AskCosts* ask_costs(const Session& s, CostModel& model, AskCosts& out) {
  if (!s.assembly.costs.present) return nullptr;
  model = learn::simulated_costs(s.assembly, s.options.seed);
  out.model = &model;
  out.soft.clear();
  for (const Constraint& k : s.kb->steering())
    if (k.soft) out.soft.push_back(k);
  out.optimum = options_of(s);
  return &out;
}

std::optional<PlanCost> session_plan_cost(const Session& s, const learn::Plan& plan) {
  if (!s.assembly.costs.present) return std::nullopt;
  const CostModel model = learn::simulated_costs(s.assembly, s.options.seed);
  return plan_cost(model, *s.kb, plan.parts, plan.seconds, plan.complete, options_of(s));
}

std::string cost_line(const Session& s, const learn::Plan& plan) {
  const auto c = session_plan_cost(s, plan);
  if (!c) return {};
  return "\n      expected time: " + c->text;
}

void add_cost_json(const Session& s, const learn::Plan& plan, nlohmann::json& j) {
  const auto c = session_plan_cost(s, plan);
  if (!c) return;
  j["expected_seconds"] = plan.complete ? nlohmann::json(c->seconds) : nlohmann::json(nullptr);
  j["optimum_seconds"] = c->optimum.exact() ? nlohmann::json(c->optimum.seconds) : nlohmann::json(nullptr);
  j["optimality_gap"] = c->has_gap ? nlohmann::json(c->gap) : nlohmann::json(nullptr);
  nlohmann::json opt = nlohmann::json::array();
  for (PartIndex t : c->optimum.sequence) opt.push_back(s.assembly.parts[t].id);
  j["optimum_plan"] = opt;
}

namespace {
/// Every wish `plan` trades, with its cost: one optimum for the plan without the wish, one per
/// wish with it binding.
std::vector<TradedWish> all_traded(const Session& s, const learn::Plan& plan) {
  std::vector<TradedWish> out;
  const CostModel model = learn::simulated_costs(s.assembly, s.options.seed);
  const OptimumOptions o = options_of(s);
  std::vector<Constraint> soft;
  for (const Constraint& k : s.kb->steering())
    if (k.soft) soft.push_back(k);
  const std::vector<PartSet> before = s.kb->predecessors(true, true);
  const Optimum free = optimal_sequence(model, before, soft, o);
  for (const Constraint& c : plan.violated) {
    if (!c.soft || c.level != Constraint::Level::Part) continue;
    std::vector<PartSet> bound = before;
    bound[c.after].insert(c.before);
    const Optimum met = optimal_sequence(model, bound, soft, o);
    TradedWish w{c, std::nullopt};
    if (free.exact() && met.exact()) w.extra_seconds = met.seconds - free.seconds;
    out.push_back(w);
  }
  return out;
}
}  // namespace

std::vector<TradedWish> traded_wishes(const Session& s, const learn::Plan& plan, std::size_t limit) {
  if (!s.assembly.costs.present || !plan.tradeoff_only) return {};
  auto& cache = s.traded_cache;
  if (!cache.filled || cache.parts != plan.parts || cache.steering != s.kb->steering()) {
    cache.wishes = all_traded(s, plan);
    cache.steering = s.kb->steering();
    cache.parts = plan.parts;
    cache.filled = true;
  }
  return {cache.wishes.begin(), cache.wishes.begin() + static_cast<std::ptrdiff_t>(std::min(limit, cache.wishes.size()))};
}

std::string traded_text(const std::vector<TradedWish>& traded, std::size_t total) {
  if (total == 0) return {};
  std::string t = fmt::format("{} soft wish{} not met, to save time", total, total == 1 ? "" : "es");
  if (total == 1 && !traded.empty() && traded.front().extra_seconds)
    t += fmt::format(": meeting it takes {:.1f} s more", *traded.front().extra_seconds);
  else if (total > 1)
    t += " (:plan says what each would cost)";
  return t;
}

std::string why_time(const Session& s, const learn::Plan& plan, PartIndex p, nlohmann::json& j) {
  if (!s.assembly.costs.present || !plan.complete) return {};
  const CostModel model = learn::simulated_costs(s.assembly, s.options.seed);
  const TimeReason r = time_reason(model, s.kb->predecessors(true, true), plan.parts, p);
  const auto& parts = s.assembly.parts;
  const std::size_t i = static_cast<std::size_t>(std::find(plan.parts.begin(), plan.parts.end(), p) - plan.parts.begin());
  std::string t;
  // Its neighbours: the tool it shares, or the change it needs.
  const std::uint16_t before_ctx = i == 0 ? 0 : model.context_after(plan.parts[i - 1]);
  if (i > 0) {
    const PartIndex q = plan.parts[i - 1];
    if (model.tool_change(before_ctx, p))
      t += fmt::format("  after {} the tool changes to {} ({:.1f} s)\n", parts[q].id,
                       model.tool_name(p).empty() ? "the default tool" : model.tool_name(p), model.tool_change_seconds());
    else
      t += fmt::format("  after {} it keeps the {} (no tool change)\n", parts[q].id,
                       model.tool_name(p).empty() ? "default tool" : model.tool_name(p));
  }
  nlohmann::json jr;
  jr["movable"] = r.movable;
  if (!r.movable) {
    t += "  for time: it has no other place the advice and the physics allow\n";
  } else {
    std::string how;
    if (r.extra_tool_changes > 0)
      how = fmt::format("{} more tool change{}", r.extra_tool_changes, r.extra_tool_changes == 1 ? "" : "s");
    else if (r.extra_tool_changes < 0)
      how = fmt::format("{} fewer tool change{}", -r.extra_tool_changes, r.extra_tool_changes == -1 ? "" : "s");
    if (std::abs(r.extra_travel) >= 0.05)
      how += fmt::format("{}{:.1f} s {} travel", how.empty() ? "" : ", ", std::abs(r.extra_travel),
                         r.extra_travel > 0 ? "more" : "less");
    const std::string where = r.best_position == 0 ? std::string("first")
                                                   : fmt::format("after {}", parts[r.order[r.best_position - 1]].id);
    if (r.extra_seconds > 1e-9)
      t += fmt::format("  for time: its best other place ({}) takes {:.1f} s longer{}{}\n", where, r.extra_seconds,
                       how.empty() ? "" : ": ", how);
    else
      t += fmt::format("  for time: it could go {} at no extra time{}{}\n", where, how.empty() ? "" : " (", how.empty() ? "" : how + ")");
    jr["best_other_place"] = where;
    jr["extra_seconds"] = r.extra_seconds;
    jr["extra_tool_changes"] = r.extra_tool_changes;
    jr["extra_travel_seconds"] = r.extra_travel;
  }
  j["time"] = jr;
  return t;
}

}  // namespace heed::repl
