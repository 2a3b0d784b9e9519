#pragma once
// Number agreement in messages: "1 run", "2 runs", "1 episode per second".
#include <fmt/format.h>

#include <string>
#include <string_view>

namespace heed {

/// "1 run", "30 runs": n and the noun, plural (by adding "s", or `plural`) unless n is 1.
template <class N>
std::string counted(N n, std::string_view noun, std::string_view plural = {}) {
  if (n == N{1}) return fmt::format("{} {}", n, noun);
  if (!plural.empty()) return fmt::format("{} {}", n, plural);
  return fmt::format("{} {}s", n, noun);
}

}  // namespace heed
