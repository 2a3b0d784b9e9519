// heed serve's HTTP/1.1 on Boost.Beast, after Beast's advanced server example: asynchronous
// reads and writes on a few threads, one strand per connection, a parser with explicit
// limits, a deadline on the stream (tcp_stream::expires_after) for every whole request and
// every write. See server.hpp and docs/web.md, "Limits".
#include "server.hpp"

#include <fmt/format.h>

#include <array>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <vector>

#include "serve/serve.hpp"

namespace heed::serve {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

/// Bytes of requests read ahead (pipelined) at most, beyond the one being parsed.
constexpr std::size_t kBufferBytes = 64 * 1024;

/// The connections open, in all and per client address.
struct Shared {
  App& app;
  Limits limits;
  std::mutex mutex;
  std::size_t total = 0;
  std::unordered_map<std::string, std::size_t> per_client;

  bool take(const std::string& client) {
    std::lock_guard lock(mutex);
    auto& mine = per_client[client];
    if (total >= limits.connections || mine >= limits.connections_per_client) {
      if (mine == 0) per_client.erase(client);
      return false;
    }
    ++total;
    ++mine;
    return true;
  }
  void release(const std::string& client) {
    std::lock_guard lock(mutex);
    --total;
    if (auto it = per_client.find(client); it != per_client.end() && --it->second == 0) per_client.erase(it);
  }
};

/// An answer as bytes: status line, headers (the common ones first), body (none for HEAD).
std::string serialize(const Reply& r, bool close, bool head_only) {
  const auto reason = http::obsolete_reason(http::int_to_status(r.status));
  std::string out = fmt::format("HTTP/1.1 {} {}\r\n", r.status, std::string_view(reason.data(), reason.size()));
  const auto add = [&](std::string_view name, std::string_view value) {
    out.append(name).append(": ").append(value).append("\r\n");
  };
  for (const auto& [name, value] : App::common_headers()) add(name, value);
  for (const auto& [name, value] : r.headers) add(name, value);
  if (!r.content_type.empty()) add("Content-Type", r.content_type);
  if (r.stream) {
    add("Transfer-Encoding", "chunked");
  } else {
    add("Content-Length", std::to_string(r.body.size()));
  }
  if (close) add("Connection", "close");
  out += "\r\n";
  if (!head_only) out += r.body;
  return out;
}

std::string chunk(std::string_view data) { return fmt::format("{:x}\r\n{}\r\n", data.size(), data); }

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket&& socket, Shared& shared, std::string client)
      : stream_(std::move(socket)), shared_(shared), buffer_(kBufferBytes), timer_(stream_.get_executor()) {
    head_.client = std::move(client);
  }
  ~Connection() {
    if (streaming_) shared_.app.stream_closed();
    shared_.release(head_.client);
  }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  void start() {
    asio::dispatch(stream_.get_executor(), [self = shared_from_this()] { self->read_header(); });
  }

 private:
  void read_header();
  void on_header(beast::error_code ec);
  void on_body(beast::error_code ec);
  /// The request could not be read: answered when that helps the client, else closed.
  void failed(beast::error_code ec);
  void answer();
  void send(Reply r);
  void on_written(beast::error_code ec, bool close);
  /// After an answer with Connection: close: no more sending, a little reading (so that the
  /// client's unread bytes do not reset the connection before it reads the answer), closed.
  void finish();
  void drain();
  void close();
  void stream_next();
  void watch_stream();

  beast::tcp_stream stream_;
  Shared& shared_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  RequestHead head_;
  std::string out_;
  asio::steady_timer timer_;
  std::array<char, 4096> scratch_{};
  std::size_t drained_ = 0;
  unsigned served_ = 0;
  bool keep_alive_ = false;
  bool answered_ = false;
  bool streaming_ = false;
  bool closed_ = false;
  std::uint64_t stream_version_ = 0;
  std::chrono::steady_clock::time_point stream_written_;
};

void Connection::read_header() {
  parser_.emplace();
  parser_->header_limit(static_cast<std::uint32_t>(shared_.limits.header_bytes));
  parser_->body_limit(kMaxBody);
  head_.method.clear();
  head_.target.clear();
  head_.fields.clear();
  keep_alive_ = false;
  stream_.expires_after(shared_.limits.request_deadline);
  http::async_read_header(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    self->on_header(ec);
  });
}

