// Microbenchmarks of heed_core's hot paths: evaluating the compiled potential,
// compiling it, counting sequences, generating advice.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <vector>

#include "heed/counting.hpp"
#include "heed/generate.hpp"
#include "heed/learn/environment.hpp"
#include "heed/potential.hpp"

namespace {

const heed::Assembly& cranfield() {
  static const heed::Assembly a = [] {
    auto as = heed::load_assembly("cranfield");
    if (!as) throw std::runtime_error(as.error().message);
    return *as;
  }();
  return a;
}

heed::Assembly generated(std::size_t n) {
  auto a = heed::generate_assembly({.parts = n, .kinds = std::min<std::size_t>(n, 8), .seed = 1});
  if (!a) throw std::runtime_error(a.error().message);
  return *a;
}

std::vector<heed::Constraint> advice(const heed::Assembly& a) {
  auto cs = heed::generate_advice(a);
  if (!cs) throw std::runtime_error(cs.error().message);
  return std::move(*cs);
}

/// The finished sets along the reference order (every prefix), as the learner meets them.
std::vector<heed::PartSet> prefixes(const heed::Assembly& a) {
  std::vector<heed::PartSet> out(1);
  for (auto p : a.reference) out.push_back(out.back().with(p));
  out.pop_back();
  return out;
}

/// newly_violated_weight() for every unfinished part of every prefix state (the improved
/// method's look-ahead of one episode): items = evaluations.
void BM_PotentialLookahead(benchmark::State& state) {
  const heed::Assembly a = state.range(0) == 0 ? cranfield() : generated(static_cast<std::size_t>(state.range(0)));
  const auto cs = state.range(0) == 0 ? heed::learn::reference_constraints(a) : advice(a);
  const heed::Potential pot(a, cs);
  const auto states = prefixes(a);
  const heed::PartSet all = heed::PartSet::first_n(a.size());
  std::int64_t n = 0;
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& f : states)
      (all - f).for_each([&](std::size_t x) {
        sum += pot.newly_violated_weight(f, static_cast<heed::PartIndex>(x));
        ++n;
      });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(n);
  state.SetLabel(state.range(0) == 0 ? "cranfield" : "generated");
}
BENCHMARK(BM_PotentialLookahead)->Arg(0)->Arg(40)->Arg(80);

/// Full evaluation phi(finished) over the prefix states: items = evaluations.
void BM_PotentialPhi(benchmark::State& state) {
  const heed::Assembly& a = cranfield();
  const heed::Potential pot(a, heed::learn::reference_constraints(a));
  const auto states = prefixes(a);
  for (auto _ : state)
    for (const auto& f : states) benchmark::DoNotOptimize(pot.phi(f));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * states.size()));
}
BENCHMARK(BM_PotentialPhi);

/// Compiling the potential from the constraints (part of every set_constraints()).
void BM_PotentialCompile(benchmark::State& state) {
  const heed::Assembly a = state.range(0) == 0 ? cranfield() : generated(static_cast<std::size_t>(state.range(0)));
  const auto cs = state.range(0) == 0 ? heed::learn::reference_constraints(a) : advice(a);
  for (auto _ : state) benchmark::DoNotOptimize(heed::Potential(a, cs));
}
BENCHMARK(BM_PotentialCompile)->Arg(0)->Arg(80);

/// count_sequences(): Cranfield with its physical precedence only (the REPL's first count),
/// and generated assemblies of N parts with the generated advice only.
void BM_CountSequences(benchmark::State& state) {
  if (state.range(0) == 0) {
    const heed::KnowledgeBase kb(cranfield());
    for (auto _ : state) benchmark::DoNotOptimize(heed::count_sequences(kb, true));
    state.SetLabel("cranfield, physical");
    return;
  }
  const auto a = generated(static_cast<std::size_t>(state.range(0)));
  std::vector<heed::PartSet> pred(a.size());
  for (const auto& c : advice(a)) pred[c.after].insert(c.before);
  heed::SequenceCount last;
  for (auto _ : state) benchmark::DoNotOptimize(last = heed::count_sequences(pred));
  state.SetLabel(last.exact() ? "generated advice, exact" : "generated advice, not exact");
}
BENCHMARK(BM_CountSequences)->Arg(0)->Arg(12)->Arg(20)->Arg(40)->Unit(benchmark::kMicrosecond);

void BM_GenerateAdvice(benchmark::State& state) {
  const auto a = generated(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(advice(a));
}
BENCHMARK(BM_GenerateAdvice)->Arg(80);

}  // namespace

BENCHMARK_MAIN();
