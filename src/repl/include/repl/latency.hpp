#pragma once
// What answering costs on the REPL thread, for `heed bench --scale`: a terminal session (the
// same Session object a person types into) is given lines, and each answer is timed from the
// call to the finished reply, as from the Enter key to the text on the screen.
#include <string>
#include <vector>

#include "heed/diagnostic.hpp"
#include "repl/repl.hpp"

namespace heed::repl {

struct AnswerTimes {
  double startup_ms = 0;       ///< from nothing to the first prompt (assembly loaded, trainer started)
  std::vector<double> ms;      ///< one per line, in order
  std::vector<bool> ok;        ///< whether each line was taken (advice accepted, command done)
};

/// Runs the lines through a terminal session made with `options`; fails when the session
/// cannot be made (the assembly or options are unusable).
Expected<AnswerTimes> time_answers(const ReplOptions& options, const std::vector<std::string>& lines);

}  // namespace heed::repl
