#pragma once
// All REPL state in one struct, and the handling of one input line. Nothing here prints:
// handle_line() returns a Reply that the input loop shows (text) or emits (JSON).
#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/diagnostic.hpp"
#include "grammar/translator.hpp"
#include "heed/learn/learner.hpp"
#include "repl/repl.hpp"
#include "repl/trainer.hpp"

namespace heed::repl {

using LearnerTrainer = Trainer<learn::Learner>;

struct Reply {
  bool ok = true;
  std::string text;                 ///< what a person reads
  nlohmann::json json;              ///< the same as one JSON object
  std::optional<Diagnostic> error;  ///< for a failed line: message and column
  bool quit = false;
};

struct Session {
  ReplOptions options;
  Assembly assembly;
  std::unique_ptr<KnowledgeBase> kb;
  std::unique_ptr<Translator> translator;  ///< the assembly's vocabulary, built once
  learn::Method method = learn::Method::Improved;
  learn::Hyperparameters hyper;
  std::unique_ptr<LearnerTrainer> trainer;
  std::uint64_t ticket = 0;  ///< last advice ticket sent to the trainer
  bool interactive = false;
  /// How long an answer waits for the trainer to adapt: long in batch mode (the answer must
  /// be deterministic), short on a terminal (the plan is shown as it is then).
  std::chrono::milliseconds settle_wait{120000};
  LearnerTrainer::Notify notify;  ///< passed to every trainer (wakes the terminal loop)

  /// Loads the assembly and checks the method; the error is for the user as it is.
  static Expected<std::unique_ptr<Session>> create(const ReplOptions& options, bool interactive,
                                                   LearnerTrainer::Notify notify = {});
  ~Session();

  /// Starts (or restarts) the trainer on the current knowledge base.
  void start_trainer();
  /// Waits until the trainer has taken up the last advice and settled, or settle_wait ends.
  std::shared_ptr<const LearnerTrainer::Snapshot> settle() const;
  std::shared_ptr<const LearnerTrainer::Snapshot> snapshot() const { return trainer->snapshot(); }

  Reply handle_line(const std::string& line);
  /// The prompt for a terminal: shows whether the agent is adapting or ready.
  std::string prompt() const;
};

}  // namespace heed::repl
