#pragma once
// The background trainer: one thread that keeps training a learner in the simulated
// environment. It shares nothing mutable with the REPL thread except a message queue
// (advice in) and immutable published snapshots (plans and statistics out).
#include <chrono>
#include <concepts>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>
#include <vector>

#include "heed/constraints.hpp"
#include "heed/defaults.hpp"
#include "heed/learn/progress.hpp"

namespace heed::repl {

/// What the trainer needs of a learner.
template <class L>
concept TrainableLearner = requires(L& l, const L& cl, const std::vector<Constraint>& cs) {
  l.set_constraints(cs);
  { l.train_episode().violations } -> std::convertible_to<std::size_t>;
  { cl.greedy_summary().valid() } -> std::convertible_to<bool>;
  { cl.greedy_summary().signature } -> std::convertible_to<std::uint64_t>;
  { cl.greedy_plan().parts } -> std::convertible_to<std::vector<PartIndex>>;
  { cl.greedy_plan().violations } -> std::convertible_to<std::size_t>;
  { cl.greedy_plan().complete } -> std::convertible_to<bool>;
};

/// A pace (episodes per second) is 0 (full speed) or within [kMinPace, kMaxPace]
/// (heed/defaults.hpp): a tiny positive pace would overflow the period's conversion.
using defaults::kMaxPace;
using defaults::kMinPace;
constexpr bool valid_pace(double pace) { return pace == 0.0 || (pace >= kMinPace && pace <= kMaxPace); }
/// The period between paced episodes; a pace outside the range counts as its nearest limit
/// (callers validate with valid_pace() first and tell the user).
inline std::chrono::steady_clock::duration pace_period(double pace) {
  const double p = pace < kMinPace ? kMinPace : pace > kMaxPace ? kMaxPace : pace;
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / p));
}

struct TrainerSettings {
  /// The greedy plan must be complete, violation-free and unchanged for this many
  /// consecutive episodes before the trainer calls it converged and idles.
  std::size_t stable_episodes = defaults::kStableEpisodes;
  /// After new advice the trainer stops after at most this many episodes even when it has
  /// not converged, and idles until the next advice (0 = never stop).
  std::size_t budget_episodes = defaults::kBudgetEpisodes;
  /// Episodes per second; 0 = full speed.
  double pace = 0.0;
  /// The trainer idles once the learner's tables hold this many bytes (0 = no limit): a
  /// learner whose tables grow with every new state (irl-pbrs on hundreds of parts) cannot
  /// take the machine's memory. Checked between episodes; one episode adds at most one state
  /// per part, so the tables end at most that much above it.
  std::size_t max_table_bytes = defaults::kMaxTableBytes;
  /// While training, the checkpoint callback (if any) runs at most this often; it also runs
  /// when the trainer becomes idle (before that snapshot is published) and when it stops.
  std::chrono::milliseconds checkpoint_every{2000};
  /// Training episodes over which the recent violation rate is measured.
  std::size_t window = 100;
  /// Points kept for the sparkline of the recent violation rate, one per block of episodes.
  std::size_t history_points = 40;
  std::size_t history_block = 10;
};

template <class Plan>
struct TrainerSnapshot {
  std::uint64_t episodes = 0;              ///< training episodes so far
  std::uint64_t ticket = 0;                ///< last advice ticket the learner uses
  std::uint64_t episodes_since_advice = 0;
  std::optional<std::uint64_t> adapted_after;  ///< episodes after the advice until the plan first became valid
  bool converged = false;  ///< valid plan, stable for stable_episodes
  bool idle = false;       ///< not training: converged or budget spent
  bool memory_full = false;  ///< idle because the tables reached TrainerSettings::max_table_bytes
  Plan plan{};
  double violation_rate = 0.0;        ///< share of recent training episodes with a violation
  std::vector<double> rate_history;   ///< violation rate per block of episodes, oldest first
  double epsilon = 0.0;  ///< exploration rate in use (when the learner reports it)
  double alpha = 0.0;    ///< learning rate of the greedy first decision (when reported)
  /// Why the trainer thread stopped, when building the learner or training threw: it then
  /// trains no more (idle) and the REPL reports this as an error. Empty while all is well.
  std::string failure;
};

/// Runs `Learner` on a background thread. Learner is built on that thread by `make`.
template <TrainableLearner Learner>
class Trainer {
 public:
  using Plan = std::decay_t<decltype(std::declval<const Learner&>().greedy_plan())>;
  using Snapshot = TrainerSnapshot<Plan>;
  using Notify = std::function<void()>;  ///< called on the trainer thread after a state change
  /// Called on the trainer thread, between episodes, with the learner, the advice ticket it
  /// uses and the training progress: writes a checkpoint (it must not print; it has its own
  /// database connection).
  using Checkpoint = std::function<void(const Learner&, std::uint64_t ticket, const learn::TrainingProgress&)>;
  using Visitor = std::function<void(const Learner&, const learn::TrainingProgress&)>;

