// heed_store: round trips of advice and fitness tables, and every bad file the issue names
// (corrupt, truncated, read-only, foreign, another assembly, a future schema) gives a clear
// error naming the file and leaves the file as it was.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "heed/input_file.hpp"
#include "heed/store.hpp"
#include "support/test_support.hpp"

namespace heed::store {
namespace {

/// Changes a database behind the store's back, as another program (or damage) would.
void run_sql(const std::string& path, const char* sql) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(raw, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  sqlite3_close(raw);
}

namespace fs = std::filesystem;
using test::TempDir;

PartIndex P(const Assembly& a, const char* id) {
  auto p = a.find(id);
  EXPECT_TRUE(p.has_value()) << id;
  return p.value_or(0);
}

std::string message(const Diagnostic& d) { return format_as(d); }

/// A session with three pieces of advice (one retracted, one soft, one action-level) and a
/// trained learner, stored in `path`.
struct Fixture {
  Assembly a = test::builtin("cranfield");
  SessionSettings settings;
  std::unique_ptr<KnowledgeBase> kb;
  std::optional<learn::Learner> learner;

  void build(const std::string& path, std::uint64_t episodes = 300) {
    settings.seed = 7;
    kb = std::make_unique<KnowledgeBase>(a);
    auto db = Database::open(path, Mode::Create, &a, &settings);
    ASSERT_TRUE(db) << message(db.error());
    auto r1 = kb->add("the first red peg before the shaft", {Before{P(a, "round_peg1"), P(a, "shaft")}}, 1.0, false, 0);
    ASSERT_TRUE(r1.ok);
    ASSERT_FALSE(db->add_advice(*kb->find(r1.id)));
    PartSet later;
    later.insert(P(a, "round_peg1"));
    later.insert(P(a, "round_peg2"));
    auto r2 = kb->add("preferably a blue peg before the red pegs", {SetBefore{PartSet().with(P(a, "square_peg1")), later}},
                      kSoftWeight, true, 10);
    ASSERT_TRUE(r2.ok);
    ASSERT_FALSE(db->add_advice(*kb->find(r2.id)));
    auto r3 = kb->add("always position before assembling", {ActionBefore{a.all(), Action::Position, Action::Assemble}}, 1.0,
                      false, 20);
    ASSERT_TRUE(r3.ok);
    ASSERT_FALSE(db->add_advice(*kb->find(r3.id)));
    ASSERT_TRUE(kb->retract(r2.id));
    ASSERT_FALSE(db->retract_advice(r2.id, 30));
    learner.emplace(a, settings.hyper, settings.method, settings.seed);
    learner->set_constraints(*kb);
    for (std::uint64_t e = 0; e < episodes; ++e) learner->train_episode();
    ASSERT_FALSE(db->save_checkpoint(make_checkpoint(*learner, /*kb_revision=*/1)));
  }
};

TEST(Store, RoundTripAdviceAndTables) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());

  auto db = Database::open(path, Mode::ReadOnly);
  ASSERT_TRUE(db) << message(db.error());
  EXPECT_EQ(db->schema_version(), kSchemaVersion);
  EXPECT_EQ(db->assembly_hash(), assembly_hash(f.a));
  EXPECT_EQ(db->assembly().name, f.a.name);
  EXPECT_EQ(db->settings().seed, 7U);
  EXPECT_EQ(db->settings().method, f.settings.method);

  auto advice = db->advice();
  ASSERT_TRUE(advice) << message(advice.error());
  ASSERT_EQ(advice->size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    const Advice& want = f.kb->history()[i];
    const Advice& got = (*advice)[i];
    EXPECT_EQ(got.id, want.id);
    EXPECT_EQ(got.text, want.text);
    EXPECT_EQ(got.episode, want.episode);
    EXPECT_EQ(got.unix_ms, want.unix_ms);
    EXPECT_EQ(got.retracted, want.retracted);
    EXPECT_EQ(got.soft, want.soft);
    EXPECT_EQ(got.weight, want.weight);
    EXPECT_EQ(got.predicates.size(), want.predicates.size());
    ASSERT_EQ(got.constraints.size(), want.constraints.size());
    for (std::size_t k = 0; k < got.predicates.size(); ++k)
      EXPECT_EQ(describe(f.a, got.predicates[k]), describe(f.a, want.predicates[k]));
  }