void Connection::on_header(beast::error_code ec) {
  if (ec) return failed(ec);
  const auto& m = parser_->get();
  head_.method = std::string(m.method_string());
  head_.target = std::string(m.target());
  for (const auto& f : m) {
    std::string name(f.name_string());
    for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    head_.fields.emplace_back(std::move(name), std::string(f.value()));
  }
  keep_alive_ = m.keep_alive();
  if (auto refusal = shared_.app.admit(head_)) {
    refusal->close = true;  // its body, if any, is never read
    return send(std::move(*refusal));
  }
  if (parser_->is_done()) return answer();
  // The rest of the body, within the same deadline as the header.
  http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code e, std::size_t) {
    self->on_body(e);
  });
}

void Connection::on_body(beast::error_code ec) {
  if (ec) return failed(ec);
  answer();
}

void Connection::failed(beast::error_code ec) {
  if (ec == http::error::end_of_stream || ec == asio::error::eof || ec == asio::error::connection_reset ||
      ec == http::error::partial_message || ec == asio::error::operation_aborted)
    return close();  // the client went away
  if (ec == beast::error::timeout) {
    // The stream closed the socket: a request that took too long is logged, an idle
    // connection kept alive is not.
    if (!head_.method.empty() || buffer_.size() > 0) shared_.app.log(head_, 408, {});
    return close();
  }
  keep_alive_ = false;
  if (ec == http::error::header_limit || ec == http::error::buffer_overflow)
    return send(App::error(431, fmt::format("the request line and header fields are longer than {} bytes in all",
                                            shared_.limits.header_bytes)));
  if (ec == http::error::body_limit)
    return send(App::error(413, fmt::format("the request body is larger than {} bytes", kMaxBody)));
  send(App::error(400, fmt::format("the request is not well-formed HTTP ({})", ec.message())));
}

void Connection::answer() {
  answered_ = false;
  const auto self = shared_from_this();
  timer_.expires_after(shared_.limits.answer_deadline);
  timer_.async_wait([self](beast::error_code ec) {
    if (ec || self->answered_ || self->closed_) return;
    self->answered_ = true;
    self->send(App::error(504, "the session did not answer in time"));
  });
  shared_.app.answer(head_, parser_->get().body(), [self](Reply r) {
    asio::post(self->stream_.get_executor(), [self, r = std::move(r)]() mutable {
      if (self->answered_ || self->closed_) return;
      self->answered_ = true;
      self->timer_.cancel();
      self->send(std::move(r));
    });
  });
}

void Connection::send(Reply r) {
  if (closed_) return;
  if (r.stream) {
    shared_.app.log(head_, r.status, {});
    streaming_ = true;
    out_ = serialize(r, true, false);
    watch_stream();
    return stream_next();
  }
  const bool close = r.close || !keep_alive_ || ++served_ >= shared_.limits.requests_per_connection;
  shared_.app.log(head_, r.status, parser_ && parser_->is_done() ? parser_->get().body() : std::string());
  out_ = serialize(r, close, head_.method == "HEAD");
  stream_.expires_after(shared_.limits.write_deadline);
  asio::async_write(stream_, asio::buffer(out_), [self = shared_from_this(), close](beast::error_code ec, std::size_t) {
    self->on_written(ec, close);
  });
}

void Connection::on_written(beast::error_code ec, bool close) {
  if (ec) return this->close();
  if (close) return finish();
  read_header();  // the next request: perhaps already in the buffer (pipelined)
}

void Connection::finish() {
  beast::error_code ec;
  stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  if (ec) return close();
  drained_ = 0;
  stream_.expires_after(shared_.limits.drain_deadline);
  drain();
}

void Connection::drain() {
  stream_.async_read_some(asio::buffer(scratch_), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
    self->drained_ += n;
    if (ec || self->drained_ >= self->shared_.limits.drain_bytes) return self->close();
    self->drain();
  });
}

void Connection::close() {
  if (closed_) return;
  closed_ = true;
  timer_.cancel();
  beast::error_code ec;
  stream_.socket().close(ec);
}

/// Reads (and drops) whatever the page sends on its event stream, to notice at once when
/// it goes away.
void Connection::watch_stream() {
  stream_.socket().async_read_some(asio::buffer(scratch_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) return self->close();
    self->watch_stream();
  });
}

