// Session: one line in, one Reply out, with the real trainer behind it.
#include "repl/session.hpp"

#include <gtest/gtest.h>

#include <sqlite3.h>

#include <stdexcept>

#include "support/test_support.hpp"

namespace heed::repl {
namespace {

void run_sql(const std::string& path, const char* sql) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(raw, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql << ": " << sqlite3_errmsg(raw);
  sqlite3_close(raw);
}

std::unique_ptr<Session> make_session(const std::string& db = "") {
  ReplOptions o;
  o.json = true;
  o.db = db;
  auto s = Session::create(o, /*interactive=*/false);
  EXPECT_TRUE(s) << (s ? "" : format_as(s.error()));
  return s ? std::move(s).value() : nullptr;
}

// An exception while the trainer thread builds its learner is reported as an error reply
// (it used to call std::terminate), and :reset starts a working trainer again.
TEST(Session, ATrainerThatFailedToBuildItsLearnerAnswersWithAnError) {
  auto s = make_session();
  ASSERT_TRUE(s);
  s->trainer->stop();
  s->trainer = std::make_unique<LearnerTrainer>(
      []() -> std::unique_ptr<learn::Learner> { throw std::bad_alloc(); }, TrainerSettings{});
  s->ticket = s->trainer->advise({});
  const Reply r = s->handle_line("Start with the yellow faceplate.");
  EXPECT_FALSE(r.ok) << r.json;
  ASSERT_TRUE(r.error);
  EXPECT_NE(r.error->message.find("the trainer stopped: std::bad_alloc"), std::string::npos) << r.error->message;
  EXPECT_FALSE(r.json["ok"].get<bool>());
  const Reply plan = s->handle_line(":plan");
  EXPECT_FALSE(plan.ok);
  EXPECT_TRUE(s->handle_line("# a comment").ok);
  EXPECT_TRUE(s->handle_line(":quit").quit);
  const Reply reset = s->handle_line(":reset");
  EXPECT_TRUE(reset.ok) << reset.json;
  EXPECT_TRUE(s->handle_line(":plan").ok);
}

// :reset stopped the trainer, the database refused the reset, and the new trainer started
// from a fresh learner: the learned values were gone, and the next checkpoint overwrote the
// stored ones. Now the reset that cannot be recorded goes on with the learner it had.
TEST(Session, AResetTheDatabaseRefusesKeepsTheLearner) {
  test::TempDir dir;
  const std::string db = dir.file("s.heed");
  auto s = make_session(db);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->handle_line("Start with the yellow faceplate.").ok);
  const auto trained = s->settle();
  ASSERT_TRUE(trained->idle);
  ASSERT_GT(trained->episodes, 0u);
  ASSERT_NO_FATAL_FAILURE(
      run_sql(db, "CREATE TRIGGER refuse BEFORE DELETE ON advice BEGIN SELECT RAISE(ABORT, 'the disk is full'); END;"));

  const Reply r = s->handle_line(":reset");
  EXPECT_FALSE(r.ok);
  ASSERT_TRUE(r.error);
  EXPECT_NE(r.error->message.find("nothing was reset"), std::string::npos) << r.error->message;
  EXPECT_NE(r.error->message.find("the disk is full"), std::string::npos) << r.error->message;
  EXPECT_EQ(s->kb->active().size(), 1u);
  // The same learner goes on: its episode count carries on from where it was (a fresh one
  // would start again from 0 and, with the same seed, settle at the same count as before).
  const auto after = s->settle();
  EXPECT_TRUE(after->idle);
  EXPECT_GT(after->episodes, trained->episodes);
  EXPECT_EQ(after->plan.parts, trained->plan.parts);
}

// A retraction whose recording failed used to stay applied in memory (and reach the
// trainer); advice whose recording failed stayed in the history as "retracted", so :advice
// listed it and :save wrote it. An operation that cannot be recorded changes nothing.
TEST(Session, AnOperationThatCannotBeRecordedLeavesMemoryAsItWas) {
  test::TempDir dir;
  const std::string db = dir.file("s.heed");
  auto s = make_session(db);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->handle_line("Start with the yellow faceplate.").ok);
  s->settle();
  const auto constraints = s->kb->constraints();
  const auto revision = s->kb->revision();
  const auto ticket = s->ticket;
  ASSERT_NO_FATAL_FAILURE(run_sql(db,
                                  "CREATE TRIGGER no_update BEFORE UPDATE ON advice BEGIN SELECT RAISE(ABORT, 'disk full'); END;"
                                  "CREATE TRIGGER no_insert BEFORE INSERT ON advice BEGIN SELECT RAISE(ABORT, 'disk full'); END;"));

  const Reply undo = s->handle_line(":undo");
  EXPECT_FALSE(undo.ok);
  EXPECT_NE(undo.text.find("nothing was retracted"), std::string::npos) << undo.text;
  EXPECT_EQ(s->kb->active().size(), 1u);
  EXPECT_FALSE(s->kb->history().at(0).retracted);
  EXPECT_EQ(s->kb->constraints().size(), constraints.size());
  EXPECT_EQ(s->kb->revision(), revision);
  EXPECT_EQ(s->ticket, ticket);  // the trainer was not told
  EXPECT_EQ(s->trainer->wait_for([](const auto&) { return true; }, std::chrono::seconds(0))->ticket, ticket);

  const Reply advice = s->handle_line("Place the red pegs before the spacer.");
  EXPECT_FALSE(advice.ok);
  EXPECT_NE(advice.text.find("the advice was not taken"), std::string::npos) << advice.text;
  EXPECT_EQ(s->kb->history().size(), 1u);  // not even as retracted
  EXPECT_EQ(s->kb->revision(), revision);
  const Reply listed = s->handle_line(":advice");
  EXPECT_EQ(listed.json["advice"].size(), 1u) << listed.json;

  // :save writes what memory holds: one piece of advice.
  const Reply saved = s->handle_line(":save " + dir.file("copy.heed"));
  ASSERT_TRUE(saved.ok) << saved.text;
  EXPECT_EQ(saved.json["advice"].get<std::size_t>(), 1u);
}

}  // namespace
}  // namespace heed::repl