  KnowledgeBase kb(db->assembly());
  ASSERT_FALSE(db->restore_into(kb));
  EXPECT_EQ(constraints_fingerprint(kb.constraints()), constraints_fingerprint(f.kb->constraints()));
  EXPECT_EQ(kb.active().size(), 2U);

  auto ck = db->checkpoint();
  ASSERT_TRUE(ck) << message(ck.error());
  ASSERT_TRUE(ck->has_value());
  EXPECT_EQ((*ck)->state.episodes, 300U);
  auto l = restore_learner(db->assembly(), db->settings(), *ck, kb.constraints(), path);
  ASSERT_TRUE(l) << message(l.error());
  const auto want = f.learner->export_state();
  const auto got = l->export_state();
  EXPECT_EQ(got.top_values, want.top_values);
  EXPECT_EQ(got.top_counts, want.top_counts);
  EXPECT_EQ(got.low_values, want.low_values);
  EXPECT_EQ(got.low_counts, want.low_counts);
  EXPECT_EQ(got.rng, want.rng);
  EXPECT_EQ(got.episodes, want.episodes);
  EXPECT_EQ(l->greedy_plan().parts, f.learner->greedy_plan().parts);
  // The resumed learner continues exactly as the original would have.
  for (int e = 0; e < 50; ++e) {
    f.learner->train_episode();
    l->train_episode();
  }
  EXPECT_EQ(l->export_state().top_values, f.learner->export_state().top_values);
}

TEST(Store, NewAdviceAfterTheCheckpointKeepsValuesResetsCounts) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());
  auto r = f.kb->add("the lever before the second red peg", {Before{P(f.a, "lever"), P(f.a, "round_peg2")}}, 1.0, false, 300);
  ASSERT_TRUE(r.ok);
  {
    auto db = Database::open(path, Mode::ReadWrite, &f.a);
    ASSERT_TRUE(db) << message(db.error());
    ASSERT_FALSE(db->add_advice(*f.kb->find(r.id)));
  }
  auto db = Database::open(path, Mode::ReadOnly);
  ASSERT_TRUE(db);
  KnowledgeBase kb(db->assembly());
  ASSERT_FALSE(db->restore_into(kb));
  EXPECT_EQ(kb.history().size(), 4U);
  auto ck = db->checkpoint();
  ASSERT_TRUE(ck && ck->has_value());
  EXPECT_NE((*ck)->constraints_hash, constraints_fingerprint(kb.constraints()));
  auto l = restore_learner(db->assembly(), db->settings(), *ck, kb.constraints(), path);
  ASSERT_TRUE(l) << message(l.error());
  EXPECT_EQ(constraints_fingerprint(l->constraints()), constraints_fingerprint(kb.constraints()));
  EXPECT_EQ(l->export_state().top_values, f.learner->export_state().top_values);
  for (auto c : l->export_state().top_counts) ASSERT_EQ(c, 0U);
}

TEST(Store, CreateRefusesAnExistingFileButTakesAnEmptyOne) {
  TempDir dir;
  Fixture f;
  const auto path = dir.file("s.heed");
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());
  const std::string before = test::read_file(path);
  auto again = Database::open(path, Mode::Create, &f.a, &f.settings);
  ASSERT_FALSE(again);
  EXPECT_NE(message(again.error()).find(path), std::string::npos);
  EXPECT_NE(message(again.error()).find("never overwrites"), std::string::npos) << message(again.error());
  EXPECT_EQ(test::read_file(path), before);

  const auto empty = dir.file("empty.heed");
  std::ofstream(empty).close();
  auto made = Database::open(empty, Mode::OpenOrCreate, &f.a, &f.settings);
  ASSERT_TRUE(made) << message(made.error());
  EXPECT_TRUE(made->created());

  auto missing = Database::open(dir.file("missing.heed"), Mode::ReadOnly);
  ASSERT_FALSE(missing);
  EXPECT_NE(message(missing.error()).find("missing.heed: no such file"), std::string::npos) << message(missing.error());
  EXPECT_FALSE(fs::exists(dir.file("missing.heed")));
}

