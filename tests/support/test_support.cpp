#include "support/test_support.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace heed::test {

std::string heed_binary() { return HEED_BINARY; }
std::string build_path(const std::string& relative) { return std::string(HEED_BUILD_DIR) + "/" + relative; }
std::string cmake_program() { return HEED_CMAKE; }
std::string cpack_program() { return HEED_CPACK; }

std::string source_path(const std::string& relative) { return std::string(HEED_SOURCE_DIR) + "/" + relative; }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expect_golden(const std::string& name, const std::string& actual) {
  const std::string path = source_path("tests/golden/" + name);
  const char* update = std::getenv("HEED_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << actual;
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing golden file " << path
                                             << " (run with HEED_UPDATE_GOLDEN=1 to create it)";
  EXPECT_EQ(read_file(path), actual) << "output differs from " << path
                                     << " (after review, HEED_UPDATE_GOLDEN=1 rewrites it)";
}

Assembly builtin(const std::string& name) {
  auto a = load_assembly(name);
  if (!a) {
    ADD_FAILURE() << format_as(a.error());
    return {};
  }
  return std::move(a).value();
}

std::vector<PartSet> crown(std::size_t half, std::size_t below) {
  std::vector<PartSet> pred(2 * half);
  for (std::size_t i = 0; i < half; ++i)
    for (std::size_t d = 0; d < below; ++d) pred[half + i].insert((i + d) % half);
  return pred;
}

std::vector<nlohmann::json> json_lines(const std::string& out) {
  std::vector<nlohmann::json> v;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) v.push_back(nlohmann::json::parse(line));
  return v;
}

namespace {
/// In a forked child: replaces it with `program` (a path, or a name looked up on PATH) and `args`.
[[noreturn]] void exec_program(std::string program, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(program.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execvp(program.c_str(), argv.data());
  _exit(127);
}
/// In a forked child: replaces it with the heed binary and `args`.
[[noreturn]] void exec_heed(const std::vector<std::string>& args) { exec_program(HEED_BINARY, args); }
}  // namespace

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "heed-test-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}
TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

namespace {
int decode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }
}  // namespace

int wait_child(pid_t pid, std::chrono::milliseconds timeout) {
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // A pidfd becomes readable when the child exits: poll() on it blocks with a real deadline.
  // (Through syscall(): glibc 2.36's <sys/pidfd.h> lacks extern "C".)
  const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      if (pidfd >= 0) close(pidfd);
      return decode(status);
    }
    if (done < 0 && errno != EINTR) {
      if (pidfd >= 0) close(pidfd);
      return -1;  // not our child (or already reaped)
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    if (pidfd >= 0) {
      pollfd p{pidfd, POLLIN, 0};
      poll(&p, 1, static_cast<int>(left.count()));  // wakes on exit, deadline or signal
    } else {
      std::this_thread::sleep_for(std::min(left, std::chrono::milliseconds(10)));  // no pidfd: a timed nap
    }
  }
  if (pidfd >= 0) close(pidfd);
  kill(pid, SIGKILL);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return -1;
}

