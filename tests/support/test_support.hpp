#pragma once
// Helpers shared by every test: the source tree, golden files, and running the binary.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

/// Compares `actual` with tests/golden/NAME. With HEED_UPDATE_GOLDEN=1 in the environment
/// the golden file is (re)written instead, so that a reviewed change updates it in one step.
void expect_golden(const std::string& name, const std::string& actual);

/// A built-in assembly, loaded or failing the test.
Assembly builtin(const std::string& name);

/// One JSON object per non-empty line of `out` (the REPL's and translate's --json output).
std::vector<nlohmann::json> json_lines(const std::string& out);

struct RunResult {
  int status = -1;  ///< exit status, or 128+signal
  std::string out;
  std::string err;
};
/// Runs the heed binary with `args`, feeding `input` on standard input (not a terminal).
/// `timeout_s` kills it (status 128+9) so that a hang fails the test instead of the suite.
RunResult run_heed(const std::vector<std::string>& args, const std::string& input = "", int timeout_s = 120);

/// The heed binary as a running child with its standard input and output on pipes that the
/// test keeps open: write a line, read the answer line, kill it at any moment (issue 6's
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
