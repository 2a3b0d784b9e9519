#pragma once
// GNU readline through its callback interface, so that the trainer's progress can update
// the prompt while the user types (the half-typed line is redrawn intact).
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace heed::repl {

class LineEditor {
 public:
  /// `history_file` empty: no persistent history. `words`: what Tab completes (completion_words());
  /// `parts`: what it completes after `:why` (part_words()).
  LineEditor(std::string history_file, std::vector<std::string> words, std::vector<std::string> parts);
  ~LineEditor();
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  /// Reads one line. While waiting, calls `on_wake` whenever `wake_fd` becomes readable
  /// (after draining it): what it returns (if anything) is printed above the line being
  /// typed, and the line is redrawn with prompt() if that changed. nullopt on end of input.
  std::optional<std::string> read_line(const std::function<std::string()>& prompt, int wake_fd,
                                       const std::function<std::string()>& on_wake);

  /// The capped, persistent history file: $XDG_STATE_HOME/heed/history, or
  /// ~/.local/state/heed/history.
  static std::string default_history_file();

 private:
  std::string history_file_;
};

}  // namespace heed::repl
