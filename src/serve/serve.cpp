// heed serve: the HTTP front of one teaching session (docs/web.md). cpp-httplib's workers
// check each request (guard.hpp), turn lines into jobs for the engine thread (engine.hpp)
// and stream its published states; the thread that called run_serve() prints the address
// and one line per request, and is the only one that prints.
#include "serve/serve.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <httplib.h>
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

#include "dot_svg.hpp"
#include "engine.hpp"
#include "guard.hpp"

#if defined(__SANITIZE_THREAD__)
// cpp-httplib is Debian's compiled library, not built with ThreadSanitizer: its function-local
// statics are initialised under a guard that TSan cannot see, so their first use on one worker
// and a later use on another look like a race to the intercepted calls (memcpy, memcmp, send)
// the library makes. Those calls from that library are not checked; Heed's own code is.
extern "C" const char* __tsan_default_suppressions() { return "called_from_lib:libcpp-httplib.so\n"; }
#endif

namespace heed::serve {

namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& web_assets();
}

namespace {

constexpr std::size_t kWorkers = 32;    ///< HTTP worker threads
constexpr int kMaxStreams = 16;         ///< open event streams (pages) at once
constexpr auto kLineTimeout = std::chrono::seconds(120);
constexpr auto kStreamPing = std::chrono::seconds(5);
constexpr const char* kJson = "application/json";

/// Request lines from the HTTP workers to the printing thread (bounded: a terminal that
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

/// `s` for a terminal: control characters (and a terminal's escape sequences with them)
/// shown as \xNN, at most `max` bytes.
std::string printable(std::string_view s, std::size_t max) {
  std::string out;
  for (char c : s.substr(0, max)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  if (s.size() > max) out += "…";
  return out;
}

std::string json_error(const std::string& message) {
  return nlohmann::json{{"error", message}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// The SVG of the last few DOT texts (two per state: with and without the physics).
class SvgCache {
 public:
  Expected<std::string> get(const std::string& dot) {
    {
      std::lock_guard lock(mutex_);
      for (const auto& [d, svg] : entries_)
        if (d == dot) return svg;
    }
    auto svg = render_svg(dot);
    if (!svg) return svg;
    std::lock_guard lock(mutex_);
    entries_.emplace_front(dot, *svg);
    if (entries_.size() > 4) entries_.pop_back();
    return svg;
  }

 private:
  std::mutex mutex_;
  std::deque<std::pair<std::string, std::string>> entries_;
};

std::string regex_path(std::string_view name) {
  std::string out = "/";
  for (char c : name) {
    if (c == '.') out += '\\';
    out += c;
  }
  return out;
}

std::string content_type(std::string_view name) {
  if (name.ends_with(".html")) return "text/html; charset=utf-8";
  if (name.ends_with(".js")) return "text/javascript; charset=utf-8";
  if (name.ends_with(".css")) return "text/css; charset=utf-8";
  if (name.ends_with(".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

std::string url_host(const std::string& host) {
  if (is_wildcard_host(host)) return "127.0.0.1";
  if (host.find(':') != std::string::npos && host.front() != '[') return "[" + host + "]";
  return host;
}

struct Context {
  Binding binding;
  std::string cookie_name;
  Engine& engine;
  RateLimiter limiter;
  SvgCache svgs;
  LogQueue& log;
  std::atomic<int> streams{0};
  double rate = 0;
};

httplib::Server::HandlerResponse refuse(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_header("Connection", "close");  // an unread body must not be taken for the next request
  res.set_content(json_error(message), kJson);
  return httplib::Server::HandlerResponse::Handled;
}

/// The rules every request passes before a handler sees it (docs/web.md, "Security").
httplib::Server::HandlerResponse check_request(Context& cx, const httplib::Request& req, httplib::Response& res) {
  if (req.has_header("Transfer-Encoding"))
    return refuse(res, 411, "send the request body with a Content-Length (chunked bodies are not taken)");
  if (req.has_header("Content-Length")) {
    const std::string v = req.get_header_value("Content-Length");
    std::uint64_t n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc{} || end != v.data() + v.size()) return refuse(res, 400, "the Content-Length header is not a number");
    if (n > kMaxBody) return refuse(res, 413, fmt::format("the request body is {} bytes long; at most {} are taken", n, kMaxBody));
  }
  double retry = 0;
  if (!cx.limiter.take(req.remote_addr, RateLimiter::Clock::now(), &retry)) {
    const auto seconds = static_cast<long>(std::ceil(retry));
    res.set_header("Retry-After", std::to_string(std::max(1L, seconds)));
    return refuse(res, 429,
                  fmt::format("too many requests from {}: at most {:g} a second on average; try again in {} s",
                              req.remote_addr, cx.rate, std::max(1L, seconds)));
  }
  const std::string host = req.get_header_value("Host");
  if (std::string why = check_host(host, cx.binding); !why.empty()) return refuse(res, 403, why);
  if (std::string why = check_origin(req.get_header_value("Origin"), req.get_header_value("Sec-Fetch-Site"), host);
      !why.empty())
    return refuse(res, 403, why);
  if (!cx.binding.token.empty()) {
    std::string given = bearer_token(req.get_header_value("Authorization"));
    if (given.empty()) given = cookie_value(req.get_header_value("Cookie"), cx.cookie_name);
    bool ok = !given.empty() && tokens_equal(given, cx.binding.token);
    const std::string query = req.get_param_value("token");
    if (!ok && !query.empty() && tokens_equal(query, cx.binding.token)) {
      // The address printed at start: the token goes into a cookie, and out of the address bar.
      const std::string cookie = fmt::format("{}={}; Path=/; HttpOnly; SameSite=Strict", cx.cookie_name, cx.binding.token);
      if (req.method == "GET" && req.path == "/") {
        res.status = 303;
        res.set_header("Location", "/");
        res.set_header("Set-Cookie", cookie);
        return httplib::Server::HandlerResponse::Handled;
      }
      res.set_header("Set-Cookie", cookie);
      ok = true;
    }
    if (!ok)
      return refuse(res, 401,
                    "this server needs its access token: open the address heed serve printed when it started (it ends "
                    "in ?token=...), or send the header Authorization: Bearer TOKEN");
  }
  return httplib::Server::HandlerResponse::Unhandled;
}

void post_line(Context& cx, const httplib::Request& req, httplib::Response& res) {
  if (!req.get_header_value("Content-Type").starts_with(kJson)) {
    refuse(res, 415, R"(send the line as JSON: Content-Type: application/json, body {"line": "..."})");
    return;
  }
  nlohmann::json body;
  try {
    body = nlohmann::json::parse(req.body);
  } catch (const nlohmann::json::parse_error& e) {
    refuse(res, 400, fmt::format("the body is not JSON (at byte {})", e.byte));
    return;
  }
  if (!body.is_object() || body.size() != 1 || !body.contains("line") || !body["line"].is_string()) {
    refuse(res, 400, R"(the body must be a JSON object with one key, "line", whose value is a string)");
    return;
  }
  const std::string line = body["line"].get<std::string>();
  if (line.size() > kMaxLine) {
    refuse(res, 413, fmt::format("the line is {} bytes long; at most {} are taken", line.size(), kMaxLine));
    return;
  }
  for (char c : line)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
      refuse(res, 400, "the line must be one line: no line breaks or other control characters");
      return;
    }
  if (std::string why = repl::LiveSession::remote_refusal(line); !why.empty()) {
    res.status = 403;
    res.set_content(nlohmann::json{{"error", why}, {"refused", true}}.dump(), kJson);
    return;
  }
  auto o = cx.engine.submit(line, kLineTimeout);
  switch (o.status) {
    case Engine::Status::Busy:
      res.set_header("Retry-After", "1");
      refuse(res, 503, fmt::format("{} lines are waiting for the session already: try again in a moment", Engine::kMaxQueue));
      return;
    case Engine::Status::Stopping: refuse(res, 503, "the server is stopping"); return;
    case Engine::Status::TimedOut:
      refuse(res, 504, fmt::format("the session did not answer within {} s", kLineTimeout.count()));
      return;
    case Engine::Status::Failed: refuse(res, 500, o.answer.text); return;
    case Engine::Status::Done: break;
  }
  nlohmann::json reply = std::move(o.answer.json);
  reply["ok"] = o.answer.ok;
  reply["text"] = o.answer.text;
  reply["state_version"] = o.after->version;
  res.set_content(reply.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), kJson);
}

void install_routes(httplib::Server& svr, Context& cx) {
  svr.set_default_headers({
      {"Content-Security-Policy",
       "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self'; connect-src 'self'; "
       "base-uri 'none'; form-action 'none'; frame-ancestors 'none'"},
      {"X-Content-Type-Options", "nosniff"},
      {"X-Frame-Options", "DENY"},
      {"Referrer-Policy", "no-referrer"},
      {"Cross-Origin-Opener-Policy", "same-origin"},
      {"Cross-Origin-Resource-Policy", "same-origin"},
      {"Cache-Control", "no-store"},
  });
  svr.set_pre_routing_handler([&cx](const httplib::Request& req, httplib::Response& res) { return check_request(cx, req, res); });
  svr.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;  // already says why
    std::string message;
    switch (res.status) {
      case 400: message = "the request is not well-formed HTTP"; break;
      case 404: message = fmt::format("there is nothing at {} (the page is at /)", printable(req.path, 100)); break;
      case 405: message = fmt::format("{} is not a method this server takes", printable(req.method, 20)); break;
      case 413: message = fmt::format("the request body is larger than {} bytes", kMaxBody); break;
      case 414: message = "the request line is too long"; break;
      case 416: message = "the Range header is not understood"; break;
      default: message = fmt::format("HTTP status {}", res.status); break;
    }
    res.set_content(json_error(message), kJson);
    return httplib::Server::HandlerResponse::Handled;
  }));
  svr.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown exception";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    res.status = 500;
    res.set_content(json_error(fmt::format("internal error: {}", what)), kJson);
  });
  svr.set_logger([&cx](const httplib::Request& req, const httplib::Response& res) {
    std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);
    std::string line = fmt::format("{:%H:%M:%S} {} {} {} {}", tm, printable(req.remote_addr, 60),
                                   req.method.empty() ? std::string("-") : printable(req.method, 10),
                                   printable(req.path, 120), res.status);
    if (req.method == "POST" && req.path == "/api/line") {
      const auto body = nlohmann::json::parse(req.body, nullptr, false);
      if (body.is_object() && body.contains("line") && body["line"].is_string())
        line += fmt::format(" \"{}\"", printable(body["line"].get<std::string>(), 100));
    }
    cx.log.push(std::move(line));
  });

  for (const auto& [name, text] : detail::web_assets()) {
    const std::string path = name == "index.html" ? std::string("/") : regex_path(name);
    svr.Get(path, [text = text, type = content_type(name)](const httplib::Request&, httplib::Response& res) {
      res.set_content(text.data(), text.size(), type.c_str());
    });
  }
  svr.Get("/api/state", [&cx](const httplib::Request&, httplib::Response& res) {
    res.set_content(cx.engine.current()->json, kJson);
  });
  svr.Get("/api/graph\\.svg", [&cx](const httplib::Request& req, httplib::Response& res) {
    const bool physical = req.get_param_value("physical") == "1";
    const auto state = cx.engine.current();
    auto svg = cx.svgs.get(physical ? state->dot_physical : state->dot_advice);
    if (!svg) {
      res.status = 503;
      res.set_content(json_error(svg.error().message), kJson);
      return;
    }
    res.set_content(*svg, "image/svg+xml");
  });
  svr.Get("/api/events", [&cx](const httplib::Request&, httplib::Response& res) {
    if (cx.streams.fetch_add(1) >= kMaxStreams) {
      cx.streams.fetch_sub(1);
      res.status = 503;
      res.set_content(json_error(fmt::format("at most {} pages may follow the session at once", kMaxStreams)), kJson);
      return;
    }
    res.set_chunked_content_provider(
        "text/event-stream",
        [&cx, last = std::uint64_t{0}](std::size_t, httplib::DataSink& sink) mutable {
          const auto state = cx.engine.wait_newer(last, kStreamPing);
          // The server is stopping: the stream ends by closing the connection (the page's
          // EventSource would reconnect to a restarted server). Not by sink.done(): its
          // end-of-chunks marker is a function-local static of the (uninstrumented) library,
          // whose initialisation ThreadSanitizer cannot see and reports as a race.
          if (cx.engine.streams_closed()) return false;
          std::string message;
          if (last == 0) message = "retry: 1000\n";
          if (state->version > last) {
            last = state->version;
            message += "event: state\ndata: " + state->json + "\n\n";
          } else {
            message += ": still here\n\n";
          }
          return sink.write(message.data(), message.size());
        },
        [&cx](bool) { cx.streams.fetch_sub(1); });
  });
  svr.Post("/api/line", [&cx](const httplib::Request& req, httplib::Response& res) { post_line(cx, req, res); });
  const auto not_allowed = [](const httplib::Request&, httplib::Response& res) { res.status = 405; };
  svr.Put(".*", not_allowed);
  svr.Patch(".*", not_allowed);
  svr.Delete(".*", not_allowed);
  svr.Options(".*", not_allowed);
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

}  // namespace