void expect_refused(const std::string& path, Mode mode, const std::string& fragment, const Assembly* a = nullptr) {
  const std::string before = test::read_file(path);
  SessionSettings s;
  auto db = Database::open(path, mode, a, &s);
  ASSERT_FALSE(db) << "opened " << path;
  const std::string m = message(db.error());
  EXPECT_EQ(m.rfind(path + ":", 0), 0U) << m;
  EXPECT_NE(m.find(fragment), std::string::npos) << m;
  EXPECT_EQ(test::read_file(path), before) << "the file was changed";
}

TEST(Store, NotADatabase) {
  TempDir dir;
  const auto path = dir.file("notes.heed");
  std::ofstream(path) << "this is a shopping list, not a database\n";
  for (Mode m : {Mode::ReadOnly, Mode::ReadWrite, Mode::OpenOrCreate}) expect_refused(path, m, "not an SQLite database");
}

TEST(Store, Truncated) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 2000);
  ASSERT_FALSE(HasFatalFailure());
  f.kb.reset();
  const auto size = fs::file_size(path);
  ASSERT_GT(size, 8192U);
  fs::resize_file(path, size / 2);
  expect_refused(path, Mode::ReadOnly, "truncated");
  expect_refused(path, Mode::ReadWrite, "truncated");
  fs::resize_file(path, 60);
  expect_refused(path, Mode::OpenOrCreate, "truncated");
}

TEST(Store, CorruptBytes) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 2000);
  ASSERT_FALSE(HasFatalFailure());
  // Overwrite every page after the first with seeded noise: b-tree pages are garbage.
  const std::string original = test::read_file(path);
  std::string bytes = original;
  std::uint64_t x = 12345;
  for (std::size_t i = 4096; i < bytes.size(); ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    bytes[i] = static_cast<char>(x >> 56);
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  expect_refused(path, Mode::ReadOnly, "corrupted");
  expect_refused(path, Mode::ReadWrite, "corrupted");
}

TEST(Store, DamagedCheckpointIsCaughtByItsChecksum) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());
  ASSERT_NO_FATAL_FAILURE(run_sql(path, "UPDATE checkpoints SET top_values = zeroblob(length(top_values))"));
  auto db = Database::open(path, Mode::ReadOnly);
  ASSERT_TRUE(db) << message(db.error());
  auto ck = db->checkpoint();
  ASSERT_FALSE(ck);
  EXPECT_NE(message(ck.error()).find(path + ": the database is damaged: checkpoint"), std::string::npos)
      << message(ck.error());
}

// The checksum used to cover only the blobs: a changed size or count passed, and with
// low_contexts = 0 and empty low tables the learner read out of bounds. Now every column a
// restore reads is covered, and the learner refuses a state without a low-level context.
TEST(Store, TheChecksumCoversEveryColumnARestoreReads) {
  for (const char* change : {"episodes = episodes + 1", "low_contexts = low_contexts + 1", "low_classes = low_classes + 1",
                             "parts = parts + 1", "kb_revision = kb_revision + 1", "method = 'irl-pbrs'",
                             "hyper = replace(hyper, '{', '{ ')"}) {
    TempDir dir;
    const auto path = dir.file("s.heed");
    Fixture f;
    f.build(path, 20);
    ASSERT_FALSE(HasFatalFailure());
    ASSERT_NO_FATAL_FAILURE(run_sql(path, (std::string("UPDATE checkpoints SET ") + change).c_str()));
    auto db = Database::open(path, Mode::ReadOnly);
    ASSERT_TRUE(db) << message(db.error());
    auto ck = db->checkpoint();
    ASSERT_FALSE(ck) << change;
    EXPECT_NE(message(ck.error()).find("checkpoint: the tables do not match their checksum"), std::string::npos)
        << change << ": " << message(ck.error());
  }
}

