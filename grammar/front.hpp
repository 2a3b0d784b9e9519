#pragma once
// The non-template front of the grammar: the vocabulary of a loaded assembly, the
// normalisation of a sentence (lower case, one space between words, columns kept), and
// parse_advice(), which runs the Spirit X3 parser compiled in advice.cpp. No Spirit here.
#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "ast.hpp"
#include "heed/assembly.hpp"
#include "heed/diagnostic.hpp"
#include "heed/edit_distance.hpp"
#include "heed/partset.hpp"
#include "grammar/translator.hpp"

namespace heed::grammar {

/// `w` is one of `set`.
inline bool one_of(std::string_view w, std::initializer_list<std::string_view> set) {
  return std::find(set.begin(), set.end(), w) != set.end();
}

/// `t` is one of the words of `phrase` ("board" of "top board").
inline bool has_word(std::string_view phrase, std::string_view t) {
  if (phrase == t) return true;
  for (std::size_t at = phrase.find(t); at != std::string_view::npos; at = phrase.find(t, at + 1)) {
    const bool starts = at == 0 || phrase[at - 1] == ' ';
    const bool ends = at + t.size() == phrase.size() || phrase[at + t.size()] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

/// One canonical word of a normalised text and the bytes of the text it spans.
struct Token {
  std::string text;
  std::size_t begin = 0, end = 0;
};

/// The canonical words of a normalised text, one per token, with where each stands.
inline std::vector<Token> tokens_of(const std::string& text) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    if (j > i) out.push_back({text.substr(i, j - i), i, j});
    i = j + 1;
  }
  return out;
}

/// Longest sentence accepted, in bytes.
inline constexpr std::size_t kMaxSentenceBytes = 1000;

struct CompiledSymbols;  // the x3::symbols tables, defined and built in advice.cpp

/// What the assembly's parts are called, gathered once per assembly.
struct Vocabulary {
  struct Kind {
    std::string singular, plural;  ///< the name as written in the assembly file
    PartSet parts;
  };
  std::vector<std::string> colours;
  std::vector<PartSet> colour_parts;
  std::vector<Kind> kinds;  ///< one per distinct name or synonym, then one per part id
  std::size_t named_kinds = 0;  ///< kinds[0, named_kinds) are names and synonyms, the rest part ids
  /// Noun words (singular and plural, multi-word allowed) and what they name; generic
  /// nouns ("part", "objects") have kind == ast::kGeneric.
  std::vector<std::pair<std::string, ast::Noun>> nouns;
  /// Every single word the grammar can read, sorted: for unknown-word errors.
  std::vector<std::string> known_words;
  /// The assembly's own words (colours, names): preferred in suggestions.
  std::vector<std::string> assembly_words;
  /// The phrase rewrites, longest first: pattern words -> replacement words.
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> rewrites;
  /// First word of a pattern -> the rewrites that start with it, longest first.
  std::unordered_map<std::string, std::vector<std::size_t>> rewrites_by_first;
  /// A collective name's singular and the name ("electronic part", "electronic parts"): read
  /// as the whole group after "every", "each" or "any".
  std::vector<std::pair<std::string, std::string>> group_singulars;
  std::unordered_set<std::string> quiet;  ///< words dropped without comment
  std::unordered_set<std::string> base_verbs;     ///< kVerbs and the quiet words: inflections are read as these
  std::unordered_set<std::string> closed_words;   ///< the grammar's closed classes: never read as inflections
  std::size_t part_count = 0;
  /// "say for example '...'", in this assembly's own words (for sentences not understood).
  std::string example_hint;  ///< "say for example '...'": set by Translator from the candidates it checked
  std::vector<std::vector<std::string>> hint_candidates;  ///< per slot, in order of preference
  /// "expected a part (such as 'the shaft' or 'yellow')": a part and a colour of this assembly.
  std::string example_part, example_colour;
  std::shared_ptr<const CompiledSymbols> symbols;
};

/// One of the assembly's own words (a colour, a word of a name).
inline bool is_assembly_word(const Vocabulary& v, std::string_view w) {
  return std::binary_search(v.assembly_words.begin(), v.assembly_words.end(), w);
}

Vocabulary make_vocabulary(const Assembly& assembly);
/// The base form of an inflected verb that the rules name ("placing" -> "place", "went" -> "go",
/// "has" -> "have"; WordNet's morphology), if `word` is one.
std::optional<std::string> verb_base(const std::string& word, const Vocabulary& vocabulary);
/// Builds the x3::symbols tables of a vocabulary (advice.cpp).
std::shared_ptr<const CompiledSymbols> compile_symbols(const Vocabulary& vocabulary);

/// One word (or ',' ';') of a sentence after lexing: lower case, contractions expanded,
/// verb forms reduced to their base, spelling variants and typos read as known words. Keeps
/// where it came from in the original sentence.
struct Word {
  std::string text;
  std::size_t begin = 0, end = 0;  ///< bytes of the original it stands for
  int column = 1, end_column = 2;  ///< 1-based columns (code points) of the original
  bool word = true;                ///< false for ',' and ';'
  bool known = true;               ///< a word of the lexicon or the assembly (after correction)
  bool canonical = false;          ///< produced by a phrase rewrite: never dropped
  bool adjective = false;          ///< an instance adjective before a part ("the top plate")
  std::uint8_t english = 0;        ///< an English word the grammar does not read: its english::Flag bits
};

/// A lexed sentence: its words, and what lexing read differently ("read 'purpel' as 'purple'").
struct Lexed {
  std::string original;
  std::vector<Word> words;
  std::vector<std::string> readings;
  bool question_mark = false;  ///< the sentence ended with '?'
};

/// Splits, lower-cases and reads every word: rejects over-long, invalid UTF-8 or
/// control-character input and a typo that is as close to two different known words.
Expected<Lexed> lex(std::string_view sentence, const Vocabulary& vocabulary);

/// A sentence made ready for the parser.
struct Normalised {
  std::string original;
  std::string text;          ///< canonical words and ',' ';' separated by single spaces
  std::vector<int> column;   ///< per byte of text, plus one: 1-based column (code points) in original
  std::vector<std::size_t> source;      ///< per byte of text, plus one: first original byte of its word
  std::vector<std::size_t> source_end;  ///< per byte of text, plus one: just past the original word
  bool soft = false;         ///< a preference ("preferably", "I'd prefer", "if possible")
  std::vector<std::string> soft_words;
  std::vector<std::string> ignored;   ///< original words dropped as carrying no ordering meaning
  std::vector<std::string> readings;  ///< words read as another known word
  std::vector<Word> unknown;          ///< words neither the lexicon nor the assembly knows
  /// Words that change what a sentence means but that the grammar cannot read where they
  /// stand ("immediately after": adjacency, which Heed does not represent), with the reason:
  /// the line is refused, never read without them.
  std::vector<std::pair<Word, std::string>> unread;

