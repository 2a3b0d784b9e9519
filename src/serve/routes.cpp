#include "routes.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <ctime>

#include "grammar/translator.hpp"
#include "serve/serve.hpp"

namespace heed::serve {

namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& web_assets();
}

namespace {

constexpr const char* kJson = "application/json";

std::string json_error(const std::string& message) {
  return nlohmann::json{{"error", message}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string content_type(std::string_view name) {
  if (name.ends_with(".html")) return "text/html; charset=utf-8";
  if (name.ends_with(".js")) return "text/javascript; charset=utf-8";
  if (name.ends_with(".css")) return "text/css; charset=utf-8";
  if (name.ends_with(".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

/// The embedded file served at `path`, if any.
const std::pair<std::string_view, std::string_view>* asset(std::string_view path) {
  for (const auto& a : detail::web_assets())
    if ((a.first == "index.html" && path == "/") || (path.size() == a.first.size() + 1 && path.substr(1) == a.first)) return &a;
  return nullptr;
}

/// The methods `path` is served with ("" when there is nothing at `path`).
std::string_view allowed_methods(std::string_view path) {
  if (path == "/api/line") return "POST";
  if (path == "/api/events") return "GET";
  if (path == "/api/state" || path == "/api/graph.svg" || asset(path) != nullptr) return "GET, HEAD";
  return "";
}

bool allows(std::string_view allowed, std::string_view method) {
  std::size_t pos = 0;
  while (pos < allowed.size()) {
    auto end = allowed.find(", ", pos);
    if (end == std::string_view::npos) end = allowed.size();
    if (allowed.substr(pos, end - pos) == method) return true;
    pos = end + 2;
  }
  return false;
}

Reply ok(std::string body, std::string type) {
  Reply r;
  r.body = std::move(body);
  r.content_type = std::move(type);
  return r;
}

/// The refusal of a request whose header fields are not each given once (or not at all).
std::optional<Reply> check_fields(const RequestHead& head) {
  if (head.count("host") != 1)
    return App::error(400, head.count("host") == 0 ? "the request has no Host header"
                                                   : "the request has more than one Host header");
  for (const char* name : {"origin", "sec-fetch-site", "content-type", "content-length", "authorization", "cookie"})
    if (head.count(name) > 1) return App::error(400, fmt::format("the request has more than one {} header", name));
  if (head.count("transfer-encoding") > 0)
    return App::error(411, "send the request body with a Content-Length (chunked bodies are not taken)");
  if (head.count("content-length") > 0) {
    const std::string_view v = head.get("content-length");
    std::uint64_t n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc{} || end != v.data() + v.size()) return App::error(400, "the Content-Length header is not a number");
    if (n > kMaxBody) return App::error(413, fmt::format("the request body is {} bytes long; at most {} are taken", n, kMaxBody));
  }
  return std::nullopt;
}

}  // namespace

std::size_t RequestHead::count(std::string_view name) const {
  return static_cast<std::size_t>(std::count_if(fields.begin(), fields.end(), [&](const auto& f) { return f.first == name; }));
}

std::string_view RequestHead::get(std::string_view name) const {
  for (const auto& [n, v] : fields)
    if (n == name) return v;
  return {};
}

std::string_view RequestHead::path() const { return std::string_view(target).substr(0, target.find('?')); }

std::string_view RequestHead::query(std::string_view name) const {
  const auto q = target.find('?');
  if (q == std::string::npos) return {};
  std::string_view rest = std::string_view(target).substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view item = rest.substr(0, amp);
    const auto eq = item.find('=');
    if (item.substr(0, eq) == name) return eq == std::string_view::npos ? std::string_view{} : item.substr(eq + 1);
    if (amp == std::string_view::npos) break;
    rest.remove_prefix(amp + 1);
  }
  return {};
}

App::App(Engine& engine, Binding binding, double rate, Sessions* sessions, LogSink log)
    : engine_(engine), binding_(std::move(binding)), rate_(rate), limiter_(rate), sessions_(sessions), log_(std::move(log)) {}

void App::listening(unsigned port, std::string cookie_name, std::string url) {
  binding_.port = port;
  cookie_name_ = std::move(cookie_name);
  url_ = std::move(url);
}

const std::vector<std::pair<std::string, std::string>>& App::common_headers() {
  static const std::vector<std::pair<std::string, std::string>> headers = {
      {"Content-Security-Policy",
       "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self'; connect-src 'self'; "
       "base-uri 'none'; form-action 'none'; frame-ancestors 'none'"},
      {"X-Content-Type-Options", "nosniff"},
      {"X-Frame-Options", "DENY"},
      {"Referrer-Policy", "no-referrer"},
      {"Cross-Origin-Opener-Policy", "same-origin"},
      {"Cross-Origin-Resource-Policy", "same-origin"},
      {"Cache-Control", "no-store"},
  };
  return headers;
}

Reply App::error(unsigned status, const std::string& message, bool close) {
  Reply r = ok(json_error(message), kJson);
  r.status = status;
  r.close = close;  // an unread body must not be taken for the next request
  return r;
}

std::optional<Reply> App::admit(const RequestHead& head) {
  if (auto refusal = check_fields(head)) return refusal;
  // Host and Origin first (cheap and pure): a request another site's page makes the browser
  // send is refused without using up the rate of the address the real page shares.
  const std::string_view host = head.get("host");
  if (std::string why = check_host(host, binding_); !why.empty()) return error(403, why);
  if (std::string why = check_origin(head.get("origin"), head.get("sec-fetch-site"), host); !why.empty())
    return error(403, why);
  double retry = 0;
  if (!limiter_.take(head.client, RateLimiter::Clock::now(), &retry)) {
    const long seconds = std::max(1L, static_cast<long>(std::ceil(retry)));
    Reply r = error(429, fmt::format("too many requests from {}: at most {:g} a second on average; try again in {} s",
                                     head.client, rate_, seconds));
    r.headers.emplace_back("Retry-After", std::to_string(seconds));
    return r;
  }
  if (auto refusal = check_token(head)) return refusal;
  const std::string_view allowed = allowed_methods(head.path());
  if (allowed.empty() && (head.method == "GET" || head.method == "HEAD" || head.method == "POST"))
    return error(404, fmt::format("there is nothing at {} (the page is at /)",
                                  grammar::escape_unprintable(head.path(), 100)), false);
  if (!allows(allowed.empty() ? "GET, HEAD, POST" : allowed, head.method)) {
    Reply r = error(405, fmt::format("{} is not a method this server takes at {} (it takes {})",
                                     grammar::escape_unprintable(head.method, 20), grammar::escape_unprintable(head.path(), 100),
                                     allowed.empty() ? "GET, HEAD and POST" : allowed));
    r.headers.emplace_back("Allow", allowed.empty() ? "GET, HEAD, POST" : std::string(allowed));
    return r;
  }
  if (head.method == "POST" && !head.get("content-type").starts_with(kJson))
    return error(415, R"(send the line as JSON: Content-Type: application/json, body {"line": "..."})");
  return std::nullopt;
}

std::optional<Reply> App::check_token(const RequestHead& head) {
  if (binding_.token.empty()) return std::nullopt;
  const auto now = Sessions::Clock::now();
  const std::string given = bearer_token(head.get("authorization"));
  if (!given.empty() && tokens_equal(given, binding_.token)) return std::nullopt;
  const std::string session = cookie_value(head.get("cookie"), cookie_name_);
  if (!session.empty() && sessions_->valid(session, now)) return std::nullopt;
  const std::string_view link = head.query("token");
  if (!link.empty() && head.method == "GET") {
    if (auto ex = sessions_->exchange(link, now)) {
      // The printed link, used once: this browser's session value goes into a cookie, the link
      // out of the address bar (and is no longer valid: the next browser gets a fresh one).
      Reply r = ok({}, {});
      r.status = 303;
      r.headers.emplace_back("Location", "/");
      r.headers.emplace_back("Set-Cookie", fmt::format("{}={}; Path=/; HttpOnly; SameSite=Strict; Max-Age={}", cookie_name_,
                                                       ex->session, std::chrono::seconds(Sessions::kLifetime).count()));
      log_(fmt::format("heed serve: the one-time link was used by {}; for another browser open {}?token={}",
                       grammar::escape_unprintable(head.client, 60), url_, ex->new_link));
      return r;
    }
  }
  return error(401,
               "this server needs its access token: open the newest one-time link heed serve printed (it ends in "
               "?token=...; each link lets in one browser, and a browser stays in for 8 hours), or send the header "
               "Authorization: Bearer TOKEN");
}

void App::answer(const RequestHead& head, const std::string& body, std::function<void(Reply)> done) {
  const std::string_view path = head.path();
  if (head.method == "POST") {
    post_line(body, std::move(done));
  } else if (const auto* a = asset(path)) {
    done(ok(std::string(a->second), content_type(a->first)));
  } else if (path == "/api/state") {
    done(ok(engine_.current()->json, kJson));
  } else if (path == "/api/graph.svg") {
    const bool physical = head.query("physical") == "1";
    const auto state = engine_.current();
    svgs_->get(physical ? state->dot_physical : state->dot_advice, [done = std::move(done)](const SvgCache::Result& svg) {
      if (!svg) {
        Reply r = error(503, svg.error().message, false);
        r.headers.emplace_back("Retry-After", "1");
        done(std::move(r));
      } else {
        done(ok(*svg, "image/svg+xml"));
      }
    });
  } else if (streams_.fetch_add(1) >= kMaxStreams) {
    streams_.fetch_sub(1);
    done(error(503, fmt::format("at most {} pages may follow the session at once", kMaxStreams), false));
  } else {
    Reply r = ok({}, "text/event-stream");
    r.stream = true;
    done(std::move(r));
  }
}

void App::post_line(const std::string& body, std::function<void(Reply)> done) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(body);
  } catch (const nlohmann::json::parse_error& e) {
    return done(error(400, fmt::format("the body is not JSON (at byte {})", e.byte), false));
  }
  if (!j.is_object() || j.size() != 1 || !j.contains("line") || !j["line"].is_string())
    return done(error(400, R"(the body must be a JSON object with one key, "line", whose value is a string)", false));
  const std::string line = j["line"].get<std::string>();
  if (line.size() > kMaxLine)
    return done(error(413, fmt::format("the line is {} bytes long; at most {} are taken", line.size(), kMaxLine), false));
  for (char c : line)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
      return done(error(400, "the line must be one line: no line breaks or other control characters", false));
  if (std::string why = repl::LiveSession::remote_refusal(line); !why.empty()) {
    Reply r = ok(nlohmann::json{{"error", why}, {"refused", true}}.dump(), kJson);
    r.status = 403;
    return done(std::move(r));
  }
  engine_.submit(line, [done = std::move(done)](Engine::Outcome o) {
    switch (o.status) {
      case Engine::Status::Busy: {
        Reply r = error(503, fmt::format("{} lines are waiting for the session already: try again in a moment", Engine::kMaxQueue), false);
        r.headers.emplace_back("Retry-After", "1");
        return done(std::move(r));
      }
      case Engine::Status::Stopping: return done(error(503, "the server is stopping"));
      case Engine::Status::TimedOut: return done(error(504, "the session did not answer in time"));
      case Engine::Status::Failed: return done(error(500, o.answer.text));
      case Engine::Status::Done: break;
    }
    nlohmann::json reply = std::move(o.answer.json);
    reply["ok"] = o.answer.ok;
    reply["text"] = o.answer.text;
    reply["state_version"] = o.after->version;
    done(ok(reply.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), kJson));
  });
}

void App::log(const RequestHead& head, unsigned status, const std::string& body) {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::string line = fmt::format("{:%H:%M:%S} {} {} {} {}", tm, grammar::escape_unprintable(head.client, 60),
                                 head.method.empty() ? std::string("-") : grammar::escape_unprintable(head.method, 10),
                                 head.target.empty() ? std::string("-") : grammar::escape_unprintable(head.path(), 120), status);
  if (head.method == "POST" && head.path() == "/api/line" && !body.empty()) {
    const auto j = nlohmann::json::parse(body, nullptr, false);
    if (j.is_object() && j.contains("line") && j["line"].is_string())
      line += fmt::format(" \"{}\"", grammar::escape_unprintable(j["line"].get<std::string>(), 100));
  }
  log_(std::move(line));
}

}  // namespace heed::serve
