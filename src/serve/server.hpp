#pragma once
// The HTTP/1.1 server of heed serve on Boost.Beast (docs/web.md, "Limits"): asynchronous, so
// that a slow client holds no thread; one strand per connection; explicit limits on the
// header and the body, a deadline for each whole request and for each write, caps on the
// connections in all and per client address; a refused request is answered without its body
// being read, and the connection closed. Pipelined requests are answered one after another,
// in order. The answers themselves come from the App (routes.hpp).
#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include "heed/diagnostic.hpp"
#include "routes.hpp"

namespace heed::serve {

struct Limits {
  std::size_t header_bytes = 8 * 1024;  ///< the request line and the header fields together
  std::chrono::milliseconds request_deadline{10000};  ///< for a whole request, from when the server waits for it
  std::chrono::milliseconds write_deadline{10000};    ///< for writing one answer (or one event)
  std::chrono::milliseconds answer_deadline{120000};  ///< for the session's answer to a line
  std::size_t connections = 256;                      ///< open at once, in all
  std::size_t connections_per_client = 32;            ///< open at once from one client address
  unsigned requests_per_connection = 100;             ///< then the connection is closed
  std::size_t drain_bytes = 64 * 1024;  ///< read (and dropped) after a refusal, so that the answer arrives
  std::chrono::milliseconds drain_deadline{1000};
  std::chrono::milliseconds stream_poll{100};  ///< how often an event stream looks for a new state
  std::chrono::milliseconds stream_ping{5000};  ///< a comment on an idle event stream
};

class HttpServer {
 public:
  HttpServer(App& app, Limits limits = {});
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;
  /// Listens on `host` (a name or an address) and `port` (0: a free one); the port bound.
  Expected<unsigned> bind(const std::string& host, unsigned port);
  /// Accepts and serves on `threads` threads of its own.
  void start(unsigned threads);
  /// Stops accepting and serving, and joins the threads; the open connections are dropped
  /// when the server is destroyed (after the engine and the renders stopped).
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace heed::serve
