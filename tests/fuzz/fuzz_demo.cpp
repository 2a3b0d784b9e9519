// Any bytes as a demonstration file (heed demo FILE): read on Cranfield, each line a sequence
// of every part once that meets the physics or a diagnostic with its line and what; never a
// crash.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "repl/demonstrations.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const heed::Assembly cranfield = *heed::load_assembly("cranfield");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  const auto file = heed::repl::read_demonstration_file(cranfield, text, "fuzz.txt");
  for (const auto& e : file.errors)
    if (e.message.empty() || e.line < 1 || e.line > lines || e.column != 1 || e.source != "fuzz.txt") std::abort();
  for (const auto& d : file.sequences) {
    if (d.line < 1 || d.line > lines || d.sequence.size() != cranfield.size()) std::abort();
    heed::PartSet seen;
    for (heed::PartIndex p : d.sequence) seen.insert(p);
    if (seen != cranfield.all()) std::abort();
  }
  if (heed::repl::demonstration_script(text).empty()) std::abort();
  return 0;
}
