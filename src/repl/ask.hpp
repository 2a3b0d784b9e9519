#pragma once
// The words of asking (issue 23), read in the REPL before a line goes to the translator:
// a request for a question ("what should I tell you?", "any questions?", "ask me"), and the
// answers to one ("yes", "no, the other way round", "either way", "doesn't matter"). Also
// the question's own words. Nothing here prints or changes a session.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "heed/asking.hpp"
#include "heed/assembly.hpp"

namespace heed::repl {

enum class AnswerWord : std::uint8_t {
  Yes,    ///< the first part before the second, as asked
  No,     ///< the other way round
  Either  ///< either way: the order of the pair does not matter
};

/// The line as these words are compared: lower case, spaces collapsed, the punctuation
/// around words dropped, a leading "well" or trailing "please" dropped.
std::string plain_words(std::string_view line);

/// "yes", "no", "the other way round", "either way", ... (see docs/repl.md, "Asking"), or nullopt.
std::optional<AnswerWord> answer_word(std::string_view line);

/// Does the line ask Heed to ask? ("what should I tell you?", "any questions?", "ask me")
bool asks_for_a_question(std::string_view line);

/// "Must the white shaft go on before one red round peg (round_peg1)? (yes / no, the other way round / either way)"
std::string question_text(const Assembly& assembly, const PairQuestion& q);

/// "Does the order among the white shaft, ... and ... matter at all? (yes / no, any order)"
std::string set_question_text(const Assembly& assembly, const SetQuestion& q);
/// "shaft, round_peg1 and round_peg2 in any order": what "no" to it is recorded as.
std::string set_answer_sentence(const Assembly& assembly, const SetQuestion& q);

/// The sentence an answer is recorded as (it reads back as the same advice): "shaft before
/// round_peg1", or for "either way" "shaft and round_peg1 in either order".
std::string answer_sentence(const Assembly& assembly, const PairQuestion& q, AnswerWord word);

/// A demonstration typed as `:show plate1 square_peg1 ...` or "watch: the plate, the
/// square pegs, ...": part ids, or the words of each item (a name of one part, or of a kind,
/// whose parts are taken in id order). The sequence of every part once, or an error naming
/// the item.
struct Demonstration {
  std::vector<PartIndex> sequence;
  std::string error;  ///< when the demonstration cannot be read
};
Demonstration read_demonstration(const Assembly& assembly, std::string_view items);

/// The line's demonstration words after "watch:" / "watch" / "look:", or nullopt.
std::optional<std::string> watch_words(std::string_view line);

}  // namespace heed::repl