learn::TrainingProgress sample_progress() {
  learn::TrainingProgress p;
  p.episodes_since_advice = 17;
  p.adapted_after = 3;
  p.stable = 14;
  p.converged = false;
  p.idle = false;
  p.window = {true, false, false, true, false};
  p.block = 5;
  p.block_violations = 2;
  p.rate_history = {0.1, 0.3, 0.0, 1.0 / 3.0};
  p.epsilon = 0.01;
  p.alpha = 0.15617376188860607;
  return p;
}

// Issue 12, item 2: the trainer's progress (episodes since the advice, converged, the
// violation statistics) is stored with the tables, so that a reopened session is the one
// that was closed.
TEST(Store, TheTrainersProgressRoundTripsWithTheCheckpoint) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 20);
  ASSERT_FALSE(HasFatalFailure());
  {
    auto db = Database::open(path, Mode::ReadWrite, &f.a);
    ASSERT_TRUE(db) << message(db.error());
    ASSERT_FALSE(db->save_checkpoint(make_checkpoint(*f.learner, /*kb_revision=*/1, sample_progress())));
  }
  auto db = Database::open(path, Mode::ReadOnly);
  ASSERT_TRUE(db) << message(db.error());
  auto ck = db->checkpoint();
  ASSERT_TRUE(ck && ck->has_value()) << (ck ? "" : message(ck.error()));
  ASSERT_TRUE((*ck)->progress);
  EXPECT_EQ(*(*ck)->progress, sample_progress());
  // Resumed on the same advice: the stored progress; on new advice: as new advice leaves it.
  EXPECT_EQ(resume_progress(*ck, f.kb->constraints()), sample_progress());
  auto more = f.kb->constraints();
  more.pop_back();
  auto advised = sample_progress();
  advised.advised();
  EXPECT_EQ(resume_progress(*ck, more), advised);
  EXPECT_EQ(advised.episodes_since_advice, 0U);
  EXPECT_EQ(advised.window, sample_progress().window);
  // A checkpoint without a progress (the fixture's first one) gives none.
  EXPECT_FALSE(resume_progress(std::nullopt, f.kb->constraints()));
}

TEST(Store, TheChecksumCoversTheTrainersProgress) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 20);
  ASSERT_FALSE(HasFatalFailure());
  {
    auto db = Database::open(path, Mode::ReadWrite, &f.a);
    ASSERT_TRUE(db);
    ASSERT_FALSE(db->save_checkpoint(make_checkpoint(*f.learner, /*kb_revision=*/1, sample_progress())));
  }
  for (const char* change : {"trainer = replace(trainer, '\"idle\":false', '\"idle\":true')", "trainer = NULL"}) {
    const auto copy = dir.file("copy.heed");
    fs::remove(copy);
    fs::copy_file(path, copy);
    ASSERT_NO_FATAL_FAILURE(run_sql(copy, (std::string("UPDATE checkpoints SET ") + change).c_str()));
    auto db = Database::open(copy, Mode::ReadOnly);
    ASSERT_TRUE(db) << message(db.error());
    auto ck = db->checkpoint();
    ASSERT_FALSE(ck) << change;
    EXPECT_NE(message(ck.error()).find("the database is damaged: checkpoint"), std::string::npos)
        << change << ": " << message(ck.error());
  }
}

// A file of schema version 1 (checkpoints without the trainer's progress) is read as it is
// and migrated when it is opened for writing; its checkpoint has no progress.
TEST(Store, ASchemaVersion1FileIsReadAndMigrated) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 20);
  ASSERT_FALSE(HasFatalFailure());
  ASSERT_NO_FATAL_FAILURE(run_sql(path,
                                  "ALTER TABLE checkpoints DROP COLUMN trainer; PRAGMA user_version = 1; "
                                  "UPDATE meta SET value = '1' WHERE key = 'schema_version'"));
  {
    auto db = Database::open(path, Mode::ReadOnly);
    ASSERT_TRUE(db) << message(db.error());
    EXPECT_EQ(db->schema_version(), 1);
    auto ck = db->checkpoint();
    ASSERT_TRUE(ck && ck->has_value()) << (ck ? "" : message(ck.error()));
    EXPECT_FALSE((*ck)->progress);
    EXPECT_EQ((*ck)->state.episodes, 20U);
  }
  auto db = Database::open(path, Mode::ReadWrite, &f.a);
  ASSERT_TRUE(db) << message(db.error());
  EXPECT_EQ(db->schema_version(), kSchemaVersion);
  ASSERT_FALSE(db->save_checkpoint(make_checkpoint(*f.learner, /*kb_revision=*/1, sample_progress())));
  auto ck = db->checkpoint();
  ASSERT_TRUE(ck && ck->has_value());
  EXPECT_EQ((*ck)->progress, sample_progress());
}

