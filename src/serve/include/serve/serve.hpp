#pragma once
// heed serve: the teaching screen of the paper's user study (its Figure 7) as a page in a
// browser, driving the same session as the REPL (docs/web.md).
#include <cstdint>
#include <iosfwd>
#include <string>

#include "repl/repl.hpp"

namespace heed::serve {

/// The defaults of heed serve's own options, defined once.
inline constexpr const char* kDefaultHost = "127.0.0.1";
inline constexpr unsigned kDefaultPort = 8080;
/// Requests per second from one client address, on average (bursts up to kBurstSeconds of them).
inline constexpr double kDefaultRate = 50;
inline constexpr double kBurstSeconds = 4;
/// The largest request body (a line of advice in JSON) and the longest line.
inline constexpr std::size_t kMaxBody = 16 * 1024;
inline constexpr std::size_t kMaxLine = 1000;

struct ServeOptions {
  repl::ReplOptions session;  ///< assembly, method, seed, pace, budget, db: as the REPL's
  std::string host = kDefaultHost;
  unsigned port = kDefaultPort;  ///< 0: a free port, printed
  double rate = kDefaultRate;
  /// Ask for the access token on a loopback address too (it is always asked for on others).
  bool require_token = false;
};

/// Serves one session until SIGINT, SIGTERM or SIGHUP. Prints the address (with the token
/// when one is needed) and one line per request on `out`: this thread is the only one that
/// prints. Returns 0 after a clean stop, 1 when it cannot listen, 2 for unusable options.
int run_serve(const ServeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace heed::serve
