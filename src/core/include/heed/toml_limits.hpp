#pragma once
// What toml++ is never handed (docs/assemblies.md, "Limits"): toml++ reads a dotted key and a
// nesting of arrays and inline tables by recursion, and a key of 40,000 components took about
// 30,000 frames and crashed heed. A small linear scan of the text, which knows strings and
// comments, refuses such a text first, with the line and column of the key or the bracket.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "heed/diagnostic.hpp"

namespace heed {

/// The most components of a dotted key (`a.b.c` has 3) in any TOML text heed reads; an
/// assembly file needs 2 (`costs.durations`).
inline constexpr std::size_t kMaxTomlKeyComponents = 32;
/// The deepest nesting of arrays and inline tables; an assembly file needs 2
/// (`physical.precedence`). Table headers (`[a]`, `[[a]]`) count while they are open.
inline constexpr std::size_t kMaxTomlNesting = 32;

/// The first dotted key or nesting beyond the limits in `text` (line and column counted in
/// characters, as toml++ counts them), or nothing. Linear in the text, no recursion, no
/// allocation. Does not check the rest of TOML: that is toml++'s job.
std::optional<Diagnostic> check_toml_limits(std::string_view text, const std::string& source);

}  // namespace heed
