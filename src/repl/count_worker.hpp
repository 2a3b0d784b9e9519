#pragma once
// Counting on a background worker, so that the REPL never blocks on it: the answer to a
// sentence comes at once, and the count follows when it is ready. The worker shares nothing
// mutable with the REPL thread except its request slot and its cache of finished counts,
// both under one mutex.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <list>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "heed/counting.hpp"
#include "heed/partset.hpp"

namespace heed::repl {

/// The two counts every answer shows: sequences allowed by the advice, and those that are
/// also physically possible.
struct CountPair {
  SequenceCount advice;
  SequenceCount both;
};

/// The relations a CountPair counts: the key of a request and of the cache.
struct CountQuery {
  std::vector<PartSet> advice;
  std::vector<PartSet> both;
  bool operator==(const CountQuery&) const = default;
};

class CountWorker {
 public:
  /// `notify` runs on the worker thread after each finished count (it must be thread-safe:
  /// the terminal loop passes the function that wakes it). `options` are the work budgets
  /// and seed of every count (its `cancel` is set by the worker).
  explicit CountWorker(CountOptions options = {}, std::function<void()> notify = {});
  ~CountWorker();
  CountWorker(const CountWorker&) = delete;
  CountWorker& operator=(const CountWorker&) = delete;

  /// The counts of `q` if they are known, else nullopt, and then `q` is being counted: a
  /// count of other relations still running is cancelled (its work is stale). Counts that
  /// finish within a small budget of work (kQuickParts, kQuickStates) are made at once, on the
  /// caller's thread: a small assembly's counts never wait for a thread to be scheduled.
  std::optional<CountPair> get(const CountQuery& q);
  /// Waits for the counts of `q` however long the work budget takes (piped answers: the
  /// result depends on the relations and the seed only).
  CountPair wait(const CountQuery& q);

  /// A standing query, counted whenever nothing else is wanted and kept for good (the
  /// assembly's physical count, which the banner and the answers show). Once started it is
  /// never cancelled (a request waits for it, once per session), so that advice given faster
  /// than it counts cannot starve it. Made at once when it is quick.
  void keep(const CountQuery& q);
  /// The standing query's counts, if finished; never waits and never starts anything.
  std::optional<CountPair> standing() const;

  /// Counts started and counts cancelled so far (for tests and :status).
  std::uint64_t started() const;
  std::uint64_t cancelled() const;

  /// The work of a count made at once, a few milliseconds at most (1-2 µs a set on 60 parts):
  /// assemblies of at most kQuickParts parts, kQuickStates sets of parts counted.
  static constexpr std::size_t kQuickParts = 64;
  static constexpr std::size_t kQuickStates = 2'000;

 private:
  /// The counts of `q` if both finish exactly within kQuickStates (then cached); mutex held.
  std::optional<CountPair> quick(const CountQuery& q);
  std::optional<CountPair> known(const CountQuery& q);  // cached or quick; mutex held
  void run();
  std::optional<CountPair> cached(const CountQuery& q) const;  // mutex held
  void remember(const CountQuery& q, const CountPair& pair);    // mutex held
  void request(const CountQuery& q);                            // mutex held

  CountOptions options_;
  std::function<void()> notify_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;      // the worker: a request or the end
  std::condition_variable finished_;  // waiters: a count finished
  std::optional<CountQuery> wanted_;  // what the REPL asked for last (nullopt: nothing to do)
  std::optional<CountQuery> standing_;        // keep(): counted when nothing else is wanted
  std::optional<CountPair> standing_result_;  // its counts, once finished
  /// The next query to count: the wanted one, else the standing one; nullopt: nothing to do.
  std::optional<CountQuery> next_job() const;  // mutex held
  std::optional<CountQuery> running_; // what the worker counts now
  std::list<std::pair<CountQuery, CountPair>> cache_;  // most recent first, a few entries
  std::optional<CountQuery> not_quick_;  // the last query quick() could not finish
  std::atomic<bool> cancel_{false};
  bool stop_ = false;
  std::uint64_t started_ = 0;
  std::uint64_t cancelled_ = 0;
  std::thread thread_;  // last: started after everything it uses
};

}  // namespace heed::repl
