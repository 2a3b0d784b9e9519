#pragma once
// The potential function of the paper (eq. 7-8), compiled from the knowledge base into flat
// arrays so that evaluating it on a learning step allocates nothing.
#include <array>
#include <cstdint>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/partset.hpp"

namespace heed {

/// Low-level state of the part in hand: nothing applied yet, or the last applied action.
/// With a recipe that is a chain of distinct actions this is the progress through the recipe.
inline constexpr std::size_t kLowStates = kActionCount + 1;
inline constexpr std::uint8_t kLowDefault = 0;
constexpr std::uint8_t low_state_after(Action a) { return static_cast<std::uint8_t>(a) + 1; }

class Potential {
 public:
  Potential() = default;
  /// Compiles an explicit constraint list (used by tests and the simulated human).
  Potential(const Assembly& assembly, const std::vector<Constraint>& constraints);

  std::size_t parts() const { return parts_; }
  std::size_t part_constraints() const { return before_.size(); }
  bool empty() const { return before_.empty() && !has_action_constraints_; }
  bool has_action_constraints() const { return has_action_constraints_; }

  // ---- top level: the state is the set of finished parts ----
  /// eval(c, s) summed: -sum w over before(a, b) with b finished and a not.
  double phi(const PartSet& finished) const;
  /// Number of part-level constraints violated in `finished`.
  std::size_t violated(const PartSet& finished) const;
  /// Change of phi() when part x becomes finished in state `finished` (x not in it).
  double delta_finish(const PartSet& finished, PartIndex x) const;
  /// Weight of the constraints that finishing x now would newly violate (x before a
  /// required part): the "sticky" violations that never resolve once x is assembled.
  /// O(1) per word when x's constraints have distinct earlier parts and one common weight
  /// that sums exactly (dyadic, small): the result is then bit-identical to the sum in list
  /// order; otherwise the list is walked.
  double newly_violated_weight(const PartSet& finished, PartIndex x) const {
    if (uniform_[x]) {
      const std::uint32_t n = count_missing(required_before_[x], finished);
      return n == 0 ? 0.0 : static_cast<double>(n) * uniform_weight_[x];
    }
    return newly_violated_weight_slow(finished, x);
  }
  std::size_t newly_violated(const PartSet& finished, PartIndex x) const {
    if (uniform_[x]) return count_missing(required_before_[x], finished);
    return newly_violated_slow(finished, x);
  }
  /// Would finishing x in `finished` violate a part-level constraint?
  bool finishing_violates(const PartSet& finished, PartIndex x) const {
    return !required_before(x).subset_of(finished);
  }
  /// Parts that some constraint requires before x.
  const PartSet& required_before(PartIndex x) const { return required_before_[x]; }

  // ---- low level: the state is the last applied action on the part in hand ----
  /// Potential of part `part` in low-level state `low` (precomputed from its recipe).
  double phi_low(PartIndex part, std::uint8_t low) const { return low_phi_[part * kLowStates + low]; }
  bool low_violated(PartIndex part, std::uint8_t low) const { return low_phi_[part * kLowStates + low] < 0.0; }
  /// Look-ahead potential of attempting `a` on `part` in state `low`: -sum w of the action
  /// constraints before(p, a) whose p has not been applied yet (Wiewiora et al. 2003).
  double phi_low_action(PartIndex part, std::uint8_t low, Action a) const {
    return low_action_phi_[(part * kLowStates + low) * kActionCount + static_cast<std::size_t>(a)];
  }

 private:
  /// Members of `need` not in `have` (few on a learning step: clears bits one by one, which
  /// needs no popcnt instruction).
  static std::uint32_t count_missing(const PartSet& need, const PartSet& have) {
    std::uint32_t n = 0;
    for (std::size_t w = 0; w < need.words_in_use(); ++w)
      for (std::uint64_t b = need.word(w) & ~have.word(w); b != 0; b &= b - 1) ++n;
    return n;
  }
  double newly_violated_weight_slow(const PartSet& finished, PartIndex x) const;
  std::size_t newly_violated_slow(const PartSet& finished, PartIndex x) const;
  void compile(const Assembly& assembly, const std::vector<Constraint>& constraints);

  std::size_t parts_ = 0;
  // part level, as CSR by the later part: constraints before(a, b) grouped by b
  std::vector<std::uint32_t> by_after_offset_;  // size parts+1
  std::vector<PartIndex> by_after_part_;        // a
  std::vector<double> by_after_weight_;
  // grouped by the earlier part
  std::vector<std::uint32_t> by_before_offset_;
  std::vector<PartIndex> by_before_part_;       // b
  std::vector<double> by_before_weight_;
  std::vector<PartIndex> before_;  // flat lists for full evaluation
  std::vector<PartIndex> after_;
  std::vector<double> weight_;
  std::vector<PartSet> required_before_;
  std::vector<std::uint8_t> uniform_;    // per part: the fast path of newly_violated* applies
  std::vector<double> uniform_weight_;   // the common weight of x's constraints
  // low level
  bool has_action_constraints_ = false;
  std::vector<double> low_phi_;         // parts * kLowStates
  std::vector<double> low_action_phi_;  // parts * kLowStates * kActionCount
};

}  // namespace heed
