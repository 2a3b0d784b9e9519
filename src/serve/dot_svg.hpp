#pragma once
// Graphviz DOT to SVG with the `dot` program: started without a shell (posix_spawnp, the
// DOT on its standard input), with every other descriptor closed, a deadline and a cap on
// what it may write.
#include <chrono>
#include <string>

#include "heed/diagnostic.hpp"

namespace heed::serve {

struct DotLimits {
  std::chrono::milliseconds deadline{10000};  ///< then dot is killed
  std::size_t max_output = 8u << 20;          ///< bytes of SVG (or of messages) at most
};

/// The SVG that `dot -Tsvg` makes of `dot_text`, or why there is none (dot missing,
/// failed, too slow, too much output).
Expected<std::string> render_svg(const std::string& dot_text, DotLimits limits = {});

}  // namespace heed::serve
