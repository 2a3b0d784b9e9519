#pragma once
// Errors that a user sees: where (source, line, column) and what.
#include <fmt/format.h>

#include <optional>
#include <string>
#include <utility>
#include <variant>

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
