#pragma once
// The command-line front of heed: one function per subcommand, registered on a CLI11 app.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

// Only a reference to CLI::App here: main.cpp and other users of run() do not compile the
// (header-only, heavy) CLI11.
namespace CLI {
class App;
}  // namespace CLI

namespace heed::cli {

/// Where a command reads and writes; tests pass string streams.
struct Io {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
  int in_fd = -1;   ///< the descriptors behind in and out, when there are any (isatty)
  int out_fd = -1;
  int err_fd = -1;
};

/// A subcommand registers its options on `app` and returns the action to run when chosen.
/// The action returns the process exit status.
using Runner = std::function<int(Io&)>;
using Registrar = std::function<Runner(CLI::App& app)>;

Runner register_info(CLI::App& app);
Runner register_generate(CLI::App& app);
Runner register_replay(CLI::App& app);
Runner register_experiment(CLI::App& app);
Runner register_plan(CLI::App& app);    // heed plan --db FILE: the Greedy Action Selector
Runner register_export(CLI::App& app);  // heed export --db FILE --json
Runner register_translate(CLI::App& app);
Runner register_bench(CLI::App& app);  // heed bench: speed and memory figures
Runner register_demo(CLI::App& app);   // heed demo FILE: logged sequences as demonstrations, then a question
Runner register_serve(CLI::App& app);  // heed serve: the teaching page in a browser

/// Parses argv, runs the chosen subcommand, and turns every error into a message and an
/// exit status: 0 success, 1 a failed run, 2 unusable arguments or files.
int run(int argc, const char* const* argv, Io io);

}  // namespace heed::cli
