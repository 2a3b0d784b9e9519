#include "vocabulary.hpp"

#include <algorithm>

namespace heed::detail {

std::size_t VocabularyIndex::other_kind(const First& first, std::size_t other, std::size_t kind) {
  ++probes_;
  if (first.index == kNone) return kNone;
  if (first.kind != kind) return first.index;
  ++probes_;
  return other;  // the first of another kind than `first`'s, which is `kind`
}

void VocabularyIndex::record(First& first, std::size_t& other, std::size_t kind, std::size_t index) {
  if (first.index == kNone) first = {index, kind};
  else if (other == kNone && first.kind != kind) other = index;
}

std::optional<std::size_t> VocabularyIndex::add(std::string_view phrase, Use u, std::size_t index) {
  Entry& e = by_phrase_[phrase];
  std::size_t clash = kNone;
  if (!u.noun) {
    ++probes_;
    clash = e.noun.index;  // a colour that is also a noun: "the orange"
  } else {
    ++probes_;
    // A noun that is a colour, or that names another kind of part, unless both are synonyms
    // (two kinds may share a synonym: "peg" names round and square pegs).
    clash = std::min(e.colour, u.synonym ? other_kind(e.plain, e.plain_other, u.kind)
                                         : other_kind(e.noun, e.noun_other, u.kind));
  }
  if (clash != kNone) return clash;
  if (!u.noun) {
    if (e.colour == kNone) e.colour = index;
    return std::nullopt;
  }
  record(e.noun, e.noun_other, u.kind, index);
  if (!u.synonym) record(e.plain, e.plain_other, u.kind, index);
  return std::nullopt;
}

}  // namespace heed::detail
