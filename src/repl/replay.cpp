#include "repl/replay.hpp"

#include <fmt/format.h>

#include <charconv>

#include "grammar/translator.hpp"
#include "heed/bom.hpp"
#include "heed/counting.hpp"

namespace heed::repl {

Expected<std::vector<TranscriptLine>> parse_transcript(std::string_view whole, const std::string& source) {
  // Columns count from after a byte-order mark, as an editor shows them.
  const std::string_view text = strip_bom(whole);
  std::vector<TranscriptLine> out;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = text.find('\n', pos);
    std::string_view line = text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
    pos = eol == std::string_view::npos ? text.size() + 1 : eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;
    auto err = [&](std::size_t col, std::string msg) {
      return Diagnostic{source, line_no, static_cast<int>(col) + 1, std::move(msg)};
    };
    std::size_t i = first;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
    if (i == first) return err(first, "expected an episode number at the start of the line, e.g. '155: Start with the shaft'");
    std::uint64_t episode = 0;
    auto [p, ec] = std::from_chars(line.data() + first, line.data() + i, episode);
    if (ec != std::errc{} || episode > 100'000'000) return err(first, "the episode number is too large (at most 100000000)");
    std::size_t j = i;
    while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
    if (j >= line.size() || line[j] != ':') return err(j, "expected ':' after the episode number");
    ++j;
    while (j < line.size() && (line[j] == ' ' || line[j] == '\t')) ++j;
    if (j >= line.size()) return err(j, "expected a sentence after ':'");
    if (!out.empty() && episode < out.back().episode)
      return err(first, fmt::format("episode {} comes before the previous line's episode {}: lines must be in episode order",
                                    episode, out.back().episode));
    out.push_back({static_cast<std::uint32_t>(episode), std::string(line.substr(j)), line_no, static_cast<int>(j) + 1});
  }
  if (out.empty()) return Diagnostic{source, 0, 0, "the transcript has no sentence"};
  return out;
}

Expected<PreparedReplay> prepare_replay(const Assembly& assembly, std::vector<TranscriptLine> lines,
                                        const std::string& source) {
  PreparedReplay r;
  KnowledgeBase kb(assembly);
  Dialogue dialogue(assembly);
  for (const auto& l : lines) {
    auto outcome = give_advice(dialogue, kb, l.sentence, l.episode);
    if (outcome.informational()) continue;  // a question or talk in a transcript changes nothing
    if (!outcome.ok()) {
      int col = l.column;
      std::string message = outcome.message();
      if (outcome.translation.error && outcome.translation.error->column > 0) {
        const int in_sentence = outcome.translation.error->column;
        col = l.column + in_sentence - 1;
        // One column, the file's: "t.txt:2:14: unknown word 'magenta' at column 14", not the
        // sentence's 11 beside the file's 14 (issue 26, item 15).
        const std::string said = fmt::format("at column {}", in_sentence);
        if (const auto at = message.find(said); at != std::string::npos)
          message.replace(at, said.size(), fmt::format("at column {}", col));
      }
      return Diagnostic{source, l.line, col, message};
    }
    r.schedule.push_back({l.episode, kb.steering()});
    r.translations.push_back(outcome.message());
    r.sequences.push_back(count_sequences(kb, false));
  }
  r.lines = std::move(lines);
  return r;
}

}  // namespace heed::repl
