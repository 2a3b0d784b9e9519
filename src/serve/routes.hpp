#pragma once
// What heed serve answers (docs/web.md, "The HTTP interface" and "Security"), apart from the
// network: the rules every request passes before its body is read (admit), the routes
// (answer), the log line of each request. The HTTP connections (server.hpp) call these; no
// Boost.Beast type appears here.
#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dot_svg.hpp"
#include "engine.hpp"
#include "guard.hpp"

namespace heed::serve {

/// A request's start line and header fields as they arrived: field names in lower case,
/// values raw (never percent-decoded).
struct RequestHead {
  std::string method, target, client;
  std::vector<std::pair<std::string, std::string>> fields;
  std::size_t count(std::string_view name) const;
  /// The first value of field `name` ("" when absent).
  std::string_view get(std::string_view name) const;
  /// The target up to '?'.
  std::string_view path() const;
  /// The raw value of `name` in the query ("" when absent).
  std::string_view query(std::string_view name) const;
};

struct Reply {
  unsigned status = 200;
  std::string content_type;
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
  bool close = false;   ///< the connection ends after this answer (its body, if any, unread)
  bool stream = false;  ///< the event stream: the connection follows the published states
};

/// The request lines for the printing thread.
using LogSink = std::function<void(std::string)>;

class App {
 public:
  /// `sessions` is null when no token is needed.
  App(Engine& engine, Binding binding, double rate, Sessions* sessions, LogSink log);
  /// Once the port is bound (before the first request): the port, the name of the session
  /// cookie, the address printed ("http://host:port/").
  void listening(unsigned port, std::string cookie_name, std::string url);

  /// Before the body is read: the refusal to answer (the connection is closed after it, and
  /// the body never read), or nullopt when the request may go on.
  std::optional<Reply> admit(const RequestHead& head);
  /// The answer to an admitted request with its body; `done` is called once, on this or
  /// another thread.
  void answer(const RequestHead& head, const std::string& body, std::function<void(Reply)> done);
  /// The log line of one answered (or refused) request.
  void log(const RequestHead& head, unsigned status, const std::string& body);
  /// A line of the server's own for the printing thread.
  void note(std::string line) { log_(std::move(line)); }

  /// The headers of every answer.
  static const std::vector<std::pair<std::string, std::string>>& common_headers();
  static Reply error(unsigned status, const std::string& message, bool close = true);

  Engine& engine() { return engine_; }
  /// An event stream ended (its slot is free again).
  void stream_closed() { streams_.fetch_sub(1); }
  /// Renders still running are finished and their threads joined (before the connections go).
  void stop_renders() { svgs_.reset(); }
  std::uint64_t renders() const { return svgs_ ? svgs_->renders() : 0; }

  static constexpr int kMaxStreams = 16;  ///< open event streams (pages) at once

 private:
  std::optional<Reply> check_token(const RequestHead& head);
  void post_line(const std::string& body, std::function<void(Reply)> done);

  Engine& engine_;
  Binding binding_;
  double rate_;
  RateLimiter limiter_;
  Sessions* sessions_;
  std::string cookie_name_, url_;
  LogSink log_;
  std::unique_ptr<SvgCache> svgs_ = std::make_unique<SvgCache>();
  std::atomic<int> streams_{0};
};

}  // namespace heed::serve
