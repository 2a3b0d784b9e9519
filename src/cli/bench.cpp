// heed bench: the user-facing speed figures (docs/performance.md): training
// episodes per second and nanoseconds per primitive step on one core after convergence,
// advice-to-valid-plan latency, peak memory. The --scale study is in bench_scale.cpp, the
// timers in metrics.cpp.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>

#include "bench.hpp"
#include "common.hpp"
#include "grammar/translator.hpp"
#include "heed/gnuplot.hpp"
#include "heed/input_file.hpp"
#include "heed/constraints.hpp"
#include "heed/count_json.hpp"
#include "heed/counting.hpp"
#include "heed/generate.hpp"
#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"
#include "metrics.hpp"
#include "repl/replay.hpp"

namespace heed::cli {

namespace {

/// The advice a benchmark trains with: the reference chain when the assembly has a complete
/// reference order (Cranfield: the paper's 8 constraints), else nothing to stand on.
Expected<std::vector<Constraint>> full_advice(const Assembly& a) {
  if (a.reference.size() == a.size() && a.size() > 1) return learn::reference_constraints(a);
  return Diagnostic{a.source, 0, 0, fmt::format("{} has no reference order to advise with", a.name)};
}

// ---- throughput ---------------------------------------------------------------------------
struct Throughput {
  learn::Method method = learn::Method::Improved;
  std::uint64_t converged_after = 0;  ///< episodes until converged(kStable)
  std::vector<double> eps_cpu, eps_wall, ns_step, trainer_eps;  ///< one per repetition
  std::uint64_t episodes = 0, steps = 0;
};

/// Trains to convergence, then measures `reps` repetitions of about `seconds / reps` each:
/// train_episode() alone, and the trainer's loop (train_episode() + greedy_summary()).
Expected<Throughput> measure_throughput(const Assembly& a, learn::Method m, const std::vector<Constraint>& advice,
                                        const BenchOptions& o) {
  auto made = learn::Learner::create(a, {}, m, o.seed);
  if (!made) return made.error();
  learn::Learner& l = *made;
  l.set_constraints(advice);
  Throughput t;
  t.method = m;
  while (!l.converged(kStable) && l.episodes() < 200'000) l.train_episode();
  t.converged_after = l.episodes();
  for (int e = 0; e < 2000; ++e) l.train_episode();  // warm caches and branch predictors
  const double slice = o.seconds / static_cast<double>(o.repetitions);
  constexpr int kBatch = 256;
  for (std::uint32_t r = 0; r < o.repetitions; ++r) {
    std::uint64_t episodes = 0, steps = 0;
    const double c0 = thread_cpu_seconds();
    const auto w0 = Clock::now();
    do {
      for (int i = 0; i < kBatch; ++i) steps += l.train_episode().steps;
      episodes += kBatch;
    } while (thread_cpu_seconds() - c0 < 0.5 * slice);
    const double cpu = thread_cpu_seconds() - c0, wall = seconds_since(w0);
    t.eps_cpu.push_back(static_cast<double>(episodes) / cpu);
    t.eps_wall.push_back(static_cast<double>(episodes) / wall);
    t.ns_step.push_back(1e9 * cpu / static_cast<double>(steps));
    t.episodes += episodes;
    t.steps += steps;
    // the trainer's loop: every episode is followed by the allocation-free plan summary
    std::uint64_t n = 0, sink = 0;
    const double c1 = thread_cpu_seconds();
    do {
      for (int i = 0; i < kBatch; ++i) {
        l.train_episode();
        sink += l.greedy_summary().signature;
      }
      n += kBatch;
    } while (thread_cpu_seconds() - c1 < 0.5 * slice);
    t.trainer_eps.push_back(static_cast<double>(n) / (thread_cpu_seconds() - c1) + static_cast<double>(sink & 0));
  }
  return t;
}

// ---- advice latency -----------------------------------------------------------------------
struct LatencyStep {
  std::string dialogue, sentence;
  std::uint64_t run = 0;
  double ms = 0.0;               ///< sentence in -> violation-free greedy plan
  std::uint64_t episodes = 0;    ///< training episodes in between
  bool reached = false;
};

/// After advice: trains as the REPL's trainer does (one episode, then the plan summary; the
/// full plan rebuilt when its signature changed) until the greedy plan is valid.
template <class Add>
Expected<LatencyStep> advice_step(learn::Learner& l, KnowledgeBase& kb, Add&& add) {
  LatencyStep st;
  const auto t0 = Clock::now();
  if (auto d = add(kb)) return *d;
  l.set_constraints(kb);
  learn::Plan plan = l.greedy_plan();
  std::uint64_t signature = l.greedy_summary().signature;
  while (st.episodes < kBudget) {
    l.train_episode();
    ++st.episodes;
    const auto summary = l.greedy_summary();
    if (summary.signature != signature) {
      signature = summary.signature;
      plan = l.greedy_plan();
    }
    if (summary.valid()) {
      st.reached = true;
      break;
    }
  }
  st.ms = 1e3 * seconds_since(t0);
  // then the trainer goes on until the plan is stable, and idles (not timed)
  const std::uint64_t end = l.episodes() + kBudget;
  while (!l.converged(kStable) && l.episodes() < end) l.train_episode();
  return st;
}

struct Dialogue {
  std::string name;
  std::vector<std::string> sentences;  ///< empty: generated advice, one constraint per step
};

Expected<std::vector<LatencyStep>> measure_latency(const Assembly& a, const std::vector<Dialogue>& dialogues,
                                                   const std::vector<Constraint>& generated, const BenchOptions& o) {
  std::vector<LatencyStep> steps;
  const Translator translator(a);  // built once, as the REPL does at start-up
  for (const Dialogue& d : dialogues) {
    for (std::uint32_t r = 0; r < o.repetitions; ++r) {
      auto made = learn::Learner::create(a, {}, learn::Method::Improved, o.seed + r);
      if (!made) return made.error();
      KnowledgeBase kb(a);
      auto record = [&](Expected<LatencyStep> st, const std::string& what) -> std::optional<Diagnostic> {
        if (!st) return st.error();
        st->dialogue = d.name;
        st->sentence = what;
        st->run = r;
        steps.push_back(*st);
        return std::nullopt;
      };
      if (!d.sentences.empty()) {
        for (const std::string& s : d.sentences) {
          auto st = advice_step(*made, kb, [&](KnowledgeBase& k) -> std::optional<Diagnostic> {
            const AdviceOutcome out = give_advice(translator, k, s);
            if (!out.ok()) return Diagnostic{d.name, 0, 0, fmt::format("'{}' was not accepted: {}", s, out.message())};
            return std::nullopt;
          });
          if (auto e = record(std::move(st), s)) return *e;
        }
      } else {
        for (const Constraint& c : generated) {
          auto st = advice_step(*made, kb, [&](KnowledgeBase& k) -> std::optional<Diagnostic> {
            const AddResult res = k.add("generated", {Before{c.before, c.after}}, c.weight);
            if (!res.ok) return Diagnostic{d.name, 0, 0, "generated advice was refused"};
            return std::nullopt;
          });
          if (auto e = record(std::move(st), fmt::format("{} before {}", a.parts[c.before].id, a.parts[c.after].id))) return *e;
        }
      }
    }
  }
  return steps;
}

// ---- the default figures --------------------------------------------------------------------
int run_bench(const BenchOptions& o, Io& io) {
  if (!(o.seconds > 0.0) || o.repetitions == 0) {
    fmt::print(io.err, "heed: --seconds and --repetitions must be positive\n");
    return 2;
  }
  if (o.scale) return run_scale(o, io);
  if (o.ask) return run_ask_bench(o, io);
  auto loaded = load_or_report(o.assembly, io);
  if (!loaded) return 2;
  const Assembly& a = *loaded;
  auto advice = full_advice(a);
  if (!advice) {
    fmt::print(io.err, "heed: {}\n", advice.error().message);
    return 2;
  }
  // dialogues: --transcript files, else the paper's on Cranfield, else generated advice
  std::vector<Dialogue> dialogues;
  auto add_transcript = [&](const std::string& name, const std::string& text) -> bool {
    auto lines = repl::parse_transcript(text, name);
    if (!lines) {
      fmt::print(io.err, "{}\n", format_as(lines.error()));
      return false;
    }
    Dialogue d{name, {}};
    for (auto& l : *lines) d.sentences.push_back(l.sentence);
    dialogues.push_back(std::move(d));
    return true;
  };
  for (const std::string& path : o.transcripts) {
    auto text = read_input_file(path, kTranscriptFile);
    if (!text) {
      fmt::print(io.err, "heed: {}\n", format_as(text.error()));
      return 2;
    }
    if (!add_transcript(path, *text)) return 2;
  }
  std::vector<Constraint> generated;
  if (dialogues.empty() && a.name == "cranfield") {
    if (!add_transcript("participant 2", kParticipant2) || !add_transcript("participant 5", kParticipant5)) return 1;
  } else if (dialogues.empty()) {
    auto g = generate_advice(a, {.per_part = o.advice, .seed = o.seed});
    if (!g) {
      fmt::print(io.err, "heed: {}\n", g.error().message);
      return 2;
    }
    generated = std::move(*g);
    dialogues.push_back({"generated advice", {}});
  }

  std::vector<Throughput> tp;
  for (learn::Method m : {learn::Method::Improved, learn::Method::IrlPbrs}) {
    auto t = measure_throughput(a, m, *advice, o);
    if (!t) {
      fmt::print(io.err, "heed: {}\n", t.error().message);
      return 1;
    }
    tp.push_back(std::move(*t));
  }
  auto steps = measure_latency(a, dialogues, generated, o);
  if (!steps) {
    fmt::print(io.err, "heed: {}\n", format_as(steps.error()));
    return 1;
  }
  std::vector<double> ms, eps;
  std::size_t reached = 0;
  for (const auto& s : *steps) {
    ms.push_back(s.ms);
    eps.push_back(static_cast<double>(s.episodes));
    reached += s.reached ? 1 : 0;
  }
  const double rss = peak_rss_mib();
  const Throughput& main = tp.front();

  if (o.json) {
    nlohmann::json j;
    j["assembly"] = a.name;
    j["machine"] = cpu_model();
    j["method"] = std::string(to_string(main.method));
    j["repetitions"] = o.repetitions;
    j["episodes_per_second"] = median(main.eps_cpu);
    j["ns_per_step"] = median(main.ns_step);
    j["episodes_per_second_wall"] = median(main.eps_wall);
    j["trainer_episodes_per_second"] = median(main.trainer_eps);
    j["advice_latency_ms"] = median(ms);
    j["advice_latency_max_ms"] = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
    j["advice_episodes_median"] = median(eps);
    j["advice_steps"] = steps->size();
    j["advice_steps_valid"] = reached;
    j["peak_rss_mib"] = rss;
    for (const auto& t : tp)
      j["methods"][std::string(to_string(t.method))] = {{"episodes_per_second", median(t.eps_cpu)},
                                                         {"ns_per_step", median(t.ns_step)},
                                                         {"episodes_per_second_wall", median(t.eps_wall)},
                                                         {"trainer_episodes_per_second", median(t.trainer_eps)},
                                                         {"converged_after_episodes", t.converged_after}};
    for (const auto& d : dialogues) j["dialogues"].push_back(d.name);
    io.out << j.dump() << "\n";
    return 0;
  }
  fmt::print(io.out, "heed bench: {} on {} (one core; medians of {} repetitions)\n", a.name, cpu_model(), o.repetitions);
  for (const auto& t : tp)
    fmt::print(io.out,
               "  {:<9} {:>12.0f} training episodes/s ({:.1f} ns per primitive step; {:.0f}/s wall clock; {:.0f}/s with the "
               "trainer's plan check), converged after {} episodes\n",
               to_string(t.method), median(t.eps_cpu), median(t.ns_step), median(t.eps_wall), median(t.trainer_eps),
               t.converged_after);
  std::string names;
  for (const auto& d : dialogues) names += (names.empty() ? "" : ", ") + d.name;
  fmt::print(io.out,
             "  advice to a violation-free greedy plan (improved): median {:.3f} ms, max {:.3f} ms, median {} episodes, "
             "over {} advice steps ({}; {} reached a valid plan)\n",
             median(ms), ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end()), median(eps), steps->size(), names,
             reached);
  fmt::print(io.out, "  peak RSS {:.1f} MiB\n", rss);
  return 0;
}

}  // namespace

Runner register_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  add_assembly_option(app, o->assembly);
  app.add_flag("--json", o->json, "Print one JSON object");
  add_number(app, "--seconds", o->seconds, "CPU seconds per method for the throughput measurement", 0.01, 3600.0)
      ->capture_default_str();
  add_number(app, "--repetitions", o->repetitions, "Repetitions (throughput) and runs per dialogue (latency); medians",
             1U, 1000U)
      ->capture_default_str();
  add_number(app, "--seed", o->seed, "Seed of the learners and of generated advice", std::uint64_t{0}, UINT64_MAX)
      ->capture_default_str();
  app.add_option("--transcript", o->transcripts,
                 "Advice latency over this transcript's sentences (repeatable; default on Cranfield: the paper's "
                 "participants 2 and 5; elsewhere: generated advice, one constraint per step)");
  add_number(app, "--advice", o->advice, "Generated advice constraints per part", 0.0, 64.0)->capture_default_str();
  app.add_flag("--ask", o->ask, "Questions asked of simulated workers until the advice is their target (--targets, --ask-sizes)");
  add_number(app, "--targets", o->targets, "With --ask: total orders per assembly", 1U, 100'000U)->capture_default_str();
  add_number(app, "--partial-targets", o->partial_targets, "With --ask: random partial orders per generated assembly", 1U, 100'000U)
      ->capture_default_str();
  app.add_option("--ask-sizes", o->ask_sizes, "With --ask: generated assemblies' part counts, beside Cranfield")->capture_default_str();
  app.add_flag("--scale", o->scale, "Scaling study on generated assemblies (--sizes, --runs, --csv, --plot)");
  app.add_option("--sizes", o->sizes, fmt::format("With --scale: part counts, each between 2 and {}", kMaxParts))
      ->capture_default_str();
  app.add_option("--methods", o->methods, "With --scale: irl-pbrs and/or improved")->capture_default_str();
  add_number(app, "--runs", o->runs, "With --scale: seeded runs per size", 1U, 100'000U)->capture_default_str();
  add_number(app, "--cap", o->cap_seconds, "With --scale: seconds before a run counts as not converging", 0.01, 86400.0)
      ->capture_default_str();
  app.add_option("--csv", o->csv, "With --scale: write one row per run to FILE ('-': stdout)");
  app.add_option("--plot", o->plot, "With --scale: plot time and table memory against parts into FILE.svg or FILE.png");
  return [o](Io& io) { return run_bench(*o, io); };
}

}  // namespace heed::cli
