#include "heed/learn/hyperparameters.hpp"

#include <fmt/format.h>

#include "heed/ascii.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace heed::learn {

std::string_view to_string(Method m) {
  switch (m) {
    case Method::IrlPbrs: return "irl-pbrs";
    case Method::IrlFb: return "irl-fb";
    case Method::IrlFbws: return "irl-fbws";
    case Method::Improved: return "improved";
  }
  return "?";
}

std::optional<Method> parse_method(std::string_view name) {
  const std::string lower = ascii_lower(name);
  for (Method m : kAllMethods)
    if (lower == to_string(m)) return m;
  return std::nullopt;
}

std::optional<bool> parse_physics(std::string_view name) {
  const std::string lower = ascii_lower(name);
  if (lower == physics_name(true)) return true;
  if (lower == physics_name(false)) return false;
  return std::nullopt;
}

Expected<std::vector<Method>> parse_methods(std::string_view list) {
  std::vector<Method> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string_view item = list.substr(start, comma - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    auto m = parse_method(item);
    if (!m)
      return Diagnostic{"", 0, 0,
                        fmt::format("unknown method '{}' (expected irl-pbrs, irl-fb, irl-fbws or improved)", item)};
    if (std::find(out.begin(), out.end(), *m) == out.end()) out.push_back(*m);
    start = comma + 1;
  }
  return out;
}

std::optional<Diagnostic> validate(const Hyperparameters& h) {
  auto bad = [](std::string msg) { return Diagnostic{"", 0, 0, std::move(msg)}; };
  if (!(h.omega >= 0.5 && h.omega <= 1.0))
    return bad(fmt::format("omega must be in [0.5, 1] (alpha = 1/n^omega), got {}", h.omega));
  if (!(h.gamma > 0.0 && h.gamma <= 1.0)) return bad(fmt::format("gamma must be in (0, 1], got {}", h.gamma));
  if (!(h.epsilon >= 0.0 && h.epsilon <= 1.0)) return bad(fmt::format("epsilon must be in [0, 1], got {}", h.epsilon));
  if (!(h.weight > 0.0 && std::isfinite(h.weight)))
    return bad(fmt::format("the constraint weight w must be positive and finite, got {}", h.weight));
  if (!(h.feedback > 0.0 && std::isfinite(h.feedback)))
    return bad(fmt::format("the feedback penalty must be positive and finite, got {}", h.feedback));
  if (h.step_cap > 100'000'000U) return bad(fmt::format("the step cap must be at most 100000000, got {}", h.step_cap));
  return std::nullopt;
}

}  // namespace heed::learn
