// heed serve under attack (issue 25; docs/web.md, "Limits"): the build's own `heed serve`
// on 127.0.0.1, and hostile clients on loopback only, each bounded in bytes and time. After
// each attack (and during the long ones) a well-behaved client must be answered within 1 s
// and the server's resident memory must stay under 100 MB; every refused request must be
// answered or closed within a deadline. ctest runs this suite as Serve.Hostile.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <thread>

#include "support/test_support.hpp"

extern char** environ;

namespace heed::test {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr auto kPolite = 1000ms;                 ///< a well-behaved client is answered within this
constexpr std::size_t kMaxRssKib = 100 * 1024;  ///< the server's resident memory stays under this
constexpr auto kRefusalDeadline = 30s;          ///< a refused or slow request is ended within this

/// The heed under attack: the build's own, or HEED_HOSTILE_BINARY (to replay the attacks
/// against another build, e.g. one from before the fixes).
std::string binary_under_attack() {
  const char* other = std::getenv("HEED_HOSTILE_BINARY");
  return other != nullptr && *other != '\0' ? std::string(other) : heed_binary();
}

/// One `heed serve --port 0` child; its output is read on a thread (the log lines).
class Served {
 public:
  explicit Served(std::vector<std::string> args, std::string path_prefix = {}) {
    int out[2];
    EXPECT_EQ(::pipe2(out, O_CLOEXEC), 0);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    args.insert(args.begin(), {binary_under_attack(), "serve", "--port", "0", "--seed", "3"});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
      std::string v = *e;
      if (!path_prefix.empty() && v.starts_with("PATH=")) v = "PATH=" + path_prefix + ":" + v.substr(5);
      env.push_back(v);
    }
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), envp.data()), 0);
    posix_spawn_file_actions_destroy(&fa);
    ::close(out[1]);
    reader_ = std::thread([this, fd = out[0]] { read_output(fd); });
    const std::string open = wait_line("^open http://");
    std::smatch m;
    static const std::regex url(R"(:(\d+)/(\?token=([0-9a-f]+))?)");
    if (std::regex_search(open, m, url)) port_ = static_cast<unsigned>(std::stoul(m[1]));
    if (m[3].matched) {
      const std::string bearer = wait_line("Authorization: Bearer");
      token_ = bearer.substr(bearer.rfind(' ') + 1);
    }
  }
  ~Served() {
    ::kill(pid_, SIGTERM);
    EXPECT_EQ(wait_child(pid_, kChildDeadline), 0) << "heed serve did not stop cleanly";
    reader_.join();
  }
  Served(const Served&) = delete;
  Served& operator=(const Served&) = delete;

  unsigned port() const { return port_; }
  const std::string& token() const { return token_; }
  std::string host() const { return "127.0.0.1:" + std::to_string(port_); }
  /// The first output line matching `pattern` (empty after the deadline or the end of output).
  std::string wait_line(const std::string& pattern, std::chrono::milliseconds deadline = kChildDeadline) {
    const std::regex rx(pattern);
    std::unique_lock lock(mutex_);
    std::size_t i = 0;
    const auto end = Clock::now() + deadline;
    for (;;) {
      for (; i < lines_.size(); ++i)
        if (std::regex_search(lines_[i], rx)) return lines_[i];
      if (done_ || cv_.wait_until(lock, end) == std::cv_status::timeout) {
        ADD_FAILURE() << "heed serve printed no line matching /" << pattern << "/";
        return {};
      }
    }
  }
  std::size_t rss_kib() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(in, line))
      if (line.starts_with("VmRSS:")) return std::stoul(line.substr(6));
    return 0;
  }

 private:
  void read_output(int fd) {
    std::string partial;
    char buf[4096];
    ssize_t n;
    while ((n = ::read(fd, buf, sizeof buf)) > 0) {
      partial.append(buf, static_cast<std::size_t>(n));
      std::lock_guard lock(mutex_);
      for (auto nl = partial.find('\n'); nl != std::string::npos; nl = partial.find('\n')) {
        lines_.push_back(partial.substr(0, nl));
        partial.erase(0, nl + 1);
      }
      cv_.notify_all();
    }
    ::close(fd);
    std::lock_guard lock(mutex_);
    done_ = true;
    cv_.notify_all();
  }

  pid_t pid_ = -1;
  unsigned port_ = 0;
  std::string token_;
  std::thread reader_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::string> lines_;
  bool done_ = false;
};

