#include "common.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace heed::cli {

void add_assembly_option(CLI::App& app, std::string& spec) {
  spec = kDefaultAssembly;
  std::string names;
  for (const auto& n : builtin_assembly_names()) names += (names.empty() ? "" : ", ") + n;
  app.add_option("-a,--assembly", spec, fmt::format("A built-in assembly ({}) or a TOML file", names))
      ->capture_default_str();
}

std::optional<Assembly> load_or_report(const std::string& spec, Io& io) {
  auto a = load_assembly(spec);
  if (!a) {
    fmt::print(io.err, "heed: {}\n", format_as(a.error()));
    return std::nullopt;
  }
  return std::move(a).value();
}

nlohmann::json count_json(const SequenceCount& c) {
  if (c.fits_u64()) return static_cast<std::uint64_t>(c.value);
  return c.approx;
}

}  // namespace heed::cli