  /// `resume`: the progress stored with a resumed learner's checkpoint (the learner is on the
  /// constraints it was trained for), so that the trainer goes on exactly where the stored
  /// one stopped: an idle one stays idle. Without it the trainer starts training.
  Trainer(std::function<std::unique_ptr<Learner>()> make, TrainerSettings settings, Notify notify = {},
          Checkpoint checkpoint = {}, std::optional<learn::TrainingProgress> resume = std::nullopt)
      : settings_(settings), notify_(std::move(notify)), checkpoint_(std::move(checkpoint)) {
    snapshot_ = std::make_shared<const Snapshot>();
    // An exception on this thread (building the learner, training) must not terminate the
    // program: it is caught here and published as the snapshot's failure.
    thread_ = std::thread([this, make = std::move(make), resume = std::move(resume)] {
      try {
        loop(make(), resume);
      } catch (const std::exception& e) {
        fail(e.what());
      } catch (...) {
        fail("unknown exception");
      }
    });
  }
  ~Trainer() { stop(); }
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  /// Sends new constraints; returns the ticket that snapshots will report once in use.
  std::uint64_t advise(std::vector<Constraint> constraints) {
    std::lock_guard lock(mutex_);
    const std::uint64_t t = ++last_ticket_;
    queue_.push_back(Advise{std::move(constraints), t});
    cv_.notify_all();
    return t;
  }
  void set_pace(double episodes_per_second) {
    std::lock_guard lock(mutex_);
    queue_.push_back(Pace{episodes_per_second});
    cv_.notify_all();
  }
  void stop() {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      stopping_ = true;
      cv_.notify_all();
    }
    if (thread_.joinable()) thread_.join();
  }

  /// Stops the trainer and hands over the learner it trained (nullptr when its thread
  /// failed or it was taken already): a new trainer can go on from it.
  std::unique_ptr<Learner> take_learner() {
    stop();
    return std::move(released_);
  }
  /// The training progress when the trainer stopped (after stop() or take_learner(); nullopt
  /// when its thread failed): a new trainer on the taken learner goes on from it.
  std::optional<learn::TrainingProgress> released_progress() const { return released_progress_; }

  std::shared_ptr<const Snapshot> snapshot() const {
    std::lock_guard lock(mutex_);
    return snapshot_;
  }

  /// Runs `f` on the trainer thread between episodes (e.g. to export the tables for :save)
  /// and waits for it; false when the trainer is stopping or `timeout` passed. `f` takes the
  /// learner, or the learner and the training progress.
  template <class F>
  bool with_learner(F f, std::chrono::milliseconds timeout) {
    Visitor v;
    if constexpr (std::is_invocable_v<F&, const Learner&, const learn::TrainingProgress&>)
      v = std::move(f);
    else
      v = [f = std::move(f)](const Learner& l, const learn::TrainingProgress&) mutable { f(l); };
    auto done = std::make_shared<std::promise<void>>();
    auto fut = done->get_future();
    {
      std::lock_guard lock(mutex_);
      if (stopping_ || !snapshot_->failure.empty()) return false;
      queue_.push_back(Visit{std::move(v), done});
      cv_.notify_all();
    }
    return fut.wait_for(timeout) == std::future_status::ready;
  }

  /// Blocks until the trainer has taken up `ticket` and settled (idle), or failed, or until
  /// `timeout`.
  std::shared_ptr<const Snapshot> wait_settled(std::uint64_t ticket, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    published_.wait_for(lock, timeout,
                        [&] { return (snapshot_->ticket >= ticket && snapshot_->idle) || !snapshot_->failure.empty(); });
    return snapshot_;
  }
  /// Blocks until the snapshot satisfies pred or timeout.
  template <class Pred>
  std::shared_ptr<const Snapshot> wait_for(Pred pred, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    published_.wait_for(lock, timeout, [&] { return pred(*snapshot_); });
    return snapshot_;
  }

 private:
  struct Advise {
    std::vector<Constraint> constraints;
    std::uint64_t ticket;
  };
  struct Pace {
    double eps;
  };
  struct Visit {
    Visitor f;
    std::shared_ptr<std::promise<void>> done;
  };
  using Message = std::variant<Advise, Pace, Visit>;

  void publish(const Snapshot& s) {
    {
      std::lock_guard lock(mutex_);
      snapshot_ = std::make_shared<const Snapshot>(s);
    }
    published_.notify_all();
    if (notify_) notify_();
  }

  /// On the trainer thread, after an exception: publishes an idle snapshot with the failure
  /// and releases whoever waits for a visit. The thread then ends.
  void fail(std::string what) {
    auto s = std::make_shared<Snapshot>(*snapshot());
    s->failure = what.empty() ? std::string("unknown exception") : std::move(what);
    s->idle = true;
    {
      std::lock_guard lock(mutex_);
      for (auto& m : queue_)
        if (auto* v = std::get_if<Visit>(&m)) v->done->set_value();
      queue_.clear();
      snapshot_ = std::move(s);
    }
    published_.notify_all();
    if (notify_) notify_();
  }

  /// The snapshot's statistics from the progress (the plan and counts are set by the loop).
  static void show(const learn::TrainingProgress& p, Snapshot& s) {
    s.episodes_since_advice = p.episodes_since_advice;
    s.adapted_after = p.adapted_after;
    s.converged = p.converged;
    s.idle = p.idle;
    std::size_t violations = 0;
    for (bool v : p.window) violations += v ? 1 : 0;
    s.violation_rate = p.window.empty() ? 0.0 : static_cast<double>(violations) / static_cast<double>(p.window.size());
    s.rate_history = p.rate_history;
    s.epsilon = p.epsilon;
    s.alpha = p.alpha;
  }

  /// Paced: an episode only when its tick has come (a message that woke the wait is handled
  /// first, then the wait goes on: true, the caller loops), and the next tick a period from this
  /// one, or at least nine tenths of a period from now: a steady rate, and never a catch-up
  /// burst after an idle prompt or a slow episode (issue 26, item 3).
  bool wait_for_tick(double pace, std::chrono::steady_clock::time_point& next_tick) {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_tick) {
      std::unique_lock lock(mutex_);
      cv_.wait_until(lock, next_tick, [&] { return stopping_ || !queue_.empty(); });
      return true;
    }
    const auto period = pace_period(pace);
    next_tick = std::max(next_tick + period, now + period * 9 / 10);
    return false;
  }

  /// One episode's violation into the recent window (its count kept incrementally) and the
  /// blocks of the sparkline's history.
  void count_violation(bool violated, std::deque<bool>& window, std::size_t& window_violations,
                       learn::TrainingProgress& p) const {
    window.push_back(violated);
    window_violations += violated ? 1 : 0;
    if (window.size() > settings_.window) {
      window_violations -= window.front() ? 1 : 0;
      window.pop_front();
    }
    p.block_violations += violated ? 1 : 0;
    if (++p.block == settings_.history_block) {
      p.rate_history.push_back(static_cast<double>(p.block_violations) / static_cast<double>(p.block));
      if (p.rate_history.size() > settings_.history_points) p.rate_history.erase(p.rate_history.begin());
      p.block = p.block_violations = 0;
    }
  }

  /// After an episode: show() with the window's rate kept incrementally (no walk over the
  /// window) and the history copied only when a block of it is complete.
  static void show_episode(const learn::TrainingProgress& p, std::size_t window_violations, std::size_t window_size,
                           Snapshot& s) {
    s.episodes_since_advice = p.episodes_since_advice;
    s.adapted_after = p.adapted_after;
    s.converged = p.converged;
    s.idle = p.idle;
    s.violation_rate = static_cast<double>(window_violations) / static_cast<double>(window_size);
    if (p.block == 0) s.rate_history = p.rate_history;
    s.epsilon = p.epsilon;
    s.alpha = p.alpha;
  }

  /// The learning rate and exploration the learner uses now (a learner that reports them).
  static void read_rates(const Learner& learner, learn::TrainingProgress& p) {
    if constexpr (requires { learner.current_alpha(); learner.hyperparameters().epsilon; }) {
      p.alpha = learner.current_alpha();
      p.epsilon = learner.hyperparameters().epsilon;
    }
  }

  /// The fitness tables have reached their memory cap (a learner that reports its size).
  bool tables_full(const Learner& learner) const {
    if constexpr (requires { learner.table_bytes(); })
      return settings_.max_table_bytes != 0 && learner.table_bytes() >= settings_.max_table_bytes;
    return false;
  }

  void loop(std::unique_ptr<Learner> learner, const std::optional<learn::TrainingProgress>& resume) {
    Snapshot s;
    learn::TrainingProgress p = resume.value_or(learn::TrainingProgress{});
    std::deque<bool> window(p.window.begin(), p.window.end());  // recent episodes: had a violation?
    while (window.size() > settings_.window) window.pop_front();
    p.window.assign(window.begin(), window.end());
    std::size_t window_violations = 0;
    for (bool v : window) window_violations += v ? 1 : 0;
    double pace = settings_.pace;
    auto next_tick = std::chrono::steady_clock::now();
    auto last_publish = next_tick;
    auto last_checkpoint = next_tick;
    bool unsaved = false;  // trained or re-advised since the last checkpoint
    auto sync_window = [&] { p.window.assign(window.begin(), window.end()); };
    auto checkpoint = [&] {
      if (checkpoint_ && unsaved) {
        sync_window();
        checkpoint_(*learner, s.ticket, p);
      }
      unsaved = false;
      last_checkpoint = std::chrono::steady_clock::now();
    };
    if constexpr (requires { learner->episodes(); }) s.episodes = learner->episodes();  // a resumed learner
    show(p, s);
    s.plan = learner->greedy_plan();
    std::uint64_t signature = learner->greedy_summary().signature;
    // A resumed trainer that was idle is published as it is: nothing to train.
    if (resume) publish(s);
    for (;;) {
      std::deque<Message> inbox;
      {
        std::unique_lock lock(mutex_);
        if (s.idle && queue_.empty() && !stopping_) {
          cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        }
        if (stopping_) {
          for (auto& m : queue_)
            if (auto* v = std::get_if<Visit>(&m)) v->done->set_value();
          lock.unlock();
          checkpoint();
          sync_window();
          released_progress_ = p;
          released_ = std::move(learner);  // read by take_learner() after the join
          return;
        }
        inbox.swap(queue_);
      }
      for (auto& m : inbox) {
        if (auto* a = std::get_if<Advise>(&m)) {
          learner->set_constraints(a->constraints);
          s.ticket = a->ticket;
          p.advised();
          show(p, s);
          s.plan = learner->greedy_plan();
          signature = learner->greedy_summary().signature;
          unsaved = true;
        } else if (auto* pc = std::get_if<Pace>(&m)) {
          pace = pc->eps;
          next_tick = std::chrono::steady_clock::now();
        } else if (auto* v = std::get_if<Visit>(&m)) {
          sync_window();
          v->f(*learner, p);
          v->done->set_value();
        }
      }
      if (!inbox.empty()) publish(s);
      if (s.idle) continue;
      if (pace > 0 && wait_for_tick(pace, next_tick)) continue;

      // One episode.
      const auto stats = learner->train_episode();
      unsaved = true;
      ++s.episodes;
      ++p.episodes_since_advice;
      count_violation(stats.violations > 0, window, window_violations, p);
      // The allocation-free summary decides; the full plan is rebuilt only when it changed.
      const auto summary = learner->greedy_summary();
      const bool valid = summary.valid();
      if (valid && !p.adapted_after) p.adapted_after = p.episodes_since_advice;
      const bool changed = summary.signature != signature;
      p.stable = (valid && !changed) ? p.stable + 1 : (valid ? 1 : 0);
      if (changed) {
        signature = summary.signature;
        s.plan = learner->greedy_plan();
      }
      read_rates(*learner, p);
      const bool was_converged = p.converged;
      const bool was_idle = p.idle;
      p.converged = p.stable >= settings_.stable_episodes;
      const bool full = tables_full(*learner);
      p.idle = p.converged || full ||
               (settings_.budget_episodes != 0 && p.episodes_since_advice >= settings_.budget_episodes);
      s.memory_full = full && !p.converged;
      show_episode(p, window_violations, window.size(), s);
      const auto now = std::chrono::steady_clock::now();
      // Checkpoint before the idle snapshot is published: whoever sees "idle" finds the
      // tables committed.
      if ((p.idle && !was_idle) || now - last_checkpoint >= settings_.checkpoint_every) checkpoint();
      if (p.idle || changed || p.converged != was_converged || now - last_publish > std::chrono::milliseconds(50)) {
        publish(s);
        last_publish = now;
      }
    }
  }

  TrainerSettings settings_;
  Notify notify_;
  Checkpoint checkpoint_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;                  // messages for the trainer
  mutable std::condition_variable published_;   // snapshots for the REPL
  std::deque<Message> queue_;
  std::shared_ptr<const Snapshot> snapshot_;
  std::uint64_t last_ticket_ = 0;
  bool stopping_ = false;
  std::unique_ptr<Learner> released_;  ///< the learner, once the thread has stopped
  std::optional<learn::TrainingProgress> released_progress_;
  std::thread thread_;
};

}  // namespace heed::repl