/// A TCP connection to the server from a loopback address of our choice (127.0.0.2 for the
/// attackers, so that the per-address cap on connections does not meet the polite client).
class Conn {
 public:
  Conn(unsigned port, const char* from = "127.0.0.1", int sndbuf = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (sndbuf > 0) ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    ::inet_pton(AF_INET, from, &a.sin_addr);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    ok_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    const int yes = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  }
  ~Conn() {
    if (fd_ >= 0) ::close(fd_);
  }
  Conn(const Conn&) = delete;
  Conn& operator=(const Conn&) = delete;
  bool ok() const { return ok_; }
  int fd() const { return fd_; }
  bool send(std::string_view data) {
    while (!data.empty()) {
      const ssize_t n = ::send(fd_, data.data(), data.size(), MSG_NOSIGNAL);
      if (n <= 0) return false;
      data.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
  }
  /// Reads until `enough(received)` or the peer closes or `deadline`; false on the deadline.
  bool read_until(const std::function<bool(const std::string&)>& enough, std::chrono::milliseconds deadline) {
    const auto end = Clock::now() + deadline;
    while (!enough(in_)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
      if (left <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char buf[16384];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) {
        closed_ = true;
        return true;
      }
      in_.append(buf, static_cast<std::size_t>(n));
    }
    return true;
  }
  /// One read of what has arrived, without waiting; false once the peer closed.
  bool read_some() {
    char buf[16384];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) in_.append(buf, static_cast<std::size_t>(n));
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) closed_ = true;
    return !closed_;
  }
  /// Waits until the server closes the connection (true) or `deadline` passes (false).
  bool wait_closed(std::chrono::milliseconds deadline) {
    return read_until([this](const std::string&) { return closed_; }, deadline) && closed_;
  }
  const std::string& received() const { return in_; }
  bool closed() const { return closed_; }

 private:
  int fd_ = -1;
  bool ok_ = false;
  bool closed_ = false;
  std::string in_;
};

/// The complete answers in `raw`: their status codes, in order.
std::vector<int> statuses(const std::string& raw) {
  std::vector<int> out;
  std::size_t pos = 0;
  while (pos < raw.size()) {
    const auto end = raw.find("\r\n\r\n", pos);
    if (end == std::string::npos || raw.compare(pos, 9, "HTTP/1.1 ") != 0) break;
    const std::string head = raw.substr(pos, end - pos);
    std::size_t length = 0;
    static const std::regex cl(R"(\r\nContent-Length: (\d+))", std::regex::icase);
    std::smatch m;
    if (std::regex_search(head, m, cl)) length = std::stoul(m[1]);
    if (end + 4 + length > raw.size()) break;
    out.push_back(std::stoi(raw.substr(pos + 9, 3)));
    pos = end + 4 + length;
  }
  return out;
}

std::string get_request(const Served& s, const std::string& path, const std::string& extra = {}) {
  std::string r = "GET " + path + " HTTP/1.1\r\nHost: " + s.host() + "\r\n" + extra;
  if (!s.token().empty()) r += "Authorization: Bearer " + s.token() + "\r\n";
  return r + "\r\n";
}

/// One request on a connection of its own; the status codes of the answers.
std::vector<int> round_trip(const Served& s, const std::string& request, std::size_t answers = 1,
                          std::chrono::milliseconds deadline = kChildDeadline) {
  Conn c(s.port());
  EXPECT_TRUE(c.ok() && c.send(request));
  c.read_until([&](const std::string& raw) { return statuses(raw).size() >= answers; }, deadline);
  return statuses(c.received());
}

/// The polite client: its state within 1 s, and the server's memory under 100 MB.
void expect_polite_answered(const Served& s, const std::string& when) {
  const auto start = Clock::now();
  const auto got = round_trip(s, get_request(s, "/api/state"), 1, 5 * kPolite);
  const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
  EXPECT_EQ(got, std::vector<int>{200}) << when;
  EXPECT_LT(took, kPolite) << "the polite client waited " << took.count() << " ms " << when;
  EXPECT_LT(s.rss_kib(), kMaxRssKib) << "resident memory " << when;
}

