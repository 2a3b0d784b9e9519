#pragma once
// A sequence count in JSON output (heed info, heed translate, the REPL's --json): the number
// and, next to it, its kind. Header-only: only the JSON-writing layers include it.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "heed/counting.hpp"

namespace heed {

/// "exact", "approximate" or "upper_bound".
inline const char* count_kind(const SequenceCount& c) {
  switch (c.kind) {
    case SequenceCount::Kind::Exact: return "exact";
    case SequenceCount::Kind::Approximate: return "approximate";
    case SequenceCount::Kind::UpperBound: return "upper_bound";
  }
  return "";
}

/// Sets j[key] to the count and j[key + "_kind"] to its kind. An exact count is exact: a JSON
/// integer up to 2^53 (what every JSON reader holds exactly), above it a string of digits.
/// An approximate count or an upper bound is a number (a double).
inline void put_count(nlohmann::json& j, const std::string& key, const SequenceCount& c) {
  constexpr u128 kExactInJson = u128{1} << 53;
  if (!c.exact()) j[key] = c.approx;
  else if (c.value <= kExactInJson) j[key] = static_cast<std::uint64_t>(c.value);
  else j[key] = to_decimal(c.value);
  j[key + "_kind"] = count_kind(c);
}

}  // namespace heed
