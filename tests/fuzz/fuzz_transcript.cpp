// Any bytes as a user-study transcript: parsed and translated on Cranfield, or a Diagnostic
// with a line and column; never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "repl/replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const heed::Assembly cranfield = *heed::load_assembly("cranfield");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto lines = heed::repl::parse_transcript(text, "fuzz.txt");
  if (!lines) {
    if (lines.error().message.empty()) std::abort();
    return 0;
  }
  if (lines->size() > 16) lines->resize(16);
  auto prepared = heed::repl::prepare_replay(cranfield, std::move(lines).value(), "fuzz.txt");
  if (!prepared && prepared.error().line <= 0) std::abort();  // a failing sentence says where
  return 0;
}
