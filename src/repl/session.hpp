#pragma once
// All REPL state in one struct, and the handling of one input line. Nothing here prints:
// handle_line() returns a Reply that the input loop shows (text) or emits (JSON).
#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "heed/asking.hpp"
#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/diagnostic.hpp"
#include "grammar/translator.hpp"
#include "heed/learn/learner.hpp"
#include "heed/store.hpp"
#include "ask.hpp"
#include "commands.hpp"
#include "cost_report.hpp"
#include "count_worker.hpp"
#include "repl/questions.hpp"
#include "repl/repl.hpp"
#include "trainer.hpp"

namespace heed::repl {

using LearnerTrainer = Trainer<learn::Learner>;

struct Reply {
  bool ok = true;
  std::string text;                 ///< what a person reads
  nlohmann::json json;              ///< the same as one JSON object
  std::optional<Diagnostic> error;  ///< for a failed line: message and column
  bool quit = false;
};

/// The trainer thread's end of --db: its own connection, and what went wrong there (the
/// trainer thread never prints; :status shows it).
struct CheckpointSink {
  std::unique_ptr<store::Database> db;  ///< used on the trainer thread only
  std::mutex mutex;
  std::optional<Diagnostic> error;  ///< the last failed checkpoint (cleared by a good one)
  std::uint64_t written = 0;
  void write(const learn::Learner& learner, std::uint64_t ticket, const learn::TrainingProgress& progress);
};

/// An exclusive advisory lock (flock) on a session file, held while a REPL writes it: a
/// second REPL on the same file is refused instead of overwriting the first one's
/// checkpoints. Readers (heed plan, heed export, :load) take no lock. Released on destruction.
class SessionFileLock {
 public:
  /// Locks `path`, creating it (empty) when it is missing, before anything else reads or writes
  /// it, so that of several REPLs started at once on a missing file one creates the session and
  /// the others are refused ("another heed is already writing this session"). The lock is on
  /// the file the path names when it is taken (a file removed and made again meanwhile is
  /// locked again). The error names the file.
  static Expected<SessionFileLock> acquire(const std::string& path);
  SessionFileLock() = default;
  SessionFileLock(SessionFileLock&& o) noexcept
      : fd_(std::exchange(o.fd_, -1)), made_(std::exchange(o.made_, false)) {}
  SessionFileLock& operator=(SessionFileLock&& o) noexcept;
  ~SessionFileLock();
  bool held() const { return fd_ >= 0; }
  /// True when acquire() created the file: a creation that fails removes it again.
  bool made_file() const { return made_; }
  /// Removes the file (and SQLite's files beside it) if acquire() made it, still locked, so
  /// that a failed creation leaves nothing behind.
  void remove_made_file(const std::string& path);

