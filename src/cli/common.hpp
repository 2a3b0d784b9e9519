#pragma once
// Small pieces shared by the subcommands.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>

#include "cli.hpp"
#include "heed/assembly.hpp"
#include "heed/counting.hpp"

namespace heed::cli {

inline constexpr const char* kDefaultAssembly = "cranfield";

/// Adds the common `--assembly NAME|FILE` option.
void add_assembly_option(CLI::App& app, std::string& spec);
/// Loads the assembly, or prints the diagnostic to io.err and returns nullopt.
std::optional<Assembly> load_or_report(const std::string& spec, Io& io);
/// Is `program` an executable on PATH?
bool find_in_path(const std::string& program);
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