int run_serve(const ServeOptions& o, std::ostream& out, std::ostream& err) {
  if (o.host.empty() || o.host.size() > 253 || o.host.find_first_of(" /\t\r\n") != std::string::npos) {
    fmt::print(err, "heed: --host must be an address or a host name of this machine, not '{}'\n", printable(o.host, 80));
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

  // Only this thread reads the stop signals (from a signalfd); every thread started from
  // here on inherits the blocked mask.
  sigset_t stop_signals, old_mask;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &stop_signals, &old_mask);
  const int sfd = ::signalfd(-1, &stop_signals, SFD_CLOEXEC | SFD_NONBLOCK);
  std::signal(SIGPIPE, SIG_IGN);  // a page closed mid-answer, a dot that stopped reading
  auto restore = [&] {
    if (sfd >= 0) {
      read_signals(sfd);
      ::close(sfd);
    }
    pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  };
  LogQueue log;
  if (sfd < 0 || !log.ok()) {
    fmt::print(err, "heed: cannot set up the signal and log descriptors\n");
    restore();
    return 1;
  }

  auto engine = Engine::start(o.session);
  if (!engine) {
    fmt::print(err, "heed: {}\n", format_as(engine.error()));
    restore();
    return 2;
  }
  int status = 0;
  {
    Context cx{binding, {}, **engine, RateLimiter(o.rate), {}, log};
    cx.rate = o.rate;
    httplib::Server svr;
    svr.new_task_queue = [] { return new httplib::ThreadPool(kWorkers); };
    svr.set_payload_max_length(kMaxBody);
    // SO_REUSEADDR only (a restart need not wait for old connections to time out): not
    // cpp-httplib's default SO_REUSEPORT, with which a second server could bind the same port
    // and silently take half of the connections.
    svr.set_socket_options([](int sock) {
      const int yes = 1;
      ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    svr.set_tcp_nodelay(true);  // the headers and the body are two writes: no 40 ms wait for an ACK between them
    svr.set_keep_alive_max_count(100);
    svr.set_keep_alive_timeout(2);
    svr.set_read_timeout(5);
    svr.set_write_timeout(5);
    const int port = o.port == 0 ? svr.bind_to_any_port(o.host)
                                 : (svr.bind_to_port(o.host, static_cast<int>(o.port)) ? static_cast<int>(o.port) : -1);
    if (port <= 0) {
      fmt::print(err,
                 "heed: cannot listen on {}:{}: the address is not one of this machine's, or the port is taken "
                 "(--port 0 picks a free one)\n",
                 printable(o.host, 80), o.port);
      (*engine)->stop();
      engine->reset();
      restore();
      return 1;
    }
    cx.binding.port = static_cast<unsigned>(port);
    cx.cookie_name = fmt::format("heed_token_{}", port);
    install_routes(svr, cx);

    const auto& a = (*engine)->assembly();
    const std::string url = fmt::format("http://{}:{}/", url_host(o.host), port);
    fmt::print(out, "heed serve: teaching the {} assembly ({} parts), method {}, seed {}\n", a.value("name", ""),
               a["parts"].size(), a.value("method", ""), a.value("seed", std::uint64_t{0}));
    if (binding.token.empty()) {
      fmt::print(out, "open {} in a browser (Ctrl-C stops the server)\n", url);
    } else {
      fmt::print(out, "open {}?token={} in a browser (Ctrl-C stops the server)\n", url, binding.token);
      fmt::print(out, "every request needs the access token {} (the page keeps it in a cookie)\n", binding.token);
    }
    if (is_wildcard_host(o.host))
      fmt::print(out, "listening on every interface: from another machine, use this machine's address for {}\n",
                 url_host(o.host));
    out.flush();

    std::atomic<bool> listener_done{false};
    std::thread listener([&] {
      if (!svr.listen_after_bind()) log.push("heed serve: the server stopped accepting connections");
      listener_done = true;
      log.push({});
    });
    // stop() reaches the accept loop only once it runs.
    while (!svr.is_running() && !listener_done) std::this_thread::sleep_for(std::chrono::milliseconds(1));

    std::string why;
    auto print_log = [&] {
      for (auto& line : log.take())
        if (!line.empty()) out << line << '\n';
      out.flush();
    };
    for (;;) {
      pollfd fds[2] = {{sfd, POLLIN, 0}, {log.fd(), POLLIN, 0}};
      if (::poll(fds, 2, -1) < 0 && errno != EINTR) break;
      if ((fds[1].revents & POLLIN) != 0) print_log();
      if ((fds[0].revents & POLLIN) != 0) {
        why = read_signals(sfd);
        break;
      }
      if (listener_done) {
        status = 1;
        break;
      }
    }
    if (!why.empty()) fmt::print(out, "heed serve: stopping ({})\n", why);
    svr.stop();
    (*engine)->close_streams();
    listener.join();
    (*engine)->stop();
    print_log();
  }
  engine->reset();
  fmt::print(out, "heed serve: stopped\n");
  out.flush();
  restore();
  return status;
}

}  // namespace heed::serve
