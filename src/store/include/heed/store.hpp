#pragma once
// Sessions that last (docs/persistence.md): the assembly, the advice and the fitness tables in an
// embedded SQLite database (WAL mode). One Database object is one connection; use one per
// thread. Every failure is a Diagnostic whose source is the file name, never an exception.
// Schema, guarantees and decisions: docs/persistence.md.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/constraints.hpp"
#include "heed/diagnostic.hpp"
#include "heed/learn/hyperparameters.hpp"
#include "heed/learn/learner.hpp"
#include "heed/learn/progress.hpp"

namespace heed::store {

/// The schema this build writes. Older files are migrated when opened for writing; newer
/// ones are refused.
inline constexpr int kSchemaVersion = 2;
/// PRAGMA application_id of a heed database: "HEED" in ASCII.
inline constexpr std::int32_t kApplicationId = 0x48454544;

enum class Mode {
  ReadOnly,   ///< must exist; nothing is ever written (heed plan, heed export, :load)
  ReadWrite,  ///< must exist and be a heed database; older schemas are migrated
  Create,     ///< must be missing or an empty (0-byte) file; a new database is made
  OpenOrCreate,  ///< ReadWrite when the file has content, Create otherwise
  /// OpenOrCreate for a REPL resuming whatever the file holds: `assembly` and `settings` make a
  /// new session (a missing, empty or blank file), but a stored session keeps its own assembly
  /// (the given one is not compared).
  Resume,
};

/// What a session was started with (stored in `meta` at creation, updated by :load).
struct SessionSettings {
  learn::Method method = learn::Method::Improved;
  learn::Hyperparameters hyper;
  std::uint64_t seed = 1;
};

/// One checkpoint of the learner: its tables and the constraint set they were trained for.
struct Checkpoint {
  learn::LearnerState state;
  std::vector<Constraint> constraints;  ///< Learner::constraints() when it was taken
  std::uint64_t kb_revision = 0;        ///< the writer's advice ticket when it was taken (informative)
  std::uint64_t constraints_hash = 0;   ///< constraints_fingerprint(constraints)
  std::int64_t unix_ms = 0;
  std::int64_t id = 0;  ///< row id (increases with every checkpoint)
  /// The trainer's progress when it was taken (schema version 2); nullopt in a checkpoint
  /// of version 1, or one not taken by a trainer.
  std::optional<learn::TrainingProgress> progress;
};

/// A stable 64-bit fingerprint of a constraint list (FNV-1a over its fields).
std::uint64_t constraints_fingerprint(const std::vector<Constraint>& cs);
/// FNV-1a 64 of text, as 16 hex digits (the assembly hash).
std::string text_hash(std::string_view text);
/// The assembly's canonical TOML (to_toml) and its hash: what identifies "the same assembly".
std::string assembly_hash(const Assembly& a);

class Database {
 public:
  /// Opens `path`. For Create (and OpenOrCreate or Resume on a missing or empty file) `assembly`
  /// and `settings` are required: they are written into the new file; a blank SQLite file
  /// (no table, no application id) opened for writing with both is initialised too. For the
  /// other modes but Resume an `assembly` given is compared with the stored one (a mismatch is
  /// an error). A file this call makes is removed again when the call fails (a full disk).
  static Expected<Database> open(const std::string& path, Mode mode, const Assembly* assembly = nullptr,
                                 const SessionSettings* settings = nullptr);
  /// The checks open() makes before SQLite sees the file (its kind and size, its header, a
  /// read-only file or directory), without creating or changing anything.
  static std::optional<Diagnostic> check(const std::string& path, Mode mode, const Assembly* assembly = nullptr,
                                         const SessionSettings* settings = nullptr);
  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  ~Database();

  const std::string& path() const;
  /// The stored assembly (parsed from the stored TOML): advice indices refer to it.
  const Assembly& assembly() const;
  const std::string& assembly_hash() const;
  const SessionSettings& settings() const;
  int schema_version() const;
  std::int64_t created_ms() const;
  bool read_only() const;
  /// True when the file was made by this open() call.
  bool created() const;

  /// Every advice in order (retracted included), validated against the stored assembly.
  Expected<std::vector<Advice>> advice() const;
  /// Restores the stored advice into `kb` (built on assembly() or an identical assembly).
  std::optional<Diagnostic> restore_into(KnowledgeBase& kb) const;
  /// The newest checkpoint, nullopt when there is none yet.
  Expected<std::optional<Checkpoint>> checkpoint() const;

  /// Appends one advice, committed (synchronous=FULL) before it returns.
  std::optional<Diagnostic> add_advice(const Advice& a);
  /// Marks advice `id` retracted at training episode `episode`, committed before it returns.
  std::optional<Diagnostic> retract_advice(AdviceId id, std::int64_t episode);
  /// Writes a checkpoint (and drops the older ones) in one transaction.
  std::optional<Diagnostic> save_checkpoint(const Checkpoint& c);
  /// Replaces the whole session (advice, checkpoint, settings) in one transaction: :reset
  /// (empty advice, no checkpoint) and :load.
  std::optional<Diagnostic> replace_session(const std::vector<Advice>& advice, const std::optional<Checkpoint>& c,
                                            const SessionSettings& settings);

  struct Impl;

 private:
  explicit Database(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The learner a stored session describes: the store hands its decoded settings and
/// checkpoint to learn::restore_learner(), which rebuilds it (`source` names the file).
inline Expected<learn::Learner> restore_learner(const Assembly& assembly, const SessionSettings& settings,
                                                const std::optional<Checkpoint>& checkpoint,
                                                const std::vector<Constraint>& current, const std::string& source) {
  static const std::vector<Constraint> kNone;
  return learn::restore_learner(assembly, settings.method, settings.hyper, settings.seed,
                                checkpoint ? &checkpoint->state : nullptr, checkpoint ? checkpoint->constraints : kNone,
                                current, source);
}

/// A checkpoint of `learner` as it is now, with the trainer's progress when there is one.
Checkpoint make_checkpoint(const learn::Learner& learner, std::uint64_t kb_revision,
                           std::optional<learn::TrainingProgress> progress = std::nullopt);

/// The progress a trainer resumes from `checkpoint` with, for a learner restored by
/// restore_learner() on `current`: the stored one, or, when advice changed after the
/// checkpoint, the stored one as new advice leaves it (training starts again, the statistics
/// go on). nullopt when the checkpoint has none (version 1): the trainer starts training.
std::optional<learn::TrainingProgress> resume_progress(const std::optional<Checkpoint>& checkpoint,
                                                       const std::vector<Constraint>& current);

}  // namespace heed::store
