// heed replay: a user-study transcript learned over many seeded runs (the paper's Figure 8
// and Table 1 columns).
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "common.hpp"
#include "heed/count_json.hpp"
#include "heed/counted.hpp"
#include "heed/data_dir.hpp"
#include "heed/input_file.hpp"
#include "heed/gnuplot.hpp"
#include "heed/learn/learner.hpp"
#include "heed/learn/schedule.hpp"
#include "repl/replay.hpp"

namespace heed::cli {

namespace {

struct ReplayOptions {
  std::string file;
  std::string assembly = defaults::kAssembly;
  std::string method = defaults::kMethod;
  std::uint32_t runs = defaults::kRuns;
  std::uint32_t episodes = 0;  // 0: last stamp + 100
  std::uint64_t seed = defaults::kSeed;
  std::uint32_t threads = 0;
  std::string csv, plot;
  bool json = false;
};

std::string csv_text(const learn::ScheduleResult& r) {
  std::string out = "episode,violations_mean,violations_std,valid_share,clean_share\n";
  for (std::size_t e = 0; e < r.violations_mean.size(); ++e)
    out += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g}\n", e, r.violations_mean[e], r.violations_std[e],
                       r.valid_share[e], r.clean_share[e]);
  return out;
}

std::string gnuplot_script(const learn::ScheduleResult& r, const std::string& title, const std::string& output) {
  const bool svg = output.ends_with(".svg");
  std::string s = svg ? "set terminal svg size 900,700 dynamic font 'Helvetica,12' background '#ffffff'\n"
                      : "set terminal pngcairo size 900,700 font 'Helvetica,11'\n";
  s += fmt::format("set output {}\n$data << EOD\n", gnuplot_string(output));
  for (std::size_t e = 0; e < r.violations_mean.size(); ++e)
    s += fmt::format("{} {:.6g} {:.6g} {:.6g} {:.6g}\n", e, r.violations_mean[e], r.violations_std[e], r.valid_share[e],
                     r.clean_share[e]);
  s += "EOD\n";
  for (const auto& a : r.advice)
    s += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead dashtype 2 linecolor rgb '#2ca02c'\n", a.episode);
  // Both panels share the x axis: the same range (the replay's episodes, not gnuplot's next
  // round number) and the same margins, so that an episode is at the same place in both.
  s += fmt::format("set xrange [0:{}]\nset lmargin 10\nset rmargin 3\n", r.violations_mean.empty() ? 1 : r.violations_mean.size() - 1);
  s += fmt::format(R"(set multiplot layout 2,1 title {}
set grid
set xlabel 'episode'
set ylabel 'constraint violations per episode'
set yrange [0:*]
set key top right
plot $data using 1:($2-$3 < 0 ? 0 : $2-$3):($2+$3) with filledcurves fillcolor rgb '#1f4fd8' fillstyle transparent solid 0.2 noborder title 'mean ± std', \
     '' using 1:2 with lines linecolor rgb '#1f4fd8' linewidth 1.5 title 'mean over runs'
set ylabel 'share of runs'
set yrange [0:1.05]
set key bottom right
plot $data using 1:4 with lines linecolor rgb '#e08a00' linewidth 1.5 title 'greedy plan violation-free', \
     '' using 1:5 with lines linecolor rgb '#1f4fd8' linewidth 1 title 'training episode violation-free', \
     0.9 with lines dashtype 3 linecolor rgb '#888888' title '90%'
unset multiplot
)", gnuplot_string(title));
  return s;
}