/// Sends `prefix` and then `filler` again and again (at most `cap` bytes), reading at the
/// same time, until the server answers and closes, or closes. The bytes sent by then.
std::size_t flood(Conn& c, const std::string& prefix, const std::string& filler, std::size_t cap) {
  ::fcntl(c.fd(), F_SETFL, O_NONBLOCK);
  std::string pending = prefix;
  std::size_t sent = 0;
  const auto end = Clock::now() + kRefusalDeadline;
  while (!c.closed() && Clock::now() < end) {
    pollfd p{c.fd(), static_cast<short>(POLLIN | (sent < cap ? POLLOUT : 0)), 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    if ((p.revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      c.read_some();
      continue;
    }
    if (pending.empty()) pending = filler;
    const ssize_t n = ::send(c.fd(), pending.data(), pending.size(), MSG_NOSIGNAL);
    if (n < 0 && errno != EAGAIN) break;  // the server closed: a reset, or a broken pipe
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      pending.erase(0, static_cast<std::size_t>(n));
    }
  }
  return sent;
}

// Item 1: 64 MiB of header lines are cut off at the header limit (431), not buffered.
TEST(Hostile, AHeaderFloodIsCutOffAtTheLimit) {
  Served s({"--host", "0.0.0.0"});
  Conn c(s.port(), "127.0.0.2", 64 * 1024);
  ASSERT_TRUE(c.ok());
  const std::string line = "X-Flood: " + std::string(100, 'a') + "\r\n";
  std::string filler;
  while (filler.size() < 64 * 1024) filler += line;
  const std::size_t cap = 64u << 20;
  const std::size_t sent = flood(c, "GET / HTTP/1.1\r\nHost: " + s.host() + "\r\n", filler, cap);
  EXPECT_LT(sent, cap) << "the server read the whole flood";
  EXPECT_TRUE(c.received().empty() || c.received().starts_with("HTTP/1.1 431")) << c.received().substr(0, 80);
  expect_polite_answered(s, "after a header flood");
}

// Item 1: a POST without a length and a large body is refused (401) and its body not read;
// PUT and PATCH without a length are answered at once, not left waiting for a body.
TEST(Hostile, ABodyAfterARefusalIsNotRead) {
  Served s({"--host", "0.0.0.0"});
  Conn c(s.port(), "127.0.0.2", 64 * 1024);
  ASSERT_TRUE(c.ok());
  const std::size_t cap = 64u << 20;
  const std::size_t sent = flood(c, "POST /api/line HTTP/1.1\r\nHost: " + s.host() + "\r\nContent-Type: application/json\r\n\r\n",
                                 std::string(64 * 1024, 'x'), cap);
  EXPECT_LT(sent, cap) << "the server read the whole body";
  EXPECT_TRUE(c.received().empty() || c.received().starts_with("HTTP/1.1 401")) << c.received().substr(0, 80);
  for (const char* method : {"PUT", "PATCH"}) {
    const std::string r = std::string(method) + " /api/line HTTP/1.1\r\nHost: " + s.host() + "\r\n\r\n";
    EXPECT_EQ(round_trip(s, r, 1, 5s), std::vector<int>{401}) << method;
  }
  expect_polite_answered(s, "after a body flood");
}

// Item 2: 40 connections (from another address) sending a header byte now and then, and
// one sending its body slowly, take no thread: the polite client is answered meanwhile;
// the server closes each at the request deadline (10 s), the ones beyond 32 at once.
TEST(Hostile, SlowClientsDoNotStarveOthers) {
  Served s({});
  std::vector<std::unique_ptr<Conn>> slow;
  const std::string request = get_request(s, "/api/state");
  for (int i = 0; i < 40; ++i) {
    slow.push_back(std::make_unique<Conn>(s.port(), "127.0.0.2"));
    ASSERT_TRUE(slow.back()->ok());
  }
  auto body = std::make_unique<Conn>(s.port(), "127.0.0.3");
  ASSERT_TRUE(body->send("POST /api/line HTTP/1.1\r\nHost: " + s.host() +
                         "\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{"));
  const auto start = Clock::now();
  std::size_t sent = 0;
  auto open = [&] {
    std::size_t n = 0;
    for (auto& c : slow) n += !c->closed();
    return n + !body->closed();
  };
  while (open() > 0 && Clock::now() - start < kRefusalDeadline) {
    for (auto& c : slow)
      if (!c->closed()) {
        c->send(request.substr(sent % request.size(), 1));
        c->read_some();
      }
    body->read_some();
    ++sent;
    expect_polite_answered(s, "while slow clients are connected");
    std::this_thread::sleep_for(500ms);  // the attackers' pace, not a wait for the server
  }
  EXPECT_EQ(open(), 0u) << "slow connections left open after " << kRefusalDeadline.count() << " s";
  std::size_t early = 0;
  for (auto& c : slow) early += c->received().find("503") != std::string::npos;
  EXPECT_EQ(early, 8u) << "connections beyond the 32 from one address are refused at once";
  expect_polite_answered(s, "after the slow clients");
}

// Item 6: 30 requests for the same new graph start one dot, which all of them share; the
// result is kept. (dot here is a stand-in that counts its runs and waits to be let go.)
TEST(Hostile, ConcurrentRendersOfOneGraphShareOneDot) {
  TempDir dir;
  const auto bin = std::filesystem::path(dir.path()) / "bin";
  std::filesystem::create_directory(bin);
  const std::string runs = (std::filesystem::path(dir.path()) / "runs").string();
  const std::string release = (std::filesystem::path(dir.path()) / "release").string();
  {
    std::ofstream dot(bin / "dot");
    dot << "#!/bin/sh\necho run >> '" << runs << "'\ncat > /dev/null\ni=0\n"
        << "while [ ! -e '" << release << "' ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done\n"
        << "echo '<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>'\n";
  }
  std::filesystem::permissions(bin / "dot", std::filesystem::perms::owner_all);
  Served s({}, bin.string());
  std::vector<std::unique_ptr<Conn>> clients;
  for (int i = 0; i < 30; ++i) {
    clients.push_back(std::make_unique<Conn>(s.port(), "127.0.0.2"));
    ASSERT_TRUE(clients.back()->send(get_request(s, "/api/graph.svg?physical=0")));
  }
  const auto first_run = [&] { return std::filesystem::exists(runs); };
  for (auto end = Clock::now() + kRefusalDeadline; !first_run() && Clock::now() < end;) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(first_run());
  expect_polite_answered(s, "while a graph is drawn");
  std::ofstream(release).put('x');
  for (auto& c : clients) {
    c->read_until([](const std::string& raw) { return !statuses(raw).empty(); }, kChildDeadline);
    EXPECT_EQ(statuses(c->received()), std::vector<int>{200}) << c->received().substr(0, 200);
  }
  EXPECT_EQ(round_trip(s, get_request(s, "/api/graph.svg?physical=0")), std::vector<int>{200});
  std::ifstream in(runs);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  EXPECT_EQ(n, 1u) << "dot runs for one graph";
}

// Item 7: header values are checked as they arrived (no percent-decoding, no NUL cutting
// them short), and a second Host is refused.
TEST(Hostile, HeaderValuesAreCheckedRaw) {
  Served s({});
  const std::string p = std::to_string(s.port());
  const auto ask = [&](const std::string& fields) {
    return round_trip(s, "GET /api/state HTTP/1.1\r\n" + fields + "\r\n", 1, 5s);
  };
  EXPECT_EQ(ask("Host: localhost%00.evil.example\r\n"), std::vector<int>{403});
  EXPECT_EQ(ask("Host: localhost%3A" + p + "\r\n"), std::vector<int>{403});
  EXPECT_EQ(ask("Host: 127.0.0.1:" + p + "\r\nHost: evil.example\r\n"), std::vector<int>{400});
  EXPECT_EQ(ask("Host: 127.0.0.1:" + p + "\r\nHost: 127.0.0.1:" + p + "\r\n"), std::vector<int>{400});
  EXPECT_EQ(ask("Host: 127.0.0.1:" + p + "\r\nOrigin: http://127.0.0.1:" + p + "%00.evil.example\r\n"), std::vector<int>{403});
  EXPECT_EQ(ask("Host: 127.0.0.1:" + p + "\r\nSec-Fetch-Site: same-origin%00\r\n"), std::vector<int>{403});
  EXPECT_EQ(ask("Host: 127.0.0.1:" + p + "\r\n"), std::vector<int>{200});
  expect_polite_answered(s, "after the header tricks");
}

// Item 9: three requests in one write get three answers, in order; three lines in one
// write are each applied and answered.
TEST(Hostile, PipelinedRequestsAreEachAnswered) {
  Served s({});
  EXPECT_EQ(round_trip(s, get_request(s, "/api/state") + get_request(s, "/app.css") + get_request(s, "/nothing"), 3), (std::vector<int>{200, 200, 404}));
  std::string lines;
  for (const char* text : {"Start with one yellow block", "End with a yellow block", ":advice"}) {
    const std::string body = std::string(R"({"line": ")") + text + "\"}";
    lines += "POST /api/line HTTP/1.1\r\nHost: " + s.host() + "\r\nContent-Type: application/json\r\nContent-Length: " +
             std::to_string(body.size()) + "\r\n\r\n" + body;
  }
  EXPECT_EQ(round_trip(s, lines, 3), (std::vector<int>{200, 200, 200}));
  s.wait_line(R"(POST /api/line 200 ":advice")");
  Conn c(s.port());
  ASSERT_TRUE(c.send(get_request(s, "/api/state")));
  c.read_until([](const std::string& raw) { return !statuses(raw).empty(); }, kChildDeadline);
  EXPECT_NE(c.received().find("End with a yellow block"), std::string::npos) << "the second line was applied";
  expect_polite_answered(s, "after pipelined requests");
}

// Item 12: 2,000 ranges in one request get one whole answer, not 2,000 parts.
TEST(Hostile, ManyRangesGetOneAnswer) {
  Served s({});
  Conn plain(s.port());
  ASSERT_TRUE(plain.send(get_request(s, "/")));
  plain.read_until([](const std::string& raw) { return !statuses(raw).empty(); }, kChildDeadline);
  std::string ranges = "Range: bytes=0-";
  for (int i = 1; i < 2000; ++i) ranges += ",0-";  // each the whole page: 2,000 copies in 6 KB
  Conn c(s.port());
  ASSERT_TRUE(c.send(get_request(s, "/", ranges + "\r\n")));
  c.read_until([](const std::string& raw) { return !statuses(raw).empty(); }, kChildDeadline);
  const auto got = statuses(c.received());
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got[0], 200);
  EXPECT_LE(c.received().size(), plain.received().size() + 100) << "the answer grew with the ranges";
  expect_polite_answered(s, "after a range request");
}

