#pragma once
// Text from outside (file names, titles) inside a generated gnuplot script.
#include <string>
#include <string_view>

namespace heed {

/// A gnuplot string literal that means exactly `text`: double-quoted, every byte other than
/// a letter, a digit, a space or one of `._-+/,:=()#%` written as an octal escape. So no quote
/// or newline can end the literal, and no backquote can run a command (gnuplot substitutes
/// `commands` inside double-quoted strings, before it reads the escapes). An octal digit
/// right after an escape is escaped too: gnuplot reads octal digits past the third.
inline std::string gnuplot_string(std::string_view text) {
  static constexpr std::string_view kPlain = "._-+/,:=()#% ";
  std::string out = "\"";
  bool escaped = false;  // the last byte written was an escape
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    const bool alnum = (u >= '0' && u <= '9') || (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z');
    const bool octal_digit = u >= '0' && u <= '7';
    if ((alnum || kPlain.find(c) != std::string_view::npos) && !(escaped && octal_digit)) {
      out += c;
      escaped = false;
    } else {
      escaped = true;
      out += '\\';
      out += static_cast<char>('0' + ((u >> 6) & 7));
      out += static_cast<char>('0' + ((u >> 3) & 7));
      out += static_cast<char>('0' + (u & 7));
    }
  }
  return out + "\"";
}

/// `text` for a gnuplot comment line: control characters (a newline would end the comment
/// and start a command) become '?'.
inline std::string gnuplot_comment(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

}  // namespace heed
