// The learner's hot-path caches change no result: the cached greedy summary equals a fresh
// rollout after every episode, and the O(1) newly-violated weight equals the sum in list order.
#include <gtest/gtest.h>

#include <bit>
#include <vector>

#include "heed/generate.hpp"
#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"
#include "heed/potential.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

using learn::Learner;
using learn::Method;

void expect_same(const learn::PlanSummary& a, const learn::PlanSummary& b) {
  EXPECT_EQ(a.signature, b.signature);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.violations, b.violations);
  EXPECT_EQ(a.complete, b.complete);
  EXPECT_EQ(a.shortest, b.shortest);
}

TEST(LearnerCache, SummaryEqualsRolloutAfterEveryEpisode) {
  const Assembly a = test::builtin("cranfield");
  const auto full = learn::reference_constraints(a);
  const std::vector<Constraint> half(full.begin(), full.begin() + 4);
  for (Method m : learn::kAllMethods) {
    Learner l(a, {}, m, 3);
    expect_same(l.greedy_summary(), l.greedy_rollout());
    l.set_constraints(half);
    for (int e = 0; e < 400; ++e) {
      if (e == 150) l.set_constraints(full);
      if (e == 300) {
        ASSERT_FALSE(l.set_epsilon(0.3));
      }
      l.train_episode();
      expect_same(l.greedy_summary(), l.greedy_rollout());
      ASSERT_FALSE(::testing::Test::HasFailure()) << to_string(m) << " episode " << e;
    }
    // a copy restored from the exported state agrees as well
    Learner k(a, {}, m, 9);
    k.set_constraints(full);
    ASSERT_FALSE(k.import_state(l.export_state()));
    expect_same(k.greedy_summary(), l.greedy_rollout());
  }
}

TEST(LearnerCache, FastNewlyViolatedWeightIsBitIdentical) {
  const Assembly a = *generate_assembly({.parts = 30, .kinds = 5, .seed = 4});
  auto base = *generate_advice(a, {.per_part = 3.0, .seed = 2});
  // uniform weights (fast path), non-dyadic soft weights, mixed weights and a duplicate (list walk)
  std::vector<std::vector<Constraint>> sets{base, base, base, base};
  for (auto& c : sets[1]) c.weight = 0.1;
  for (std::size_t i = 0; i < sets[2].size(); ++i) sets[2][i].weight = i % 3 == 0 ? kSoftWeight : 1.0;
  sets[3].push_back(sets[3].front());
  for (const auto& cs : sets) {
    const Potential pot(a, cs);
    PartSet f;
    for (std::size_t k = 0; k <= a.size(); ++k) {
      for (std::size_t x = 0; x < a.size(); ++x) {
        if (f.contains(x)) continue;
        double w = 0.0;
        std::size_t n = 0;
        for (const auto& c : cs)
          if (c.after == x && !f.contains(c.before)) {
            w += c.weight;
            ++n;
          }
        EXPECT_EQ(std::bit_cast<std::uint64_t>(pot.newly_violated_weight(f, static_cast<PartIndex>(x))),
                  std::bit_cast<std::uint64_t>(w));
        EXPECT_EQ(pot.newly_violated(f, static_cast<PartIndex>(x)), n);
      }
      if (k < a.size()) f.insert(a.reference[k]);
    }
  }
}

}  // namespace
}  // namespace heed
