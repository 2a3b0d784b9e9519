// heed bench --ask (issue 23): simulated workers with a hidden target answer Heed's
// questions truthfully; the rows say how many questions each kind of target needs, beside
// the information-theoretic bound and a naive questioner (docs/performance.md, "Asking").
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <cmath>
#include <numeric>
#include <random>

#include "bench.hpp"
#include "common.hpp"
#include "grammar/translator.hpp"
#include "heed/asking.hpp"
#include "heed/counting.hpp"
#include "heed/generate.hpp"
#include "repl/replay.hpp"

namespace heed::cli {

namespace {

/// A hidden target: the closure of the order the worker has in mind (a total order, or a
/// partial one whose free pairs the worker calls "either way").
using Target = std::vector<PartSet>;

struct Asked {
  std::size_t questions = 0;
  std::vector<double> choose_ms;  ///< the time each choice took
};

/// The worker's answer to "must a go on before b?", applied to the state.
void apply_answer(AskState& s, const Target& t, PartIndex a, PartIndex b) {
  if (t[b].contains(a) || t[a].contains(b)) {
    std::vector<PartSet> pred = s.closure;
    if (t[b].contains(a)) pred[b].insert(a);
    else pred[a].insert(b);
    s.closure = transitive_closure(pred);
  } else {
    s.free[a].insert(b);
    s.free[b].insert(a);
  }
}

/// The worker's answer to "does the order among these parts matter at all?".
void apply_set_answer(AskState& s, const Target& t, const SetQuestion& q) {
  bool matters = false;
  q.parts.for_each([&](std::size_t b) { matters = matters || t[b].intersects(q.parts); });
  if (matters) {
    s.matter.push_back(q.parts);
    return;
  }
  q.parts.for_each([&](std::size_t a) { s.free[a] = s.free[a] | (q.parts - PartSet{}.with(a)); });
}

/// Heed's questions until no pair is open; the shares are counted again only when an answer
/// changed the relation ("either way" does not). The free rate, as the REPL's, is the share
/// of "either way" among the answers to pair questions, once there is one.
Asked ask_until_done(AskState s, const Target& t) {
  Asked out;
  std::optional<PairShares> shares;
  std::vector<PartSet> counted_for;
  std::size_t pair_answers = 0, free_answers = 0;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    s.free_rate = free_rate_of(free_answers, pair_answers);
    std::optional<PairQuestion> q;
    if (s.free_rate <= 0 && !demonstrated_pairs(s).empty()) {
      q = choose_question(s);
    } else {
      if (!shares || counted_for != s.closure) {
        if (open_pairs(s).empty()) break;
        shares = pair_shares(s.closure);
        counted_for = s.closure;
      }
      q = choose_question(s, *shares);
    }
    const auto set = q ? choose_set_question(s, *q) : std::nullopt;
    out.choose_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (!q) break;
    ++out.questions;
    if (set) {
      apply_set_answer(s, t, *set);
      continue;
    }
    ++pair_answers;
    free_answers += t[q->b].contains(q->a) || t[q->a].contains(q->b) ? 0 : 1;
    apply_answer(s, t, q->a, q->b);
  }
  return out;
}

/// The naive questioner: the pairs in index order, each asked unless settled by then.
std::size_t naive_questions(AskState s, const Target& t) {
  std::size_t n = 0;
  for (PartIndex a = 0; a < s.closure.size(); ++a)
    for (PartIndex b = static_cast<PartIndex>(a + 1); b < s.closure.size(); ++b)
      if (!s.closure[b].contains(a) && !s.closure[a].contains(b) && !s.free[a].contains(b) && !interchangeable(s, a, b)) {
        ++n;
        apply_answer(s, t, a, b);
      }
  return n;
}

/// About what a questioner who knew the target would need: a pair question for each covering
/// pair of the target that the start lacks (transitivity never gives a covering pair, and
/// only a pair question gives an order), and a question for each set of a greedy cover of
/// the target's free pairs (those not interchangeable) by sets unordered in the target.
std::size_t oracle_questions(const AskState& s, const Target& t) {
  const std::size_t n = t.size();
  std::size_t covers = 0;
  for (std::size_t b = 0; b < n; ++b)
    t[b].for_each([&](std::size_t a) {
      bool between = false;
      t[b].for_each([&](std::size_t c) { between = between || t[c].contains(a); });
      covers += between || s.closure[b].contains(a) ? 0 : 1;
    });
  std::vector<PartSet> unordered(n), left(n);  // left: the free pairs not covered yet
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      if (a != b && !t[b].contains(a) && !t[a].contains(b)) {
        unordered[a].insert(b);
        if (!interchangeable(s, a, b) && !s.free[a].contains(b)) left[a].insert(b);
      }
  std::size_t sets = 0;
  for (;;) {
    std::size_t seed = n, degree = 0;
    for (std::size_t a = 0; a < n; ++a)
      if (left[a].size() > degree) degree = left[a].size(), seed = a;
    if (seed == n) return covers + sets;
    PartSet set = PartSet{}.with(seed), can = unordered[seed];
    for (;;) {  // add the part unordered with all of the set that covers most pairs left
      std::size_t best = n, gain = 0;
      can.for_each([&](std::size_t y) {
        if (const std::size_t g = (left[y] & set).size(); best == n || g > gain) best = y, gain = g;
      });
      if (best == n) break;
      set.insert(best);
      can = can & unordered[best];
    }
    set.for_each([&](std::size_t a) { left[a] = left[a] - set; });
    ++sets;
  }
}

/// log2 of the sequences that differ in more than a swap of identical parts the physics
/// cannot tell apart: what a questioner that never asks about those pairs needs at least.
double distinct_bits(const AskState& s, double bits) {
  std::vector<bool> counted(s.closure.size(), false);
  for (const PartSet& c : s.identical)
    c.for_each([&](std::size_t a) {
      if (counted[a]) return;
      std::size_t same = 0;
      c.for_each([&](std::size_t b) {
        if (!counted[b] && (a == b || interchangeable(s, a, b))) counted[b] = true, ++same;
      });
      for (std::size_t k = 2; k <= same; ++k) bits -= std::log2(static_cast<double>(k));
    });
  return bits;
}

/// The closure of a sequence.
Target chain_of(const std::vector<PartIndex>& seq, std::size_t parts) {
  Target t(parts);
  PartSet seen;
  for (PartIndex x : seq) {
    t[x] = seen;
    seen.insert(x);
  }
  return t;
}

std::size_t chain_steps(std::size_t parts) { return 20 * parts * parts * parts + 1000; }

struct Row {
  std::string assembly, target, of;  ///< of: the kind of target a demos row starts from
  std::size_t parts = 0;
  std::vector<double> questions, naive, oracle;
  std::vector<double> choose_ms;
  double bound_bits = 0, distinct_bits = 0;
};

nlohmann::json row_json(const Row& r) {
  const auto mean = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
  std::vector<double> ms = r.choose_ms;
  std::sort(ms.begin(), ms.end());
  const double qmean = mean(r.questions), nmean = mean(r.naive);
  return {{"assembly", r.assembly},
          {"parts", r.parts},
          {"target", r.target},
          {"of", r.of},
          {"targets", r.questions.size()},
          {"questions_mean", qmean},
          {"questions_max", r.questions.empty() ? 0.0 : *std::max_element(r.questions.begin(), r.questions.end())},
          {"bound_bits", r.bound_bits},
          {"ratio_to_bound", r.bound_bits > 0 ? qmean / r.bound_bits : 0.0},
          {"distinct_bits", r.distinct_bits},
          {"ratio_to_distinct", r.distinct_bits > 0 ? qmean / r.distinct_bits : 0.0},
          {"oracle_mean", mean(r.oracle)},
          {"naive_mean", nmean},
          {"ratio_to_naive", nmean > 0 ? qmean / nmean : 0.0},
          {"choose_ms_median", ms.empty() ? 0.0 : ms[ms.size() / 2]},
          {"choose_ms_max", ms.empty() ? 0.0 : ms.back()}};
}

/// One kind of target on one assembly: each target asked from the physics alone, and after
/// one and after three demonstrations drawn from the target's sequences.
void play(const std::string& name, const Assembly& assembly, const std::vector<PartSet>& physics,
          const std::vector<Target>& targets, const std::string& kind, std::uint64_t seed, std::vector<Row>& rows) {
  const std::size_t n = physics.size();
  AskState start;
  start.closure = physics;
  start.free.assign(n, PartSet{});
  describe_parts(start, assembly);
  const SequenceCount e = count_sequences(physics);
  const double bits = e.log10 * std::log2(10.0), distinct = distinct_bits(start, bits);
  Row plain{name, kind, kind, n, {}, {}, {}, {}, bits, distinct}, one{name, "demos1", kind, n, {}, {}, {}, {}, bits, distinct},
      three{name, "demos3", kind, n, {}, {}, {}, {}, bits, distinct};
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Target& t = targets[i];
    const std::size_t naive = naive_questions(start, t);
    const Asked asked = ask_until_done(start, t);
    plain.questions.push_back(static_cast<double>(asked.questions));
    plain.naive.push_back(static_cast<double>(naive));
    plain.oracle.push_back(static_cast<double>(oracle_questions(start, t)));
    plain.choose_ms.insert(plain.choose_ms.end(), asked.choose_ms.begin(), asked.choose_ms.end());
    std::vector<std::vector<PartIndex>> demos;
    for (int d = 0; d < 3; ++d) {
      demos.push_back(random_sequence(t, seed * 1000 + i * 3 + static_cast<std::uint64_t>(d), chain_steps(n)));
      if (d == 1) continue;
      AskState shown = start;
      shown.candidates = common_order(n, demos);
      shown.free = demonstrated_free(n, demos);
      const Asked after = ask_until_done(shown, t);
      Row& row = d == 0 ? one : three;
      row.questions.push_back(static_cast<double>(after.questions));
      row.naive.push_back(static_cast<double>(naive));
      row.oracle.push_back(static_cast<double>(oracle_questions(shown, t)));
      row.choose_ms.insert(row.choose_ms.end(), after.choose_ms.begin(), after.choose_ms.end());
    }
  }
  rows.push_back(std::move(plain));
  rows.push_back(std::move(one));
  rows.push_back(std::move(three));
}

