#pragma once
// Small pieces shared by the subcommands.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <concepts>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>

#include "cli/cli.hpp"
#include "heed/assembly.hpp"
#include "heed/counting.hpp"
#include "heed/defaults.hpp"

namespace heed::cli {

/// An option value refused by a range check, printed as it is after "heed: " (exit 2):
/// "--runs must be between 1 and 100000, not 0".
class OptionError : public CLI::ParseError {
 public:
  explicit OptionError(std::string message)
      : CLI::ParseError("OptionError", std::move(message), CLI::ExitCodes::ValidationError) {}
};

namespace detail {
/// "between 1 and 100000": the range as --help and the errors state it.
std::string range_words(double lo, double hi);
std::string range_words(std::uint64_t lo, std::uint64_t hi);
/// The refusal of `text` as a whole number in [lo, hi] for option `name`; empty when fine.
/// A sign is refused outright: "-1" never wraps around to 18446744073709551615.
std::string check_whole(const std::string& name, const std::string& text, std::uint64_t lo, std::uint64_t hi);
/// The same for a real number (finite, in [lo, hi]).
std::string check_real(const std::string& name, const std::string& text, double lo, double hi);
}  // namespace detail

/// Adds a numeric option whose value must lie in [lo, hi]. --help states the range in words,
/// and a value outside it, negative, or not a number is refused before anything runs:
/// "--runs must be between 1 and 100000, not 0".
template <class T>
  requires std::unsigned_integral<T> || std::floating_point<T>
CLI::Option* add_number(CLI::App& app, const std::string& names, T& value, const std::string& help, T lo, T hi) {
  using Bound = std::conditional_t<std::floating_point<T>, double, std::uint64_t>;
  CLI::Option* opt =
      app.add_option(names, value, fmt::format("{} ({})", help, detail::range_words(Bound{lo}, Bound{hi})));
  const std::string name = opt->get_name();
  opt->check(CLI::Validator(
      [name, lo, hi](std::string& text) {
        std::string refusal;
        if constexpr (std::floating_point<T>)
          refusal = detail::check_real(name, text, lo, hi);
        else
          refusal = detail::check_whole(name, text, lo, hi);
        if (!refusal.empty()) throw OptionError(refusal);
        return std::string();
      },
      "", ""));
  return opt;
}

/// Adds the common `--assembly NAME|FILE` option.
void add_assembly_option(CLI::App& app, std::string& spec);
/// Adds `--physics known|told` (docs/learning.md, "Physics known or told").
void add_physics_option(CLI::App& app, std::string& physics);
/// Adds `--pace N`: 0, or within [defaults::kMinPace, defaults::kMaxPace], as --help says.
void add_pace_option(CLI::App& app, double& pace);
/// Loads the assembly, or prints the diagnostic to io.err and returns nullopt.
std::optional<Assembly> load_or_report(const std::string& spec, Io& io);
/// Is `program` an executable on PATH?
bool find_in_path(const std::string& program);
/// Can `path`, the value of `option`, be written (checked before any work starts)? Says
/// why not on io.err ("heed: --plot /nonexistent/f.svg: the directory /nonexistent does not
/// exist") and returns false; the caller exits 2. "-" (standard output) always can.
bool output_possible(const std::string& option, const std::string& path, Io& io);
/// Writes a whole file; on failure says so on io.err and returns false.
bool write_text_file(const std::string& path, const std::string& text, Io& io);
/// Quotes for /bin/sh.
std::string shell_quote(const std::string& s);
/// A progress bar on io.err when it is a terminal (empty function otherwise): (done, total).
std::function<void(std::size_t, std::size_t)> progress_bar(Io& io, const char* unit);
/// Checks a --plot file name (.svg or .png) and that gnuplot is there; message on io.err.
bool plot_possible(const std::string& output, Io& io);
/// Writes `script` next to `output` (as OUTPUT.gp, kept for editing) and runs gnuplot on it.
bool run_gnuplot(const std::string& script, const std::string& output, Io& io);

}  // namespace heed::cli
