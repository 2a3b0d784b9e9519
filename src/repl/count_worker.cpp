#include "count_worker.hpp"

#include <utility>

namespace heed::repl {

namespace {
/// Finished counts kept: enough for undo and redo to find the counts they had.
constexpr std::size_t kCacheEntries = 8;
}  // namespace

CountWorker::CountWorker(CountOptions options, std::function<void()> notify)
    : options_(options), notify_(std::move(notify)), thread_([this] { run(); }) {}

CountWorker::~CountWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    cancel_.store(true);
  }
  wake_.notify_all();
  thread_.join();
}

std::optional<CountPair> CountWorker::cached(const CountQuery& q) const {
  if (standing_result_ && standing_ && *standing_ == q) return standing_result_;
  for (const auto& [key, value] : cache_)
    if (key == q) return value;
  return std::nullopt;
}

void CountWorker::remember(const CountQuery& q, const CountPair& pair) {
  cache_.emplace_front(q, pair);
  if (cache_.size() > kCacheEntries) cache_.pop_back();
}

std::optional<CountPair> CountWorker::quick(const CountQuery& q) {
  if (q.advice.size() > kQuickParts || (not_quick_ && *not_quick_ == q)) return std::nullopt;
  CountOptions o = options_;
  o.max_states = kQuickStates;
  o.max_samples = 0;  // no estimate: an unfinished count is left to the worker
  auto done = [](const SequenceCount& c) { return c.kind != SequenceCount::Kind::UpperBound; };
  CountPair pair;
  pair.advice = count_sequences(q.advice, o);
  if (done(pair.advice)) pair.both = q.both == q.advice ? pair.advice : count_sequences(q.both, o);
  if (!done(pair.advice) || !done(pair.both)) {
    not_quick_ = q;
    return std::nullopt;
  }
  remember(q, pair);
  return pair;
}

std::optional<CountPair> CountWorker::known(const CountQuery& q) {
  if (auto c = cached(q)) return c;
  auto c = quick(q);
  if (c) {
    // Known now, so nothing else is wanted: a count still running is stale.
    wanted_ = q;
    const bool standing = running_ && standing_ && *running_ == *standing_;  // still wanted
    if (running_ && !(*running_ == q) && !standing) cancel_.store(true);
  }
  return c;
}

void CountWorker::request(const CountQuery& q) {
  if (wanted_ && *wanted_ == q) return;
  wanted_ = q;
  // Stale: what is running is no longer wanted. The standing count is never stale: it runs
  // to its end once (else advice given faster than it counts would starve it for ever).
  const bool standing = running_ && standing_ && *running_ == *standing_;
  if (running_ && !(*running_ == q) && !standing) cancel_.store(true);
  wake_.notify_all();
}

std::optional<CountPair> CountWorker::get(const CountQuery& q) {
  std::lock_guard lock(mutex_);
  if (auto c = known(q)) return c;
  request(q);
  return std::nullopt;
}

CountPair CountWorker::wait(const CountQuery& q) {
  std::unique_lock lock(mutex_);
  if (auto c = known(q)) return *c;
  request(q);
  std::optional<CountPair> found;
  finished_.wait(lock, [&] { return (found = cached(q)).has_value(); });
  return *found;
}

void CountWorker::keep(const CountQuery& q) {
  std::lock_guard lock(mutex_);
  standing_ = q;
  standing_result_.reset();
  if (auto c = cached(q)) standing_result_ = c;
  else if (auto quick_count = quick(q)) standing_result_ = quick_count;
  wake_.notify_all();
}

std::optional<CountPair> CountWorker::standing() const {
  std::lock_guard lock(mutex_);
  return standing_result_;
}

std::optional<CountQuery> CountWorker::next_job() const {
  if (wanted_ && !cached(*wanted_)) return wanted_;
  if (standing_ && !standing_result_) return standing_;
  return std::nullopt;
}

std::uint64_t CountWorker::started() const {
  std::lock_guard lock(mutex_);
  return started_;
}

std::uint64_t CountWorker::cancelled() const {
  std::lock_guard lock(mutex_);
  return cancelled_;
}

void CountWorker::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || next_job().has_value(); });
    if (stop_) return;
    running_ = next_job();
    cancel_.store(false);
    ++started_;
    const CountQuery q = *running_;
    lock.unlock();
    CountOptions o = options_;
    o.cancel = &cancel_;
    CountPair pair;
    pair.advice = count_sequences(q.advice, o);
    // With no physical precedence beyond the advice the second count is the first.
    pair.both = pair.advice.cancelled || q.both == q.advice ? pair.advice : count_sequences(q.both, o);
    lock.lock();
    running_.reset();
    if (pair.advice.cancelled || pair.both.cancelled) {
      ++cancelled_;
      continue;
    }
    if (standing_ && *standing_ == q) standing_result_ = pair;
    remember(q, pair);
    finished_.notify_all();
    if (notify_) {
      lock.unlock();
      notify_();
      lock.lock();
    }
  }
}

}  // namespace heed::repl
