// The background trainer with the real learner: advice in through the queue, snapshots out.
#include "repl/trainer.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <thread>

#include "heed/learn/learner.hpp"
#include "support/test_support.hpp"

namespace heed::repl {
namespace {

using T = Trainer<learn::Learner>;

std::unique_ptr<T> make(const Assembly& a, std::uint64_t seed, TrainerSettings s = {}) {
  return std::make_unique<T>([&a, seed] { return std::make_unique<learn::Learner>(a, learn::Hyperparameters{}, learn::Method::Improved, seed); }, s);
}

std::vector<Constraint> reference_chain(const Assembly& a) {
  KnowledgeBase kb(a);
  std::vector<Predicate> preds;
  for (std::size_t i = 0; i + 1 < a.reference.size(); ++i) preds.push_back(Before{a.reference[i], a.reference[i + 1]});
  EXPECT_TRUE(kb.add("reference", preds).ok);
  return kb.constraints();
}

TEST(Trainer, SettlesOnAdviceWithAValidPlanAndThenIdles) {
  const Assembly a = test::builtin("cranfield");
  auto t = make(a, 11);
  const auto ticket = t->advise(reference_chain(a));
  auto s = t->wait_settled(ticket, std::chrono::seconds(60));
  ASSERT_EQ(s->ticket, ticket);
  ASSERT_TRUE(s->idle);
  EXPECT_TRUE(s->converged);
  EXPECT_TRUE(s->plan.valid());
  EXPECT_EQ(s->plan.parts, a.reference);
  ASSERT_TRUE(s->adapted_after);
  // idle means idle: no more episodes until new advice
  const auto episodes = s->episodes;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(t->snapshot()->episodes, episodes);
}

TEST(Trainer, SameSeedSameSettledState) {
  const Assembly a = test::builtin("cranfield");
  auto run = [&] {
    auto t = make(a, 4);
    auto first = t->wait_for([](const auto& s) { return s.idle; }, std::chrono::seconds(60));
    const auto ticket = t->advise(reference_chain(a));
    auto s = t->wait_settled(ticket, std::chrono::seconds(60));
    return std::make_pair(first->episodes, s->episodes);
  };
  EXPECT_EQ(run(), run());
}

// Issue 12, item 2: a trainer resumed with the progress of an idle one stays idle (a
// reopened converged session used to train 20 more episodes each time it was looked at),
// and one resumed mid-training goes on exactly as the uninterrupted one.
TEST(Trainer, AResumedTrainerGoesOnWhereTheStoredOneStopped) {
  const Assembly a = test::builtin("cranfield");
  struct Stored {
    learn::LearnerState state;
    std::vector<Constraint> constraints;
    learn::TrainingProgress progress;
  };
  auto resume = [&](const Stored& st, const T::Checkpoint& checkpoint = {}) {
    return std::make_unique<T>(
        [&a, st] {
          auto l = std::make_unique<learn::Learner>(a, learn::Hyperparameters{}, learn::Method::Improved, 4);
          l->set_constraints(st.constraints);
          EXPECT_FALSE(l->import_state(st.state));
          return l;
        },
        TrainerSettings{}, T::Notify{}, checkpoint, st.progress);
  };
  auto t = make(a, 4);
  const auto ticket = t->advise(reference_chain(a));
  const auto settled = t->wait_settled(ticket, std::chrono::seconds(60));
  ASSERT_TRUE(settled->converged);
  Stored idle;
  ASSERT_TRUE(t->with_learner(
      [&](const learn::Learner& l, const learn::TrainingProgress& p) {
        idle = {l.export_state(), l.constraints(), p};
      },
      std::chrono::seconds(60)));
  EXPECT_TRUE(idle.progress.idle);
  EXPECT_EQ(idle.progress.episodes_since_advice, settled->episodes_since_advice);

  std::size_t checkpoints = 0;
  auto r = resume(idle, [&](const learn::Learner&, std::uint64_t, const learn::TrainingProgress&) { ++checkpoints; });
  const auto s = r->wait_settled(0, std::chrono::seconds(60));
  EXPECT_TRUE(s->idle);
  EXPECT_TRUE(s->converged);
  EXPECT_EQ(s->episodes, settled->episodes);
  EXPECT_EQ(s->episodes_since_advice, settled->episodes_since_advice);
  EXPECT_EQ(s->adapted_after, settled->adapted_after);
  EXPECT_EQ(s->violation_rate, settled->violation_rate);
  EXPECT_EQ(s->rate_history, settled->rate_history);
  EXPECT_EQ(s->alpha, settled->alpha);
  EXPECT_EQ(s->plan.parts, settled->plan.parts);
  r->stop();
  EXPECT_EQ(checkpoints, 0U) << "an idle trainer that did nothing has nothing to save";

  // New advice after the resumption: the same answer as the uninterrupted trainer gives.
  auto again = resume(idle);
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("square before round", {Before{*a.find("square_peg1"), *a.find("round_peg1")}}).ok);
  const auto want = t->wait_settled(t->advise(kb.constraints()), std::chrono::seconds(60));
  const auto got = again->wait_settled(again->advise(kb.constraints()), std::chrono::seconds(60));
  EXPECT_EQ(got->episodes, want->episodes);
  EXPECT_EQ(got->episodes_since_advice, want->episodes_since_advice);
  EXPECT_EQ(got->rate_history, want->rate_history);
  EXPECT_EQ(got->violation_rate, want->violation_rate);
  EXPECT_EQ(got->plan.parts, want->plan.parts);
}

TEST(Trainer, BudgetBoundsAnUnconvergedRun) {
  const Assembly a = test::builtin("cranfield");
  TrainerSettings st;
  st.budget_episodes = 7;
  st.stable_episodes = 1000000;  // never "converged"
  auto t = make(a, 2, st);
  auto s = t->wait_for([](const auto& x) { return x.idle; }, std::chrono::seconds(60));
  EXPECT_TRUE(s->idle);
  EXPECT_FALSE(s->converged);
  EXPECT_EQ(s->episodes, 7u);
}

TEST(Trainer, PaceThrottlesAndStopIsPrompt) {
  const Assembly a = test::builtin("cranfield");
  TrainerSettings st;
  st.pace = 20;  // 20 episodes per second
  st.stable_episodes = 1000000;
  st.budget_episodes = 0;
  auto t = make(a, 2, st);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto n = t->snapshot()->episodes;
  EXPECT_LE(n, 20u);  // far below full speed, whatever the machine
  const auto start = std::chrono::steady_clock::now();
  t->stop();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

// Issue 26, item 3: after an idle prompt the paced trainer ran 20 episodes at once (its
// tick was in the past by the idle time). Questions (visits) wake the trainer too; they must
// not speed it up either. The bounds are upper bounds: a loaded machine only lowers counts.
TEST(Trainer, PaceHoldsAfterAnIdlePromptAndWhileQuestionsArrive) {
  const Assembly a = test::builtin("cranfield");
  TrainerSettings st;
  st.pace = 20;  // one episode every 50 ms
  auto t = make(a, 2, st);
  const auto first = t->wait_settled(t->advise(reference_chain(a)), std::chrono::seconds(60));
  ASSERT_TRUE(first->idle);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // the idle prompt
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("square before round", {Before{*a.find("square_peg1"), *a.find("round_peg1")}}).ok);
  const auto ticket = t->advise(kb.constraints());
  const auto start = std::chrono::steady_clock::now();
  t->wait_for([&](const auto& s) { return s.ticket == ticket; }, std::chrono::seconds(60));
  std::this_thread::sleep_for(std::chrono::milliseconds(200) - (std::chrono::steady_clock::now() - start));
  const auto after_idle = t->snapshot()->episodes_since_advice;
  EXPECT_LE(after_idle, 6u) << "200 ms at 20 episodes a second: 4 ticks and the first episode, not a burst";
  // 40 questions in 200 ms: they are answered, and the pace holds.
  const auto before = t->snapshot()->episodes;
  const auto asked = std::chrono::steady_clock::now();
  for (int i = 0; i < 40; ++i) {
    ASSERT_TRUE(t->with_learner([](const learn::Learner&) {}, std::chrono::seconds(60)));
    std::this_thread::sleep_until(asked + std::chrono::milliseconds(5 * (i + 1)));
  }
  EXPECT_LE(t->snapshot()->episodes - before, 6u) << "questions must not speed the trainer up";
  t->stop();
}

// Building the learner on the trainer thread used to call std::terminate when it threw.
TEST(Trainer, ALearnerThatCannotBeBuiltIsAFailureNotATermination) {
  T t([]() -> std::unique_ptr<learn::Learner> { throw std::runtime_error("no room for the fitness tables"); }, {});
  const auto ticket = t.advise({});
  const auto s = t.wait_settled(ticket, std::chrono::seconds(60));
  EXPECT_EQ(s->failure, "no room for the fitness tables");
  EXPECT_TRUE(s->idle);
  EXPECT_EQ(s->episodes, 0u);
  // Nothing waits on a thread that is gone.
  EXPECT_FALSE(t.with_learner([](const learn::Learner&) {}, std::chrono::seconds(60)));
  t.set_pace(5);
  t.stop();
}

TEST(Trainer, PacePeriodFitsTheClockOverTheWholeRange) {
  EXPECT_TRUE(valid_pace(0.0));
  EXPECT_TRUE(valid_pace(kMinPace));
  EXPECT_TRUE(valid_pace(kMaxPace));
  EXPECT_FALSE(valid_pace(1e-300));  // its period (1e300 s) does not fit any integer duration
  EXPECT_FALSE(valid_pace(-1.0));
  EXPECT_FALSE(valid_pace(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(valid_pace(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(pace_period(kMinPace), std::chrono::seconds(1000));
  EXPECT_EQ(pace_period(kMaxPace), std::chrono::nanoseconds(1));
  EXPECT_EQ(pace_period(20), std::chrono::milliseconds(50));
  EXPECT_EQ(pace_period(1e-300), pace_period(kMinPace));  // clamped, never undefined
}

}  // namespace
}  // namespace heed::repl
