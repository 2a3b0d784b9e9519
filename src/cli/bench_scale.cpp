// heed bench --scale: how time to a valid and a stable plan, table memory and the time per
// episode grow with the number of parts, on generated assemblies with generated advice
// (docs/performance.md). Apart from the throughput figures of bench.cpp.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "bench.hpp"
#include "common.hpp"
#include "heed/count_json.hpp"
#include "heed/counting.hpp"
#include "heed/generate.hpp"
#include "heed/gnuplot.hpp"
#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"
#include "metrics.hpp"
#include "repl/latency.hpp"

namespace heed::cli {

namespace {

struct ScaleRow {
  std::size_t parts = 0;
  learn::Method method = learn::Method::Improved;
  std::uint32_t run = 0;
  std::size_t constraints = 0;
  bool reached = false, stable = false;
  std::uint64_t episodes_valid = 0, episodes_stable = 0;
  double ms_valid = 0.0, ms_stable = 0.0;
  std::size_t top_states = 0;
  double table_mib = 0.0;
  double us_per_episode = 0.0;  ///< after convergence (0 when it did not converge)
  std::string count_kind;
  double count_ms = 0.0;
  // Of the size (one terminal session per size and method, after the runs):
  double repl_startup_ms = 0.0, repl_answer_ms = 0.0, peak_rss_mib = 0.0;
};


Expected<ScaleRow> scale_run(std::size_t n, learn::Method m, std::uint32_t run, const BenchOptions& o) {
  auto a = generate_assembly({.parts = n, .kinds = std::min<std::size_t>(n, 8), .seed = o.seed + run, .relations_per_part = 1.0});
  if (!a) return a.error();
  auto advice = generate_advice(*a, {.per_part = o.advice, .seed = o.seed + run});
  if (!advice) return advice.error();
  ScaleRow row;
  row.parts = n;
  row.method = m;
  row.run = run;
  row.constraints = advice->size();
  {
    // what exhaustive reasoning costs: counting the sequences the advice allows
    std::vector<PartSet> pred(n);
    for (const Constraint& c : *advice) pred[c.after].insert(c.before);
    const auto c0 = Clock::now();
    const SequenceCount count = count_sequences(pred);
    row.count_ms = 1e3 * seconds_since(c0);
    row.count_kind = count_kind(count);
  }
  auto made = learn::Learner::create(*a, {}, m, o.seed + run);
  if (!made) return made.error();
  learn::Learner& l = *made;
  const auto t0 = Clock::now();
  l.set_constraints(*advice);
  while (seconds_since(t0) < o.cap_seconds) {
    l.train_episode();
    if (!row.reached && l.greedy_summary().valid()) {
      row.reached = true;
      row.episodes_valid = l.episodes();
      row.ms_valid = 1e3 * seconds_since(t0);
    }
    if (l.converged(kStable)) {
      row.stable = true;
      row.episodes_stable = l.episodes();
      row.ms_stable = 1e3 * seconds_since(t0);
      break;
    }
  }
  if (!row.reached) row.episodes_valid = l.episodes();
  if (!row.stable) row.episodes_stable = l.episodes();
  if (row.stable) {
    constexpr int kEpisodes = 200;
    const double c0 = thread_cpu_seconds();
    for (int e = 0; e < kEpisodes; ++e) l.train_episode();
    row.us_per_episode = 1e6 * (thread_cpu_seconds() - c0) / kEpisodes;
  }
  row.top_states = l.top_states();
  row.table_mib = static_cast<double>(l.table_bytes()) / (1024.0 * 1024.0);
  return row;
}

std::string scale_csv(const std::vector<ScaleRow>& rows) {
  std::string s =
      "parts,method,run,constraints,valid,episodes_to_valid,ms_to_valid,stable,episodes_to_stable,ms_to_stable,"
      "top_states,table_mib,us_per_episode,count,count_ms,repl_startup_ms,repl_answer_ms,peak_rss_mib\n";
  for (const auto& r : rows)
    s += fmt::format("{},{},{},{},{},{},{:.3f},{},{},{:.3f},{},{:.3f},{:.3f},{},{:.3f},{:.3f},{:.3f},{:.1f}\n", r.parts,
                     to_string(r.method), r.run, r.constraints, r.reached ? 1 : 0, r.episodes_valid, r.ms_valid,
                     r.stable ? 1 : 0, r.episodes_stable, r.ms_stable, r.top_states, r.table_mib, r.us_per_episode,
                     r.count_kind, r.count_ms, r.repl_startup_ms, r.repl_answer_ms, r.peak_rss_mib);
  return s;
}

/// The REPL's answers on one generated assembly: a terminal session given three sentences of
/// the generated advice, one that contradicts the first (refused), the commands, and the
/// questions a worker asks.
struct ReplTimes {
  double startup_ms = 0;
  double median_ms = 0;
  double max_ms = 0;
  std::size_t answers = 0;
  std::vector<std::string> lines;
  std::vector<double> each_ms;
};

Expected<ReplTimes> repl_times(std::size_t n, learn::Method m, const BenchOptions& o) {
  auto a = generate_assembly({.parts = n, .kinds = std::min<std::size_t>(n, 8), .seed = o.seed, .relations_per_part = 1.0});
  if (!a) return a.error();
  auto advice = generate_advice(*a, {.per_part = o.advice, .seed = o.seed});
  if (!advice) return advice.error();
  std::vector<std::string> lines;
  const auto& p = a->parts;
  for (std::size_t i = 0; i < std::min<std::size_t>(3, advice->size()); ++i)
    lines.push_back(fmt::format("{} before {}", p[(*advice)[i].before].id, p[(*advice)[i].after].id));
  if (!advice->empty()) lines.push_back(fmt::format("{} before {}", p[advice->front().after].id, p[advice->front().before].id));
  for (const char* c : {":plan", ":status", ":graph", ":count", ":undo"}) lines.emplace_back(c);
  // The questions a worker asks, and :help (issue 26, item 4: each froze a 200-part terminal
  // for 5 to 11 s while it counted).
  for (const char* q : {"how many are left?", "what comes first?", "what is the plan?", "is that too strict?",
                        "what is still free?", ":help"})
    lines.emplace_back(q);
  if (p.size() >= 2) lines.push_back(fmt::format("why is {} before {}?", p[0].id, p[1].id));
  // The session loads its assembly from a file, as a user's would be.
  const auto path = std::filesystem::temp_directory_path() / fmt::format("heed-bench-{}-{}.toml", n, getpid());
  {
    std::ofstream f(path);
    f << to_toml(*a);
    if (!f.flush()) return Diagnostic{path.string(), 0, 0, "cannot write the generated assembly for the REPL's timing"};
  }
  repl::ReplOptions ro;
  ro.assembly = path.string();
  ro.method = std::string(to_string(m));
  ro.seed = o.seed;
  auto t = repl::time_answers(ro, lines);
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (!t) return t.error();
  ReplTimes out;
  out.startup_ms = t->startup_ms;
  out.answers = t->ms.size();
  out.lines = lines;
  out.each_ms = t->ms;
  out.median_ms = median(t->ms);
  out.max_ms = t->ms.empty() ? 0 : *std::max_element(t->ms.begin(), t->ms.end());
  return out;
}

/// Medians over the runs of one (parts, method).
struct ScaleSummary {
  std::size_t parts = 0;
  learn::Method method{};
  std::size_t runs = 0, reached = 0;
  double constraints = 0, episodes_valid = 0, ms_valid = 0, ms_stable = 0, table_mib = 0, top_states = 0, us_episode = 0,
         count_ms = 0;
  std::string count_kind;
  ReplTimes repl;
  double peak_rss_mib = 0;  ///< of the process, after this size's runs (sizes in increasing order)
};

std::vector<ScaleSummary> summarise(const std::vector<ScaleRow>& rows) {
  std::vector<ScaleSummary> out;
  for (const auto& r : rows) {
    auto it = std::find_if(out.begin(), out.end(), [&](const ScaleSummary& s) { return s.parts == r.parts && s.method == r.method; });
    if (it == out.end()) {
      ScaleSummary s;
      s.parts = r.parts;
      s.method = r.method;
      out.push_back(s);
    }
  }
  for (auto& s : out) {
    std::vector<double> c, ev, mv, ms, tm, ts, us, cm;
    std::size_t exact = 0;
    for (const auto& r : rows) {
      if (r.parts != s.parts || r.method != s.method) continue;
      ++s.runs;
      s.reached += r.reached ? 1 : 0;
      c.push_back(static_cast<double>(r.constraints));
      ev.push_back(static_cast<double>(r.episodes_valid));
      mv.push_back(r.ms_valid);
      ms.push_back(r.ms_stable);
      tm.push_back(r.table_mib);
      ts.push_back(static_cast<double>(r.top_states));
      if (r.stable) us.push_back(r.us_per_episode);
      cm.push_back(r.count_ms);
      exact += r.count_kind == "exact" ? 1 : 0;
    }
    s.constraints = median(c);
    s.episodes_valid = median(ev);
    s.ms_valid = median(mv);
    s.ms_stable = median(ms);
    s.table_mib = median(tm);
    s.top_states = median(ts);
    s.us_episode = median(us);
    s.count_ms = median(cm);
    s.count_kind = exact == s.runs ? "exact" : exact == 0 ? "estimate" : "mixed";
  }
  return out;
}

std::string scale_gnuplot(const std::string& csv, const std::string& output, const std::vector<learn::Method>& methods) {
  const bool png = output.ends_with(".png");
  std::string s = fmt::format(
      "# Made by heed bench --scale; run: gnuplot {3}.gp\n"
      "set terminal {1} size 1200,420 {2}\nset output {0}\nset datafile separator ','\n"
      "set multiplot layout 1,3 title 'heed: generated assemblies, 1.5 advice constraints per part (one core)'\n"
      "set logscale xy\nset key bottom right font ',9'\nset offsets graph 0.1, graph 0.1, graph 0.3, graph 0.1\n"
      "set xlabel 'parts'\nset grid\n",
      gnuplot_string(output), png ? "pngcairo" : "svg", png ? "" : "dynamic background rgb 'white'", gnuplot_comment(output));
  auto series = [&](int col, const std::string& what) {
    std::string p;
    for (std::size_t i = 0; i < methods.size(); ++i) {
      if (!p.empty()) p += ", ";
      p += fmt::format("{} using 1:(strcol(2) eq '{}' && ${} > 0 ? ${} : 1/0) with points pt 7 title '{}{}'", gnuplot_string(csv),
                       to_string(methods[i]), col, col, what, to_string(methods[i]));
    }
    return p;
  };
  s += "set ylabel 'milliseconds'\n";
  s += "plot " + series(7, "advice to a valid plan, ") + ", " + series(17, "slowest REPL answer, ") +
       ", 50 with lines dt 2 lc 'grey' title '50 ms'\n";
  s += "set ylabel 'MiB'\n";
  s += "plot " + series(12, "fitness tables, ") + ", " + series(18, "peak RSS, ") +
       ", 1024 with lines dt 2 lc 'grey' title '1 GiB'\n";
  s += "set ylabel 'milliseconds to count the sequences'\n";
  s += "plot " + series(15, "count (ms), ") + "\n";
  s += "unset multiplot\n";
  return s;
}

}  // namespace

std::optional<std::vector<std::size_t>> parse_sizes(const std::string& text) {
  std::vector<std::size_t> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const unsigned long v = std::stoul(item, &used);
      if (used != item.size() || v < 2 || v > kMaxParts) return std::nullopt;
      out.push_back(v);
    } catch (...) {
      return std::nullopt;
    }
  }
  if (out.empty()) return std::nullopt;
  return out;
}

