// Microbenchmarks of the learner's hot paths on Cranfield: one training episode and
// one greedy rollout, after convergence, on one core.
#include <benchmark/benchmark.h>

#include "heed/generate.hpp"
#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"

namespace {

heed::learn::Learner converged(heed::learn::Method m) {
  auto as = heed::load_assembly("cranfield");
  if (!as) throw std::runtime_error(as.error().message);
  heed::learn::Learner l(*as, {}, m, 1);
  l.set_constraints(heed::learn::reference_constraints(*as));
  for (int e = 0; e < 2000; ++e) l.train_episode();
  return l;
}

void BM_TrainEpisode(benchmark::State& state) {
  auto l = converged(static_cast<heed::learn::Method>(state.range(0)));
  std::uint64_t steps = 0;
  for (auto _ : state) {
    auto s = l.train_episode();
    steps += s.steps;
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(heed::learn::to_string(l.method())));
}
BENCHMARK(BM_TrainEpisode)->Arg(0)->Arg(3);  // irl-pbrs, improved

void BM_GreedyRollout(benchmark::State& state) {
  auto l = converged(static_cast<heed::learn::Method>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(l.greedy_rollout());
  state.SetLabel(std::string(heed::learn::to_string(l.method())));
}
BENCHMARK(BM_GreedyRollout)->Arg(0)->Arg(3);

/// greedy_summary() after a training episode that changed no value: the cached rollout.
void BM_GreedySummaryCached(benchmark::State& state) {
  auto l = converged(heed::learn::Method::Improved);
  for (auto _ : state) benchmark::DoNotOptimize(l.greedy_summary());
}
BENCHMARK(BM_GreedySummaryCached);

void BM_GreedyPlan(benchmark::State& state) {
  auto l = converged(heed::learn::Method::Improved);
  for (auto _ : state) benchmark::DoNotOptimize(l.greedy_plan());
}
BENCHMARK(BM_GreedyPlan);

/// The REPL trainer's loop body: one episode, then the allocation-free plan summary.
void BM_TrainerStep(benchmark::State& state) {
  auto l = converged(heed::learn::Method::Improved);
  for (auto _ : state) {
    l.train_episode();
    benchmark::DoNotOptimize(l.greedy_summary());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TrainerStep);

/// New advice reaching the learner: compile the potential, reset counts (Cranfield, improved).
void BM_SetConstraints(benchmark::State& state) {
  auto l = converged(heed::learn::Method::Improved);
  const auto cs = l.constraints();
  for (auto _ : state) l.set_constraints(cs);
}
BENCHMARK(BM_SetConstraints);

/// One training episode after convergence on a generated assembly of N parts with generated
/// advice (hashed top-level table beyond 12 parts).
void BM_TrainEpisodeGenerated(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  auto a = heed::generate_assembly({.parts = n, .kinds = std::min<std::size_t>(n, 8), .seed = 1});
  if (!a) throw std::runtime_error(a.error().message);
  auto advice = heed::generate_advice(*a);
  if (!advice) throw std::runtime_error(advice.error().message);
  heed::learn::Learner l(*a, {}, static_cast<heed::learn::Method>(state.range(1)), 1);
  l.set_constraints(*advice);
  while (!l.converged(20) && l.episodes() < 100000) l.train_episode();
  std::uint64_t steps = 0;
  for (auto _ : state) steps += l.train_episode().steps;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(heed::learn::to_string(l.method())));
}
BENCHMARK(BM_TrainEpisodeGenerated)->Args({40, 3})->Args({80, 3})->Args({80, 0})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
