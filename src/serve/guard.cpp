#include "guard.hpp"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <sys/random.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>

#include "heed/ascii.hpp"

#include "serve/serve.hpp"

namespace heed::serve {

namespace {

/// A Host header split into its name (IPv6 without brackets) and port (0 when absent);
/// nullopt when it is not a well-formed host.
struct HostPort {
  std::string name;
  unsigned port = 0;
};
std::optional<HostPort> split_host(std::string_view h) {
  if (h.empty() || h.size() > 255) return std::nullopt;
  HostPort hp;
  std::string_view rest;
  if (h.front() == '[') {
    const auto close = h.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    hp.name = ascii_lower(h.substr(1, close - 1));
    rest = h.substr(close + 1);
  } else {
    const auto colon = h.find(':');
    hp.name = ascii_lower(h.substr(0, colon));
    rest = colon == std::string_view::npos ? std::string_view{} : h.substr(colon);
  }
  if (hp.name.empty()) return std::nullopt;
  for (char c : hp.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == ':' || c == '_')) return std::nullopt;
  if (!rest.empty()) {
    if (rest.front() != ':' || rest.size() < 2 || rest.size() > 6) return std::nullopt;
    unsigned port = 0;
    for (char c : rest.substr(1)) {
      if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
      port = port * 10 + static_cast<unsigned>(c - '0');
    }
    if (port == 0 || port > 65535) return std::nullopt;
    hp.port = port;
  }
  return hp;
}

}  // namespace

bool is_loopback_host(std::string_view host) {
  const std::string h = ascii_lower(host);
  if (h == "localhost" || h == "::1" || h == "[::1]") return true;
  in_addr a{};
  if (inet_pton(AF_INET, h.c_str(), &a) == 1) return (ntohl(a.s_addr) >> 24) == 127;
  return false;
}

bool is_wildcard_host(std::string_view host) { return host.empty() || host == "0.0.0.0" || host == "::" || host == "[::]"; }

std::string check_host(std::string_view host_header, const Binding& b) {
  const auto hp = split_host(host_header);
  if (!hp) return fmt::format("the Host header '{}' is not a host name", host_header.substr(0, 80));
  if (hp->port != 0 && hp->port != b.port)
    return fmt::format("the Host header names port {}, but this server listens on {}", hp->port, b.port);
  const bool loopback_name = hp->name == "localhost" || hp->name == "127.0.0.1" || hp->name == "::1" ||
                             (is_loopback_host(b.host) && hp->name == ascii_lower(b.host));
  if (loopback_name) return {};
  if (!b.token.empty()) {
    if (is_wildcard_host(b.host)) return {};
    std::string bound = ascii_lower(b.host);
    if (bound.size() > 2 && bound.front() == '[' && bound.back() == ']') bound = bound.substr(1, bound.size() - 2);
    if (hp->name == bound) return {};
  }
  return fmt::format(
      "the Host header '{}' is not this server's name (a page of another site that resolved its name to this "
      "address?): open it as http://localhost:{}/",
      host_header.substr(0, 80), b.port);
}

std::string check_origin(std::string_view origin, std::string_view sec_fetch_site, std::string_view host_header) {
  if (!sec_fetch_site.empty() && sec_fetch_site != "same-origin" && sec_fetch_site != "none")
    return fmt::format("a request from a page of another site (Sec-Fetch-Site: {}) is refused", sec_fetch_site.substr(0, 40));
  if (origin.empty()) return {};
  if (ascii_lower(origin) == "http://" + ascii_lower(host_header)) return {};
  return fmt::format("a request from the page at '{}' is refused: only this server's own page may send requests",
                     origin.substr(0, 80));
}

bool tokens_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::optional<std::string> new_token() {
  unsigned char bytes[24];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      return std::nullopt;
    }
    got += static_cast<std::size_t>(n);
  }
  std::string hex;
  for (unsigned char c : bytes) hex += fmt::format("{:02x}", c);
  return hex;
}

std::string cookie_value(std::string_view header, std::string_view name) {
  std::size_t pos = 0;
  while (pos < header.size()) {
    auto end = header.find(';', pos);
    if (end == std::string_view::npos) end = header.size();
    std::string_view item = header.substr(pos, end - pos);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    const auto eq = item.find('=');
    if (eq != std::string_view::npos && item.substr(0, eq) == name) return std::string(item.substr(eq + 1));
    pos = end + 1;
  }
  return {};
}

std::string bearer_token(std::string_view authorization) {
  constexpr std::string_view prefix = "Bearer ";
  if (authorization.size() <= prefix.size() || ascii_lower(authorization.substr(0, prefix.size())) != "bearer ") return {};
  return std::string(authorization.substr(prefix.size()));
}

RateLimiter::RateLimiter(double rate) : rate_(rate), capacity_(std::max(10.0, rate * kBurstSeconds)) {}

bool RateLimiter::take(const std::string& client, Clock::time_point now, double* retry_after) {
  std::lock_guard lock(mutex_);
  if (buckets_.size() > 4096) {
    // Forget the clients whose buckets have refilled: they lose nothing by it.
    for (auto it = buckets_.begin(); it != buckets_.end();) {
      const double t = it->second.tokens + rate_ * std::chrono::duration<double>(now - it->second.last).count();
      it = t >= capacity_ ? buckets_.erase(it) : std::next(it);
    }
  }
  auto [it, fresh] = buckets_.try_emplace(client, Bucket{capacity_, now});
  Bucket& b = it->second;
  if (!fresh) {
    const double elapsed = std::max(0.0, std::chrono::duration<double>(now - b.last).count());
    b.tokens = std::min(capacity_, b.tokens + rate_ * elapsed);
    b.last = now;
  }
  if (b.tokens >= 1.0) {
    b.tokens -= 1.0;
    return true;
  }
  if (retry_after != nullptr) *retry_after = (1.0 - b.tokens) / rate_;
  return false;
}

Sessions::Sessions(std::string first_link) : link_(std::move(first_link)) {}

std::string Sessions::link() const {
  std::lock_guard lock(mutex_);
  return link_;
}

std::optional<Sessions::Exchange> Sessions::exchange(std::string_view given, Clock::time_point now) {
  std::lock_guard lock(mutex_);
  if (link_.empty() || !tokens_equal(given, link_)) return std::nullopt;
  auto session = new_token();
  auto next = new_token();
  if (!session || !next) return std::nullopt;
  link_ = *next;
  if (sessions_.size() >= kMaxSessions) sessions_.erase(sessions_.begin());
  sessions_.emplace_back(*session, now);
  return Exchange{*session, *next};
}

bool Sessions::valid(std::string_view session, Clock::time_point now) const {
  std::lock_guard lock(mutex_);
  bool ok = false;
  for (const auto& [value, issued] : sessions_)
    ok |= tokens_equal(session, value) && now >= issued && now - issued < kLifetime;
  return ok;
}

}  // namespace heed::serve
