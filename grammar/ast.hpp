#pragma once
// The abstract syntax of one advice sentence, as the Spirit X3 grammar produces it. Plain
// structs (no Spirit types), so that the semantics (semantics.cpp) and the tests need no X3.
// References keep the byte offsets of their words in the normalised sentence, so that
// messages can point at them.
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "heed/assembly.hpp"

namespace heed::grammar::ast {

/// The determiner or quantifier of a reference.
enum class Det : std::uint8_t {
  None,   ///< a bare colour or name ("yellow", "round pegs")
  A,      ///< a, an, one
  The,    ///< the
  All,    ///< all, every, each, all the
  Both,   ///< both (all, and there must be two)
  Other,     ///< the other, the remaining, other, remaining, another
  AllOther,  ///< every other, all other, all the other, all remaining, the rest of the
};

/// A noun: a part name or synonym of the assembly (kind >= 0), a generic noun such as
/// "part", "objects" (kind == kGeneric), the pronoun "one"/"ones" (kind == kOne: "the other
/// one" refers back to the kind named before it), or none (kind == kNone).
inline constexpr int kGeneric = -1;
inline constexpr int kNone = -2;
inline constexpr int kOne = -3;
struct Noun {
  int kind = kNone;
  bool plural = false;
};

struct Ref {
  std::size_t begin = 0;  ///< offset of its first word in the normalised text
  Det det = Det::None;
  unsigned number = 0;    ///< a numeral ("two", "3"), 0 when none
  std::string adjective;  ///< an instance adjective ("top" in "the top plate"), empty when none
  std::vector<int> colours;  ///< indices into the vocabulary's colours
  Noun noun;
  std::size_t end = 0;    ///< offset just past its last word
  int pronoun = 0;        ///< 1: it, that, this; 2: them, both (resolved against the context)
  bool excluded = false;  ///< after "except": parts taken out of the rest of its side
};
using RefList = std::vector<Ref>;

enum class Rel : std::uint8_t { Before, After };

/// "X before Y", "Y after X", "don't place X before Y", "X must not go before Y".
struct Precedence {
  bool negated_front = false;  ///< don't / do not / never (at the front)
  RefList lhs;
  bool negated_mid = false;    ///< must not / should never (between subject and relation)
  Rel rel = Rel::Before;
  RefList rhs;
};

/// "Before Y, (place) X" and "After X, (place) Y": rel applies to subject relative to anchor.
struct Fronted {
  bool negated = false;  ///< "not before the lever (do) the round pegs"
  Rel rel = Rel::Before;
  RefList anchor;
  RefList subject;
  bool then_first = false;  ///< "once the bottom plate is down, the square pegs first"
};

/// "start with X", "X first", "first X", "the first part is X" (last == false) and the same
/// for the end.
struct Edge {
  bool last = false;
  RefList refs;
};

/// A chain: "X then Y then Z", "first X, then Y, and finally Z", "X, Y and Z in that order",
/// "begin with X, then Y" (pinned_start: the head also binds the first part).
struct Chain {
  bool pinned_start = false;
  bool listed = false;  ///< "X, Y and Z in that order": every reference (and colour) is an item
  std::vector<RefList> items;
};

/// "X and Y in any order", "the order of X and Y does not matter".
struct AnyOrder {
  RefList refs;
};

/// Action level: "position the part before assembling it", "always position before assembling".
/// p rel q on every part of refs (all parts when refs is empty).
struct ActionOrder {
  bool negated = false;
  Action p = Action::Grasp;
  RefList refs;
  Rel rel = Rel::Before;
  Action q = Action::Grasp;
};

/// "the spacer between the blue pegs and the shaft": after < subject < before.
struct Between {
  RefList subject;
  RefList after;
  RefList before;
};

/// "the same goes for the square pegs": the previous line's relation with these parts as its
/// subject.
struct Same {
  RefList refs;
};

/// "next, the shaft", "then the two blue pegs", "bearings next": these parts after the end of
/// the previous line.
struct FollowUp {
  RefList refs;
};

/// Where a clause starts (offset in the normalised text) and what it says.
using ClauseBody = std::variant<Precedence, Fronted, Edge, Chain, AnyOrder, ActionOrder, Between, Same, FollowUp>;
struct Clause {
  std::size_t begin = 0;
  std::size_t end = 0;
  ClauseBody body;
};

struct Sentence {
  std::vector<Clause> clauses;
};

}  // namespace heed::grammar::ast
