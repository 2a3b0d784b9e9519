// heed serve: the HTTP front of one teaching session (docs/web.md). The HTTP server
// (server.hpp, on Boost.Beast) reads each request within its limits, the App (routes.hpp)
// checks it (guard.hpp), turns lines into jobs for the engine thread (engine.hpp) and streams
// its published states; the thread that called run_serve() prints the address and one line
// per request, and is the only one that prints.
#include "serve/serve.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <csignal>
#include <ctime>
#include <deque>
#include <mutex>
#include <ostream>
#include <string_view>
#include <thread>
#include <vector>

#include "engine.hpp"
#include "grammar/translator.hpp"
#include "guard.hpp"
#include "routes.hpp"
#include "server.hpp"


namespace heed::serve {

namespace {

constexpr unsigned kThreads = 2;  ///< HTTP threads (asynchronous: a slow client holds none)

/// Request lines from the HTTP threads to the printing thread (bounded: a terminal that
/// does not keep up loses lines, and says how many, rather than the server its memory).
class LogQueue {
 public:
  LogQueue() : fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) {}
  ~LogQueue() {
    if (fd_ >= 0) ::close(fd_);
  }
  LogQueue(const LogQueue&) = delete;
  LogQueue& operator=(const LogQueue&) = delete;
  bool ok() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void push(std::string line) {
    {
      std::lock_guard lock(mutex_);
      if (lines_.size() >= 10000)
        ++dropped_;
      else
        lines_.push_back(std::move(line));
    }
    const std::uint64_t one = 1;
    [[maybe_unused]] auto n = ::write(fd_, &one, sizeof one);
  }
  std::deque<std::string> take() {
    std::uint64_t count = 0;
    [[maybe_unused]] auto n = ::read(fd_, &count, sizeof count);
    std::deque<std::string> out;
    std::lock_guard lock(mutex_);
    out.swap(lines_);
    if (dropped_ > 0) out.push_back(fmt::format("({} request lines were not printed: the terminal did not keep up)", dropped_));
    dropped_ = 0;
    return out;
  }

