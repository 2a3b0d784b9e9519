#pragma once
// Transcript replay (the paper's user study): sentences stamped with the training episode at
// which they were given, translated once, then learned over many seeded runs.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/counting.hpp"
#include "heed/diagnostic.hpp"
#include "heed/learn/schedule.hpp"

namespace heed::repl {

struct TranscriptLine {
  std::uint32_t episode = 0;
  std::string sentence;
  int line = 0;    ///< 1-based line in the transcript
  int column = 0;  ///< 1-based column where the sentence starts
};

/// `EPISODE: sentence` per line; '#' starts a comment line; blank lines are ignored.
/// Episodes must not decrease. Errors say `source:line:column: message`.
Expected<std::vector<TranscriptLine>> parse_transcript(std::string_view text, const std::string& source);

struct PreparedReplay {
  std::vector<TranscriptLine> lines;
  std::vector<learn::ScheduledAdvice> schedule;  ///< one entry per line
  std::vector<std::string> translations;         ///< what each sentence was understood as
  std::vector<SequenceCount> sequences;          ///< advice-only sequence count after each line
};

/// Translates every sentence in order on one knowledge base, as the REPL would. A sentence
/// that fails or contradicts earlier ones is an error at its line and column.
Expected<PreparedReplay> prepare_replay(const Assembly& assembly, std::vector<TranscriptLine> lines,
                                        const std::string& source);

}  // namespace heed::repl
