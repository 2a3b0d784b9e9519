#pragma once
// The one thread that owns the teaching session. A session is not thread-safe, so every
// request of every client becomes a job in one queue, applied in arrival order on this
// thread; the connection that queued it is answered from a callback. After each job, and at most
// ten times a second while the trainer reports progress, the engine publishes the page's
// state as one immutable JSON text: /api/state returns the newest, and every open event
// stream receives each new one.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "heed/diagnostic.hpp"
#include "repl/live_session.hpp"
#include "repl/repl.hpp"

namespace heed::serve {

/// One published state of the page.
struct Published {
  std::uint64_t version = 0;  ///< grows by one with each publication
  std::string json;           ///< {"version", "assembly", "knowledge", "trainer", "curve", "graph_version"}
  std::string dot_advice;     ///< the precedence graph of the advice (Graphviz DOT)
  std::string dot_physical;   ///< the same with the physical precedence, dashed
  std::uint64_t graph_version = 0;  ///< grows when either DOT text changes
};

class Engine {
 public:
  /// Creates the session (the REPL's, interactive) and starts the engine thread.
  static Expected<std::unique_ptr<Engine>> start(const repl::ReplOptions& options);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  enum class Status { Done, Busy, Stopping, TimedOut, Failed };
  struct Outcome {
    Status status = Status::Done;
    repl::LiveSession::Answer answer;
    std::shared_ptr<const Published> after;  ///< the state published right after the line (Done)
  };
  using Done = std::function<void(Outcome)>;
  /// Queues one line; `done` is called once with its outcome: on the engine thread when the
  /// line was applied (Done, or Failed when the session threw: answer.text says what) or
  /// when the engine stops first (Stopping), at once on the calling thread when kMaxQueue
  /// lines wait already (Busy: nothing is queued) or the engine is stopping. No thread waits.
  void submit(std::string line, Done done);

  /// The assembly's part of the state (it never changes).
  const nlohmann::json& assembly() const { return assembly_view_; }
  /// The newest state.
  std::shared_ptr<const Published> current() const;
  /// Waits until a state newer than `version` is published, the streams are closed, or
  /// `timeout`; returns the newest state (check streams_closed()).
  std::shared_ptr<const Published> wait_newer(std::uint64_t version, std::chrono::milliseconds timeout) const;
  /// Releases every waiting event stream, for good (when the HTTP server stops).
  void close_streams();
  bool streams_closed() const;
  /// Stops the engine thread; queued lines are answered Stopping. Idempotent.
  void stop();

  static constexpr std::size_t kMaxQueue = 64;
  /// Points of the learning curve kept; beyond, every other point is dropped.
  static constexpr std::size_t kMaxCurvePoints = 2000;

 private:
  Engine() = default;
  struct Job {
    std::string line;
    Done done;
  };
  void run();
  void wake_for_trainer();
  /// On the engine thread: the views the state is made of.
  void refresh_knowledge();
  void refresh_trainer();
  std::shared_ptr<const Published> publish();

  // Guarded by mutex_: the queue, the trainer's flag, stopping.
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::shared_ptr<Job>> jobs_;
  bool trainer_changed_ = false;
  bool stopping_ = false;

  // Guarded by state_mutex_: the published state.
  mutable std::mutex state_mutex_;
  mutable std::condition_variable state_cv_;
  std::shared_ptr<const Published> state_;
  bool streams_closed_ = false;

  // The engine thread's own (the session, and the parts of the state it last built).
  nlohmann::json assembly_view_, knowledge_view_, trainer_view_;
  std::string dot_advice_, dot_physical_;
  std::uint64_t graph_version_ = 0;
  std::vector<std::pair<std::uint64_t, double>> curve_;  ///< (episodes, violation rate)
  std::uint64_t version_ = 0;
  std::unique_ptr<repl::LiveSession> live_;  ///< declared last: destroyed (trainer stopped) first
  std::thread thread_;
};

}  // namespace heed::serve
