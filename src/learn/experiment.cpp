#include "heed/learn/experiment.hpp"

#include "heed/counted.hpp"

#include <fmt/format.h>


#include "heed/gnuplot.hpp"
#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"
#include "rng.hpp"
#include "heed/learn/schedule.hpp"

namespace heed::learn {

namespace {

std::string_view colour(Method m) {
  switch (m) {
    case Method::IrlPbrs: return "#1f4fd8";
    case Method::IrlFb: return "#1a9e3a";
    case Method::IrlFbws: return "#d62728";
    case Method::Improved: return "#e08a00";
  }
  return "#000000";
}

}  // namespace

Expected<ExperimentResult> run_experiment(const Assembly& assembly, const ExperimentConfig& cfg) {
  auto bad = [](std::string m) { return Diagnostic{"", 0, 0, std::move(m)}; };
  if (assembly.reference.size() != assembly.size() || assembly.size() < 2)
    return bad(fmt::format("assembly {} has no fully constrained reference sequence to run the experiment with",
                           assembly.name));
  if (cfg.runs == 0 || cfg.episodes == 0) return bad("--runs and --episodes must be at least 1");
  if (cfg.methods.empty()) return bad("no method to run");
  const std::vector<Constraint> constraints = cfg.no_advice ? std::vector<Constraint>{} : reference_constraints(assembly);
  for (Method m : cfg.methods) {
    auto probe = Learner::create(assembly, cfg.hyper, m, 0);
    if (!probe) return probe.error();
  }
  ExperimentResult res;
  res.assembly = assembly.name;
  res.runs = cfg.runs;
  res.episodes = cfg.episodes;
  res.seed = cfg.seed;
  res.constraints = constraints.size();
  // One schedule per method: all the advice before the first episode.
  const std::vector<ScheduledAdvice> schedule{{0, constraints}};
  for (std::size_t mi = 0; mi < cfg.methods.size(); ++mi) {
    ScheduleConfig sc;
    sc.method = cfg.methods[mi];
    sc.runs = cfg.runs;
    sc.episodes = cfg.episodes;
    sc.seed = cfg.seed;
    sc.threads = cfg.threads;
    sc.hyper = cfg.hyper;
    if (cfg.progress)
      sc.progress = [&, mi](std::size_t done, std::size_t) { cfg.progress(mi * cfg.runs + done, cfg.methods.size() * cfg.runs); };
    auto run = run_schedule(assembly, schedule, sc);
    if (!run) return run.error();
    MethodSeries s;
    s.method = cfg.methods[mi];
    s.violations_mean = std::move(run->violations_mean);
    s.violations_std = std::move(run->violations_std);
    s.greedy_mean = std::move(run->greedy_mean);
    s.greedy_std = std::move(run->greedy_std);
    s.valid_share = std::move(run->valid_share);
    s.interactions_mean = std::move(run->interactions_mean);
    s.convergence = run->advice.front().converged_after;  // advice at episode 0: 1-based episode
    s.optimal_share = std::move(run->optimal_share);
    s.gap_mean = std::move(run->gap_mean);
    s.optimal_convergence = run->advice.front().optimal_after;
    res.costed = run->costed;
    res.optimum_seconds = run->advice.front().optimum_seconds;
    for (double m : s.interactions_mean) s.interactions_total += m;
    s.interactions_per_episode = s.interactions_total / cfg.episodes;
    res.series.push_back(std::move(s));
  }
  return res;
}

std::string experiment_csv(const ExperimentResult& r) {
  std::string out =
      "method,episode,violations_mean,violations_std,greedy_violations_mean,greedy_violations_std,valid_share,"
      "interactions_mean\n";
  for (const auto& s : r.series)
    for (std::size_t e = 0; e < s.violations_mean.size(); ++e)
      out += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}{}\n", to_string(s.method), e + 1,
                         s.violations_mean[e], s.violations_std[e], s.greedy_mean[e], s.greedy_std[e],
                         s.valid_share[e], s.interactions_mean[e],
                         r.costed ? fmt::format(",{:.6g},{:.6g}", s.optimal_share[e], s.gap_mean[e]) : "");
  if (r.costed) out.insert(out.find('\n'), ",optimal_share,gap_mean");
  return out;
}

std::string experiment_summary(const ExperimentResult& r) {
  std::string out = fmt::format("Simulated experiment on {}: {} x {}, seed {}, {} ({})\n", r.assembly,
                                counted(r.runs, "run"), counted(r.episodes, "episode"), r.seed, counted(r.constraints, "constraint"),
                                r.constraints == 0 ? "no advice, the physics only" : "fully constrained");
  if (r.costed)
    out += fmt::format("expected time of the optimum under the advice: {}\n",
                       r.optimum_seconds ? fmt::format("{:.2f} s (run 0's cell)", *r.optimum_seconds) : "not known (beyond the budget)");
  out += "\n";
  out += fmt::format("{:<10}  {:>11}  {:>20}  {:>18}{}\n", "method", "convergence", "interactions/episode",
                     "total interactions", r.costed ? "  optimal (1%)  gap at the end" : "");
  for (const auto& s : r.series) {
    const std::string conv = s.convergence ? fmt::format("{}", *s.convergence) : "never";
    std::string total = uses_feedback(s.method) ? fmt::format("{:.1f}", s.interactions_total)
                                                : fmt::format("{} advice", r.constraints);
    std::string per = uses_feedback(s.method) ? fmt::format("{:.2f}", s.interactions_per_episode) : "0";
    std::string opt;
    if (r.costed)
      opt = fmt::format("  {:>13}  {:>13.2f}%", s.optimal_convergence ? fmt::format("{}", *s.optimal_convergence) : "never",
                        s.gap_mean.empty() ? 0.0 : 100.0 * s.gap_mean.back());
    out += fmt::format("{:<10}  {:>11}  {:>20}  {:>18}{}\n", to_string(s.method), conv, per, total, opt);
  }
  out += "\nconvergence: first episode from which >= 90% of runs have a complete, violation-free greedy plan\n";
  if (r.costed)
    out += "optimal: first episode from which >= 90% of runs have a valid greedy plan within 1% of the optimum\n";
  return out;
}

