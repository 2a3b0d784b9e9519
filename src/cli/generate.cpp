// heed generate: a random assembly file for scaling tests.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "common.hpp"
#include "heed/generate.hpp"

namespace heed::cli {

namespace {

struct GenerateCliOptions {
  GenerateOptions gen;
  std::string output;
  bool force = false;
};

int run_generate(const GenerateCliOptions& o, Io& io) {
  const bool to_file = !o.output.empty() && o.output != "-";
  std::error_code ec;
  if (to_file && !o.force && std::filesystem::exists(o.output, ec)) {
    fmt::print(io.err, "heed generate: {}: already exists (use --force to overwrite)\n", o.output);
    return 2;
  }
  if (to_file && !output_possible("--output", o.output, io)) return 2;
  auto a = generate_assembly(o.gen);
  if (!a) {
    fmt::print(io.err, "heed generate: {}\n", format_as(a.error()));
    return 2;
  }
  const std::string text = fmt::format("# {}\n# Made by: heed generate --parts {} --kinds {} --seed {} --relations {}{}\n{}",
                                       a->description, o.gen.parts, o.gen.kinds, o.gen.seed,
                                       o.gen.relations_per_part, o.gen.costs ? " --costs" : "", to_toml(*a));
  if (!to_file) {
    io.out << text;
    return 0;
  }
  std::ofstream f(o.output, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) {
    fmt::print(io.err, "heed generate: {}: cannot write the file\n", o.output);
    return 1;
  }
  return 0;
}

}  // namespace

Runner register_generate(CLI::App& app) {
  auto o = std::make_shared<GenerateCliOptions>();
  add_number(app, "-n,--parts", o->gen.parts, "Number of parts", std::size_t{1}, kMaxParts)->capture_default_str();
  add_number(app, "-k,--kinds", o->gen.kinds,
             "Number of kinds (colour and part name), at most one per part",
             std::size_t{1}, kMaxGeneratedKinds)
      ->capture_default_str();
  add_number(app, "-s,--seed", o->gen.seed, "Random seed", std::uint64_t{0}, UINT64_MAX)->capture_default_str();
  add_number(app, "--relations", o->gen.relations_per_part, "Physical precedence relations per part", 0.0, 16.0)
      ->capture_default_str();
  app.add_flag("--costs", o->gen.costs, "Add a cost model: tools, feeders, failing insertions (docs/assemblies.md)");
  app.add_option("-o,--output", o->output, "Write to this file instead of standard output");
  app.add_flag("--force", o->force, "Overwrite an existing output file");
  return [o](Io& io) { return run_generate(*o, io); };
}

}  // namespace heed::cli