TEST(Store, AStateWithoutALowLevelContextIsRefused) {
  TempDir dir;
  Fixture f;
  f.build(dir.file("s.heed"), 20);
  ASSERT_FALSE(HasFatalFailure());
  auto ck = make_checkpoint(*f.learner, /*kb_revision=*/1);
  ck.state.low_contexts = 0;
  ck.state.low_values.clear();
  ck.state.low_counts.clear();
  auto l = restore_learner(f.a, f.settings, ck, f.kb->constraints(), "crafted.heed");
  ASSERT_FALSE(l);
  EXPECT_NE(message(l.error()).find("no context to train in"), std::string::npos) << message(l.error());
}

// quick_check reads the whole file: a read-only open (every poll of heed plan) no longer
// pays for it. Damage in pages that a read does not touch is found where a session is
// resumed for writing.
TEST(Store, OnlyAResumeChecksTheWholeFile) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 20);
  ASSERT_FALSE(HasFatalFailure());
  ASSERT_NO_FATAL_FAILURE(run_sql(path,
                                  "CREATE TABLE junk(x); WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n "
                                  "WHERE i < 20) INSERT INTO junk SELECT randomblob(2000) FROM n; PRAGMA wal_checkpoint(TRUNCATE);"));
  std::int64_t root = 0, page_size = 0;
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    auto one = [&](const char* sql) {
      sqlite3_stmt* st = nullptr;
      EXPECT_EQ(sqlite3_prepare_v2(raw, sql, -1, &st, nullptr), SQLITE_OK);
      EXPECT_EQ(sqlite3_step(st), SQLITE_ROW);
      const std::int64_t v = sqlite3_column_int64(st, 0);
      sqlite3_finalize(st);
      return v;
    };
    root = one("SELECT rootpage FROM sqlite_master WHERE name = 'junk'");
    page_size = one("PRAGMA page_size");
    sqlite3_close(raw);
  }
  ASSERT_GT(root, 1);
  ASSERT_FALSE(fs::exists(path + "-wal") && fs::file_size(path + "-wal") > 0);
  {
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    file.seekp((root - 1) * page_size);
    const std::string garbage(64, '\xff');
    file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  auto ro = Database::open(path, Mode::ReadOnly);
  ASSERT_TRUE(ro) << message(ro.error());
  auto ck = ro->checkpoint();
  ASSERT_TRUE(ck) << message(ck.error());
  EXPECT_TRUE(ck->has_value());
  KnowledgeBase kb(f.a);
  EXPECT_FALSE(ro->restore_into(kb));
  expect_refused(path, Mode::ReadWrite, "corrupted");
}

TEST(Store, ReadOnlyFileAndDirectory) {
  TempDir dir;
  const auto sub = dir.file("ro");
  fs::create_directory(sub);
  const auto path = sub + "/s.heed";
  Fixture f;
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expect_refused(path, Mode::ReadWrite, "read-only");
  expect_refused(path, Mode::OpenOrCreate, "read-only");
  {
    auto db = Database::open(path, Mode::ReadOnly);  // heed plan still reads it
    ASSERT_TRUE(db) << message(db.error());
    EXPECT_TRUE(db->advice());
  }
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  fs::permissions(sub, fs::perms::owner_read | fs::perms::owner_exec);
  expect_refused(path, Mode::ReadWrite, "directory");
  auto created = Database::open(sub + "/new.heed", Mode::Create, &f.a, &f.settings);
  EXPECT_FALSE(created);
  EXPECT_FALSE(fs::exists(sub + "/new.heed"));
  {
    auto db = Database::open(path, Mode::ReadOnly);
    ASSERT_TRUE(db) << message(db.error());
    EXPECT_TRUE(db->checkpoint());
  }
  fs::permissions(sub, fs::perms::owner_all);
}

