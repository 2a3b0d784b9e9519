#pragma once
// Counting the part sequences (linear extensions) consistent with a precedence relation.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "heed/constraints.hpp"
#include "heed/partset.hpp"

namespace heed {

__extension__ using u128 = unsigned __int128;

std::string to_decimal(u128 value);

struct SequenceCount {
  enum class Kind : std::uint8_t {
    Exact,        ///< `value` is the exact number
    Approximate,  ///< exact count overflowed 128 bits; `approx` is the dynamic programme in long double
    UpperBound,   ///< too many partial orders to enumerate; `approx` is a proven upper bound
  };
  Kind kind = Kind::Exact;
  u128 value = 0;      ///< when exact
  double approx = 0;   ///< always set: the value, a rounding of it, or the bound
  std::size_t states = 0;  ///< downsets visited by the dynamic programme

  bool exact() const { return kind == Kind::Exact; }
  bool fits_u64() const { return exact() && value <= UINT64_MAX; }
  /// "840", "about 1.2e+40", or "at most 3.1e+25 (upper bound: ...)".
  std::string text() const;
};

struct CountOptions {
  /// Exact dynamic programming visits at most this many downsets (order ideals) per layer.
  std::size_t max_states_per_layer = 4'000'000;
};

/// Counts the sequences of `n` parts in which every part comes after all of pred[part].
/// Exact by dynamic programming over the reachable downsets (at least 25 parts fit in the
/// default limit whatever the constraints); beyond the limit an upper bound, labelled so.
SequenceCount count_sequences(const std::vector<PartSet>& pred, CountOptions opt = {});

/// Counts for a knowledge base: advice only, or advice together with physical precedence.
SequenceCount count_sequences(const KnowledgeBase& kb, bool with_physical, CountOptions opt = {});

/// One sequence consistent with pred (smallest index first), or nullopt on a cycle.
std::optional<std::vector<PartIndex>> topological_sequence(const std::vector<PartSet>& pred);

}  // namespace heed