  /// The original words behind text[begin, end).
  std::string original_slice(std::size_t begin, std::size_t end) const {
    if (source.empty() || end <= begin) return {};
    const std::size_t b = source[std::min(begin, source.size() - 1)];
    const std::size_t e = source_end[std::min(end - 1, source_end.size() - 1)];
    return e > b ? original.substr(b, e - b) : std::string();
  }
  int column_at(std::size_t offset) const {
    return column.empty() ? 1 : column[offset < column.size() ? offset : column.size() - 1];
  }
};

/// Rewrites words [first, last) of a lexed sentence into the grammar's canonical words:
/// phrase rewrites (kRewrites), then the words without ordering meaning are dropped and
/// listed. Fails only when nothing is left.
Expected<Normalised> canonicalise(const Lexed& lexed, std::size_t first, std::size_t last,
                                  const Vocabulary& vocabulary);

/// lex() then canonicalise() of every word.
Expected<Normalised> normalise(std::string_view sentence, const Vocabulary& vocabulary);

/// The diagnostic for the first unknown word of a sentence, with suggestions.
Diagnostic unknown_word(const Normalised& n, const Word& w, const Vocabulary& vocabulary);

/// Parses a normalised sentence into its syntax tree, or says where and what was expected.
Expected<ast::Sentence> parse_advice(const Normalised& sentence, const Vocabulary& vocabulary);

/// A message about columns [column, column + width) of the original sentence, with the
/// sentence and a caret line under it.
Diagnostic point_at(std::string_view original, int column, int width, std::string message);

namespace detail {
struct CodePoint {
  std::size_t offset = 0;  ///< byte offset in the input
  std::size_t length = 1;  ///< bytes
  char32_t value = 0;
  bool valid = true;
};
/// Decodes UTF-8; an invalid byte becomes one invalid code point of one byte.
std::vector<CodePoint> decode(std::string_view s);
/// Display cells of `s` as point_at() draws it: one per code point (an invalid byte is one).
inline int display_cells(std::string_view s) { return static_cast<int>(decode(s).size()); }
inline bool is_space(char32_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == 0xA0; }
inline bool is_control(char32_t c) { return is_control_character(c); }
inline bool is_apostrophe(char32_t c) { return c == '\'' || c == 0x2018 || c == 0x2019; }
inline std::string lower_ascii(std::string_view s) {
  std::string out(s);
  for (auto& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}
inline bool is_ascii_word(char32_t c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
}  // namespace detail

/// The closest known words to `word` by edit distance (at most 3), best first.
std::vector<std::string> suggestions(std::string_view word, const Vocabulary& vocabulary);

}  // namespace heed::grammar
