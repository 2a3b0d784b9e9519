#pragma once
// A one-line chart of values in [0, 1] with Unicode block elements.
#include <algorithm>
#include <string>
#include <vector>

namespace heed::repl {

inline std::string sparkline(const std::vector<double>& values) {
  static const char* const kBlocks[] = {"\u2581", "\u2582", "\u2583", "\u2584", "\u2585", "\u2586", "\u2587", "\u2588"};
  std::string out;
  for (double v : values) {
    const double c = std::clamp(v, 0.0, 1.0);
    out += kBlocks[std::min<std::size_t>(7, static_cast<std::size_t>(c * 8.0))];
  }
  return out;
}

}  // namespace heed::repl
