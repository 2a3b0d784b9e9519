#pragma once
// The UTF-8 byte-order mark (EF BB BF) that some editors put at the start of a file. Every
// place where input starts (the REPL's first line, heed translate, transcripts) drops it, as
// the TOML loader does, so that it never becomes part of the first word.
#include <string>
#include <string_view>

namespace heed {

inline constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

/// `text` without a leading byte-order mark.
constexpr std::string_view strip_bom(std::string_view text) {
  return text.starts_with(kUtf8Bom) ? text.substr(kUtf8Bom.size()) : text;
}

/// Removes a leading byte-order mark from `line` in place.
inline void strip_bom_in_place(std::string& line) {
  if (std::string_view(line).starts_with(kUtf8Bom)) line.erase(0, kUtf8Bom.size());
}

}  // namespace heed
