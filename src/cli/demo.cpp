// heed demo FILE: sequences logged by a cell, one a line (part ids, or the words of
// ":show" and "watch:"), shown to a new session as demonstrations; then Heed asks its first
// question (docs/repl.md, "Asking and watching").
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <sstream>

#include "common.hpp"
#include "heed/input_file.hpp"
#include "repl/demonstrations.hpp"
#include "repl/repl.hpp"

namespace heed::cli {

namespace {

struct DemoOptions {
  std::string file;
  std::string assembly = defaults::kAssembly;
  bool json = false;
};

int run_demo(const DemoOptions& o, Io& io) {
  auto text = read_input_file(o.file, kDemonstrationFile);
  if (!text) {
    fmt::print(io.err, "heed demo: {}\n", format_as(text.error()));
    return 2;
  }
  repl::ReplOptions ro;
  ro.assembly = o.assembly;
  ro.json = o.json;
  ro.source = o.file;
  std::istringstream script(repl::demonstration_script(*text));
  return repl::run_repl(ro, repl::Streams{script, io.out, io.err, -1, -1});
}

}  // namespace

Runner register_demo(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  app.add_option("file", o->file, "Demonstrations: one sequence of every part a line (part ids in order; # comments)")
      ->required();
  add_assembly_option(app, o->assembly);
  app.add_flag("--json", o->json, "One JSON object per line of the file, and one for the question");
  return [o](Io& io) { return run_demo(*o, io); };
}

}  // namespace heed::cli
