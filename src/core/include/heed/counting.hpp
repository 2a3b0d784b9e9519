#pragma once
// Counting the part sequences (linear extensions) consistent with a precedence relation.
#include <atomic>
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
    Exact,        ///< `digits` is the exact number (and `value`, when it fits 128 bits)
    Estimate,     ///< too many partial orders to enumerate: a seeded Monte Carlo estimate, ±rel_error
    UpperBound,   ///< no samples allowed (CountOptions::max_samples == 0): between `lower` and `approx`
  };
  Kind kind = Kind::Exact;
  u128 value = 0;      ///< when exact and `!big`
  bool big = false;    ///< exact, but beyond 128 bits: only `digits` holds it
  std::string digits = "0";  ///< when exact: its decimal digits, however many
  double approx = 0;   ///< the value, a rounding of it, the estimate or the bound (inf beyond a double)
  double log10 = 0;    ///< log10 of approx, also where approx is beyond a double
  double rel_error = 0;  ///< an estimate's 95% confidence half-width, relative (0.05 is ±5%)
  double lower_log10 = 0;  ///< an upper bound's proven lower bound, log10
  std::size_t samples = 0;  ///< random sequences drawn for an estimate
  std::size_t states = 0;  ///< sets of parts counted by the exact recursion (and the dense programme)
  /// CountOptions::cancel was set while counting: the other fields mean nothing.
  bool cancelled = false;

  bool exact() const { return kind == Kind::Exact; }
  bool fits_u128() const { return exact() && !big; }
  bool fits_u64() const { return fits_u128() && value <= UINT64_MAX; }
  /// "840", "1.234e+1103 (exact, 1104 digits)", "≈ 1.03e+103, ±5% at 95% confidence", or
  /// "at most 3.1e+25 ...".
  std::string text() const;
};

/// "1.034e+1103": a number given by its log10, in scientific notation with `digits` significant digits.
std::string scientific(double log10_value, int digits = 4);

struct CountOptions {
  /// Exact counting counts at most this many sets of parts (subproblems of the recursion), so
  /// that a count that cannot finish gives way to an estimate quickly. A budget of work, not
  /// of time: the same input gives the same answer.
  std::size_t max_states = 400'000;
  /// The estimate (docs/design.md, "Counting"): random sequences are drawn, as many as a
  /// pilot run says are needed for a 95% confidence interval within ±target_rel_error, but at
  /// most max_samples (then the interval says how wide it is).
  double target_rel_error = 0.05;
  std::size_t max_samples = 200'000;
  /// ... and at most this many placements in all (samples x parts), so that a large assembly
  /// is estimated in bounded work (with a wider interval, which the count states).
  std::size_t max_sample_steps = 20'000'000;
  std::uint64_t seed = 1;  ///< of the estimate's random engine: the same seed, the same estimate
  /// When set (by another thread) the count stops soon and comes back `cancelled`. Cancelling
  /// only discards work: a count that is not cancelled is the same as without this.
  const std::atomic<bool>* cancel = nullptr;
};

/// Counts the sequences of `n` parts in which every part comes after all of pred[part].
/// Exact, in integers of any size, by recursion over sets of parts that splits every subproblem
/// into what it decomposes into (parts before or after all others, independent components;
/// Kangas et al. 2016); a piece beyond the work budget is estimated by sequential importance
/// sampling (docs/design.md, "Counting").
SequenceCount count_sequences(const std::vector<PartSet>& pred, CountOptions opt = {});

/// Counts for a knowledge base: advice only, or advice together with physical precedence.
SequenceCount count_sequences(const KnowledgeBase& kb, bool with_physical, CountOptions opt = {});

/// a - b, exactly, when both are exact counts (and a >= b); otherwise nothing.
std::optional<SequenceCount> exact_difference(const SequenceCount& a, const SequenceCount& b);

/// One sequence consistent with pred (smallest index first), or nullopt on a cycle.
std::optional<std::vector<PartIndex>> topological_sequence(const std::vector<PartSet>& pred);

}  // namespace heed
