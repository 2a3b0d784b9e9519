#include "heed/potential.hpp"

#include <algorithm>
#include <cmath>

namespace heed {

Potential::Potential(const Assembly& assembly, const std::vector<Constraint>& constraints) {
  compile(assembly, constraints);
}

void Potential::compile(const Assembly& assembly, const std::vector<Constraint>& constraints) {
  parts_ = assembly.size();
  required_before_.assign(parts_, PartSet{});
  std::vector<std::vector<std::pair<PartIndex, double>>> by_after(parts_), by_before(parts_);
  for (const auto& c : constraints) {
    if (c.level != Constraint::Level::Part) continue;
    before_.push_back(c.before);
    after_.push_back(c.after);
    weight_.push_back(c.weight);
    by_after[c.after].emplace_back(c.before, c.weight);
    by_before[c.before].emplace_back(c.after, c.weight);
    required_before_[c.after].insert(c.before);
  }
  auto flatten = [&](const auto& lists, std::vector<std::uint32_t>& off, std::vector<PartIndex>& part,
                     std::vector<double>& w) {
    off.assign(1, 0);
    for (const auto& l : lists) {
      for (auto [p, wt] : l) {
        part.push_back(p);
        w.push_back(wt);
      }
      off.push_back(static_cast<std::uint32_t>(part.size()));
    }
  };
  flatten(by_after, by_after_offset_, by_after_part_, by_after_weight_);
  flatten(by_before, by_before_offset_, by_before_part_, by_before_weight_);

  // Fast path of newly_violated*: x's constraints name distinct earlier parts and share one
  // weight u that is a multiple of 2^-16 below 2^20 in magnitude. Every partial sum of k < 2^16
  // copies of u is then a multiple of 2^-16 below 2^36, exact in a double, so count * u equals
  // the sum in list order bit for bit.
  uniform_.assign(parts_, 0);
  uniform_weight_.assign(parts_, 0.0);
  for (std::size_t x = 0; x < parts_; ++x) {
    const auto& l = by_after[x];
    if (l.size() >= (1U << 16)) continue;
    const double u = l.empty() ? 1.0 : l.front().second;
    const double scaled = u * 65536.0;
    bool ok = u > 0.0 && u < 1048576.0 && scaled == std::floor(scaled);
    PartSet seen;
    for (auto [a, wt] : l) {
      if (wt != u || seen.contains(a)) ok = false;
      seen.insert(a);
    }
    uniform_[x] = ok ? 1 : 0;
    uniform_weight_[x] = u;
  }

  // Low level: applied(part, state) = the recipe prefix up to the state's action.
  low_phi_.assign(parts_ * kLowStates, 0.0);
  low_action_phi_.assign(parts_ * kLowStates * kActionCount, 0.0);
  for (const auto& c : constraints) {
    if (c.level != Constraint::Level::Action) continue;
    has_action_constraints_ = true;
    const auto& recipe = assembly.parts[c.part].recipe;
    for (std::uint8_t low = 0; low < kLowStates; ++low) {
      // actions applied so far in this state
      std::array<bool, kActionCount> applied{};
      if (low != kLowDefault) {
        const Action last = static_cast<Action>(low - 1);
        for (Action a : recipe) {
          applied[static_cast<std::size_t>(a)] = true;
          if (a == last) break;
        }
      }
      const bool p_done = applied[static_cast<std::size_t>(c.p)];
      const bool q_done = applied[static_cast<std::size_t>(c.q)];
      if (q_done && !p_done) low_phi_[c.part * kLowStates + low] -= c.weight;
      if (!p_done) low_action_phi_[(c.part * kLowStates + low) * kActionCount + static_cast<std::size_t>(c.q)] -= c.weight;
    }
  }
}

double Potential::phi(const PartSet& finished) const {
  double phi = 0.0;
  for (std::size_t i = 0; i < before_.size(); ++i)
    if (finished.contains(after_[i]) && !finished.contains(before_[i])) phi -= weight_[i];
  return phi;
}

std::size_t Potential::violated(const PartSet& finished) const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < before_.size(); ++i)
    if (finished.contains(after_[i]) && !finished.contains(before_[i])) ++n;
  return n;
}

double Potential::newly_violated_weight_slow(const PartSet& finished, PartIndex x) const {
  double w = 0.0;
  for (auto i = by_after_offset_[x]; i < by_after_offset_[x + 1]; ++i)
    if (!finished.contains(by_after_part_[i])) w += by_after_weight_[i];
  return w;
}

std::size_t Potential::newly_violated_slow(const PartSet& finished, PartIndex x) const {
  std::size_t n = 0;
  for (auto i = by_after_offset_[x]; i < by_after_offset_[x + 1]; ++i)
    if (!finished.contains(by_after_part_[i])) ++n;
  return n;
}

double Potential::delta_finish(const PartSet& finished, PartIndex x) const {
  // newly violated: before(a, x) with a unfinished; resolved: before(x, b) with b finished.
  double resolved = 0.0;
  for (auto i = by_before_offset_[x]; i < by_before_offset_[x + 1]; ++i)
    if (finished.contains(by_before_part_[i])) resolved += by_before_weight_[i];
  return resolved - newly_violated_weight(finished, x);
}

}  // namespace heed
