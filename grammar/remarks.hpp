#pragma once
// Remarks after the advice: "The wheel must never come before the brake saddle, this is
// important", "Yellow goes last. There's no other way about it", "never put the heat sink on
// before the chip thats gonna wreck it". Plain C++.
#include <cstddef>
#include <vector>

#include "front.hpp"

namespace heed::grammar {

/// The offsets in `sentence.text` of the ',' and ';' after which the rest of the sentence is a
/// remark, latest first: the rest names no part or colour of the assembly and has no word that
/// orders, frees, conditions or hedges ("before", "last" other than "last week", "or",
/// "either", "matter", "unless", "only", "if", "once", "prefer"), no word Heed does not know
/// (it could be a misspelt part), and is no lone "no". `lexed` is the sentence `sentence`
/// was made from.
std::vector<std::size_t> remark_boundaries(const Normalised& sentence, const Lexed& lexed, const Vocabulary& vocabulary);

/// The offsets in `sentence.text` of the ',' and ';' after which the rest only says that the
/// advice before it is a wish ("This is not a hard requirement", "but it is not essential",
/// "but this is only a preference and not a strict rule"), latest first.
std::vector<std::size_t> softening_boundaries(const Normalised& sentence, const Lexed& lexed);

/// The sentence up to the separator at `at` (an offset remark_boundaries() or
/// sentence_boundaries() gave).
Normalised before_separator(const Normalised& sentence, std::size_t at);

/// The offsets in `sentence.text` of its ';' (a full stop, '!' or '?' inside the line), latest
/// first.
std::vector<std::size_t> sentence_boundaries(const Normalised& sentence);

/// The sentence after the separator at `at` (its original_slice() is what it says).
Normalised after_separator(const Normalised& sentence, std::size_t at);

}  // namespace heed::grammar
