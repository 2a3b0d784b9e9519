#pragma once
// Helpers shared by every test: the source tree, golden files, and running the binary.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "heed/assembly.hpp"

namespace heed::test {

/// Absolute path of a file in the source tree, e.g. source_path("assemblies/cranfield.toml").
std::string source_path(const std::string& relative);
std::string read_file(const std::string& path);

/// Compares `actual` with tests/golden/NAME. With HEED_UPDATE_GOLDEN=1 in the environment
/// the golden file is (re)written instead, so that a reviewed change updates it in one step.
void expect_golden(const std::string& name, const std::string& actual);

/// A built-in assembly, loaded or failing the test.
Assembly builtin(const std::string& name);

struct RunResult {
  int status = -1;  ///< exit status, or 128+signal
  std::string out;
  std::string err;
};
/// Runs the heed binary with `args`, feeding `input` on standard input (not a terminal).
/// `timeout_s` kills it (status 128+9) so that a hang fails the test instead of the suite.
RunResult run_heed(const std::vector<std::string>& args, const std::string& input = "", int timeout_s = 120);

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
