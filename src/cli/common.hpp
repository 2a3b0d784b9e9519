#pragma once
// Small pieces shared by the subcommands.
#include <nlohmann/json.hpp>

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
/// A sequence count as JSON: an integer when exact and within 64 bits, else a double.
nlohmann::json count_json(const SequenceCount& c);

}  // namespace heed::cli
