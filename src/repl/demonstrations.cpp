#include "repl/demonstrations.hpp"

#include <fmt/format.h>

#include "ask.hpp"

namespace heed::repl {

namespace {

/// Calls `each(line_number, line)` for every line of `text`, without its '\r'.
template <class F>
void for_each_line(std::string_view text, F each) {
  int number = 0;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    each(++number, line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
}

/// The line without leading blanks, or empty for a blank or '#' line.
std::string_view sequence_of(std::string_view line) {
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos || line[first] == '#') return {};
  return line.substr(first);
}

}  // namespace

std::string demonstration_script(std::string_view text) {
  std::string script;
  for_each_line(text, [&](int, std::string_view line) {
    const std::string_view seq = sequence_of(line);
    script += seq.empty() ? std::string(line) : ":show " + std::string(seq);
    script += '\n';
  });
  return script + ":ask\n";
}

DemonstrationFile read_demonstration_file(const Assembly& a, std::string_view text, const std::string& source) {
  DemonstrationFile out;
  for_each_line(text, [&](int number, std::string_view line) {
    const std::string_view seq = sequence_of(line);
    if (seq.empty()) return;
    const Demonstration d = read_demonstration(a, seq);
    std::string what = d.error.empty() ? std::string() : "not a demonstration: " + d.error;
    if (what.empty()) {
      std::vector<std::size_t> at(a.size(), 0);
      for (std::size_t i = 0; i < d.sequence.size(); ++i) at[d.sequence[i]] = i;
      for (auto [b, af] : a.physical)
        if (what.empty() && at[b] > at[af])
          what = fmt::format("this demonstration is refused: it puts {} before {}, and the physics needs {} first",
                             a.parts[af].id, a.parts[b].id, a.parts[b].id);
    }
    if (what.empty()) out.sequences.push_back({number, d.sequence});
    else out.errors.push_back(Diagnostic{source, number, 1, std::move(what)});
  });
  return out;
}

}  // namespace heed::repl