std::string experiment_gnuplot(const ExperimentResult& r, const std::string& output) {
  const bool png = output.size() >= 4 && output.compare(output.size() - 4, 4, ".png") == 0;
  std::string g;
  const int height = r.costed ? 1600 : 1200;
  g += png ? fmt::format("set terminal pngcairo size 1000,{} font 'sans,11'\n", height)
           : fmt::format("set terminal svg size 1000,{} dynamic font 'sans,11'\n", height);
  g += fmt::format("set output {}\n", gnuplot_string(output));
  g += "set datafile separator ','\n";
  for (std::size_t i = 0; i < r.series.size(); ++i) {
    const auto& s = r.series[i];
    g += fmt::format("$m{} << EOD\n", i);
    for (std::size_t e = 0; e < s.violations_mean.size(); ++e)
      g += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.6g}{}\n", e + 1, s.violations_mean[e], s.violations_std[e],
                       s.greedy_mean[e], s.valid_share[e],
                       r.costed ? fmt::format(",{:.6g},{:.6g}", 100.0 * s.gap_mean[e], s.optimal_share[e]) : "");
    g += "EOD\n";
  }
  // One line per method from data column `column` (Figures 5 and the valid share).
  auto method_lines = [&](int column) {
    std::string p;
    for (std::size_t i = 0; i < r.series.size(); ++i) {
      p += fmt::format("$m{0} using 1:{3} with lines lw 2 lc rgb '{1}' title '{2}'", i, colour(r.series[i].method),
                       to_string(r.series[i].method), column);
      p += i + 1 < r.series.size() ? ", " : "\n";
    }
    return p;
  };
  g += r.costed ? "set multiplot layout 4,1\n" : "set multiplot layout 3,1\n";
  g += "set grid\nset key top right\nset xlabel 'episode'\nset style fill transparent solid 0.18 noborder\n";
  g += fmt::format("set xrange [1:{}]\n", r.episodes);
  g += fmt::format("set title 'Figure 4: constraint violations per training episode, mean and std over {} runs ({})'\n",
                   r.runs, r.assembly);
  g += "set ylabel 'violations'\nset yrange [0:*]\n";
  std::string plot = "plot ";
  for (std::size_t i = 0; i < r.series.size(); ++i) {
    const auto c = colour(r.series[i].method);
    plot += fmt::format("$m{0} using 1:($2-$3 < 0 ? 0 : $2-$3):($2+$3) with filledcurves lc rgb '{1}' notitle, "
                        "$m{0} using 1:2 with lines lw 2 lc rgb '{1}' title '{2}'", i, c, to_string(r.series[i].method));
    plot += i + 1 < r.series.size() ? ", " : "\n";
  }
  g += plot;
  g += fmt::format("set title 'Figure 5: constraint violations of the Greedy Action Selector (epsilon = 0), mean over {} runs'\n", r.runs);
  g += "set ylabel 'greedy violations'\n";
  g += "plot " + method_lines(4);
  g += "set title 'Share of runs whose greedy plan is complete and violation-free (convergence: >= 0.9 to the end)'\n";
  g += "set ylabel 'valid share'\nset yrange [0:1.05]\nset key bottom right\n";
  g += "plot 0.9 with lines dt 2 lc rgb '#888888' title '90%', " + method_lines(5);
  if (r.costed) {
    g += "set title 'Optimality gap of the greedy plan: expected time above the exact optimum, mean over runs (invalid plan: 100%)'\n";
    g += "set ylabel 'gap (%)'\nset logscale y\nset yrange [0.01:100]\nset key top right\n";
    std::string gp = "plot 1 with lines dt 2 lc rgb '#888888' title '1%', ";
    for (std::size_t i = 0; i < r.series.size(); ++i) {  // a gap of 0 is drawn at the axis (0.01%)
      gp += fmt::format("$m{0} using 1:($6 < 0.01 ? 0.01 : $6) with lines lw 2 lc rgb '{1}' title '{2}'", i,
                        colour(r.series[i].method), to_string(r.series[i].method));
      gp += i + 1 < r.series.size() ? ", " : "\n";
    }
    g += gp;
    g += "unset logscale y\n";
  }
  g += "unset multiplot\n";
  return g;
}

}  // namespace heed::learn