// Methods the page does not serve: 405 with Allow, never 400.
TEST(Hostile, OtherMethodsGet405WithAllow) {
  Served s({});
  for (const std::string method : {"TRACE", "PROPFIND", "DELETE", "OPTIONS", "BREW"}) {
    Conn c(s.port());
    ASSERT_TRUE(c.send(method + " /api/state HTTP/1.1\r\nHost: " + s.host() + "\r\n\r\n"));
    c.read_until([](const std::string& raw) { return !statuses(raw).empty(); }, 5s);
    EXPECT_EQ(statuses(c.received()), std::vector<int>{405}) << method;
    EXPECT_NE(c.received().find("\r\nAllow: GET, HEAD\r\n"), std::string::npos) << method;
  }
  Conn c(s.port());
  ASSERT_TRUE(c.send("CONNECT evil.example:443 HTTP/1.1\r\nHost: " + s.host() + "\r\n\r\n"));
  c.read_until([](const std::string& raw) { return !statuses(raw).empty(); }, 5s);
  EXPECT_EQ(statuses(c.received()), std::vector<int>{405});
  EXPECT_NE(c.received().find("\r\nAllow: "), std::string::npos);
  EXPECT_EQ(round_trip(s, "GET /api/line HTTP/1.1\r\nHost: " + s.host() + "\r\n\r\n"), std::vector<int>{405});
}

