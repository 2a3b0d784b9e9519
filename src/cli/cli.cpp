#include "cli/cli.hpp"

#include "common.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <exception>
#include <iostream>
#include <new>

#include "heed/version.hpp"
#include "repl/repl.hpp"

namespace heed::cli {

namespace {

struct Command {
  CLI::App* app;
  Runner action;
};

}  // namespace

int run(int argc, const char* const* argv, Io io) {
  CLI::App app{"heed: teach a cobot an assembly sequence with plain-English advice", "heed"};
  app.set_version_flag("--version", version_line(), "Print the version and the commit heed was built from, and exit");
  app.require_subcommand(0, 1);
  app.fallthrough(false);

  // Without a subcommand heed is the advice REPL; these options are its own.
  repl::ReplOptions ro;
  add_assembly_option(app, ro.assembly);
  app.add_option("-m,--method", ro.method, "Learning method: irl-pbrs, irl-fb, irl-fbws or improved")->capture_default_str();
  add_physics_option(app, ro.physics);
  add_number(app, "-s,--seed", ro.seed, "Seed of every random draw", std::uint64_t{0}, UINT64_MAX)->capture_default_str();
  add_pace_option(app, ro.pace);
  add_number(app, "--budget", ro.budget, "Episodes after advice before an unconverged trainer idles (0 = never)",
             std::size_t{0}, std::size_t{1'000'000'000})
      ->capture_default_str();
  app.add_flag("--bail", ro.bail, "Piped input: stop at the first line that fails");
  app.add_flag("--json", ro.json, "Piped input: one JSON object per input line");
  app.add_option("--db", ro.db, "Keep the session in this SQLite database: created if missing, resumed if it exists");

  std::vector<Command> commands;
  auto add = [&](const char* name, const char* help, const Registrar& reg) {
    CLI::App* sub = app.add_subcommand(name, help);
    commands.push_back({sub, reg(*sub)});
  };
  add("info", "Print the parts, the physical precedence and the number of valid sequences", register_info);
  add("generate", "Write a random assembly file (TOML) for scaling tests", register_generate);
  add("replay", "Learn a user-study transcript over many seeded runs (Figure 8, Table 1)", register_replay);
  add("experiment", "Run the paper's simulated experiment (Section 5.1): Figures 4 and 5, interactions", register_experiment);
  add("translate", "Translate advice sentences from standard input, one per line (no training)", register_translate);
  add("plan", "The Greedy Action Selector: the plan and primitive actions from a session database", register_plan);
  add("export", "Print a session database's advice history and current plan as JSON", register_export);
  add("bench", "Measure training speed, advice-to-plan latency and memory on one core (--scale: growth with parts)", register_bench);
  add("demo", "Show the sequences of FILE (one a line) to Heed as demonstrations, then let it ask", register_demo);
  add("serve", "Serve the teaching screen as a page in a browser (docs/web.md)", register_serve);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    io.out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    io.out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    io.out << version_line() << '\n';
    return 0;
  } catch (const CLI::ParseError& e) {
    fmt::print(io.err, "heed: {}\n", e.what());
    std::string which = "heed";
    for (const CLI::App* sub : app.get_subcommands()) which += " " + sub->get_name();
    fmt::print(io.err, "Run '{} --help' for the usage.\n", which);
    return 2;
  }

  try {
    for (auto& c : commands)
      if (c.app->parsed()) return c.action(io);
    // No subcommand: the default job, the advice REPL.
    ro.assembly_given = app.count("--assembly") > 0;
    ro.method_given = app.count("--method") > 0;
    ro.physics_given = app.count("--physics") > 0;
    ro.seed_given = app.count("--seed") > 0;
    return repl::run_repl(ro, repl::Streams{io.in, io.out, io.err, io.in_fd, io.out_fd});
  } catch (const std::bad_alloc&) {
    fmt::print(io.err, "heed: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    fmt::print(io.err, "heed: internal error: {}\n", e.what());
    return 1;
  }
}

}  // namespace heed::cli