int run_replay(const ReplayOptions& o, Io& io) {
  auto loaded = load_or_report(o.assembly, io);
  if (!loaded) return 2;
  auto text = read_input_file(o.file, kTranscriptFile);
  if (!text) {
    fmt::print(io.err, "heed replay: {}\n", format_as(text.error()));
    return 2;
  }
  auto lines = repl::parse_transcript(*text, o.file);
  if (!lines) {
    fmt::print(io.err, "{}\n", format_as(lines.error()));
    return 2;
  }
  auto prepared = repl::prepare_replay(*loaded, std::move(lines).value(), o.file);
  if (!prepared) {
    fmt::print(io.err, "{}\n", format_as(prepared.error()));
    return 2;
  }
  auto method = learn::parse_method(o.method);
  if (!method) {
    fmt::print(io.err, "heed replay: unknown method '{}' (expected irl-pbrs, irl-fb, irl-fbws or improved)\n", o.method);
    return 2;
  }
  // Every output is checked before the runs, not after.
  if (!o.csv.empty() && !output_possible("--csv", o.csv, io)) return 2;
  if (!o.plot.empty() && !output_possible("--plot", o.plot, io)) return 2;
  if (!o.plot.empty() && !plot_possible(o.plot, io)) return 2;
  learn::ScheduleConfig cfg;
  cfg.method = *method;
  cfg.runs = o.runs;
  cfg.seed = o.seed;
  cfg.threads = o.threads != 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  cfg.episodes = o.episodes != 0 ? o.episodes : prepared->lines.back().episode + 100;
  cfg.progress = progress_bar(io, "runs");
  auto result = learn::run_schedule(*loaded, prepared->schedule, cfg);
  if (!result) {
    fmt::print(io.err, "heed replay: {}\n", result.error().message);
    return 2;
  }
  if (!o.csv.empty()) {
    if (o.csv == "-") io.out << csv_text(*result);
    else if (!write_text_file(o.csv, csv_text(*result), io)) return 1;
  }
  if (!o.plot.empty()) {
    const std::string title = fmt::format("{} — {}, {}", o.file, learn::to_string(cfg.method), counted(cfg.runs, "run"));
    if (!run_gnuplot(gnuplot_script(*result, title, o.plot), o.plot, io)) return 1;
  }
  std::optional<std::uint32_t> worst, min_gap;
  bool all_converged = true;
  for (const auto& a : result->advice) {
    if (a.superseded) continue;  // taken with the next sentence, which has the convergence
    if (a.converged_after) worst = std::max(worst.value_or(0), *a.converged_after);
    else all_converged = false;
    if (a.episodes_until_next) min_gap = std::min(min_gap.value_or(UINT32_MAX), *a.episodes_until_next);
  }
  if (o.json) {
    nlohmann::json j;
    j["transcript"] = o.file;
    j["assembly"] = loaded->name;
    j["method"] = std::string(learn::to_string(cfg.method));
    j["runs"] = cfg.runs;
    j["episodes"] = cfg.episodes;
    j["seed"] = cfg.seed;
    j["sentences"] = nlohmann::json::array();
    for (std::size_t i = 0; i < result->advice.size(); ++i) {
      const auto& a = result->advice[i];
      nlohmann::json s = {{"episode", a.episode}, {"sentence", prepared->lines[i].sentence}};
      put_count(s, "sequences", prepared->sequences[i]);
      s["converged_after"] = a.converged_after ? nlohmann::json(*a.converged_after) : nlohmann::json(nullptr);
      s["episodes_until_next"] = a.episodes_until_next ? nlohmann::json(*a.episodes_until_next) : nlohmann::json(nullptr);
      s["with_next"] = a.superseded;
      if (result->costed) {
        s["optimal_after"] = a.optimal_after ? nlohmann::json(*a.optimal_after) : nlohmann::json(nullptr);
        s["optimum_seconds"] = a.optimum_seconds ? nlohmann::json(*a.optimum_seconds) : nlohmann::json(nullptr);
      }
      j["sentences"].push_back(s);
    }
    j["max_converged_after"] = all_converged && worst ? nlohmann::json(*worst) : nlohmann::json(nullptr);
    j["min_episodes_between"] = min_gap ? nlohmann::json(*min_gap) : nlohmann::json(nullptr);
    if (o.csv != "-") io.out << j.dump() << '\n';
    return 0;
  }
  if (o.csv == "-") return 0;
  fmt::print(io.out, "Replay of {} on {}: method {}, {} x {}, seed {}\n\n", o.file, loaded->name,
             learn::to_string(cfg.method), counted(cfg.runs, "run"), counted(cfg.episodes, "episode"), cfg.seed);
  const bool costed = result->costed;
  fmt::print(io.out, "{:>8}  {:>10}  {:>15}  {}{:>10}  {}\n", "episode", "sequences", "converged after",
             costed ? fmt::format("{:>13}  {:>9}  ", "optimal after", "optimum") : "", "until next", "sentence");
  for (std::size_t i = 0; i < result->advice.size(); ++i) {
    const auto& a = result->advice[i];
    std::string opt;
    if (costed)
      opt = fmt::format("{:>13}  {:>9}  ", a.optimal_after ? fmt::format("{}", *a.optimal_after) : "never",
                        a.optimum_seconds ? fmt::format("{:.2f} s", *a.optimum_seconds) : "?");
    fmt::print(io.out, "{:>8}  {:>10}  {:>15}  {}{:>10}  {}\n", a.episode, prepared->sequences[i].text(),
               a.superseded ? std::string("with the next") : a.converged_after ? fmt::format("{}", *a.converged_after) : "never", opt,
               a.episodes_until_next ? fmt::format("{}", *a.episodes_until_next) : "-", prepared->lines[i].sentence);
  }
  fmt::print(io.out, "\nmax episodes until convergence: {}\nmin episodes between sentences: {}\n",
             all_converged && worst ? fmt::format("{}", *worst) : "never (some sentence did not converge)",
             min_gap ? fmt::format("{}", *min_gap) : "-");
  fmt::print(io.out, "(convergence: the first episode from which at least 90% of runs have a complete, violation-free\n greedy plan until the next sentence; counted in training episodes after the sentence)\n");
  if (std::any_of(result->advice.begin(), result->advice.end(), [](const auto& a) { return a.superseded; }))
    fmt::print(io.out, "(with the next: the next sentence came at the same episode, and the learner took both as one)\n");
  if (costed)
    fmt::print(io.out, "(optimal after: the same for a valid greedy plan within 1% of the exact optimum under the advice;\n optimum: its expected time in run 0's cell)\n");
  return 0;
}

}  // namespace