/// The advice in force at the end of a transcript, with the physics, as a target.
Target transcript_target(const Assembly& a, const char* transcript) {
  KnowledgeBase kb(a);
  heed::Dialogue dialogue(a);
  auto lines = repl::parse_transcript(transcript, "participant");
  if (lines)
    for (const auto& l : *lines) give_advice(dialogue, kb, l.sentence);
  return transitive_closure(kb.predecessors(true, true));
}

/// Random partial orders: the physics and generated advice from a worker who knows one
/// random valid sequence (generate_advice: mostly between near positions).
std::vector<Target> partial_targets(const Assembly& a, const std::vector<PartSet>& physics, std::size_t count,
                                    std::uint64_t seed) {
  std::vector<Target> out;
  for (std::size_t i = 0; i < count; ++i) {
    Assembly with = a;
    with.reference = random_sequence(physics, seed * 7919 + i, chain_steps(a.size()));
    AdviceOptions ao;
    ao.per_part = 1.0;
    ao.seed = seed + i;
    std::vector<PartSet> pred = physics;
    if (auto advice = generate_advice(with, ao))
      for (const auto& c : *advice) pred[c.after].insert(c.before);
    out.push_back(transitive_closure(pred));
  }
  return out;
}

/// The time of the first question at `parts` generated parts (the physics only), median of five.
nlohmann::json speed_row(std::size_t parts, std::uint64_t seed) {
  std::vector<double> ms;
  for (std::uint64_t s = 0; s < 5; ++s) {
    GenerateOptions g;
    g.parts = parts;
    g.seed = seed + s;
    auto a = generate_assembly(g);
    if (!a) continue;
    AskState st;
    st.closure = transitive_closure(KnowledgeBase(*a).predecessors(false, true));
    st.free.assign(parts, PartSet{});
    const auto start = std::chrono::steady_clock::now();
    (void)choose_question(st);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return {{"assembly", fmt::format("generated-{}", parts)}, {"parts", parts}, {"target", "first_question"},
          {"targets", ms.size()}, {"choose_ms_median", ms.empty() ? 0.0 : ms[ms.size() / 2]},
          {"choose_ms_max", ms.empty() ? 0.0 : ms.back()}};
}

}  // namespace