 private:
  int fd_;
  std::mutex mutex_;
  std::deque<std::string> lines_;
  std::size_t dropped_ = 0;
};

std::string url_host(const std::string& host) {
  if (is_wildcard_host(host)) return "127.0.0.1";
  if (host.find(':') != std::string::npos && host.front() != '[') return "[" + host + "]";
  return host;
}

/// Reads every pending stop signal; the name of the last one.
std::string read_signals(int sfd) {
  std::string name;
  signalfd_siginfo info{};
  while (::read(sfd, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
    const char* n = sigabbrev_np(static_cast<int>(info.ssi_signo));
    name = n != nullptr ? fmt::format("SIG{}", n) : fmt::format("signal {}", info.ssi_signo);
  }
  return name;
}

/// Only the thread that made it reads the stop signals (from a signalfd); every thread
/// started while it lives inherits the blocked mask. Restores the mask when it goes.
class StopSignals {
 public:
  StopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    sigaddset(&set_, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
    fd_ = ::signalfd(-1, &set_, SFD_CLOEXEC | SFD_NONBLOCK);
    std::signal(SIGPIPE, SIG_IGN);  // a page closed mid-answer, a dot that stopped reading
  }
  ~StopSignals() {
    if (fd_ >= 0) {
      read_signals(fd_);
      ::close(fd_);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int fd() const { return fd_; }

 private:
  sigset_t set_{}, old_{};
  int fd_ = -1;
};

void print_banner(std::ostream& out, const nlohmann::json& a, const ServeOptions& o, const std::string& url,
                  const std::string& token, const Sessions* sessions) {
  fmt::print(out, "heed serve: teaching the {} assembly ({} parts), method {}, seed {}\n", a.value("name", ""),
             a["parts"].size(), a.value("method", ""), a.value("seed", std::uint64_t{0}));
  if (sessions == nullptr) {
    fmt::print(out, "open {} in a browser (Ctrl-C stops the server)\n", url);
  } else {
    fmt::print(out, "open {}?token={} in a browser (Ctrl-C stops the server)\n", url, sessions->link());
    fmt::print(out,
               "the link lets one browser in, for {} hours; then a fresh link for the next is printed here. Scripts "
               "may send the header Authorization: Bearer {}\n",
               std::chrono::hours(Sessions::kLifetime).count(), token);
  }
  if (is_wildcard_host(o.host))
    fmt::print(out, "listening on every interface: from another machine, use this machine's address for {}\n",
               url_host(o.host));
  out.flush();
}

/// Prints the request lines until a stop signal (its name) or the end of the server ("").
std::string print_until_stopped(int sfd, LogQueue& log, std::ostream& out) {
  for (;;) {
    pollfd fds[2] = {{sfd, POLLIN, 0}, {log.fd(), POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0 && errno != EINTR) return {};
    if ((fds[1].revents & POLLIN) != 0) {
      for (auto& line : log.take())
        if (!line.empty()) out << line << '\n';
      out.flush();
    }
    if ((fds[0].revents & POLLIN) != 0) return read_signals(sfd);
  }
}

/// Serves until a stop signal: 0, or 1 when it cannot listen.
int serve_session(const ServeOptions& o, Binding binding, Engine& engine, StopSignals& signals, LogQueue& log,
                  std::ostream& out, std::ostream& err) {
  std::optional<Sessions> sessions;
  std::string server_id;
  if (!binding.token.empty()) {
    auto link = new_token();
    auto id = new_token();
    if (!link || !id) {
      fmt::print(err, "heed: the kernel gave no random bytes for the access token\n");
      return 1;
    }
    sessions.emplace(*link);
    server_id = id->substr(0, 8);
  }
  App app(engine, binding, o.rate, sessions ? &*sessions : nullptr, [&log](std::string line) { log.push(std::move(line)); });
  HttpServer server(app);
  auto port = server.bind(o.host, o.port);
  if (!port) {
    fmt::print(err,
               "heed: cannot listen on {}:{} ({}): the address is not one of this machine's, or the port is taken "
               "(--port 0 picks a free one)\n",
               grammar::escape_unprintable(o.host, 80), o.port, port.error().message);
    return 1;
  }
  const std::string url = fmt::format("http://{}:{}/", url_host(o.host), *port);
  // The cookie's name is this server's own (its port and an id of this run), so that it
  // neither meets another heed's cookie nor is taken by a later run on the same port.
  app.listening(*port, fmt::format("heed_session_{}_{}", *port, server_id), url);
  print_banner(out, engine.assembly(), o, url, binding.token, sessions ? &*sessions : nullptr);
  server.start(kThreads);
  const std::string why = print_until_stopped(signals.fd(), log, out);
  if (!why.empty()) fmt::print(out, "heed serve: stopping ({})\n", why);
  server.stop();           // no connection is served any more
  engine.close_streams();  // the event streams would end
  engine.stop();           // queued lines are answered (to connections no longer served)
  app.stop_renders();       // renders in progress finish
  for (auto& line : log.take())
    if (!line.empty()) out << line << '\n';
  return 0;
}

}  // namespace

int run_serve(const ServeOptions& o, std::ostream& out, std::ostream& err) {
  if (o.host.empty() || o.host.size() > 253 || o.host.find_first_of(" /\t\r\n") != std::string::npos) {
    fmt::print(err, "heed: --host must be an address or a host name of this machine, not '{}'\n",
               grammar::escape_unprintable(o.host, 80));
    return 2;
  }
  if (!(o.rate >= 0.01 && o.rate <= 1e6)) {
    fmt::print(err, "heed: --rate must be between 0.01 and 1000000 requests a second, not {:g}\n", o.rate);
    return 2;
  }
  Binding binding{o.host, 0, ""};
  if (!is_loopback_host(o.host) || o.require_token) {
    auto token = new_token();
    if (!token) {
      fmt::print(err, "heed: the kernel gave no random bytes for the access token\n");
      return 1;
    }
    binding.token = *token;
  }
  StopSignals signals;
  LogQueue log;
  if (signals.fd() < 0 || !log.ok()) {
    fmt::print(err, "heed: cannot set up the signal and log descriptors\n");
    return 1;
  }
  auto engine = Engine::start(o.session);
  if (!engine) {
    fmt::print(err, "heed: {}\n", format_as(engine.error()));
    return 2;
  }
  const int status = serve_session(o, binding, **engine, signals, log, out, err);
  engine->reset();
  fmt::print(out, "heed serve: stopped\n");
  out.flush();
  return status;
}

}  // namespace heed::serve