Runner register_replay(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  app.add_option("transcript", o->file,
                 "Transcript: lines 'EPISODE: sentence' (# comments); an installed heed also finds a shipped one "
                 "by name (cranfield-participant2)")
      ->required();
  add_assembly_option(app, o->assembly);
  app.add_option("-m,--method", o->method, "irl-pbrs, irl-fb, irl-fbws or improved")->capture_default_str();
  add_number(app, "--runs", o->runs, "Independent seeded runs", 1U, 100'000U)->capture_default_str();
  add_number(app, "--episodes", o->episodes, "Training episodes per run (default: last sentence + 100)", 1U,
             100'000'000U);
  add_number(app, "-s,--seed", o->seed, "Seed of run 0 (run i uses a seed derived from it)", std::uint64_t{0}, UINT64_MAX)
      ->capture_default_str();
  add_number(app, "--threads", o->threads, "Threads (0, the default: all cores)", 0U, 1024U);
  app.add_option("--csv", o->csv, "Write per-episode statistics to FILE ('-': standard output)");
  app.add_option("--plot", o->plot, "Draw Figure 8 with gnuplot into FILE.svg or FILE.png");
  app.add_flag("--json", o->json, "Print one JSON object");
  return [o](Io& io) {
    // A name that is no file here is looked up among the shipped transcripts (share/heed).
    std::error_code ec;
    if (!std::filesystem::exists(o->file, ec))
      if (auto shipped = installed_data_file("transcripts", o->file, ".txt")) o->file = *shipped;
    return run_replay(*o, io);
  };
}

}  // namespace heed::cli
