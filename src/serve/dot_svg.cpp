#include "dot_svg.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace heed::serve {

namespace {

struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

bool make_pipe(Fd& read_end, Fd& write_end) {
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) return false;
  read_end.fd = p[0];
  write_end.fd = p[1];
  return true;
}

std::string first_line(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  if (l.size() > 200) l.resize(200);
  return l;
}

}  // namespace

Expected<std::string> render_svg(const std::string& dot_text, DotLimits limits) {
  Fd in_r, in_w, out_r, out_w, err_r, err_w;
  if (!make_pipe(in_r, in_w) || !make_pipe(out_r, out_w) || !make_pipe(err_r, err_w))
    return Diagnostic{"dot", 0, 0, "cannot create pipes for Graphviz dot"};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in_r.fd, 0);
  posix_spawn_file_actions_adddup2(&fa, out_w.fd, 1);
  posix_spawn_file_actions_adddup2(&fa, err_w.fd, 2);
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);  // no socket or database of the server
  // The child starts with default signal handling and no blocked signals (the server blocks
  // SIGINT and SIGTERM in its threads to read them from a signalfd).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  char arg0[] = "dot";
  char arg1[] = "-Tsvg";
  char* argv[] = {arg0, arg1, nullptr};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "dot", &fa, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0)
    return Diagnostic{"dot", 0, 0, fmt::format("cannot start Graphviz dot ({}): is graphviz installed?", std::strerror(rc))};
  in_r.reset();
  out_w.reset();
  err_w.reset();
  ::fcntl(in_w.fd, F_SETFL, O_NONBLOCK);

  std::string out, err;
  std::size_t written = 0;
  if (dot_text.empty()) in_w.reset();
  const auto deadline = std::chrono::steady_clock::now() + limits.deadline;
  std::string failure;
  while (out_r.fd >= 0 || err_r.fd >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      failure = fmt::format("Graphviz dot took longer than {} ms", limits.deadline.count());
      break;
    }
    pollfd fds[3];
    nfds_t n = 0;
    const auto add = [&](int fd, short events) {
      if (fd >= 0) fds[n++] = pollfd{fd, events, 0};
    };
    add(out_r.fd, POLLIN);
    add(err_r.fd, POLLIN);
    add(in_w.fd, POLLOUT);
    const int ready = ::poll(fds, n, static_cast<int>(std::min<std::int64_t>(left.count(), 1000)));
    if (ready < 0) {
      if (errno == EINTR) continue;
      failure = "poll failed while waiting for Graphviz dot";
      break;
    }
    for (nfds_t i = 0; i < n; ++i) {
      if (fds[i].revents == 0) continue;
      if (fds[i].fd == in_w.fd) {
        const ssize_t w = ::write(in_w.fd, dot_text.data() + written, dot_text.size() - written);
        if (w > 0) written += static_cast<std::size_t>(w);
        if (w < 0 && errno != EAGAIN && errno != EINTR) in_w.reset();  // dot stopped reading: its status says why
        else if (written == dot_text.size()) in_w.reset();
        continue;
      }
      Fd& src = fds[i].fd == out_r.fd ? out_r : err_r;
      std::string& dst = fds[i].fd == out_r.fd ? out : err;
      char buf[16384];
      const ssize_t r = ::read(src.fd, buf, sizeof buf);
      if (r > 0) {
        dst.append(buf, static_cast<std::size_t>(r));
        if (dst.size() > limits.max_output) {
          failure = fmt::format("Graphviz dot wrote more than {} bytes", limits.max_output);
          break;
        }
      } else if (r == 0 || (errno != EAGAIN && errno != EINTR)) {
        src.reset();
      }
    }
    if (!failure.empty()) break;
  }
  in_w.reset();
  out_r.reset();
  err_r.reset();
  if (!failure.empty()) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!failure.empty()) return Diagnostic{"dot", 0, 0, failure};
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string why = err.empty() ? std::string("no message") : first_line(err);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      return Diagnostic{"dot", 0, 0, "cannot run Graphviz dot: is graphviz installed?"};
    return Diagnostic{"dot", 0, 0, fmt::format("Graphviz dot failed: {}", why)};
  }
  return out;
}

SvgCache::SvgCache(DotLimits limits) : limits_(limits) {
  for (std::size_t i = 0; i < kWorkers; ++i) threads_.emplace_back([this] { work(); });
}

SvgCache::~SvgCache() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void SvgCache::get(const std::string& dot, Done done) {
  std::unique_lock lock(mutex_);
  for (const auto& [d, svg] : kept_)
    if (d == dot) {
      auto copy = svg;
      lock.unlock();
      done(Result(*copy));
      return;
    }
  if (auto it = flights_.find(dot); it != flights_.end()) {
    it->second.push_back(std::move(done));
    return;
  }
  if (flights_.size() >= kMaxFlights || stopping_) {
    lock.unlock();
    done(Result(Diagnostic{"dot", 0, 0, fmt::format("{} graphs are being drawn already: try again in a moment", kMaxFlights)}));
    return;
  }
  flights_[dot].push_back(std::move(done));
  queue_.push_back(dot);
  lock.unlock();
  cv_.notify_one();
}

std::uint64_t SvgCache::renders() const {
  std::lock_guard lock(mutex_);
  return renders_;
}

void SvgCache::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and nothing left to draw
    std::string dot = std::move(queue_.front());
    queue_.pop_front();
    ++renders_;
    lock.unlock();
    const Result svg = render_svg(dot, limits_);
    lock.lock();
    if (svg) {
      kept_.emplace_front(dot, std::make_shared<const std::string>(*svg));
      if (kept_.size() > kKept) kept_.pop_back();
    }
    auto node = flights_.extract(dot);
    lock.unlock();
    for (auto& done : node.mapped()) done(svg);
    lock.lock();
  }
}

}  // namespace heed::serve
