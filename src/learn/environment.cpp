#include "heed/learn/environment.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "rng.hpp"

namespace heed::learn {

Expected<Environment> Environment::create(const Assembly& assembly, std::uint32_t step_cap) {
  auto bad = [&](std::string msg) { return Diagnostic{assembly.source, 0, 0, std::move(msg)}; };
  if (assembly.parts.empty()) return bad("the assembly has no parts");
  if (assembly.parts.size() > kMaxParts)
    return bad(fmt::format("the assembly has {} parts; the learner supports at most {}", assembly.parts.size(), kMaxParts));
  if (assembly.costs.present && assembly.costs.parts.size() != assembly.size())
    return bad("the assembly's costs do not list every part");
  Environment e;
  e.parts_ = assembly.parts.size();
  e.all_ = assembly.all();
  std::vector<const std::vector<Action>*> recipes;
  std::vector<double> failures;  // per recipe class
  std::uint32_t total = 0;
  for (const Part& p : assembly.parts) {
    const auto& r = p.recipe;
    if (r.empty()) return bad(fmt::format("the recipe of {} is empty", p.id));
    // distinct actions, executable in order, ending with the part released
    bool holding = false;
    std::array<bool, kActionCount> seen{};
    for (Action a : r) {
      if (seen[static_cast<std::size_t>(a)]) return bad(fmt::format("action {} appears twice in the recipe of {}", to_string(a), p.id));
      seen[static_cast<std::size_t>(a)] = true;
      if (!action_allowed(a, holding))
        return bad(fmt::format("the recipe of {} cannot be executed: {} is not possible there", p.id, to_string(a)));
      if (a == Action::Grasp) holding = true;
      if (a == Action::Release) holding = false;
    }
    if (holding) return bad(fmt::format("the recipe of {} never releases the part", p.id));
    // With costs, parts whose insertion fails with another probability have other dynamics.
    const double fail = assembly.costs.present ? assembly.costs.parts[e.length_.size()].failure : 0.0;
    std::size_t k = 0;
    while (k < recipes.size() && !(*recipes[k] == r && failures[k] == fail)) ++k;
    e.class_of_.push_back(static_cast<std::uint16_t>(k));
    if (k == recipes.size()) {
      recipes.push_back(&r);
      failures.push_back(fail);
    }
    e.length_.push_back(static_cast<std::uint32_t>(r.size()));
    total += static_cast<std::uint32_t>(r.size());
  }
  e.classes_ = recipes.size();
  e.shortest_ = total;
  e.step_cap_ = step_cap != 0 ? step_cap : 20 * total;
  if (e.step_cap_ < total)
    return bad(fmt::format("the step cap {} is below the {} steps of a shortest episode", e.step_cap_, total));
  e.info_.assign(e.classes_ * kLowStates, LowInfo{});
  for (std::size_t c = 0; c < e.classes_; ++c) {
    const auto& r = *recipes[c];
    // Low state = kLowDefault or low_state_after(last applied action): progress in the chain.
    std::uint8_t s = kLowDefault;
    bool holding = false;
    for (std::size_t k = 0; k <= r.size(); ++k) {
      LowInfo& i = e.info_[c * kLowStates + s];
      i.holding = holding;
      for (Action a : kAllActions)
        if (action_allowed(a, holding)) i.legal = static_cast<std::uint8_t>(i.legal | (1U << static_cast<unsigned>(a)));
      if (k == r.size()) {
        i.next = kNoAction;
        break;
      }
      i.next = static_cast<std::uint8_t>(r[k]);
      i.after = low_state_after(r[k]);
      i.finishes = k + 1 == r.size();
      if (r[k] == Action::Grasp) holding = true;
      if (r[k] == Action::Release) holding = false;
      s = i.after;
    }
  }
  e.costed_ = assembly.costs.present;
  e.estimates_ = CostModel(assembly);
  e.use_truth(e.estimates_);
  return e;
}

void Environment::draw_true_costs(std::uint64_t seed) { use_truth(estimates_.drawn(seed)); }

void Environment::use_truth(CostModel truth) {
  truth_ = std::move(truth);
  failure_.assign(parts_, 0);
  if (!costed_) return;
  for (Action a : kAllActions) seconds_[static_cast<std::size_t>(a)] = truth_.action(a);
  for (std::size_t t = 0; t < parts_; ++t) failure_[t] = probability_threshold(truth_.failure(static_cast<PartIndex>(t)));
}

CostModel simulated_costs(const Assembly& assembly, std::uint64_t seed) {
  CostModel m(assembly);
  return assembly.costs.present && assembly.costs.noise > 0.0 ? m.drawn(seed) : m;
}

std::vector<Constraint> reference_constraints(const Assembly& assembly) {
  std::vector<Constraint> out;
  for (std::size_t i = 0; i + 1 < assembly.reference.size(); ++i) {
    Constraint c;
    c.level = Constraint::Level::Part;
    c.before = assembly.reference[i];
    c.after = assembly.reference[i + 1];
    out.push_back(c);
  }
  return out;
}

std::vector<Constraint> physical_constraints(const Assembly& assembly) {
  std::vector<Constraint> out;
  for (const auto& p : assembly.physical) {
    Constraint c;
    c.level = Constraint::Level::Part;
    c.before = p.before;
    c.after = p.after;
    out.push_back(c);
  }
  return out;
}

}  // namespace heed::learn
