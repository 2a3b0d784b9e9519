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
  // The same learner goes on as it was, with its training progress: still
  // idle at the same episode, with the same statistics (a fresh one would be re-advised and
  // train again).
  const auto after = s->settle();
  EXPECT_TRUE(after->idle);
  EXPECT_EQ(after->episodes, trained->episodes);
  EXPECT_EQ(after->episodes_since_advice, trained->episodes_since_advice);
  EXPECT_EQ(after->rate_history, trained->rate_history);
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
  const auto ticket = s->ticket;
  ASSERT_NO_FATAL_FAILURE(run_sql(db,
                                  "CREATE TRIGGER no_update BEFORE UPDATE ON advice BEGIN SELECT RAISE(ABORT, 'disk full'); END;"
                                  "CREATE TRIGGER no_insert BEFORE INSERT ON advice BEGIN SELECT RAISE(ABORT, 'disk full'); END;"));

  const Reply undo = s->handle_line(":undo");
  EXPECT_FALSE(undo.ok);
  EXPECT_NE(undo.text.find("nothing was retracted"), std::string::npos) << undo.text;
  EXPECT_EQ(s->kb->active().size(), 1u);
  EXPECT_FALSE(s->kb->history().at(0).retracted);
  EXPECT_EQ(s->kb->constraints(), constraints);
  EXPECT_EQ(s->ticket, ticket);  // the trainer was not told
  EXPECT_EQ(s->trainer->wait_for([](const auto&) { return true; }, std::chrono::seconds(0))->ticket, ticket);

  const Reply advice = s->handle_line("Place the red pegs before the spacer.");
  EXPECT_FALSE(advice.ok);
  EXPECT_NE(advice.text.find("the advice was not taken"), std::string::npos) << advice.text;
  EXPECT_EQ(s->kb->history().size(), 1u);  // not even as retracted
  EXPECT_EQ(s->kb->constraints(), constraints);
  const Reply listed = s->handle_line(":advice");
  EXPECT_EQ(listed.json["advice"].size(), 1u) << listed.json;

  // :save writes what memory holds: one piece of advice.
  const Reply saved = s->handle_line(":save " + dir.file("copy.heed"));
  ASSERT_TRUE(saved.ok) << saved.text;
  EXPECT_EQ(saved.json["advice"].get<std::size_t>(), 1u);
}

// On a terminal, a sentence with two readings waits for the user to pick one with 1 or 2.
TEST(Session, AnAmbiguousSentenceWaitsForOneOrTwo) {
  ReplOptions o;
  auto created = Session::create(o, /*interactive=*/true);
  ASSERT_TRUE(created) << format_as(created.error());
  auto& s = *created.value();
  ASSERT_TRUE(s.handle_line("the shaft and the spacer before the red pegs").ok);
  const Reply ask = s.handle_line("it goes before the lever");
  EXPECT_TRUE(ask.ok);
  EXPECT_EQ(ask.json["kind"], "ambiguous");
  EXPECT_NE(ask.text.find("1) the green spacer before the purple lever"), std::string::npos) << ask.text;
  EXPECT_NE(ask.text.find("2) the white shaft before the purple lever"), std::string::npos) << ask.text;
  EXPECT_EQ(s.kb->active().size(), 1u) << "nothing is taken before the user picks";
  const Reply pick = s.handle_line("2");
  ASSERT_TRUE(pick.ok) << pick.text;
  EXPECT_EQ(pick.json["understood"], "the white shaft before the purple lever");
  ASSERT_EQ(s.kb->active().size(), 2u);
  EXPECT_EQ(s.kb->active().back()->text, "it goes before the lever");
  // "2" with nothing pending is a line without advice: it changes nothing.
  const Reply stray = s.handle_line("2");
  EXPECT_EQ(stray.json["kind"], "chat");
  EXPECT_EQ(s.kb->active().size(), 2u);
}

}  // namespace
}  // namespace heed::repl
