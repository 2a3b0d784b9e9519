#pragma once
// The rules a request must pass before it reaches the session (docs/web.md, "Security"):
// the Host header names this server, a browser's Origin is this server's own, the access
// token when one is needed, and a rate per client address. Pure functions and one small
// rate limiter, so that the rules are tested without a network.
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace heed::serve {

/// 127.0.0.0/8, ::1 or "localhost" (any case).
bool is_loopback_host(std::string_view host);
/// 0.0.0.0, :: or "": every interface.
bool is_wildcard_host(std::string_view host);

/// Where the server listens and whom it lets in.
struct Binding {
  std::string host;   ///< as given to --host
  unsigned port = 0;  ///< the port actually bound
  std::string token;  ///< "" when none is needed
};

/// Why the Host header `host_header` is refused ("" when it is accepted). Without a token
/// only the loopback names (localhost, 127.0.0.1, [::1], the bound 127.x address) with this
/// port (or none) are accepted, which stops DNS rebinding; with a token, the bound host as
/// well, and on a wildcard address any well-formed host (the token protects it).
std::string check_host(std::string_view host_header, const Binding& b);

/// Why a request from a browser page of another site is refused ("" when it is not one):
/// an Origin header must be "http://" followed by the request's own Host, and
/// Sec-Fetch-Site, when sent, must be same-origin or none.
std::string check_origin(std::string_view origin, std::string_view sec_fetch_site, std::string_view host_header);

/// Equal strings, in time that depends only on their lengths.
bool tokens_equal(std::string_view a, std::string_view b);
/// 24 bytes from the kernel's random source (getrandom) as 48 hexadecimal digits, or
/// nullopt when the kernel gives none.
std::optional<std::string> new_token();
/// The value of cookie `name` in a Cookie header ("" when absent).
std::string cookie_value(std::string_view cookie_header, std::string_view name);
/// The token in "Authorization: Bearer TOKEN" ("" when absent).
std::string bearer_token(std::string_view authorization);

/// A token bucket per client address: `rate` requests per second on average, bursts of up
/// to rate * kBurstSeconds (at least 10). Thread-safe.
class RateLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RateLimiter(double rate);
  /// Takes one request of `client` at `now`: true when allowed, else false and the seconds
  /// until one is allowed again in `retry_after`.
  bool take(const std::string& client, Clock::time_point now, double* retry_after = nullptr);

 private:
  struct Bucket {
    double tokens = 0;
    Clock::time_point last;
  };
  double rate_;
  double capacity_;
  std::mutex mutex_;
  std::unordered_map<std::string, Bucket> buckets_;
};

/// The browsers let in by a server that needs its token (docs/web.md, "The access token").
/// The address printed at start holds a one-time link token: its first use exchanges it for
/// a session value of that browser (kept in a cookie) and makes a fresh link token, which
/// the server prints for the next browser. A session value is valid for kLifetime from its
/// issue; at most kMaxSessions are kept (a new one pushes out the oldest). Thread-safe.
class Sessions {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::hours kLifetime{8};
  static constexpr std::size_t kMaxSessions = 64;

  /// With the first link token (48 hexadecimal digits, as new_token()).
  explicit Sessions(std::string first_link);
  /// The link token in force.
  std::string link() const;
  struct Exchange {
    std::string session;   ///< the new session value
    std::string new_link;  ///< the link token that replaces the one used
  };
  /// `given` is the link token in force: it is used up, and the browser's session value and
  /// the next link token are returned. nullopt when it is not (used already, or wrong), or
  /// the kernel gave no random bytes.
  std::optional<Exchange> exchange(std::string_view given, Clock::time_point now);
  /// `session` was issued by exchange() less than kLifetime before `now`.
  bool valid(std::string_view session, Clock::time_point now) const;

 private:
  mutable std::mutex mutex_;
  std::string link_;
  std::vector<std::pair<std::string, Clock::time_point>> sessions_;  ///< oldest first
};

}  // namespace heed::serve
