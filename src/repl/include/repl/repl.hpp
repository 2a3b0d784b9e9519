#pragma once
// The advice REPL: one input loop for a terminal (GNU readline), a pipe and a script.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "heed/defaults.hpp"

namespace heed::repl {

struct ReplOptions {
  std::string assembly = defaults::kAssembly;
  std::string method = defaults::kMethod;
  /// --physics: "known" (the learner is shaped by the assembly's physics, so its plan is one
  /// the cell can build) or "told" (the paper's setting: the worker must tell it too).
  std::string physics = defaults::kPhysics;
  std::uint64_t seed = defaults::kSeed;
  double pace = 0.0;             ///< episodes per second, 0 = full speed
  bool bail = false;             ///< stop at the first failed line
  bool json = false;             ///< one JSON object per input line
  std::size_t budget = defaults::kBudgetEpisodes;  ///< episodes after advice before the trainer gives up and idles
  std::string source = "<stdin>";  ///< name used in batch error messages
  std::string db;                ///< --db FILE: keep the session in this SQLite database ("" = none)
  bool assembly_given = false;   ///< -a was on the command line (else a stored session's assembly is used)
  bool method_given = false;     ///< -m was on the command line (else a stored session's method is used)
  bool physics_given = false;    ///< --physics was on the command line (else a stored session's is used)
  bool seed_given = false;       ///< -s was on the command line (a stored session keeps its own seed)
};

struct Streams {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
  int in_fd = 0;     ///< for isatty and the readline loop
  int out_fd = 1;
};

/// Runs the REPL. Interactive (readline, banner, prompt, history) when both in_fd and out_fd
/// are terminals; otherwise batch. Returns the exit status: 0 when every line succeeded, 1
/// when some line failed, 2 when the assembly or options are unusable.
int run_repl(const ReplOptions& options, Streams io);

}  // namespace heed::repl
