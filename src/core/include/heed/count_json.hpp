#pragma once
// A sequence count in JSON output (heed info, heed translate, the REPL's --json): the number
// and, next to it, its kind. Header-only: only the JSON-writing layers include it.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <string>

#include "heed/counting.hpp"

namespace heed {

/// "exact", "estimate" or "upper_bound".
inline const char* count_kind(const SequenceCount& c) {
  switch (c.kind) {
    case SequenceCount::Kind::Exact: return "exact";
    case SequenceCount::Kind::Estimate: return "estimate";
    case SequenceCount::Kind::UpperBound: return "upper_bound";
  }
  return "";
}

/// A number given by its log10: a JSON number while a double holds it, else a string
/// ("1.03412e+1103").
inline nlohmann::json json_of_log10(double log10_value) {
  if (log10_value < 300) return std::pow(10.0, log10_value);
  return scientific(log10_value, 6);
}

/// Sets j[key] to the count and j[key + "_kind"] to its kind. An exact count is exact: a JSON
/// integer up to 2^53 (what every JSON reader holds exactly), above it a string of all its
/// digits (with its log10 in j[key + "_log10"]).
/// Any other count is a number (a double; beyond a double's range, a string in scientific
/// notation), with its log10 in j[key + "_log10"]. An estimate also has its 95% confidence
/// interval (j[key + "_interval"], low and high), the relative half-width
/// (j[key + "_rel_error"]) and the random sequences drawn (j[key + "_samples"]); an upper bound
/// its proven lower bound (j[key + "_lower"]).
inline void put_count(nlohmann::json& j, const std::string& key, const SequenceCount& c) {
  constexpr u128 kExactInJson = u128{1} << 53;
  if (c.exact()) {
    if (c.fits_u128() && c.value <= kExactInJson) {
      j[key] = static_cast<std::uint64_t>(c.value);
    } else {
      j[key] = c.digits;
      j[key + "_log10"] = c.log10;
    }
  } else {
    j[key] = json_of_log10(c.log10);
    j[key + "_log10"] = c.log10;
  }
  j[key + "_kind"] = count_kind(c);
  if (c.kind == SequenceCount::Kind::Estimate) {
    const double low = c.rel_error < 1 ? c.log10 + std::log10(1 - c.rel_error) : -INFINITY;
    j[key + "_interval"] = {low == -INFINITY ? nlohmann::json(0) : json_of_log10(low),
                            json_of_log10(c.log10 + std::log10(1 + c.rel_error))};
    j[key + "_rel_error"] = c.rel_error;
    j[key + "_samples"] = c.samples;
  } else if (c.kind == SequenceCount::Kind::UpperBound) {
    j[key + "_lower"] = json_of_log10(c.lower_log10);
  }
}

}  // namespace heed