 private:
  int fd_ = -1;
  bool made_ = false;
};

struct Session {
  /// First member, so destroyed last: after every connection to the file is closed (closing
  /// the lock's descriptor earlier would drop SQLite's own POSIX locks of this process).
  SessionFileLock file_lock;
  ReplOptions options;
  Assembly assembly;
  std::unique_ptr<KnowledgeBase> kb;
  std::unique_ptr<Translator> translator;  ///< the assembly's vocabulary, built once
  /// The dialogue so far (pronouns, "the same goes for", follow-ups) over `translator`'s words.
  std::unique_ptr<Dialogue> dialogue;
  /// A sentence that can be read two ways, waiting for the user to answer 1 or 2 (terminal).
  std::optional<Translation> pending;
  std::string pending_line;
  std::string help;                        ///< the :help text, built at the first :help
  /// The question :ask put, until it is answered (yes, no, either way) or another sentence
  /// drops it (docs/repl.md, "Asking").
  std::optional<PairQuestion> asked;
  /// Or the question about a set :ask put ("does the order among ... matter at all?").
  std::optional<SetQuestion> asked_set;
  /// The sets the worker said the order among matters, and the answers "yes"/"no" to pair
  /// questions: with the free pairs, the free rate that decides whether a set is worth asking.
  std::vector<PartSet> matter;
  std::size_t ordered_answers = 0;
  /// :ask was used in this session: advice then says when it completes the teaching (always on
  /// assemblies of at most kAskAlways parts).
  bool asking_started = false;
  static constexpr std::size_t kAskAlways = 128;
  /// The demonstrations shown so far (:show, "watch: ..."): their common order is asked about
  /// first. Not advice, and not stored in --db.
  std::vector<std::vector<PartIndex>> demos;
  learn::Method method = learn::Method::Improved;
  learn::Hyperparameters hyper;
  std::unique_ptr<LearnerTrainer> trainer;
  std::uint64_t ticket = 0;  ///< last advice ticket sent to the trainer
  /// traded_wishes() of the last plan asked about: the optima behind it are computed once per
  /// plan and advice, not once for the plan line and again for its JSON and :plan.
  struct TradedCache {
    std::vector<Constraint> steering;  // the advice the wishes were costed under
    std::vector<PartIndex> parts;
    std::vector<TradedWish> wishes;
    bool filled = false;
  };
  mutable TradedCache traded_cache;
  bool interactive = false;
  bool resumed = false;  ///< the session was read from an existing --db file
  /// What :undo took back, most recent last, for :redo; new advice, :reset and :load clear it.
  std::vector<std::string> undone;
  /// How long an answer waits for the trainer to settle (converged, or its budget spent). On
  /// a terminal briefly: the plan is shown as it is then. Piped, the answer must depend on
  /// the input and the seed only, so this is merely a guard against a trainer that never
  /// settles (budget 0): an answer given when it fired says so and fails (`unsettled`).
  std::chrono::milliseconds settle_wait{0};
  /// settle() gave up waiting (piped mode); the next reply reports it and resets it.
  mutable bool unsettled = false;
  LearnerTrainer::Notify notify;  ///< passed to every trainer (wakes the terminal loop)
  /// --db FILE (docs/persistence.md): the REPL thread's connection; advice is committed in it
  /// before the answer is shown. The trainer checkpoints through `sink`.
  std::unique_ptr<store::Database> db;
  std::shared_ptr<CheckpointSink> sink;
  /// A resumed or loaded learner for the next start_trainer() (already on the current constraints).
  std::unique_ptr<learn::Learner> ready;
  /// The trainer's progress stored with `ready`'s checkpoint (nullopt: start training).
  std::optional<learn::TrainingProgress> ready_progress;
  /// Counts on their own thread (the REPL never blocks on counting in a terminal).
  std::unique_ptr<CountWorker> counter;
  /// A count an answer in a terminal said would follow: the loop shows it when it is ready.
  mutable std::optional<CountQuery> count_owed;
  /// How long a terminal answer waits for the trainer to settle: well inside the 50 ms an
  /// answer may take.
  static constexpr std::chrono::milliseconds kTerminalSettleWait{30};

  /// Loads the assembly and checks the method; the error is for the user as it is.
  static Expected<std::unique_ptr<Session>> create(const ReplOptions& options, bool interactive,
                                                   LearnerTrainer::Notify notify = {});
  ~Session();

  /// Starts (or restarts) the trainer on the current knowledge base.
  void start_trainer();
  /// The method, hyperparameters and seed as a database stores them.
  store::SessionSettings settings() const;
  /// --db: locks the file (creating it when missing), then opens it: a new session of
  /// `assembly` for a missing, empty or blank file, else the stored session, adopted.
  std::optional<Diagnostic> open_db();
  /// Takes the advice, settings and fitness tables of a stored session (the trainer must be
  /// stopped or not started; start_trainer() afterwards).
  std::optional<Diagnostic> adopt(const store::Database& from);
  /// Waits until the trainer has taken up the last advice and settled, or settle_wait ends
  /// (then, piped, sets `unsettled`).
  std::shared_ptr<const LearnerTrainer::Snapshot> settle() const;
  std::shared_ptr<const LearnerTrainer::Snapshot> snapshot() const { return trainer->snapshot(); }