TerminalScreen render_terminal(const std::string& bytes, std::size_t columns) {
  std::vector<std::vector<std::string>> cells(1);  // one string per cell: a UTF-8 character
  std::size_t row = 0, col = 0;
  bool wrap_pending = false;  // a character in the last column: the next one wraps
  auto line = [&]() -> std::vector<std::string>& {
    while (cells.size() <= row) cells.emplace_back();
    return cells[row];
  };
  auto put = [&](std::string ch) {
    if (wrap_pending) {
      ++row;
      col = 0;
      wrap_pending = false;
    }
    auto& l = line();
    if (l.size() <= col) l.resize(col + 1, " ");
    l[col] = std::move(ch);
    if (col + 1 >= columns) wrap_pending = true;
    else ++col;
  };
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c == '\r') {
      col = 0;
      wrap_pending = false;
    } else if (c == '\n') {
      ++row;
      wrap_pending = false;
      line();
    } else if (c == '\b') {
      if (col > 0) --col;
      wrap_pending = false;
    } else if (c == 0x1b && i + 1 < bytes.size()) {
      const char kind = bytes[++i];
      if (kind == '[') {  // CSI: parameters, then a final byte
        std::string params;
        while (i + 1 < bytes.size() && !(bytes[i + 1] >= 0x40 && bytes[i + 1] <= 0x7e)) params += bytes[++i];
        if (i + 1 >= bytes.size()) break;
        const char final = bytes[++i];
        if (!params.empty() && params[0] == '?') continue;  // modes (bracketed paste, cursor keys)
        const std::size_t n = params.empty() ? 1 : static_cast<std::size_t>(std::max(1, std::atoi(params.c_str())));
        const int p0 = params.empty() ? 0 : std::atoi(params.c_str());
        auto& l = line();
        wrap_pending = false;
        switch (final) {
          case 'K':  // erase in line
            if (p0 == 0 && l.size() > col) l.resize(col);
            else if (p0 == 1) for (std::size_t k = 0; k <= col && k < l.size(); ++k) l[k] = " ";
            else if (p0 == 2) l.clear();
            break;
          case 'J':  // erase below (0) or everything (2)
            if (p0 == 0) {
              if (l.size() > col) l.resize(col);
              cells.resize(row + 1);
            } else if (p0 == 2) {
              for (auto& x : cells) x.clear();
            }
            break;
          case 'C': col = std::min(columns - 1, col + n); break;
          case 'D': col = col >= n ? col - n : 0; break;
          case 'A': row = row >= n ? row - n : 0; break;
          case 'B': row += n; line(); break;
          case 'G': col = std::min(columns, n) - 1; break;
          case 'P':  // delete characters
            if (col < l.size()) l.erase(l.begin() + static_cast<std::ptrdiff_t>(col),
                                        l.begin() + static_cast<std::ptrdiff_t>(std::min(l.size(), col + n)));
            break;
          case '@':  // insert blanks
            if (col < l.size()) l.insert(l.begin() + static_cast<std::ptrdiff_t>(col), n, " ");
            break;
          default: break;  // colours and the rest do not move text
        }
      } else if (kind == ']') {  // OSC: up to BEL or ST
        while (i + 1 < bytes.size() && bytes[i + 1] != '\a' && !(bytes[i + 1] == 0x1b)) ++i;
        if (i + 1 < bytes.size() && bytes[i + 1] == '\a') ++i;
      }
      // other two-byte escapes (keypad modes) change nothing on the screen
    } else if (c >= 0x20 && c != 0x7f) {
      std::string ch(1, static_cast<char>(c));
      if (c >= 0xc0)
        while (i + 1 < bytes.size() && (static_cast<unsigned char>(bytes[i + 1]) & 0xc0) == 0x80) ch += bytes[++i];
      put(std::move(ch));
    }
  }
  TerminalScreen screen;
  for (const auto& l : cells) {
    std::string text;
    for (const auto& ch : l) text += ch;
    while (!text.empty() && text.back() == ' ') text.pop_back();
    screen.lines.push_back(std::move(text));
  }
  screen.row = row;
  screen.column = col;
  return screen;
}

PtyProcess::PtyProcess(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env) {
  winsize ws{};
  ws.ws_row = 40;
  ws.ws_col = 160;
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (auto& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  pid_ = forkpty(&fd_, nullptr, nullptr, &ws);
  if (pid_ == 0) {
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    execv(args[0], args.data());
    _exit(127);
  }
}

PtyProcess::~PtyProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  if (fd_ >= 0) close(fd_);
}

bool PtyProcess::type(const std::string& keys) {
  std::size_t done = 0;
  while (done < keys.size()) {
    const ssize_t n = write(fd_, keys.data() + done, keys.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool PtyProcess::read_some(std::chrono::steady_clock::time_point until) {
  if (eof_ || fd_ < 0) return false;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
  pollfd p{fd_, POLLIN, 0};
  const int r = poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, left.count())));
  if (r <= 0) return true;  // nothing yet (timeout or signal): the caller checks its deadline
  char buf[4096];
  const ssize_t n = read(fd_, buf, sizeof buf);
  if (n < 0 && errno == EINTR) return true;
  if (n <= 0) {  // a pty master reads EIO once every slave end is closed
    eof_ = true;
    return false;
  }
  screen_.append(buf, static_cast<std::size_t>(n));
  return true;
}

bool PtyProcess::wait_after(const std::string& needle, std::size_t from, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (screen_.find(needle, from) == std::string::npos && std::chrono::steady_clock::now() < deadline)
    if (!read_some(deadline)) break;
  const std::size_t at = screen_.find(needle, from);
  if (at == std::string::npos) return false;
  last_match_ = at + needle.size();
  return true;
}