int run_ask_bench(const BenchOptions& o, Io& io) {
  const auto sizes = parse_sizes(o.ask_sizes);
  if (!sizes) {
    fmt::print(io.err, "heed: --ask-sizes must be a comma-separated list of part counts, not '{}'\n", o.ask_sizes);
    return 2;
  }
  std::vector<Row> rows;
  const Assembly cranfield = *load_assembly("cranfield");
  std::vector<std::pair<std::string, Assembly>> assemblies{{"cranfield", cranfield}};
  for (std::size_t parts : *sizes) {
    GenerateOptions g;
    g.parts = parts;
    g.seed = o.seed;
    auto a = generate_assembly(g);
    if (!a) {
      fmt::print(io.err, "heed: {}\n", a.error().message);
      return 2;
    }
    assemblies.emplace_back(fmt::format("generated-{}", parts), std::move(a).value());
  }
  for (const auto& [name, a] : assemblies) {
    const auto physics = transitive_closure(KnowledgeBase(a).predecessors(false, true));
    std::vector<Target> total;
    for (std::uint32_t i = 0; i < o.targets; ++i)
      total.push_back(chain_of(random_sequence(physics, o.seed * 104729 + i, chain_steps(a.size())), a.size()));
    play(name, a, physics, total, "total", o.seed, rows);
    std::vector<Target> partial;
    if (name == "cranfield") {
      partial = {transcript_target(a, kParticipant2), transcript_target(a, kParticipant5)};
    } else {
      partial = partial_targets(a, physics, o.partial_targets, o.seed);
    }
    play(name, a, physics, partial, "partial", o.seed, rows);
  }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows) out.push_back(row_json(r));
  out.push_back(speed_row(60, o.seed));
  out.push_back(speed_row(9, o.seed));
  if (!o.csv.empty()) {  // one line per row, for docs/ask.svg.gp
    std::ofstream csv(o.csv, std::ios::binary | std::ios::trunc);
    csv << "assembly,parts,target,of,targets,questions_mean,questions_max,bound_bits,naive_mean,choose_ms_median,"
           "distinct_bits,oracle_mean\n";
    for (const auto& j : out)
      if (j.contains("questions_mean"))
        csv << fmt::format("{},{},{},{},{},{:.3f},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f}\n", j["assembly"].get<std::string>(),
                           j["parts"].get<std::size_t>(), j["target"].get<std::string>(), j["of"].get<std::string>(),
                           j["targets"].get<std::size_t>(), j["questions_mean"].get<double>(),
                           j["questions_max"].get<double>(), j["bound_bits"].get<double>(),
                           j["naive_mean"].get<double>(), j["choose_ms_median"].get<double>(),
                           j["distinct_bits"].get<double>(), j["oracle_mean"].get<double>());
    if (!csv) {
      fmt::print(io.err, "heed: {}: cannot write the file\n", o.csv);
      return 1;
    }
  }
  if (o.json) {
    fmt::print(io.out, "{}\n", out.dump());
    return 0;
  }
  fmt::print(io.out, "{:<14} {:>5} {:<16} {:>7} {:>9} {:>7} {:>8} {:>7} {:>8} {:>8} {:>9}\n", "assembly", "parts", "target",
             "targets", "questions", "max", "bound", "ratio", "naive", "oracle", "ms/choice");
  for (const auto& j : out) {
    if (j["target"] == "first_question") {
      fmt::print(io.out, "{:<14} {:>5} {:<16} {:>7} {:>9} {:>7} {:>8} {:>7} {:>8} {:>8} {:>9.2f}\n", j["assembly"].get<std::string>(),
                 j["parts"].get<std::size_t>(), "first question", j["targets"].get<std::size_t>(), "", "", "", "", "", "",
                 j["choose_ms_median"].get<double>());
      continue;
    }
    fmt::print(io.out, "{:<14} {:>5} {:<16} {:>7} {:>9.2f} {:>7.0f} {:>8.2f} {:>7.3f} {:>8.2f} {:>8.2f} {:>9.2f}\n",
               j["assembly"].get<std::string>(), j["parts"].get<std::size_t>(),
               j["target"] == j["of"] ? j["target"].get<std::string>() : fmt::format("{} ({})", j["target"].get<std::string>(), j["of"].get<std::string>()),
               j["targets"].get<std::size_t>(), j["questions_mean"].get<double>(), j["questions_max"].get<double>(),
               j["bound_bits"].get<double>(), j["ratio_to_bound"].get<double>(), j["naive_mean"].get<double>(),
               j["oracle_mean"].get<double>(), j["choose_ms_median"].get<double>());
  }
  return 0;
}

}  // namespace heed::cli