/// One step of an event stream: the newest state when there is one, a comment when the
/// stream was quiet for stream_ping, else a look again after stream_poll.
void Connection::stream_next() {
  if (closed_) return;
  Engine& engine = shared_.app.engine();
  if (engine.streams_closed()) return close();
  const auto state = engine.current();
  const auto now = std::chrono::steady_clock::now();
  std::string message;
  if (stream_version_ == 0) message = "retry: 1000\n";
  if (state->version > stream_version_) {
    stream_version_ = state->version;
    message += "event: state\ndata: " + state->json + "\n\n";
  } else if (now - stream_written_ >= shared_.limits.stream_ping) {
    message += ": still here\n\n";
  }
  const auto self = shared_from_this();
  if (message.empty()) {
    timer_.expires_after(shared_.limits.stream_poll);
    timer_.async_wait([self](beast::error_code ec) {
      if (!ec) self->stream_next();
    });
    return;
  }
  out_ += chunk(message);
  stream_written_ = now;
  stream_.expires_after(shared_.limits.write_deadline);
  asio::async_write(stream_, asio::buffer(out_), [self](beast::error_code ec, std::size_t) {
    self->out_.clear();
    if (ec) return self->close();
    self->stream_next();
  });
}

}  // namespace

struct HttpServer::Impl {
  explicit Impl(App& app, Limits limits) : shared{app, limits, {}, 0, {}} {}
  void accept();
  void serve(tcp::socket socket);

  Shared shared;
  asio::io_context ioc;
  tcp::acceptor acceptor{ioc};
  asio::steady_timer retry{ioc};
  std::vector<std::thread> threads;
};

void HttpServer::Impl::accept() {
  acceptor.async_accept(asio::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
    if (!acceptor.is_open()) return;
    if (ec) {
      // Out of descriptors, perhaps: try again shortly rather than spin.
      retry.expires_after(std::chrono::milliseconds(50));
      retry.async_wait([this](beast::error_code e) {
        if (!e) accept();
      });
      return;
    }
    serve(std::move(socket));
    accept();
  });
}

void HttpServer::Impl::serve(tcp::socket socket) {
  beast::error_code ec;
  const auto peer = socket.remote_endpoint(ec);
  if (ec) return;
  std::string client = peer.address().is_v6() && peer.address().to_v6().is_v4_mapped()
                           ? asio::ip::make_address_v4(asio::ip::v4_mapped, peer.address().to_v6()).to_string()
                           : peer.address().to_string();
  socket.set_option(tcp::no_delay(true), ec);  // the headers and the body in one write, answered at once
  if (!shared.take(client)) {
    // Too many connections: a short answer without reading the request, then closed.
    RequestHead head;
    head.client = client;
    shared.app.log(head, 503, {});
    const std::string out = serialize(
        App::error(503, fmt::format("too many connections (at most {} in all, {} from one address): try again later",
                                    shared.limits.connections, shared.limits.connections_per_client)),
        true, false);
    socket.non_blocking(true, ec);
    socket.write_some(asio::buffer(out), ec);
    socket.shutdown(tcp::socket::shutdown_both, ec);
    socket.close(ec);
    return;
  }
  std::make_shared<Connection>(std::move(socket), shared, std::move(client))->start();
}

HttpServer::HttpServer(App& app, Limits limits) : impl_(std::make_unique<Impl>(app, limits)) {}

HttpServer::~HttpServer() {
  stop();
  beast::error_code ec;
  impl_->acceptor.close(ec);
}

Expected<unsigned> HttpServer::bind(const std::string& host, unsigned port) {
  std::string name = host;
  if (name.size() > 2 && name.front() == '[' && name.back() == ']') name = name.substr(1, name.size() - 2);
  if (name.empty()) name = "0.0.0.0";
  beast::error_code ec;
  tcp::resolver resolver(impl_->ioc);
  const auto results = resolver.resolve(name, std::to_string(port), tcp::resolver::passive | tcp::resolver::numeric_service, ec);
  if (ec) return Diagnostic{"serve", 0, 0, fmt::format("cannot resolve {}: {}", name, ec.message())};
  std::string why = "no address";
  for (const auto& entry : results) {
    auto& a = impl_->acceptor;
    beast::error_code e;
    a.open(entry.endpoint().protocol(), e);
    // SO_REUSEADDR only (a restart need not wait for old connections to time out), never
    // SO_REUSEPORT, with which a second server could bind the same port.
    if (!e) a.set_option(asio::socket_base::reuse_address(true), e);
    if (!e) a.bind(entry.endpoint(), e);
    if (!e) a.listen(asio::socket_base::max_listen_connections, e);
    if (!e) return static_cast<unsigned>(a.local_endpoint().port());
    why = e.message();
    beast::error_code ignored;
    a.close(ignored);
  }
  return Diagnostic{"serve", 0, 0, why};
}

void HttpServer::start(unsigned threads) {
  impl_->accept();
  for (unsigned i = 0; i < threads; ++i) impl_->threads.emplace_back([this] { impl_->ioc.run(); });
}

void HttpServer::stop() {
  impl_->ioc.stop();
  for (auto& t : impl_->threads) t.join();
  impl_->threads.clear();
}

}  // namespace heed::serve
