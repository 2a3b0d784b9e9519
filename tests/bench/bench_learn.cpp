// Microbenchmarks of the learner's hot paths on Cranfield (issue 7): one training episode and
// one greedy rollout, after convergence, on one core.
#include <benchmark/benchmark.h>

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
  for (auto _ : state) benchmark::DoNotOptimize(l.greedy_summary());
  state.SetLabel(std::string(heed::learn::to_string(l.method())));
}
BENCHMARK(BM_GreedyRollout)->Arg(0)->Arg(3);

void BM_GreedyPlan(benchmark::State& state) {
  auto l = converged(heed::learn::Method::Improved);
  for (auto _ : state) benchmark::DoNotOptimize(l.greedy_plan());
}
BENCHMARK(BM_GreedyPlan);

}  // namespace

BENCHMARK_MAIN();
