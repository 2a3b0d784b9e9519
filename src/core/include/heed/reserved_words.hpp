#pragma once
// The words that give an advice sentence its structure ("the red pegs before the shaft",
// "start with a yellow block", "the lever last"). An assembly's colours, names, plurals and
// synonyms must not use them, or a sentence could not tell a part from the grammar: the
// assembly loader refuses such a file. One list, here, for the loader and the grammar.
#include <algorithm>
#include <array>
#include <string_view>

namespace heed {

inline constexpr std::array<std::string_view, 11> kReservedWords = {
    "after", "and", "before", "except", "first", "last", "not", "or", "then", "until", "with"};

/// Is `word` (one lower-case word) a reserved word of the advice grammar?
constexpr bool is_reserved_word(std::string_view word) {
  return std::find(kReservedWords.begin(), kReservedWords.end(), word) != kReservedWords.end();
}

}  // namespace heed
