// Session: one line in, one Reply out, with the real trainer behind it.
#include "repl/session.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/test_support.hpp"

namespace heed::repl {
namespace {

std::unique_ptr<Session> make_session() {
  ReplOptions o;
  o.json = true;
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

}  // namespace
}  // namespace heed::repl