int PtyProcess::wait_exit(std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Drain the terminal until end of file, so that a child blocked on a full terminal can
  // finish; then block in wait_child for whatever is left of the deadline.
  while (std::chrono::steady_clock::now() < deadline)
    if (!read_some(deadline)) break;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  const int status = wait_child(pid_, std::max(left, std::chrono::milliseconds(0)));
  pid_ = -1;
  return status;
}

RunResult run_program(const std::vector<std::string>& argv, const RunOptions& options) {
  TempDir dir;
  const std::string in_path = dir.file("stdin"), out_path = dir.file("stdout"), err_path = dir.file("stderr");
  std::ofstream(in_path, std::ios::binary) << options.input;
  RunResult r;
  if (argv.empty()) return r;
  const pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {
    int in = open(in_path.c_str(), O_RDONLY);
    int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (in < 0 || out < 0 || err < 0) _exit(127);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    if (!options.cwd.empty() && chdir(options.cwd.c_str()) != 0) _exit(127);
    for (const auto& [name, value] : options.env) setenv(name.c_str(), value.c_str(), 1);
    exec_program(argv.front(), {argv.begin() + 1, argv.end()});
  }
  r.status = wait_child(pid, std::chrono::seconds(options.timeout_s));
  if (r.status < 0) {
    ADD_FAILURE() << argv.front() << " did not finish within " << options.timeout_s << " s";
    r.status = 128 + SIGKILL;
  }
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  return r;
}

std::vector<std::string> heed_subcommands() {
  const RunResult help = run_heed({"--help"});
  EXPECT_EQ(help.status, 0) << help.err;
  std::vector<std::string> out;
  std::istringstream in(help.out);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Subcommands:") inside = true;
    else if (inside && line.starts_with("  ") && line.size() > 2 && line[2] != ' ')
      out.push_back(line.substr(2, line.find(' ', 2) - 2));
    else if (inside && !line.empty() && line.front() != ' ')
      break;
  }
  EXPECT_FALSE(out.empty()) << help.out;
  return out;
}

RunResult run_heed(const std::vector<std::string>& args, const std::string& input, int timeout_s) {
  std::vector<std::string> argv{HEED_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  RunOptions options;
  options.input = input;
  options.timeout_s = timeout_s;
  return run_program(argv, options);
}

}  // namespace heed::test

// ---- HeedProcess ----------------------------------------------------------------------
namespace heed::test {

HeedProcess::HeedProcess(const std::vector<std::string>& args) {
  dir_ = new TempDir();
  err_path_ = dir_->file("stderr");
  int to_child[2], from_child[2];
  if (pipe2(to_child, O_CLOEXEC) != 0) return;
  if (pipe2(from_child, O_CLOEXEC) != 0) {
    close(to_child[0]);
    close(to_child[1]);
    return;
  }
  std::signal(SIGPIPE, SIG_IGN);  // a killed child must not kill the test on write
  const pid_t pid = fork();
  if (pid < 0) return;
  if (pid == 0) {
    int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (err < 0) _exit(127);
    dup2(to_child[0], 0);
    dup2(from_child[1], 1);
    dup2(err, 2);
    close(to_child[1]);
    close(from_child[0]);
    exec_heed(args);
  }
  close(to_child[0]);
  close(from_child[1]);
  in_ = to_child[1];
  out_ = from_child[0];
  pid_ = pid;
}

HeedProcess::~HeedProcess() {
  if (pid_ > 0) kill_and_wait(SIGKILL);
  if (in_ >= 0) close(in_);
  if (out_ >= 0) close(out_);
  delete dir_;
}

bool HeedProcess::write_line(const std::string& line) {
  if (in_ < 0) return false;
  const std::string data = line + "\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = write(in_, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<std::string> HeedProcess::read_line(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return line;
    }
    if (out_ < 0) return std::nullopt;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd p{out_, POLLIN, 0};
    const int r = poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return std::nullopt;
    char chunk[4096];
    const ssize_t n = read(out_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

int HeedProcess::kill_and_wait(int sig) {
  if (pid_ <= 0) return -1;
  kill(pid_, sig);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return decode(status);
}

int HeedProcess::close_and_wait(int timeout_s) {
  if (in_ >= 0) close(in_);
  in_ = -1;
  if (pid_ <= 0) return -1;
  const int status = wait_child(pid_, std::chrono::seconds(timeout_s));
  pid_ = -1;
  return status < 0 ? 128 + SIGKILL : status;
}

std::string HeedProcess::err() const { return read_file(err_path_); }

}  // namespace heed::test
