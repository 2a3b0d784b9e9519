#pragma once
// Action selection: greedy with ties broken by a fixed order (the lowest index: assembly
// declaration order for parts, Action enum order for primitives: the paper's "ordered GLIE"),
// and epsilon-greedy exploration drawing from the run's one engine.
#include <bit>
#include <cstdint>
#include <type_traits>

#include "rng.hpp"
#include "heed/partset.hpp"

namespace heed::learn {

/// Index of the largest value among the members of `mask` (bits); the first one on ties.
/// `value(i)` gives the value of i. mask must not be empty.
template <class Mask, class Value>
constexpr std::size_t argmax_ordered(const Mask& mask, Value&& value) {
  std::size_t best = 0;
  double best_v = 0.0;
  bool first = true;
  auto visit = [&](std::size_t i) {
    const double v = value(i);
    if (first || v > best_v) {
      best = i;
      best_v = v;
      first = false;
    }
  };
  if constexpr (std::is_same_v<Mask, PartSet>) {
    mask.for_each(visit);
  } else {
    auto bits = static_cast<std::uint64_t>(mask);
    while (bits != 0) {
      visit(static_cast<std::size_t>(std::countr_zero(bits)));
      bits &= bits - 1;
    }
  }
  return best;
}

/// The k-th member (0-based, increasing order) of a mask.
inline std::size_t nth_member(std::uint64_t bits, std::uint32_t k) {
  for (; k > 0; --k) bits &= bits - 1;
  return static_cast<std::size_t>(std::countr_zero(bits));
}
inline std::size_t nth_member(const PartSet& s, std::uint32_t k) {
  for (std::size_t w = 0; w < PartSet::kWords; ++w) {
    const auto in_word = static_cast<std::uint32_t>(std::popcount(s.word(w)));
    if (k < in_word) return 64 * w + nth_member(s.word(w), k);
    k -= in_word;
  }
  return kMaxParts;  // k >= the number of members: no such member
}
inline std::uint32_t member_count(std::uint64_t bits) { return static_cast<std::uint32_t>(std::popcount(bits)); }
inline std::uint32_t member_count(const PartSet& s) { return static_cast<std::uint32_t>(s.size()); }

/// Epsilon-greedy: explore with probability epsilon (one draw per decision), then pick
/// uniformly among the allowed actions; epsilon = 0 is the Greedy Action Selector.
class EpsilonGreedy {
 public:
  constexpr EpsilonGreedy() = default;
  explicit constexpr EpsilonGreedy(double epsilon) : threshold_(probability_threshold(epsilon)) {}
  bool explore(Rng& rng) const { return threshold_ != 0 && rng.chance(threshold_); }
  template <class Mask, class Value>
  std::size_t select(const Mask& mask, Value&& value, Rng& rng) const {
    return select_known(mask, [&] { return argmax_ordered(mask, value); }, rng);
  }
  /// As select(), with the greedy choice given by `greedy()` (e.g. a cached argmax): the
  /// same draws from the engine.
  template <class Mask, class Greedy>
  std::size_t select_known(const Mask& mask, Greedy&& greedy, Rng& rng) const {
    if (explore(rng)) return nth_member(mask, rng.below(member_count(mask)));
    return greedy();
  }

 private:
  std::uint64_t threshold_ = 0;
};

}  // namespace heed::learn
