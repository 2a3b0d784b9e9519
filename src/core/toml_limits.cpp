#include "heed/toml_limits.hpp"

#include <fmt/format.h>

namespace heed {
namespace {

struct Position {
  int line = 1;
  int column = 1;
};

/// One pass over the text. Outside strings and comments it counts the dots of every chain
/// `token (. token)*` (a token is a bare word or a quoted string; spaces and line breaks may
/// stand around the dots), which over-counts nothing a key can be, and the open brackets and
/// braces. It validates nothing else: on a broken text it may resynchronise differently from
/// toml++ (a one-line string ends at the line break), never by skipping a key toml++ reads.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::optional<Diagnostic> run(const std::string& source) {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      switch (c) {
        case ' ': case '\t': case '\r': case '\n': advance(); break;
        case '#': skip_comment(); break;
        case '"': case '\'': {
          const Position at = here();
          skip_string();
          token(at);
          break;
        }
        case '.':
          if (last_ == Last::None) start_ = here();
          ++dots_;
          last_ = Last::Dot;
          if (dots_ + 1 > kMaxTomlKeyComponents)
            return Diagnostic{source, start_.line, start_.column,
                              fmt::format("a dotted key of more than {} components (an assembly file needs at most 2, "
                                          "as in costs.durations): heed does not read it",
                                          kMaxTomlKeyComponents)};
          advance();
          break;
        case '[': case '{':
          if (++depth_ > kMaxTomlNesting)
            return Diagnostic{source, line_, column_,
                              fmt::format("arrays and inline tables nested more than {} deep (an assembly file needs at "
                                          "most 2, as in physical.precedence): heed does not read them",
                                          kMaxTomlNesting)};
          last_ = Last::None;
          advance();
          break;
        case ']': case '}':
          if (depth_ > 0) --depth_;
          last_ = Last::None;
          advance();
          break;
        case '=': case ',':
          last_ = Last::None;
          advance();
          break;
        default: {
          const Position at = here();
          while (i_ < text_.size() && !ends_bare(text_[i_])) advance();
          token(at);
        }
      }
    }
    return std::nullopt;
  }

 private:
  enum class Last { None, Token, Dot };

  static bool ends_bare(char c) {
    switch (c) {
      case ' ': case '\t': case '\r': case '\n': case '#': case '"': case '\'': case '.':
      case '[': case ']': case '{': case '}': case '=': case ',':
        return true;
      default:
        return false;
    }
  }

  Position here() const { return {line_, column_}; }

  /// One byte on; columns count characters, so UTF-8 continuation bytes take none.
  void advance() {
    const auto c = static_cast<unsigned char>(text_[i_++]);
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column_;
    }
  }

  bool at(std::size_t k, char c) const { return k < text_.size() && text_[k] == c; }

  /// A token starts a new chain unless it follows a dot.
  void token(Position start) {
    if (last_ != Last::Dot) {
      start_ = start;
      dots_ = 0;
    }
    last_ = Last::Token;
  }

  void skip_comment() {
    while (i_ < text_.size() && text_[i_] != '\n') advance();
  }

  /// A basic ("...") or literal ('...') string, one-line or multi-line (three quotes). A
  /// multi-line one ends after the first run of three or more of its quotes (TOML allows five:
  /// one or two quotes of content before the closing three); a one-line one ends at its quote
  /// or before a line break (an error toml++ reports). Backslash escapes only in basic ones.
  void skip_string() {
    const char q = text_[i_];
    const bool basic = q == '"';
    if (at(i_ + 1, q) && at(i_ + 2, q)) {
      for (int k = 0; k < 3; ++k) advance();
      while (i_ < text_.size()) {
        if (basic && text_[i_] == '\\') {
          advance();
          if (i_ < text_.size()) advance();
        } else if (text_[i_] == q) {
          std::size_t run = 0;
          while (at(i_, q)) {
            advance();
            ++run;
          }
          if (run >= 3) return;
        } else {
          advance();
        }
      }
      return;
    }
    advance();
    while (i_ < text_.size() && text_[i_] != '\n') {
      if (basic && text_[i_] == '\\') {
        advance();
        if (i_ < text_.size() && text_[i_] != '\n') advance();
      } else if (text_[i_] == q) {
        advance();
        return;
      } else {
        advance();
      }
    }
  }

  std::string_view text_;
  std::size_t i_ = 0;
  int line_ = 1;
  int column_ = 1;
  std::size_t depth_ = 0;
  std::size_t dots_ = 0;
  Position start_;
  Last last_ = Last::None;
};

}  // namespace

std::optional<Diagnostic> check_toml_limits(std::string_view text, const std::string& source) {
  return Scanner(text).run(source);
}

}  // namespace heed
