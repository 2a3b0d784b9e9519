#pragma once
// Helpers shared by every test: the source tree, golden files, and running the binary.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "heed/assembly.hpp"

namespace heed::test {

class TempDir;

/// Absolute path of a file in the source tree, e.g. source_path("assemblies/cranfield.toml").
std::string source_path(const std::string& relative);
std::string read_file(const std::string& path);
/// Absolute path of the heed binary under test.
std::string heed_binary();
/// Absolute path of a file in the build tree, e.g. build_path("CPackConfig.cmake").
std::string build_path(const std::string& relative);
/// The cmake and cpack that configured the build tree (its install and package rules).
std::string cmake_program();
std::string cpack_program();

/// Compares `actual` with tests/golden/NAME. With HEED_UPDATE_GOLDEN=1 in the environment
/// the golden file is (re)written instead, so that a reviewed change updates it in one step.
void expect_golden(const std::string& name, const std::string& actual);

/// A built-in assembly, loaded or failing the test.
Assembly builtin(const std::string& name);

/// A crown of 2 x `half` parts: upper part i (half + i) comes after the `below` lower parts
/// i, i+1, ... (in a ring). Connected, with no part before or after all others.
std::vector<PartSet> crown(std::size_t half, std::size_t below);

/// One JSON object per non-empty line of `out` (the REPL's and translate's --json output).
std::vector<nlohmann::json> json_lines(const std::string& out);

struct RunResult {
  int status = -1;  ///< exit status, or 128+signal
  std::string out;
  std::string err;
};
struct RunOptions {
  std::string input;  ///< fed on standard input (not a terminal)
  std::string cwd;    ///< the working directory; empty: the test's own
  std::vector<std::pair<std::string, std::string>> env;  ///< added to the environment
  int timeout_s = 120;  ///< then it is killed (status 128+9) and the test fails
};
/// Runs `argv` (argv[0] a path, or a program looked up on PATH) as run_heed does.
RunResult run_program(const std::vector<std::string>& argv, const RunOptions& options = {});
/// Runs the heed binary with `args`, feeding `input` on standard input (not a terminal).
/// `timeout_s` kills it (status 128+9) so that a hang fails the test instead of the suite.
RunResult run_heed(const std::vector<std::string>& args, const std::string& input = "", int timeout_s = 120);

/// The subcommands `heed --help` lists, in its order ("info", "generate", ...).
std::vector<std::string> heed_subcommands();

/// Waits for the child `pid` to exit, blocking (no busy loop) until it does or `timeout`
/// passes; then SIGKILLs and reaps it. Returns its status as in RunResult, or -1 when the
/// deadline passed (the child is reaped either way).
int wait_child(pid_t pid, std::chrono::milliseconds timeout);

/// How long a test waits for a child process or its output before calling it hung: long,
/// because under sanitizers on a loaded machine a child can be many times slower, and a
/// deadline that passes is a failure, never a retry.
inline constexpr std::chrono::seconds kChildDeadline{60};
/// The same deadline in milliseconds, for the line readers that take an int.
inline constexpr int kChildDeadlineMs = static_cast<int>(std::chrono::milliseconds(kChildDeadline).count());

/// A program on a pseudo-terminal (forkpty): type keys, read the screen, wait for its exit.
class PtyProcess {
 public:
  /// Runs `argv` (argv[0] is the path) with `env` added to the environment.
  PtyProcess(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env);
  ~PtyProcess();
  PtyProcess(const PtyProcess&) = delete;
  PtyProcess& operator=(const PtyProcess&) = delete;
  bool running() const { return pid_ > 0; }
  /// Writes all of `keys` to the terminal; false on error.
  bool type(const std::string& keys);
  /// Reads until `needle` appears after position `from` of everything read so far, or the
  /// terminal closes, or `timeout`. On success, remembers where the match ended.
  bool wait_after(const std::string& needle, std::size_t from, std::chrono::milliseconds timeout = kChildDeadline);
  bool wait_for(const std::string& needle, std::chrono::milliseconds timeout = kChildDeadline) {
    return wait_after(needle, 0, timeout);
  }
  /// Where the last successful wait's match ended.
  std::size_t last_match() const { return last_match_; }
  /// Reads the terminal until the child closes it (end of file), then waits for the child to
  /// exit; both within one deadline. Returns the status as in RunResult, or -1 when the
  /// deadline passed (the child is then killed).
  int wait_exit(std::chrono::milliseconds timeout = kChildDeadline);
  const std::string& screen() const { return screen_; }

 private:
  /// Reads what is there within `until`; false at end of file (or error), true otherwise.
  bool read_some(std::chrono::steady_clock::time_point until);
  int fd_ = -1;
  pid_t pid_ = -1;
  bool eof_ = false;
  std::string screen_;
  std::size_t last_match_ = 0;
};

/// What a terminal shows after `bytes` (a program's output on a pseudo-terminal): a small
/// emulator for what readline and heed write (printable text and UTF-8, CR, LF, BS, autowrap
/// at `columns`, and the CSI sequences for erasing and moving the cursor; other escapes are
/// ignored), so that a test can check the screen a person sees, not the bytes that drew it.
struct TerminalScreen {
  std::vector<std::string> lines;  ///< without trailing blanks
  std::size_t row = 0, column = 0;  ///< the cursor
  /// The line the cursor is on.
  const std::string& cursor_line() const { return lines[row]; }
};
TerminalScreen render_terminal(const std::string& bytes, std::size_t columns = 160);

/// The heed binary as a running child with its standard input and output on pipes that the
/// test keeps open: write a line, read the answer line, kill it at any moment (the
/// durability tests). Standard error goes to a file. The destructor kills what still runs.
class HeedProcess {
 public:
  explicit HeedProcess(const std::vector<std::string>& args);
  ~HeedProcess();
  HeedProcess(const HeedProcess&) = delete;
  HeedProcess& operator=(const HeedProcess&) = delete;
  bool running() const { return pid_ > 0; }
  /// Writes `line` and a newline; false when the pipe is broken.
  bool write_line(const std::string& line);
  /// The next line of standard output (without the newline), or nullopt at end of file or
  /// after `timeout_ms`.
  std::optional<std::string> read_line(int timeout_ms);
  /// Sends `sig` and reaps the child; returns its status as in RunResult.
  int kill_and_wait(int sig);
  /// Closes standard input and waits (up to timeout_s, then SIGKILL); returns the status.
  int close_and_wait(int timeout_s);
  std::string err() const;

 private:
  int pid_ = -1;
  int in_ = -1, out_ = -1;
  std::string buffer_;
  std::string err_path_;
  TempDir* dir_ = nullptr;
};

/// A fresh temporary directory for one test, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace heed::test
