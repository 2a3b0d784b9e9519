#pragma once
// How far apart two words are: the typo reader of the grammar and the REPL's "did you mean"
// for a mistyped command both measure it this way.
#include <cstddef>
#include <string_view>

namespace heed {

/// Optimal string alignment distance: insertions, deletions, substitutions and transpositions
/// of adjacent characters, each counting 1, no substring edited twice ("ca" to "abc" is 3).
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace heed
