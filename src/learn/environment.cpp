#include "heed/learn/environment.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace heed::learn {

Expected<Environment> Environment::create(const Assembly& assembly, std::uint32_t step_cap) {
  auto bad = [&](std::string msg) { return Diagnostic{assembly.source, 0, 0, std::move(msg)}; };
  if (assembly.parts.empty()) return bad("the assembly has no parts");
  if (assembly.parts.size() > kMaxParts)
    return bad(fmt::format("the assembly has {} parts; the learner supports at most {}", assembly.parts.size(), kMaxParts));
  Environment e;
  e.parts_ = assembly.parts.size();
  e.all_ = assembly.all();
  std::vector<const std::vector<Action>*> recipes;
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
    auto it = std::find_if(recipes.begin(), recipes.end(), [&](const auto* q) { return *q == r; });
    if (it == recipes.end()) {
      e.class_of_.push_back(static_cast<std::uint16_t>(recipes.size()));
      recipes.push_back(&r);
    } else {
      e.class_of_.push_back(static_cast<std::uint16_t>(it - recipes.begin()));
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
  return e;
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
