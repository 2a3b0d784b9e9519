#pragma once
// One teaching session for a front end other than the terminal loop (heed serve): the same
// Session the REPL drives (src/repl/session.hpp), behind a small interface, so that a front
// end never holds a second copy of the REPL's logic. Not thread-safe: one thread owns it and
// makes every call; only the change callback runs elsewhere (the trainer's and the count
// worker's threads).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "heed/diagnostic.hpp"
#include "repl/repl.hpp"

namespace heed::repl {

struct Session;

class LiveSession {
 public:
  /// What the REPL answers to one line: `text` as a terminal shows it, `json` as `heed --json`
  /// writes it (docs/repl.md), `ok` false for a failed line.
  struct Answer {
    bool ok = true;
    std::string text;
    nlohmann::json json;
  };

  /// Loads the assembly (or resumes options.db) and starts the trainer, as the interactive
  /// REPL does: an answer waits briefly for the trainer and then shows the plan as it is.
  /// `on_change` is called on the trainer thread after each snapshot it publishes, and on the
  /// count worker's thread when a count is ready (it must only wake the owner, and be safe to
  /// call from both at once). The error is for the user as it is.
  static Expected<std::unique_ptr<LiveSession>> create(const ReplOptions& options, std::function<void()> on_change);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  /// One input line as the REPL takes it: advice, a question, a correction, a ':' command.
  /// For a remote user, the commands that read or write files on this machine (:save, :load,
  /// :graph FILE) or end the program (:quit) are refused: `refused` then says why, and
  /// nothing changed.
  Answer handle_line(const std::string& line);
  /// Why handle_line() would refuse `line` from a remote user, or "" when it takes it.
  static std::string remote_refusal(const std::string& line);

  /// What does not change during a session: the assembly's name, its parts (id, name,
  /// plural, colour), the physical precedence pairs, method, seed, and the example
  /// sentences of :help in the assembly's own words.
  nlohmann::json assembly_view() const;
  /// What changes with each line: the advice history (as :advice answers it), the
  /// sequences left (as :count), the soft wishes that cannot be met, and the graph's DOT.
  nlohmann::json knowledge_view() const;
  /// The trainer now: the prompt's state word (ready, adapting, stuck, failed), episodes,
  /// the greedy plan with its actions and violations, the recent violation rate. Cheap: no
  /// counting, no waiting.
  nlohmann::json trainer_view() const;
  /// The precedence graph of the accepted hard advice as Graphviz DOT (heed/graph.hpp),
  /// with the physical precedence (dashed) or without it.
  std::string graph_dot(bool with_physical) const;

 private:
  LiveSession() = default;
  std::unique_ptr<Session> s_;
};

}  // namespace heed::repl
