#pragma once
// Random assemblies for scaling tests: a random physical precedence DAG over parts of a few
// kinds (colour and part name), several parts per kind.
#include <cstdint>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"

namespace heed {

/// Distinct kinds (colour and part name pairs) a generated assembly can have.
inline constexpr std::size_t kMaxGeneratedKinds = 192;

struct GenerateOptions {
  std::size_t parts = 20;
  std::size_t kinds = 5;
  std::uint64_t seed = 1;
  /// Expected number of physical precedence relations per part (before transitive reduction).
  double relations_per_part = 1.0;
  /// Also a cost model ([costs]): one of three tools and one feeder per kind, insertions that
  /// fail now and then, the durations of cranfield-cell.toml. Drawn from its own engine, so
  /// the rest of the assembly is the same with or without costs.
  bool costs = false;
};

/// Deterministic for a given seed. Fails on out-of-range sizes.
Expected<Assembly> generate_assembly(const GenerateOptions& opt);

struct AdviceOptions {
  /// Constraints per part: round(per_part x parts), at most every pair.
  double per_part = 1.5;
  std::uint64_t seed = 1;
  double weight = kDefaultWeight;
};

/// Realistic consistent advice from a worker who knows the hidden build order
/// (`assembly.reference`, which must name every part): distinct part-level constraints
/// before(order[i], order[j]) with i < j, mostly between nearby positions (the span j - i is
/// 1 with probability 1/2, 2 with 1/4, ...), so that the build order satisfies all of them.
/// In the order drawn; deterministic for a seed. Fails without a complete reference order.
Expected<std::vector<Constraint>> generate_advice(const Assembly& assembly, const AdviceOptions& opt = {});

}  // namespace heed