// Item 8: the log shows C1 and bidirectional controls escaped, in paths and sentences, also
// for refused requests.
TEST(Hostile, TheLogEscapesControlCharacters) {
  Served s({});
  EXPECT_EQ(round_trip(s, get_request(s, "/x\xc2\x9b" "31m\xe2\x80\xae" "gpj.exe")), std::vector<int>{404});
  const std::string body = "{\"line\": \"Start with \xc2\x85 one \xe2\x80\xa8 yellow block \\u202e\\u009b\"}";
  EXPECT_EQ(round_trip(s, "POST /api/line HTTP/1.1\r\nHost: " + s.host() +
                            "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
                            "\r\n\r\n" + body),
            std::vector<int>{200});
  const std::string path = s.wait_line(R"(GET /x.*gpj\.exe 404)");
  EXPECT_NE(path.find(R"(/x\x9b31m\u{202e}gpj.exe)"), std::string::npos) << path;
  const std::string line = s.wait_line(R"(POST /api/line 200 ")");
  EXPECT_NE(line.find(R"("Start with \x85 one \u{2028} yellow block \u{202e}\x9b")"), std::string::npos) << line;
  for (const std::string& l : {path, line})
    for (const char* raw : {"\xc2\x9b", "\xc2\x85", "\xe2\x80\xa8", "\xe2\x80\xae"}) EXPECT_EQ(l.find(raw), std::string::npos) << l;
}

}  // namespace
}  // namespace heed::test
