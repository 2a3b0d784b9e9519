#pragma once
// Statements of freedom that the grammar cannot parse as a whole: "the two identical shelf
// boards, order between them doesn't matter", "for the nuts I have no preference, take them how
// you want", "whether the U bend comes before the tap or after it, not important". Plain C++.
#include <optional>

#include "front.hpp"

namespace heed::grammar {

/// When a sentence the grammar could not parse says only that an order does not matter (a
/// freedom word such as "doesn't matter", "either order", "no preference", or "before or
/// after" itself) and nothing that orders, negates or conditions ("after", "first", "not",
/// "except", "or" elsewhere): the sentence as the grammar's freedom, "REF and REF anyorder"
/// with the parts it names (a pronoun only when it names no part), or "anyorder" alone when it
/// names none. Otherwise nothing: the sentence is refused as before.
std::optional<Normalised> freedom_statement(const Normalised& sentence, const Vocabulary& vocabulary);

}  // namespace heed::grammar
