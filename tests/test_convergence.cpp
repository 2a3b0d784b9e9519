// Convergence and long-run stability on Cranfield with fixed seeds (not timed).
#include <gtest/gtest.h>

#include "heed/constraints.hpp"
#include "heed/costs.hpp"
#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"
#include "learn/rng.hpp"
#include "support/test_support.hpp"

namespace heed::learn {
namespace {

constexpr std::uint64_t kSeed = 2019;

/// Share of 30 runs whose greedy plan is valid after every episode from `from` to `until`.
double share_valid_from(Method m, int from, int until) {
  const Assembly as = test::builtin("cranfield");
  int ok = 0;
  for (std::uint64_t r = 0; r < 30; ++r) {
    Learner l(as, {}, m, run_seed(kSeed, r));
    l.set_constraints(reference_constraints(as));
    bool all = true;
    for (int e = 1; e <= until; ++e) {
      l.train_episode();
      if (e >= from && !l.greedy_summary().valid()) all = false;
    }
    ok += all ? 1 : 0;
  }
  return ok / 30.0;
}

TEST(Convergence, IrlPbrsWithin50Episodes) {
  EXPECT_GE(share_valid_from(Method::IrlPbrs, 50, 60), 0.9) << "seed " << kSeed;
}

TEST(Convergence, ImprovedWithin2Episodes) {
  EXPECT_GE(share_valid_from(Method::Improved, 2, 10), 0.9) << "seed " << kSeed;
}

TEST(Convergence, ImprovedAdaptsToAnyConsistentAdviceWithin2Episodes) {
  const Assembly as = test::builtin("cranfield");
  KnowledgeBase kb(as);
  // A sequence of advice: end with plate2 reversed orders of pegs etc.; each step must be
  // violation-free within 2 episodes of the change.
  std::vector<std::vector<Predicate>> advice = {
      {First{0}},
      {Before{6, 2}, Before{6, 3}},      // shaft before the round pegs
      {SetBefore{PartSet{}.with(8), PartSet{}.with(4).with(5)}},  // lever before square pegs
      {Last{1}},
  };
  Learner l(as, {}, Method::Improved, kSeed);
  for (const auto& a : advice) {
    const AddResult r = kb.add("advice", a);
    ASSERT_TRUE(r.ok);
    l.set_constraints(kb);
    l.train_episode();
    l.train_episode();
    const Plan p = l.greedy_plan();
    EXPECT_TRUE(p.valid()) << "seed " << kSeed << " after " << kb.active().size() << " advice";
    EXPECT_TRUE(p.shortest);
  }
}

TEST(Convergence, ViolationFreePlansStayViolationFreeFor20000Episodes) {
  const Assembly as = test::builtin("cranfield");
  for (Method m : {Method::IrlPbrs, Method::Improved}) {
    for (std::uint64_t r = 0; r < 3; ++r) {
      Learner l(as, {}, m, run_seed(kSeed, r));
      l.set_constraints(reference_constraints(as));
      std::uint64_t first_valid = 0;
      for (std::uint64_t e = 1; e <= 20000 + first_valid; ++e) {
        l.train_episode();
        if (first_valid == 0 && l.greedy_summary().valid()) first_valid = e;
        if (first_valid == 0 && e > 200) break;
      }
      ASSERT_GT(first_valid, 0U) << to_string(m) << " run " << r << " seed " << kSeed;
      // The learner's own streak counter checked the greedy plan after every episode.
      EXPECT_GE(l.stable_episodes(), 20000U) << to_string(m) << " run " << r << " seed " << kSeed;
      const Plan p = l.greedy_plan();
      EXPECT_TRUE(p.valid());
      EXPECT_TRUE(p.shortest);
      EXPECT_EQ(p.parts, as.reference);
    }
  }
}

TEST(Convergence, FinishedSetPotentialIsOnlyTransient) {
  // The paper-literal potential over the finished set telescopes away (docs/learning.md):
  // the preference for the valid plan decays. This documents the measurement, in short.
  const Assembly as = test::builtin("cranfield");
  Hyperparameters h;
  h.sticky_violations = false;
  int invalid_at_end = 0;
  for (std::uint64_t r = 0; r < 3; ++r) {
    Learner l(as, h, Method::IrlPbrs, run_seed(kSeed, r));
    l.set_constraints(reference_constraints(as));
    for (int e = 0; e < 20000; ++e) l.train_episode();
    invalid_at_end += l.greedy_plan().valid() ? 0 : 1;
  }
  EXPECT_GE(invalid_at_end, 2) << "seed " << kSeed;
}


// With costs whose figures are only estimates (each run's cell draws its durations within 30%
// of them), the improved method measures the cell and plans again: within 200 episodes the
// greedy plan is within 1% of the optimum for the true durations, in every run.
TEST(Convergence, CostsImprovedFindsTheTrueOptimumFromEstimates) {
  Assembly as = test::builtin("cranfield-cell");
  as.costs.noise = 0.3;
  for (std::uint64_t r = 0; r < 10; ++r) {
    Learner l(as, {}, Method::Improved, run_seed(kSeed, r));
    std::vector<PartSet> before(as.size());
    for (auto [b, af] : as.physical) before[af].insert(b);
    const Optimum truth = optimal_sequence(l.true_costs(), before, {});
    ASSERT_TRUE(truth.exact());
    for (int e = 0; e < 200; ++e) l.train_episode();
    const Plan p = l.greedy_plan();
    ASSERT_TRUE(p.valid()) << "run " << r;
    EXPECT_LE(p.seconds, 1.01 * truth.seconds) << "run " << r;
  }
}

}  // namespace
}  // namespace heed::learn
