#pragma once
// ASCII case folding, for names, ids, options and header fields (never for sentences, whose
// words the grammar's lexicon reads).
#include <cctype>
#include <string>
#include <string_view>

namespace heed {

/// `s` with A-Z as a-z; other bytes (UTF-8 included) unchanged.
inline std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace heed