TEST(Store, ForeignSqliteDatabase) {
  TempDir dir;
  const auto path = dir.file("other.db");
  ASSERT_NO_FATAL_FAILURE(run_sql(path, "CREATE TABLE customers(id INTEGER PRIMARY KEY, name TEXT); INSERT INTO customers(name) VALUES ('x')"));
  const Assembly a = test::builtin("cranfield");
  for (Mode m : {Mode::ReadOnly, Mode::ReadWrite, Mode::OpenOrCreate, Mode::Create})
    expect_refused(path, m, m == Mode::Create ? "never overwrites" : "another program", &a);
}

TEST(Store, AnotherAssembly) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());
  const Assembly pyramid = test::builtin("pyramid");
  expect_refused(path, Mode::ReadWrite, "another assembly", &pyramid);
  expect_refused(path, Mode::ReadOnly, "another assembly", &pyramid);
  EXPECT_TRUE(Database::open(path, Mode::ReadWrite, &f.a));
}

TEST(Store, FutureSchemaVersionIsRefused) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());
  ASSERT_NO_FATAL_FAILURE(run_sql(path, "PRAGMA user_version = 99; UPDATE meta SET value = '99' WHERE key = 'schema_version'"));
  expect_refused(path, Mode::ReadOnly, "schema version 99, newer than this heed");
  expect_refused(path, Mode::ReadWrite, "schema version 99, newer than this heed");
}

TEST(Store, AnInterruptedCreationIsCompletedNotRefused) {
  // An SQLite file without any table (creation killed before its first commit) holds
  // nothing: OpenOrCreate initialises it, ReadOnly says it holds no session.
  TempDir dir;
  const auto path = dir.file("s.heed");
  ASSERT_NO_FATAL_FAILURE(run_sql(path, "PRAGMA journal_mode = WAL"));
  ASSERT_GT(fs::file_size(path), 0U);
  expect_refused(path, Mode::ReadOnly, "holds no heed session");
  const Assembly a = test::builtin("cranfield");
  SessionSettings s;
  auto db = Database::open(path, Mode::OpenOrCreate, &a, &s);
  ASSERT_TRUE(db) << message(db.error());
  EXPECT_TRUE(db->created());
}

TEST(Store, AStoredAssemblyWithAKeyTooDeepIsRefusedByEveryReader) {
  // Issue 25, item 3: the stored TOML is parsed by every reader, and its hash is easy to
  // recompute; a key of 40,000 components crashed them all.
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 20);
  ASSERT_FALSE(HasFatalFailure());
  std::string key = "a";
  for (int i = 1; i < 40'000; ++i) key += ".a";
  const std::string toml = key + " = 1\n" + to_toml(f.a);
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(raw, "UPDATE meta SET value = ?1 WHERE key = ?2", -1, &st, nullptr), SQLITE_OK);
  for (const auto& [k, v] : {std::pair<std::string, std::string>{"assembly_toml", toml}, {"assembly_hash", text_hash(toml)}}) {
    sqlite3_bind_text(st, 1, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 2, k.c_str(), -1, SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_close(raw);
  const std::string want = path + ": the stored assembly does not load: " + path +
                           " (stored assembly):1:1: a dotted key of more than";
  for (Mode m : {Mode::ReadOnly, Mode::ReadWrite}) {
    auto db = Database::open(path, m);
    ASSERT_FALSE(db);
    EXPECT_EQ(message(db.error()).substr(0, want.size()), want) << message(db.error());
  }
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"plan", "--db", path}, {"export", "--db", path, "--json"}, {"--db", path}, {"serve", "--db", path, "--port", "0"}}) {
    auto r = test::run_heed(args, ":quit\n", 60);
    EXPECT_EQ(r.status, 2) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(want), std::string::npos) << args[0] << ": " << r.err;
  }
  auto load = test::run_heed({"--json"}, ":load " + path + "\n", 60);
  EXPECT_EQ(load.status, 1) << load.err;  // a failed line, answered
  EXPECT_NE(load.out.find(want), std::string::npos) << load.out;
}

