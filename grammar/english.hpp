#pragma once
// The English lexicon of the Constraint Translator: every ordinary English word with its
// parts of speech, generated at build time from WordNet and Hunspell's en_US dictionary
// (grammar/tools/make_english.py; Debian's wordnet-base and hunspell-en-us), and WordNet's
// morphology (its exception lists and detachment rules, as its `morphy` does). The grammar's
// own words (relations, negations, quantifiers, ...) stay in lexicon.hpp; this says only what
// class an open-class word is, so that one the assembly does not use can be skipped by class
// (docs/grammar.md, "Where the words come from"). No Spirit here.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace heed::grammar::english {

/// What WordNet and Hunspell say of a word (bits).
enum Flag : std::uint8_t {
  kNoun = 1,
  kVerb = 2,
  kAdjective = 4,
  kAdverb = 8,
  kColour = 16,  ///< names a colour (below WordNet's first sense of "color"): "magenta", "navy"
  kCommon = 32,  ///< tagged in WordNet's sense-tagged corpus, or a Hunspell-only word: not a rarity
  kOther = 64,   ///< an English word of no open class (Hunspell only): "hey", "whatever", "gonna"
  kThing = 128,  ///< a noun with a sense that names a thing (an artifact, object, substance, ...):
                 ///< "spring", "washer", "leaflet"; not "customer", "foreman", "audit"
};

namespace detail {
// The generated tables (english_data.cpp): words sorted, each followed by '\n' in one blob;
// word i is kWords[kWordOffsets[i], kWordOffsets[i + 1] - 1).
extern const std::size_t kWordCount;
extern const char kWords[];
extern const std::uint32_t kWordOffsets[];
extern const std::uint8_t kWordFlags[];
// WordNet's irregular forms, sorted by form then part of speech, with their base forms.
extern const std::size_t kIrregularCount;
extern const char kForms[];
extern const std::uint32_t kFormOffsets[];
extern const char kBases[];
extern const std::uint32_t kBaseOffsets[];
extern const std::uint8_t kFormPos[];
}  // namespace detail

/// The flags of `word` (lower case) exactly as listed; 0 when it is not.
std::uint8_t flags_of(std::string_view word);

/// The base forms of `word` as a `pos` (one of kNoun, kVerb, kAdjective, kAdverb), in the order
/// WordNet's morphy finds them: the word itself if listed so, its irregular base ("went" ->
/// "go"), then the detachment rules ("placing" -> "place", "fitted" -> "fit", "boxes" -> "box").
std::vector<std::string> bases(std::string_view word, Flag pos);

/// What `word` is, inflections undone: the union of the flags of every base form of every
/// part of speech, and kOther/kCommon for a Hunspell-only word. 0: not an English word.
std::uint8_t classify(std::string_view word);

/// How many words the lexicon lists.
std::size_t size();

}  // namespace heed::grammar::english
