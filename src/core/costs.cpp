#include "heed/costs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace heed {

namespace {
/// splitmix64: the portable integer draws of the noisy cell (the same on every machine).
std::uint64_t splitmix(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
double uniform01(std::uint64_t& x) { return static_cast<double>(splitmix(x) >> 11) * 0x1.0p-53; }
}  // namespace

CostModel::CostModel(const Assembly& assembly) {
  const Costs& c = assembly.costs;
  present_ = c.present;
  if (!present_) return;
  duration_ = c.duration;
  tool_change_ = c.tool_change;
  speed_ = c.speed;
  noise_ = c.noise;
  home_ = c.home;
  tool_names_ = c.tools;
  if (tool_names_.empty()) tool_names_.emplace_back();
  for (std::size_t t = 0; t < assembly.size(); ++t) {
    const PartCost pc = t < c.parts.size() ? c.parts[t] : PartCost{};
    tools_.push_back(pc.tool);
    feeder_.push_back(pc.feeder);
    failure_.push_back(pc.failure);
    recipes_.push_back(assembly.parts[t].recipe);
  }
  compile(assembly.size());
}

void CostModel::compile(std::size_t n) {
  // Contexts: the start, then one per distinct (tool, feeder) of the parts, in part order.
  context_tool_.assign(1, 0);
  context_pos_.assign(1, home_);
  part_context_.assign(n, 0);
  for (std::size_t t = 0; t < n; ++t) {
    std::size_t k = 1;
    while (k < context_tool_.size() && !(context_tool_[k] == tools_[t] && context_pos_[k] == feeder_[t])) ++k;
    if (k == context_tool_.size()) {
      context_tool_.push_back(tools_[t]);
      context_pos_.push_back(feeder_[t]);
    }
    part_context_[t] = static_cast<std::uint16_t>(k);
  }
  contexts_ = context_tool_.size();
  manipulation_.assign(n, 0.0);
  for (std::size_t t = 0; t < n; ++t)
    for (Action a : recipes_[t])
      manipulation_[t] += a == Action::Assemble ? action(a) / (1.0 - failure_[t]) : action(a);
  setup_.assign(contexts_ * n, 0.0);
  travel_.assign(contexts_ * n, 0.0);
  distance_.assign(contexts_ * n, 0.0);
  for (std::size_t k = 0; k < contexts_; ++k)
    for (std::size_t t = 0; t < n; ++t) {
      const double dx = context_pos_[k][0] - feeder_[t][0], dy = context_pos_[k][1] - feeder_[t][1];
      const double distance = std::sqrt(dx * dx + dy * dy);
      distance_[k * n + t] = distance;
      const double travel = speed_ > 0.0 ? distance / speed_ : 0.0;
      travel_[k * n + t] = travel;
      setup_[k * n + t] = travel + (k != 0 && context_tool_[k] != tools_[t] ? tool_change_ : 0.0);
    }
  max_saving_ = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (std::size_t k = 0; k < contexts_; ++k) {
      lo = std::min(lo, setup_[k * n + t]);
      hi = std::max(hi, setup_[k * n + t]);
    }
    max_saving_ += hi - lo;
  }
}

CostModel CostModel::drawn(std::uint64_t seed) const {
  CostModel m = *this;
  if (!present_ || noise_ == 0.0) return m;
  std::uint64_t x = seed ^ 0x636f737473ULL;  // "costs"
  auto factor = [&] { return 1.0 - noise_ + 2.0 * noise_ * uniform01(x); };
  for (double& d : m.duration_) d *= factor();
  m.tool_change_ *= factor();
  m.speed_ /= factor();
  m.compile(parts());
  return m;
}

CostModel CostModel::with_figures(const std::array<double, kActionCount>& durations, double tool_change,
                                  double speed) const {
  CostModel m = *this;
  m.duration_ = durations;
  m.tool_change_ = tool_change;
  m.speed_ = speed;
  m.compile(parts());
  return m;
}

double CostModel::sequence_seconds(const std::vector<PartIndex>& order) const {
  double s = 0.0;
  std::uint16_t c = 0;
  for (PartIndex t : order) {
    s += setup(c, t) + manipulation(t);
    c = context_after(t);
  }
  return s;
}

double soft_penalty(const std::vector<PartIndex>& order, const std::vector<Constraint>& soft, double weight) {
  std::vector<std::size_t> pos(order.size() == 0 ? 0 : *std::max_element(order.begin(), order.end()) + 1u,
                               std::numeric_limits<std::size_t>::max());
  for (std::size_t i = 0; i < order.size(); ++i) pos[order[i]] = i;
  double p = 0.0;
  auto at = [&](PartIndex x) { return x < pos.size() ? pos[x] : std::numeric_limits<std::size_t>::max(); };
  for (const Constraint& k : soft)
    if (k.level == Constraint::Level::Part && k.soft && at(k.after) != std::numeric_limits<std::size_t>::max() &&
        at(k.before) > at(k.after))
      p += weight * k.weight;
  return p;
}