TEST(Store, DevicesAndOversizedFilesAreRefusedBeforeSqliteOpensThem) {
  // Issue 25, item 5: the same words for a character device as every other reader uses, and a
  // session file has a size limit too (checked on a sparse file: no disk is used).
  const Assembly a = test::builtin("cranfield");
  SessionSettings s;
  for (Mode m : {Mode::ReadOnly, Mode::ReadWrite, Mode::OpenOrCreate, Mode::Create}) {
    auto db = Database::open("/dev/zero", m, &a, &s);
    ASSERT_FALSE(db);
    EXPECT_EQ(message(db.error()),
              "/dev/zero: is a character device (a terminal, or a device such as /dev/zero), not a session file");
  }
  TempDir dir;
  const auto path = dir.file("huge.heed");
  { std::ofstream(path) << "SQLite format 3"; }
  fs::resize_file(path, kSessionFile.limit + 1);
  for (Mode m : {Mode::ReadOnly, Mode::ReadWrite})
    EXPECT_EQ(message(Database::open(path, m).error()), path + ": larger than the 4096 MiB limit for session files");
  auto r = test::run_heed({"plan", "--db", "/dev/zero"}, "", 60);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/dev/zero: is a character device"), std::string::npos) << r.err;
}

TEST(Store, ReplaceSessionForResetAndLoad) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path);
  ASSERT_FALSE(HasFatalFailure());
  auto db = Database::open(path, Mode::ReadWrite, &f.a);
  ASSERT_TRUE(db);
  SessionSettings s = f.settings;
  s.method = learn::Method::IrlPbrs;
  ASSERT_FALSE(db->replace_session({}, std::nullopt, s));
  auto ro = Database::open(path, Mode::ReadOnly);
  ASSERT_TRUE(ro);
  EXPECT_TRUE(ro->advice()->empty());
  EXPECT_FALSE(ro->checkpoint()->has_value());
  EXPECT_EQ(ro->settings().method, learn::Method::IrlPbrs);
}

TEST(Store, AReaderNeverSeesAHalfWrittenCheckpoint) {
  TempDir dir;
  const auto path = dir.file("s.heed");
  Fixture f;
  f.build(path, 10);
  ASSERT_FALSE(HasFatalFailure());
  std::atomic<bool> done{false};
  std::atomic<int> reads{0}, bad{0};
  std::string first_bad;
  std::thread reader([&] {
    auto db = Database::open(path, Mode::ReadOnly);
    if (!db) {
      first_bad = message(db.error());
      ++bad;
      return;
    }
    KnowledgeBase kb(db->assembly());
    if (db->restore_into(kb)) ++bad;
    while (!done) {
      auto ck = db->checkpoint();
      if (!ck || !ck->has_value()) {
        if (first_bad.empty()) first_bad = ck ? "no checkpoint" : message(ck.error());
        ++bad;
        continue;
      }
      auto l = restore_learner(db->assembly(), db->settings(), *ck, kb.constraints(), path);
      if (!l) {
        if (first_bad.empty()) first_bad = message(l.error());
        ++bad;
      }
      ++reads;
    }
  });
  {
    auto db = Database::open(path, Mode::ReadWrite, &f.a);
    ASSERT_TRUE(db) << message(db.error());
    for (int i = 0; i < 40; ++i) {
      for (int e = 0; e < 25; ++e) f.learner->train_episode();
      ASSERT_FALSE(db->save_checkpoint(make_checkpoint(*f.learner, /*kb_revision=*/1)));
    }
  }
  while (reads < 20 && bad == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  done = true;
  reader.join();
  EXPECT_EQ(bad.load(), 0) << first_bad;
  EXPECT_GE(reads.load(), 20);
}

}  // namespace
}  // namespace heed::store