  Reply handle_line(const std::string& line);
  /// Advice, a question, a correction in words, or talk (a line that is not a ':' command).
  Reply handle_sentence(const std::string& raw, const std::string& line);
  /// handle_line() before the trainer's state is checked: the answer to one line.
  Reply answer(const std::string& line);
  // The ':' commands, one function each; the table in repl/commands.cpp dispatches to them,
  // lists them in :help and completes their names. Each gets the reply with "input", "ok"
  // and "command" filled in.
  Reply help_command(const CommandCall& call, Reply r);
  Reply quit_command(const CommandCall& call, Reply r);
  Reply plan_command(const CommandCall& call, Reply r);
  Reply status_command(const CommandCall& call, Reply r);
  Reply advice_command(const CommandCall& call, Reply r);
  Reply undo_command(const CommandCall& call, Reply r);
  /// :redo: the advice the last :undo took back, given again (as new advice, numbered anew).
  Reply redo_command(const CommandCall& call, Reply r);
  Reply forget_command(const CommandCall& call, Reply r);
  Reply why_command(const CommandCall& call, Reply r);
  Reply count_command(const CommandCall& call, Reply r);
  Reply graph_command(const CommandCall& call, Reply r);
  Reply reset_command(const CommandCall& call, Reply r);
  Reply save_command(const CommandCall& call, Reply r);
  Reply load_command(const CommandCall& call, Reply r);
  Reply pace_command(const CommandCall& call, Reply r);
  /// :ask, "what should I tell you?": the most even question, or that teaching is complete.
  Reply ask_command(const CommandCall& call, Reply r);
  /// :show PART...: a demonstration, checked against the physics and the advice.
  Reply show_command(const CommandCall& call, Reply r);
  /// An answer in words to the question `asked`, recorded as advice (a free pair for "either way").
  Reply answer_question(const std::string& raw, AnswerWord word);
  /// Records `pairs` as free, as one advice with the text `sentence` (answers "either way" and
  /// "no" to a set): echoed, stored with --db, and the completion said when it comes.
  Reply record_free(const std::string& raw, const std::string& sentence, std::vector<std::pair<PartIndex, PartIndex>> pairs,
                    const std::string& understood, const std::string& question);
  /// An answer to the question about a set: "no" frees every open pair among it.
  Reply answer_set_question(const std::string& raw, AnswerWord word);
  /// What :ask chooses from: the closure of the advice and the physics, the free pairs, the
  /// demonstrations' common order.
  AskState ask_state() const;
  /// "teaching is complete: ..." when no pair is open, else "".
  std::string completion_line() const;
  /// handle_sentence() after the translation: records advice or a correction, or refuses it.
  Reply take_translation(const std::string& raw, const Translation& t, const std::string& sentence);
  /// :undo and :forget: retracts advice `id`, recorded first when there is a database.
  Reply retract_command(const CommandCall& call, Reply r, AdviceId id);
  /// The relations the counts of the current advice are of.
  CountQuery count_query() const;
  /// The counts of the current advice. Piped (and with --json) it waits for them, under a
  /// work budget, so the answer depends on the input and the seed only; in a terminal it
  /// returns them if they are known, else nullopt (and they are being counted).
  std::optional<CountPair> counts() const;
  /// counts() for a line a person reads: in a terminal, counts not known at once are owed
  /// (take_count_announcement() shows them when they are ready).
  std::optional<CountPair> counts_to_show() const;
  /// The assembly's physically valid sequences (no advice): piped it waits for the count; in a
  /// terminal nullopt until the worker's standing count is done (CountWorker::keep).
  std::optional<SequenceCount> physical_count() const;
  /// The counts a question's answer may use (piped: all of them; in a terminal: those known).
  KnownCounts known_counts() const;
  /// The count line owed to the terminal, once it is ready (and the advice unchanged since).
  std::optional<std::string> take_count_announcement();
  /// The prompt for a terminal: shows whether the agent is adapting or ready.
  std::string prompt() const;
};

/// The part `text` names for a command (:why): its id in any case, or a name, colour and
/// name, or synonym (with or without "the") that only one part has; nullopt otherwise.
std::optional<PartIndex> part_named(const Assembly& assembly, std::string_view text);

}  // namespace heed::repl