int run_scale(const BenchOptions& o, Io& io) {
  auto sizes = parse_sizes(o.sizes);
  if (!sizes) {
    fmt::print(io.err, "heed: --sizes must be a comma-separated list of part counts between 2 and {}, not '{}'\n", kMaxParts,
               o.sizes);
    return 2;
  }
  auto methods = learn::parse_methods(o.methods);
  if (!methods) {
    fmt::print(io.err, "heed: {}\n", methods.error().message);
    return 2;
  }
  for (learn::Method m : *methods)
    if (learn::uses_feedback(m)) {
      fmt::print(io.err, "heed: --scale measures the advice methods (irl-pbrs, improved), not {}\n", to_string(m));
      return 2;
    }
  if (!o.plot.empty() && (o.csv.empty() || o.csv == "-")) {
    fmt::print(io.err, "heed: --plot needs --csv FILE (the plot reads it)\n");
    return 2;
  }
  if (!o.csv.empty() && !output_possible("--csv", o.csv, io)) return 2;
  if (!o.plot.empty() && !output_possible("--plot", o.plot, io)) return 2;
  if (!o.plot.empty() && !plot_possible(o.plot, io)) return 2;
  std::vector<ScaleRow> rows;
  auto progress = progress_bar(io, "runs");
  const std::size_t total = sizes->size() * methods->size() * o.runs;
  std::vector<std::pair<std::size_t, double>> peak_after;  // parts, peak RSS after its runs
  for (std::size_t n : *sizes) {
    for (learn::Method m : *methods)
      for (std::uint32_t r = 0; r < o.runs; ++r) {
        auto row = scale_run(n, m, r, o);
        if (!row) {
          fmt::print(io.err, "heed: {}\n", row.error().message);
          return 1;
        }
        rows.push_back(*row);
        if (progress) progress(rows.size(), total);
      }
    peak_after.emplace_back(n, peak_rss_mib());
  }
  auto sum = summarise(rows);
  for (auto& s : sum) {
    auto t = repl_times(s.parts, s.method, o);
    if (!t) {
      fmt::print(io.err, "heed: {}\n", format_as(t.error()));
      return 1;
    }
    s.repl = *t;
    for (const auto& [n, mib] : peak_after)
      if (n == s.parts) s.peak_rss_mib = mib;
    for (auto& r : rows)
      if (r.parts == s.parts && r.method == s.method) {
        r.repl_startup_ms = s.repl.startup_ms;
        r.repl_answer_ms = s.repl.max_ms;
        r.peak_rss_mib = s.peak_rss_mib;
      }
  }
  if (!o.csv.empty()) {
    if (o.csv == "-")
      io.out << scale_csv(rows);
    else if (!write_text_file(o.csv, scale_csv(rows), io))
      return 1;
  }
  if (o.json) {
    nlohmann::json j;
    j["machine"] = cpu_model();
    j["runs"] = o.runs;
    j["cap_seconds"] = o.cap_seconds;
    for (const auto& s : sum)
      j["sizes"].push_back({{"parts", s.parts},
                            {"method", std::string(to_string(s.method))},
                            {"runs", s.runs},
                            {"valid_runs", s.reached},
                            {"constraints", s.constraints},
                            {"episodes_to_valid", s.episodes_valid},
                            {"ms_to_valid", s.ms_valid},
                            {"ms_to_stable", s.ms_stable},
                            {"top_states", s.top_states},
                            {"table_mib", s.table_mib},
                            {"us_per_episode", s.us_episode},
                            {"count", s.count_kind},
                            {"count_ms", s.count_ms},
                            // the names of docs/performance.md's limits
                            {"advice_latency_ms", s.ms_valid},
                            {"repl_startup_ms", s.repl.startup_ms},
                            {"repl_answer_ms", s.repl.max_ms},
                            {"repl_answer_median_ms", s.repl.median_ms},
                            {"repl_answers", s.repl.answers},
                            {"repl_lines", s.repl.lines},
                            {"repl_lines_ms", s.repl.each_ms},
                            {"count_seconds", s.count_ms / 1e3},
                            {"count_kind", s.count_kind},
                            {"peak_rss_mib", s.peak_rss_mib}});
    j["peak_rss_mib"] = peak_rss_mib();
    io.out << j.dump() << "\n";
  } else if (o.csv != "-") {
    fmt::print(io.out, "generated assemblies, {} advice constraints per part, medians of {} runs (cap {} s per run)\n",
               o.advice, o.runs, o.cap_seconds);
    fmt::print(io.out, "{:>5} {:>9} {:>11} {:>6} {:>9} {:>10} {:>10} {:>10} {:>10} {:>9} {:>17} {:>10} {:>10} {:>9}\n", "parts",
               "method", "constraints", "valid", "episodes", "ms valid", "ms stable", "states", "table MiB", "us/ep",
               "count ms", "REPL start", "answer max", "peak MiB");
    for (const auto& s : sum)
      fmt::print(io.out, "{:>5} {:>9} {:>11} {:>6} {:>9} {:>10.3f} {:>10.3f} {:>10} {:>10.3f} {:>9.3f} {:>8.1f} {:<8} {:>7.1f} ms {:>7.1f} ms {:>9.1f}\n",
                 s.parts, to_string(s.method), s.constraints, fmt::format("{}/{}", s.reached, s.runs), s.episodes_valid,
                 s.ms_valid, s.ms_stable, s.top_states, s.table_mib, s.us_episode, s.count_ms, s.count_kind,
                 s.repl.startup_ms, s.repl.max_ms, s.peak_rss_mib);
    fmt::print(io.out, "peak RSS {:.1f} MiB\n", peak_rss_mib());
  }
  if (!o.plot.empty()) {
    if (!run_gnuplot(scale_gnuplot(o.csv, o.plot, *methods), o.plot, io)) return 1;
    if (!o.json) fmt::print(io.out, "plot: {} (script {}.gp)\n", o.plot, o.plot);
  }
  return 0;
}

}  // namespace heed::cli
