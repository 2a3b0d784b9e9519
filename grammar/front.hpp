#pragma once
// The non-template front of the grammar: the vocabulary of a loaded assembly, the
// normalisation of a sentence (lower case, one space between words, columns kept), and
// parse_advice(), which runs the Spirit X3 parser compiled in advice.cpp. No Spirit here.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/ast.hpp"
#include "heed/assembly.hpp"
#include "heed/diagnostic.hpp"
#include "heed/partset.hpp"

namespace heed::grammar {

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
  std::vector<Kind> kinds;  ///< one per distinct name or synonym
  /// Noun words (singular and plural, multi-word allowed) and what they name; generic
  /// nouns ("part", "objects") have kind == ast::kGeneric.
  std::vector<std::pair<std::string, ast::Noun>> nouns;
  /// Every single word the grammar can read, sorted: for unknown-word errors.
  std::vector<std::string> known_words;
  /// The assembly's own words (colours, names): preferred in suggestions.
  std::vector<std::string> assembly_words;
  std::size_t part_count = 0;
  std::shared_ptr<const CompiledSymbols> symbols;
};

Vocabulary make_vocabulary(const Assembly& assembly);
/// Builds the x3::symbols tables of a vocabulary (advice.cpp).
std::shared_ptr<const CompiledSymbols> compile_symbols(const Vocabulary& vocabulary);

/// A sentence made ready for the parser.
struct Normalised {
  std::string original;
  std::string text;          ///< lower case, words and ',' ';' separated by single spaces
  std::vector<int> column;   ///< per byte of text, plus one: 1-based column (code points) in original
  std::vector<std::size_t> source;  ///< per byte of text, plus one: byte offset in original
  bool soft = false;         ///< a soft marker ("preferably", "if possible") was removed
  std::vector<std::string> soft_words;

  /// The original words behind text[begin, end).
  std::string original_slice(std::size_t begin, std::size_t end) const {
    if (source.empty() || end <= begin) return {};
    const std::size_t b = source[std::min(begin, source.size() - 1)];
    const std::size_t e = end >= source.size() ? original.size() : source[end - 1] + 1;
    return e > b ? original.substr(b, e - b) : std::string();
  }
  int column_at(std::size_t offset) const {
    return column.empty() ? 1 : column[offset < column.size() ? offset : column.size() - 1];
  }
};

/// Lower-cases and tokenises, removes soft markers, and rejects empty, over-long, invalid
/// UTF-8 or control-character input and unknown words (with suggestions).
Expected<Normalised> normalise(std::string_view sentence, const Vocabulary& vocabulary);

/// Parses a normalised sentence into its syntax tree, or says where and what was expected.
Expected<ast::Sentence> parse_advice(const Normalised& sentence, const Vocabulary& vocabulary);

/// A message about columns [column, column + width) of the original sentence, with the
/// sentence and a caret line under it.
Diagnostic point_at(std::string_view original, int column, int width, std::string message);

/// The closest known words to `word` by edit distance (at most 3), best first.
std::vector<std::string> suggestions(std::string_view word, const Vocabulary& vocabulary);

}  // namespace heed::grammar
