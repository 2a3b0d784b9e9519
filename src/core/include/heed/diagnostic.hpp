#pragma once
// Errors that a user sees: where (source, line, column) and what.
#include <fmt/format.h>

#include <optional>
#include <string>
#include <utility>
#include <variant>

// {fmt} 9 compiles its formatting engine, detail::vformat_to<char> (with the integer and
// floating-point writers it calls: about 70 KB of object code, 3 CPU seconds at -O3), into
// every unit that calls fmt::print on a stream or fmt::format_to, although libfmt exports
// it (later versions declare it extern themselves). Declared so here, every unit (all
// include this header) calls the library's copy (docs/design.md, "Where the time goes").
// g++ only: clang mangles the signature (a std::conditional on a ::value) otherwise than the
// g++ that built Debian's libfmt, and would not find the library's copy at the link.
#if FMT_VERSION >= 90000 && FMT_VERSION < 100000 && !defined(FMT_HEADER_ONLY) && !defined(__clang__)
namespace fmt {
inline namespace v9 {
namespace detail {
extern template void vformat_to<char>(buffer<char>&, basic_string_view<char>,
                                      basic_format_args<FMT_BUFFER_CONTEXT(type_identity_t<char>)>, locale_ref);
}  // namespace detail
}  // namespace v9
}  // namespace fmt
#endif

namespace heed {

struct Diagnostic {
  std::string source;  ///< file name, "<stdin>", or empty
  int line = 0;        ///< 1-based, 0 when unknown
  int column = 0;      ///< 1-based, 0 when unknown
  std::string message;
};

/// "source:line:column: message", leaving out what is unknown.
std::string format_as(const Diagnostic& d);

/// A value or the Diagnostic that explains why there is none.
template <class T>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Expected(Diagnostic error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool has_value() const { return v_.index() == 0; }
  explicit operator bool() const { return has_value(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Diagnostic& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Diagnostic> v_;
};

}  // namespace heed
