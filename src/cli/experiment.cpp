// heed experiment: the paper's Section 5.1 simulated experiment (docs/experiments.md).
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>
#include <thread>

#include "common.hpp"
#include "heed/learn/experiment.hpp"

namespace heed::cli {

namespace {

struct ExperimentOptions {
  std::string assembly = defaults::kAssembly;
  std::string methods = "irl-pbrs,irl-fb,irl-fbws,improved";
  std::uint32_t runs = defaults::kRuns;
  std::uint32_t episodes = defaults::kExperimentEpisodes;
  std::uint64_t seed = defaults::kSeed;
  std::uint32_t threads = 0;
  std::string csv, plot;
  double omega = learn::Hyperparameters{}.omega;
  double epsilon = learn::Hyperparameters{}.epsilon;
  double weight = learn::Hyperparameters{}.weight;
  bool finished_only = false;
  bool no_advice = false;
};

int run_experiment_cmd(const ExperimentOptions& o, Io& io) {
  auto loaded = load_or_report(o.assembly, io);
  if (!loaded) return 2;
  auto methods = learn::parse_methods(o.methods);
  if (!methods) {
    fmt::print(io.err, "heed: {}\n", methods.error().message);
    return 2;
  }
  // Every output is checked before the experiment runs, not after.
  if (!o.csv.empty() && !output_possible("--csv", o.csv, io)) return 2;
  if (!o.plot.empty() && !output_possible("--plot", o.plot, io)) return 2;
  if (!o.plot.empty() && !plot_possible(o.plot, io)) return 2;
  learn::ExperimentConfig cfg;
  cfg.methods = *methods;
  cfg.runs = o.runs;
  cfg.episodes = o.episodes;
  cfg.seed = o.seed;
  cfg.threads = o.threads != 0 ? o.threads : std::max(1U, std::thread::hardware_concurrency());
  cfg.hyper.omega = o.omega;
  cfg.hyper.epsilon = o.epsilon;
  cfg.hyper.weight = o.weight;
  cfg.hyper.sticky_violations = !o.finished_only;
  cfg.no_advice = o.no_advice;
  if (auto d = learn::validate(cfg.hyper)) {
    fmt::print(io.err, "heed: {}\n", d->message);
    return 2;
  }
  cfg.progress = progress_bar(io, "runs");
  auto result = learn::run_experiment(*loaded, cfg);
  if (!result) {
    fmt::print(io.err, "heed: {}\n", result.error().message);
    return 2;
  }
  if (!o.csv.empty()) {
    if (o.csv == "-")
      io.out << learn::experiment_csv(*result);
    else if (!write_text_file(o.csv, learn::experiment_csv(*result), io))
      return 1;
  }
  io.out << learn::experiment_summary(*result);
  if (!o.plot.empty()) {
    if (!run_gnuplot(learn::experiment_gnuplot(*result, o.plot), o.plot, io)) return 1;
    fmt::print(io.out, "plot: {} (script {}.gp)\n", o.plot, o.plot);
  }
  return 0;
}

}  // namespace

Runner register_experiment(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  add_assembly_option(app, o->assembly);
  app.add_option("--methods", o->methods, "Comma-separated: irl-pbrs, irl-fb, irl-fbws, improved")->capture_default_str();
  add_number(app, "--runs", o->runs, "Independent seeded runs per method", 1U, 100'000U)->capture_default_str();
  add_number(app, "--episodes", o->episodes, "Training episodes per run", 1U, 100'000'000U)->capture_default_str();
  add_number(app, "--seed", o->seed, "Seed; run i uses an engine seeded from (seed, i)", std::uint64_t{0}, UINT64_MAX)
      ->capture_default_str();
  add_number(app, "--threads", o->threads, "Worker threads (0, the default: all cores); results do not depend on it", 0U,
             1024U);
  app.add_option("--csv", o->csv, "Write one row per method and episode to FILE ('-': stdout)");
  app.add_option("--plot", o->plot, "Draw Figures 4 and 5 with gnuplot into FILE.svg or FILE.png");
  add_number(app, "--omega", o->omega, "Learning-rate exponent, alpha = 1/n^omega", 0.5, 1.0)->capture_default_str();
  add_number(app, "--epsilon", o->epsilon, "Exploration probability", 0.0, 1.0)->capture_default_str();
  add_number(app, "--weight", o->weight, "Weight w of a violated constraint in the potential", 0.001, 1e6)
      ->capture_default_str();
  app.add_flag("--finished-only-potential", o->finished_only,
               "Evaluate the potential on the finished set only (paper-literal; telescopes away, see docs/learning.md)");
  app.add_flag("--no-advice", o->no_advice,
               "Give no advice (the physics only): with costs, the order is then free to save time");
  return [o](Io& io) { return run_experiment_cmd(*o, io); };
}

}  // namespace heed::cli
