#pragma once
// A demonstration file (`heed demo FILE`, issue 23): sequences logged by a cell, one a line
// (part ids, or the words of ":show" and "watch:"), blank lines and '#' comments skipped.
// The reader `heed demo` uses, public so that the fuzz target (tests/fuzz/fuzz_demo.cpp) and
// the tests call it without a session.
#include <string>
#include <string_view>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/diagnostic.hpp"

namespace heed::repl {

/// The REPL script of a demonstration file: ":show LINE" for each line with a sequence, blank
/// and '#' lines as they are (so that an error's line number is the file's), then ":ask".
std::string demonstration_script(std::string_view text);

struct DemonstrationLine {
  int line = 0;  ///< 1-based, in the file
  std::vector<PartIndex> sequence;
};

struct DemonstrationFile {
  std::vector<DemonstrationLine> sequences;
  /// One per line that is not a demonstration: source, line, column 1 and what ("'bolt'
  /// names no part of cranfield ...", "it puts plate2 before plate1, and the physics needs
  /// plate1 first").
  std::vector<Diagnostic> errors;
};

/// Every line read as `heed demo` reads it: a sequence of every part once that meets the
/// physics, or a diagnostic. Any bytes are read; nothing throws.
DemonstrationFile read_demonstration_file(const Assembly& assembly, std::string_view text, const std::string& source);

}  // namespace heed::repl
