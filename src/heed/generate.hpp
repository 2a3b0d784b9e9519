#pragma once
// Random assemblies for scaling tests: a random physical precedence DAG over parts of a few
// kinds (colour and part name), several parts per kind.
#include <cstdint>

#include "heed/assembly.hpp"

namespace heed {

struct GenerateOptions {
  std::size_t parts = 20;
  std::size_t kinds = 5;
  std::uint64_t seed = 1;
  /// Expected number of physical precedence relations per part (before transitive reduction).
  double relations_per_part = 1.0;
};

/// Deterministic for a given seed. Fails on out-of-range sizes.
Expected<Assembly> generate_assembly(const GenerateOptions& opt);

}  // namespace heed
