#include "repl/count_worker.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "support/test_support.hpp"

namespace heed::repl {
namespace {

/// Polls `done` until it holds or the child deadline passes (a count starts on its thread).
template <class F>
bool eventually(F&& done) {
  const auto end = std::chrono::steady_clock::now() + test::kChildDeadline;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

std::vector<PartSet> chain(std::size_t n) {
  std::vector<PartSet> pred(n);
  for (std::size_t i = 1; i < n; ++i) pred[i].insert(i - 1);
  return pred;
}

/// Two chains of `len` parts, each part of the second after the first chain's part before
/// its own position: about len^2/2 downsets, more than a quick count's budget for len 100.
std::vector<PartSet> ladder(std::size_t len) {
  std::vector<PartSet> pred(2 * len);
  for (std::size_t i = 1; i < len; ++i) {
    pred[i].insert(i - 1);
    pred[len + i].insert(len + i - 1);
    pred[len + i].insert(i - 1);
  }
  return pred;
}

/// The crown of three: beyond the exact recursion's budget, so it is estimated.
std::vector<PartSet> crown() { return test::crown(40, 3); }

TEST(CountWorker, CountsBothRelationsExactly) {
  CountWorker w;
  std::vector<PartSet> one_before(3);  // a before b, c free: 3 sequences
  one_before[1].insert(0);
  const CountPair c = w.wait(CountQuery{std::vector<PartSet>(3), one_before});
  EXPECT_EQ(c.advice.text(), "6");
  EXPECT_EQ(c.both.text(), "3");
  // Known now: get() answers at once, without counting again.
  const auto again = w.get(CountQuery{std::vector<PartSet>(3), one_before});
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->both.text(), "3");
  EXPECT_EQ(w.started(), 0u);  // small: counted at once on this thread, never on the worker
}

// A count beyond the quick budget is made on the worker and announced. (The ladder's count
// passes 2^128 and is still exact.)
TEST(CountWorker, ALargerCountIsMadeOnTheWorker) {
  std::atomic<int> notified{0};
  CountWorker w(CountOptions{}, [&] { ++notified; });
  const CountQuery q{ladder(100), ladder(100)};
  EXPECT_FALSE(w.get(q).has_value());
  const CountPair c = w.wait(q);
  const auto direct = count_sequences(q.advice);
  ASSERT_TRUE(direct.exact() && direct.big) << direct.text();
  EXPECT_GT(direct.states, CountWorker::kQuickStates);
  EXPECT_EQ(c.advice.text(), direct.text());
  EXPECT_EQ(w.started(), 1u);
  EXPECT_TRUE(eventually([&] { return notified.load() == 1; }));
}

// A count is the same as counting directly with the same options and seed, however it was
// waited for: the worker changes when a count is known, never what it is.
TEST(CountWorker, AnEstimateIsTheSameAsCountingDirectly) {
  const CountQuery q{crown(), crown()};
  const auto direct = count_sequences(q.advice, CountOptions{.max_states = 20'000, .seed = 5});
  CountWorker w(CountOptions{.max_states = 20'000, .seed = 5});
  const CountPair c = w.wait(q);
  ASSERT_EQ(c.advice.kind, SequenceCount::Kind::Estimate);
  EXPECT_EQ(c.advice.log10, direct.log10);
  EXPECT_EQ(c.advice.samples, direct.samples);
  EXPECT_EQ(c.both.text(), direct.text());
}

// New advice makes a count in progress stale: it is cancelled, and the new one is counted.
// The stale count is one that could not finish on its own (an estimate asked for an interval
// of a millionth), so only cancelling ends it.
TEST(CountWorker, AStaleCountIsCancelled) {
  std::atomic<int> notified{0};
  CountWorker w(CountOptions{.target_rel_error = 1e-6, .max_samples = std::size_t{1} << 40,
                             .max_sample_steps = std::size_t{1} << 50},
                [&] { ++notified; });
  const CountQuery endless{crown(), crown()};
  EXPECT_FALSE(w.get(endless).has_value());
  ASSERT_TRUE(eventually([&] { return w.started() == 1; }));
  // The new advice's count is beyond the quick budget but finishes within the full one.
  const CountQuery next{ladder(100), ladder(100)};
  const CountPair c = w.wait(next);
  EXPECT_EQ(c.advice.text(), count_sequences(next.advice).text());
  EXPECT_EQ(w.cancelled(), 1u);
  EXPECT_EQ(w.started(), 2u);
  // The finished count is announced (after waiters are woken), the cancelled one never.
  EXPECT_TRUE(eventually([&] { return notified.load() == 1; }));
  w.wait(next);
  EXPECT_EQ(notified.load(), 1);
}

// A count made at once also makes a running one stale.
TEST(CountWorker, AQuickCountCancelsARunningOne) {
  CountWorker w(CountOptions{.target_rel_error = 1e-6, .max_samples = std::size_t{1} << 40,
                             .max_sample_steps = std::size_t{1} << 50});
  EXPECT_FALSE(w.get(CountQuery{crown(), crown()}).has_value());
  ASSERT_TRUE(eventually([&] { return w.started() == 1; }));
  EXPECT_EQ(w.wait(CountQuery{chain(4), chain(4)}).advice.text(), "1");
  EXPECT_TRUE(eventually([&] { return w.cancelled() == 1; }));
  EXPECT_EQ(w.started(), 1u);
}

// A worker that is destroyed while it counts stops at once (the REPL quits without waiting
// for a count nobody will read).
TEST(CountWorker, DestroyingItCancelsTheCountInProgress) {
  auto w = std::make_unique<CountWorker>(
      CountOptions{.target_rel_error = 1e-6, .max_samples = std::size_t{1} << 40, .max_sample_steps = std::size_t{1} << 50});
  EXPECT_FALSE(w->get(CountQuery{crown(), crown()}).has_value());
  ASSERT_TRUE(eventually([&] { return w->started() == 1; }));
  w.reset();  // returns: the test would hang otherwise
  SUCCEED();
}

// The standing query (the assembly's own count, issue 26, items 4 and 7): counted when
// nothing else is wanted, never cancelled once started (a request waits for it), and kept.
TEST(CountWorker, TheStandingQueryIsCountedWhenTheWorkerIsFreeAndKept) {
  CountWorker w;
  const CountQuery physics{std::vector<PartSet>(200), ladder(100)};
  w.keep(physics);
  EXPECT_FALSE(w.standing().has_value()) << "200 parts: not a quick count";
  const CountQuery advice{ladder(100), ladder(100)};
  w.get(advice);  // a request does not cancel it: both are counted
  ASSERT_TRUE(eventually([&] { return w.get(advice).has_value(); }));
  ASSERT_TRUE(eventually([&] { return w.standing().has_value(); }));
  EXPECT_EQ(w.cancelled(), 0U) << "the standing count is never thrown away";
  EXPECT_EQ(w.standing()->both.text(), count_sequences(ladder(100)).text());
  const auto started = w.started();
  // Kept for good: later requests find it without counting again, and other counts never evict it.
  for (std::size_t len : {90, 91, 92, 93, 94, 95, 96, 97, 98}) {
    const CountQuery other{ladder(len), ladder(len)};
    w.get(other);
    ASSERT_TRUE(eventually([&] { return w.get(other).has_value(); }));
  }
  ASSERT_TRUE(w.get(physics).has_value());
  EXPECT_EQ(w.started(), started + 9) << "the standing count was not made again";
}

}  // namespace
}  // namespace heed::repl