Optimum optimal_sequence(const CostModel& model, const std::vector<PartSet>& before, const std::vector<Constraint>& soft,
                         const OptimumOptions& options) {
  Optimum out;
  if (!model.present()) return out;
  const std::size_t n = model.parts();
  const std::size_t k = model.contexts();
  // soft_before[x]: (earlier part, penalty) of the soft wishes "earlier before x".
  std::vector<std::vector<std::pair<PartIndex, double>>> soft_before(n);
  for (const Constraint& c : soft)
    if (c.level == Constraint::Level::Part && c.soft) soft_before[c.after].emplace_back(c.before, options.weight * c.weight);
  auto penalty = [&](const PartSet& done, PartIndex x) {
    double p = 0.0;
    for (auto [b, w] : soft_before[x])
      if (!done.contains(b)) p += w;
    return p;
  };
  const PartSet all = PartSet::first_n(n);
  // value[index[F] * k + c]: the least objective of finishing the parts not in F from context c.
  std::unordered_map<PartSet, std::uint32_t, PartSetHash> index;
  std::vector<double> value;
  bool over = false;
  const double inf = std::numeric_limits<double>::infinity();
  // Depth-first with memoisation; the recursion is at most n deep.
  auto solve = [&](auto&& self, const PartSet& done) -> std::uint32_t {
    if (auto it = index.find(done); it != index.end()) return it->second;
    std::vector<double> v(k, done == all ? 0.0 : inf);
    if (done != all) {
      for (std::size_t x = 0; x < n && !over; ++x) {
        const auto t = static_cast<PartIndex>(x);
        if (done.contains(t) || !before[t].subset_of(done)) continue;
        const std::uint32_t child = self(self, done.with(t));
        if (over) break;
        const double rest = model.manipulation(t) + penalty(done, t) + value[std::size_t{child} * k + model.context_after(t)];
        for (std::size_t c = 0; c < k; ++c) v[c] = std::min(v[c], model.setup(static_cast<std::uint16_t>(c), t) + rest);
      }
    }
    if (over) return 0;
    if ((index.size() + 1) * k > options.max_states) {
      over = true;
      return 0;
    }
    const auto id = static_cast<std::uint32_t>(index.size());
    index.emplace(done, id);
    value.insert(value.end(), v.begin(), v.end());
    return id;
  };
  solve(solve, PartSet{});
  out.states = index.size() * k;
  if (over) {
    out.kind = Optimum::Kind::OverBudget;
    return out;
  }
  // The sequence: from the start, the lowest part index that attains the optimum.
  PartSet done;
  std::uint16_t c = 0;
  out.objective = value[std::size_t{index.at(done)} * k];
  while (done != all) {
    const double here = value[std::size_t{index.at(done)} * k + c];
    PartIndex pick = 0;
    double best = inf;
    for (std::size_t x = 0; x < n; ++x) {
      const auto t = static_cast<PartIndex>(x);
      if (done.contains(t) || !before[t].subset_of(done)) continue;
      const double rest = model.manipulation(t) + penalty(done, t) +
                          value[std::size_t{index.at(done.with(t))} * k + model.context_after(t)];
      const double v = model.setup(c, t) + rest;
      if (v < best) {
        best = v;
        pick = t;
      }
      if (v <= here) break;
    }
    out.sequence.push_back(pick);
    done.insert(pick);
    c = model.context_after(pick);
  }
  out.seconds = model.sequence_seconds(out.sequence);
  out.kind = Optimum::Kind::Exact;
  return out;
}

Optimum optimal_sequence(const CostModel& model, const KnowledgeBase& kb, const OptimumOptions& options) {
  std::vector<Constraint> soft;
  for (const Constraint& c : kb.steering())
    if (c.soft) soft.push_back(c);
  return optimal_sequence(model, kb.predecessors(true, true), soft, options);
}

PlanCost plan_cost(const CostModel& model, const KnowledgeBase& kb, const std::vector<PartIndex>& order,
                   double plan_seconds, bool complete, const OptimumOptions& options) {
  PlanCost c;
  c.seconds = plan_seconds;
  std::vector<Constraint> soft;
  for (const Constraint& k : kb.steering())
    if (k.soft) soft.push_back(k);
  c.objective = plan_seconds + soft_penalty(order, soft, options.weight);
  c.optimum = optimal_sequence(model, kb, options);
  if (c.optimum.exact() && complete && c.optimum.objective > 0.0) {
    c.has_gap = true;
    c.gap = std::max(0.0, (c.objective - c.optimum.objective) / c.optimum.objective);
  }
  if (!complete) c.text = "incomplete plan";
  else c.text = describe_seconds(plan_seconds, &c.optimum, c.objective);
  if (complete && c.optimum.kind == Optimum::Kind::OverBudget)
    c.text += fmt::format(" (the optimum is not known: beyond the budget of {} states)", options.max_states);
  return c;
}

std::string describe_seconds(double seconds, const Optimum* optimum, double objective) {
  if (optimum == nullptr || !optimum->exact()) return fmt::format("{:.1f} s", seconds);
  const double gap = optimum->objective > 0.0 ? (objective - optimum->objective) / optimum->objective : 0.0;
  if (gap <= 1e-9) return fmt::format("{:.1f} s, optimal", seconds);
  return fmt::format("{:.1f} s, {:.1f}% above the optimum {:.1f} s", seconds, 100.0 * gap, optimum->seconds);
}

}  // namespace heed
