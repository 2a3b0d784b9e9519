#include "heed/learn/schedule.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "heed/costs.hpp"
#include "heed/learn/learner.hpp"
#include "rng.hpp"

namespace heed::learn {

Expected<ScheduleResult> run_schedule(const Assembly& assembly, const std::vector<ScheduledAdvice>& schedule,
                                      const ScheduleConfig& cfg) {
  auto bad = [](std::string m) { return Diagnostic{"", 0, 0, std::move(m)}; };
  if (cfg.runs == 0) return bad("--runs must be at least 1");
  if (cfg.episodes == 0) return bad("--episodes must be at least 1");
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (schedule[i].episode >= cfg.episodes)
      return bad(fmt::format("advice at episode {} is past the last episode ({})", schedule[i].episode, cfg.episodes - 1));
    if (i > 0 && schedule[i].episode < schedule[i - 1].episode) return bad("advice must be in episode order");
  }
  if (auto probe = Learner::create(assembly, cfg.hyper, cfg.method, 0); !probe) return probe.error();

  const std::size_t E = cfg.episodes;
  std::vector<std::vector<std::uint32_t>> violations(cfg.runs, std::vector<std::uint32_t>(E)),
      greedy(cfg.runs, std::vector<std::uint32_t>(E)), interactions(cfg.runs, std::vector<std::uint32_t>(E));
  std::vector<std::vector<std::uint8_t>> valid(cfg.runs, std::vector<std::uint8_t>(E)), clean(cfg.runs, std::vector<std::uint8_t>(E));
  const bool costed = assembly.costs.present;
  std::vector<std::vector<double>> gap(costed ? cfg.runs : 0, std::vector<double>(E, 1.0));
  // The optimum under each entry of the schedule, per run (each run may draw its own cell).
  std::vector<std::vector<Optimum>> optima(costed ? cfg.runs : 0);
  auto optimum_under = [&](const Learner& l, const std::vector<Constraint>& cs) {
    std::vector<PartSet> before(assembly.size());
    for (auto [b, af] : assembly.physical) before[af].insert(b);
    std::vector<Constraint> soft;
    for (const Constraint& c : cs) {
      if (c.level != Constraint::Level::Part) continue;
      if (c.soft) soft.push_back(c);
      else before[c.after].insert(c.before);
    }
    OptimumOptions o;
    o.weight = cfg.hyper.weight;
    return optimal_sequence(l.true_costs(), before, soft, o);
  };
  std::atomic<std::size_t> next{0}, done{0};
  auto worker = [&] {
    for (std::size_t run = next++; run < cfg.runs; run = next++) {
      Learner l(assembly, cfg.hyper, cfg.method, run_seed(cfg.seed, run));
      std::size_t k = 0;
      for (std::uint32_t e = 0; e < E; ++e) {
        // all advice stamped with this episode enters before it; the last one is in force
        bool changed = false;
        while (k < schedule.size() && schedule[k].episode == e) {
          ++k;
          changed = true;
        }
        if (changed) {
          l.set_constraints(schedule[k - 1].constraints);
          if (costed) optima[run].push_back(optimum_under(l, schedule[k - 1].constraints));
        }
        const EpisodeStats s = l.train_episode();
        const PlanSummary g = l.greedy_summary();
        if (costed && !optima[run].empty() && optima[run].back().exact() && g.valid()) {
          const double best = optima[run].back().objective;
          gap[run][e] = std::min(1.0, std::max(0.0, (g.seconds + g.penalty - best) / best));
        }
        violations[run][e] = s.violations;
        interactions[run][e] = s.interactions;
        clean[run][e] = s.violations == 0 ? 1 : 0;
        greedy[run][e] = g.violations;
        valid[run][e] = g.valid() ? 1 : 0;
      }
      ++done;
    }
  };
  const std::size_t nthreads = std::max<std::size_t>(1, std::min<std::size_t>(cfg.threads, cfg.runs));
  std::vector<std::thread> pool;
  for (std::size_t i = 0; i < nthreads; ++i) pool.emplace_back(worker);
  if (cfg.progress) {
    while (done.load() < cfg.runs) {
      cfg.progress(done.load(), cfg.runs);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    cfg.progress(cfg.runs, cfg.runs);
  }
  for (auto& t : pool) t.join();

  ScheduleResult r;
  const double n = static_cast<double>(cfg.runs);
  auto mean_std = [&](const std::vector<std::vector<std::uint32_t>>& v, std::size_t e, std::vector<double>& means,
                      std::vector<double>* sds) {
    double sum = 0;
    for (std::size_t run = 0; run < cfg.runs; ++run) sum += v[run][e];
    const double mean = sum / n;
    means.push_back(mean);
    if (sds == nullptr) return;
    double q = 0;
    for (std::size_t run = 0; run < cfg.runs; ++run) q += (v[run][e] - mean) * (v[run][e] - mean);
    sds->push_back(std::sqrt(q / n));
  };
  for (std::size_t e = 0; e < E; ++e) {
    mean_std(violations, e, r.violations_mean, &r.violations_std);
    mean_std(greedy, e, r.greedy_mean, &r.greedy_std);
    mean_std(interactions, e, r.interactions_mean, nullptr);
    double ok = 0, cl = 0;
    for (std::size_t run = 0; run < cfg.runs; ++run) {
      ok += valid[run][e];
      cl += clean[run][e];
    }
    r.valid_share.push_back(ok / n);
    r.clean_share.push_back(cl / n);
    if (costed) {
      double within = 0, sum = 0;
      for (std::size_t run = 0; run < cfg.runs; ++run) {
        within += gap[run][e] <= kOptimalWithin ? 1 : 0;
        sum += gap[run][e];
      }
      r.optimal_share.push_back(within / n);
      r.gap_mean.push_back(sum / n);
    }
  }
  r.costed = costed;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    ScheduleResult::PerAdvice a;
    a.episode = schedule[i].episode;
    const std::size_t end = i + 1 < schedule.size() ? schedule[i + 1].episode : E;
    if (i + 1 < schedule.size()) a.episodes_until_next = static_cast<std::uint32_t>(end - a.episode);
    a.superseded = end == a.episode;
    // the first episode from which the share stays >= 90% until the next advice
    std::optional<std::size_t> from;
    for (std::size_t e = end; e-- > a.episode;) {
      if (r.valid_share[e] < 0.9) break;
      from = e;
    }
    // converged_after counts the episodes trained after the advice: 1 when the greedy plan
    // after the first episode is already valid.
    if (from) a.converged_after = static_cast<std::uint32_t>(*from - a.episode + 1);
    if (costed) {
      std::optional<std::size_t> opt_from;
      for (std::size_t e = end; e-- > a.episode;) {
        if (r.optimal_share[e] < 0.9) break;
        opt_from = e;
      }
      if (opt_from) a.optimal_after = static_cast<std::uint32_t>(*opt_from - a.episode + 1);
      // Entries stamped with the same episode reach the learner as one (the last of them).
      std::size_t group = 0;
      for (std::size_t j = 0; j < i; ++j) group += schedule[j + 1].episode != schedule[j].episode ? 1 : 0;
      if (!optima.empty() && group < optima[0].size() && optima[0][group].exact())
        a.optimum_seconds = optima[0][group].seconds;  // run 0's cell
    }
    r.advice.push_back(a);
  }
  return r;
}

}  // namespace heed::learn
