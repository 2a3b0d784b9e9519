#include "engine.hpp"

#include "heed/version.hpp"

#include <fmt/format.h>

#include <exception>

namespace heed::serve {

namespace {
constexpr auto kTrainerPublishPeriod = std::chrono::milliseconds(100);
}

Expected<std::unique_ptr<Engine>> Engine::start(const repl::ReplOptions& options) {
  std::unique_ptr<Engine> e(new Engine());
  Engine* self = e.get();
  auto live = repl::LiveSession::create(options, [self] { self->wake_for_trainer(); });
  if (!live) return live.error();
  e->live_ = std::move(live).value();
  e->assembly_view_ = e->live_->assembly_view();
  e->refresh_knowledge();
  e->refresh_trainer();
  e->publish();
  e->thread_ = std::thread([self] { self->run(); });
  return e;
}

Engine::~Engine() {
  stop();
  close_streams();
  live_.reset();  // stops the trainer, whose callback still finds this engine
}

void Engine::wake_for_trainer() {
  {
    std::lock_guard lock(mutex_);
    trainer_changed_ = true;
  }
  cv_.notify_one();
}

void Engine::submit(std::string line, Done done) {
  auto job = std::make_shared<Job>();
  job->line = std::move(line);
  job->done = std::move(done);
  Status refused = Status::Done;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) refused = Status::Stopping;
    else if (jobs_.size() >= kMaxQueue) refused = Status::Busy;
    else jobs_.push_back(job);
  }
  if (refused != Status::Done) {
    job->done(Outcome{refused, {}, nullptr});
    return;
  }
  cv_.notify_one();
}

std::shared_ptr<const Published> Engine::current() const {
  std::lock_guard lock(state_mutex_);
  return state_;
}

std::shared_ptr<const Published> Engine::wait_newer(std::uint64_t version, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(state_mutex_);
  state_cv_.wait_for(lock, timeout, [&] { return streams_closed_ || state_->version > version; });
  return state_;
}

void Engine::close_streams() {
  {
    std::lock_guard lock(state_mutex_);
    streams_closed_ = true;
  }
  state_cv_.notify_all();
}

bool Engine::streams_closed() const {
  std::lock_guard lock(state_mutex_);
  return streams_closed_;
}

void Engine::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Engine::refresh_knowledge() {
  knowledge_view_ = live_->knowledge_view();
  std::string advice = live_->graph_dot(false);
  std::string physical = live_->graph_dot(true);
  if (advice != dot_advice_ || physical != dot_physical_) {
    dot_advice_ = std::move(advice);
    dot_physical_ = std::move(physical);
    ++graph_version_;
  }
}

void Engine::refresh_trainer() {
  trainer_view_ = live_->trainer_view();
  const std::uint64_t episodes = trainer_view_.value("episodes", std::uint64_t{0});
  const double rate = trainer_view_.value("violation_rate", 0.0);
  // A new trainer (:reset, :load) counts from its own start: the curve starts again.
  if (!curve_.empty() && episodes < curve_.back().first) curve_.clear();
  if (curve_.empty() || episodes > curve_.back().first) curve_.emplace_back(episodes, rate);
  if (curve_.size() > kMaxCurvePoints) {
    std::vector<std::pair<std::uint64_t, double>> thinned;
    thinned.reserve(curve_.size() / 2 + 1);
    for (std::size_t i = 0; i < curve_.size(); i += 2) thinned.push_back(curve_[i]);
    if (thinned.back() != curve_.back()) thinned.push_back(curve_.back());
    curve_ = std::move(thinned);
  }
}

std::shared_ptr<const Published> Engine::publish() {
  auto p = std::make_shared<Published>();
  p->version = ++version_;
  p->dot_advice = dot_advice_;
  p->dot_physical = dot_physical_;
  p->graph_version = graph_version_;
  nlohmann::json curve = nlohmann::json::array();
  for (auto [e, r] : curve_) curve.push_back({e, r});
  const nlohmann::json j = {{"version", p->version},      {"assembly", assembly_view_}, {"knowledge", knowledge_view_},
                            {"trainer", trainer_view_},   {"curve", curve},            {"graph_version", graph_version_},
                            {"heed", {{"version", std::string(kVersion)}, {"commit", std::string(build_commit())}}}};
  p->json = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::shared_ptr<const Published> out = std::move(p);
  {
    std::lock_guard lock(state_mutex_);
    state_ = out;
  }
  state_cv_.notify_all();
  return out;
}

void Engine::run() {
  auto next_trainer_publish = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_);
  for (;;) {
    cv_.wait(lock, [&] { return stopping_ || !jobs_.empty() || trainer_changed_; });
    if (stopping_) break;
    if (!jobs_.empty()) {
      auto job = std::move(jobs_.front());
      jobs_.pop_front();
      lock.unlock();
      Outcome o;
      try {
        o.answer = live_->handle_line(job->line);
        refresh_knowledge();
        refresh_trainer();
        o.after = publish();
      } catch (const std::exception& e) {
        o.status = Status::Failed;
        o.answer.ok = false;
        o.answer.text = fmt::format("internal error: {}", e.what());
      }
      try {
        job->done(std::move(o));  // the HTTP side's reply: never the end of this thread
      } catch (const std::exception&) {
      }
      next_trainer_publish = std::chrono::steady_clock::now() + kTrainerPublishPeriod;
      lock.lock();
      continue;
    }
    // The trainer published a snapshot: shown at most every kTrainerPublishPeriod.
    if (std::chrono::steady_clock::now() < next_trainer_publish) {
      cv_.wait_until(lock, next_trainer_publish, [&] { return stopping_ || !jobs_.empty(); });
      continue;
    }
    trainer_changed_ = false;
    lock.unlock();
    try {
      refresh_trainer();
      // The count of a big assembly follows its answer (the REPL's count worker wakes this
      // thread as the trainer does): the page shows it when it is ready.
      if (knowledge_view_.value("sequences_kind", std::string()) == "counting" ||
          knowledge_view_.value("physical_sequences_kind", std::string()) == "counting")
        refresh_knowledge();
      publish();
    } catch (const std::exception&) {
      // A state that cannot be built now is built again with the next snapshot or line.
    }
    next_trainer_publish = std::chrono::steady_clock::now() + kTrainerPublishPeriod;
    lock.lock();
  }
  auto left = std::move(jobs_);
  jobs_.clear();
  lock.unlock();
  for (auto& job : left) job->done(Outcome{Status::Stopping, {}, nullptr});
}

}  // namespace heed::serve
