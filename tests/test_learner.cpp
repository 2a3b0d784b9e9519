// The Learner (learn/learner.hpp, the agent in learn/agent.hpp): exact MAXQ-0 updates with
// dynamic PBRS on a two-part assembly, computed by hand; the learner's contract (validation,
// determinism, persistence, re-advice, restoring a checkpoint); and its hot-path caches,
// which change no result: the cached greedy summary equals a fresh rollout after every
// episode, and the O(1) newly-violated weight equals the sum in list order.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <vector>

#include "heed/costs.hpp"
#include "heed/generate.hpp"
#include "heed/learn/environment.hpp"
#include "heed/learn/learner.hpp"
#include "learn/rng.hpp"
#include "heed/potential.hpp"
#include "support/test_support.hpp"

namespace heed::learn {
namespace {

// Parts A (index 0) and B (index 1), both with recipe [Grasp, Release]; advice before(B, A).
Assembly two_parts() {
  Assembly as;
  as.name = "two";
  as.source = "test";
  as.parts.resize(2);
  as.parts[0].id = "A";
  as.parts[1].id = "B";
  for (auto& p : as.parts) p.recipe = {Action::Grasp, Action::Release};
  as.reference = {1, 0};
  return as;
}

Constraint before(PartIndex a, PartIndex b) {
  Constraint c;
  c.before = a;
  c.after = b;
  return c;
}

constexpr std::size_t G = 0, T = 1, P = 2, Am = 3, R = 4;  // Action enum order
constexpr std::size_t kS0 = 0, kS1 = 1;                     // low states: default, after Grasp
double low_q(const LearnerState& s, std::size_t low, std::size_t a) { return s.low_values[low * 5 + a]; }
std::uint32_t low_n(const LearnerState& s, std::size_t low, std::size_t a) { return s.low_counts[low * 5 + a]; }
// Dense top table: slot = bits of the finished set ({} = 0, {A} = 1, {B} = 2).
double root_c(const LearnerState& s, std::size_t slot, std::size_t t) { return s.top_values[slot * 2 + t]; }

TEST(Learner, ExactUpdatesByHand) {
  Hyperparameters h;
  h.epsilon = 0.0;  // greedy, so the run is the one computed below
  h.omega = 1.0;    // alpha = 1/n
  h.gamma = 1.0;
  h.weight = 10.0;
  auto made = Learner::create(two_parts(), h, Method::IrlPbrs, 1);
  ASSERT_TRUE(made) << made.error().message;
  Learner& l = *made;
  l.set_constraints(std::vector<Constraint>{before(1, 0)});
  ASSERT_TRUE(l.dense());
  // Initial values: Manipulate's Q = 0; C(root, s, t) = neutral completion = the optimal
  // return of the other unfinished parts: each part is worth -(2 - 1) = -1, so
  // C({}, A) = C({}, B) = -1 and C({A}, B) = C({B}, A) = 0.
  LearnerState s = l.export_state();
  EXPECT_EQ(root_c(s, 0, 0), -1.0);
  EXPECT_EQ(root_c(s, 0, 1), -1.0);
  EXPECT_EQ(root_c(s, 1, 1), 0.0);

  // Episode 1. Root in {}: Q = V(Manip, s0) + C = 0 - 1 for both: tie -> A (declaration order).
  // Manipulate(A), all Q 0:
  //  s0: Grasp (first of G, P, A): applied. target = -1 + max Q(s1,.) = -1  -> Q(s0,G) = -1
  //  s1: Transport (first of T, P, A, R): wasted. target = -1 + 0 = -1    -> Q(s1,T) = -1
  //  s1: Position: wasted, target -1 + max(-1, 0, 0, 0) = -1               -> Q(s1,P) = -1
  //  s1: Assemble: wasted, target -1 + max(-1, -1, 0, 0) = -1              -> Q(s1,A) = -1
  //  s1: Release: applied, finishes: r = -1 + 1 = 0, V(finished) = 0        -> Q(s1,R) = 0
  //  Finishing A with B unfinished violates before(B, A): the record now holds it, so
  //  Phi({A}) = -10. Root: C({}, A) <- (Phi({A}) - Phi({})) + V(root, {A})
  //    = -10 + [V(Manip, s0) + C({A}, B)] = -10 + (max(-1, 0, 0) + 0) = -10.
  // Root in {A}: B. Manipulate(B):
  //  s0: Position (Q 0, G is -1): wasted, target -1 + max(-1, 0, 0) = -1    -> Q(s0,P) = -1
  //  s0: Assemble: wasted, target -1 + max(-1, -1, 0) = -1                   -> Q(s0,A) = -1
  //  s0: tie at -1 -> Grasp: applied, target -1 + max Q(s1,.) = -1 + 0 = -1;
  //      n = 2, alpha = 1/2: -1 + (-1 - -1)/2 = -1                           -> Q(s0,G) = -1
  //  s1: Release (0): finishes, target 0, n = 2                              -> Q(s1,R) = 0
  //  Root: C({A}, B) <- (Phi({A,B}) - Phi({A})) + 0 = (-10 - -10) + 0 = 0.
  // Steps 5 + 4 = 9. Violations: A's finishing step (record non-empty) and then every one of
  // B's 4 steps: 5. Return: A -1-1-1-1+0 = -4, B -1-1-1+0 = -3: -7.
  EpisodeStats e1 = l.train_episode();
  EXPECT_EQ(e1.steps, 9U);
  EXPECT_EQ(e1.violations, 5U);
  EXPECT_EQ(e1.ret, -7.0);
  EXPECT_TRUE(e1.complete);
  s = l.export_state();
  EXPECT_EQ(low_q(s, kS0, G), -1.0);
  EXPECT_EQ(low_n(s, kS0, G), 2U);
  EXPECT_EQ(low_q(s, kS0, P), -1.0);
  EXPECT_EQ(low_q(s, kS0, Am), -1.0);
  EXPECT_EQ(low_q(s, kS1, T), -1.0);
  EXPECT_EQ(low_q(s, kS1, P), -1.0);
  EXPECT_EQ(low_q(s, kS1, Am), -1.0);
  EXPECT_EQ(low_q(s, kS1, R), 0.0);
  EXPECT_EQ(low_n(s, kS1, R), 2U);
  EXPECT_EQ(root_c(s, 0, 0), -10.0);
  EXPECT_EQ(root_c(s, 0, 1), -1.0);
  EXPECT_EQ(root_c(s, 1, 1), 0.0);

  // The greedy plan now: in {}, Q(A) = -1 - 10 = -11 < Q(B) = -1 - 1 = -2 -> B; its
  // Manipulate picks Grasp (tie at -1, first) then Release (0); then A the same way.
  Plan plan = l.greedy_plan();
  EXPECT_EQ(plan.parts, (std::vector<PartIndex>{1, 0}));
  ASSERT_EQ(plan.actions.size(), 4U);
  EXPECT_EQ(plan.actions[0], std::make_pair(PartIndex{1}, Action::Grasp));
  EXPECT_EQ(plan.actions[1], std::make_pair(PartIndex{1}, Action::Release));
  EXPECT_TRUE(plan.valid());
  EXPECT_TRUE(plan.shortest);
  EXPECT_TRUE(plan.violated.empty());

  // Episode 2: B (Grasp: target -1 + 0 = -1, n = 3; Release: 0), root C({}, B) <- 0 +
  // V(root, {B}) = V(Manip, s0) + C({B}, A) = -1 + 0 = -1 (alpha 1, first visit); then A.
  EpisodeStats e2 = l.train_episode();
  EXPECT_EQ(e2.steps, 4U);
  EXPECT_EQ(e2.violations, 0U);
  EXPECT_EQ(e2.ret, -2.0);
  s = l.export_state();
  EXPECT_EQ(root_c(s, 0, 1), -1.0);
  EXPECT_EQ(root_c(s, 2, 0), 0.0);
  EXPECT_EQ(low_n(s, kS0, G), 4U);  // B's and A's Grasp
  EXPECT_EQ(l.episodes(), 2U);
  EXPECT_EQ(l.stable_episodes(), 2U);  // valid and unchanged after episodes 1 and 2
  EXPECT_TRUE(l.converged(2));
  EXPECT_FALSE(l.converged(3));
}

TEST(Learner, NewAdviceResetsCountsKeepsValues) {
  Hyperparameters h;
  h.epsilon = 0.0;
  Learner l(two_parts(), h, Method::IrlPbrs, 3);
  l.set_constraints(std::vector<Constraint>{before(1, 0)});
  l.train_episode();
  const LearnerState before_advice = l.export_state();
  l.set_constraints(std::vector<Constraint>{});
  const LearnerState after = l.export_state();
  EXPECT_EQ(after.top_values, before_advice.top_values);
  EXPECT_EQ(after.low_values, before_advice.low_values);
  for (auto n : after.top_counts) EXPECT_EQ(n, 0U);
  for (auto n : after.low_counts) EXPECT_EQ(n, 0U);
  EXPECT_FALSE(l.converged(1));
}

TEST(Learner, RestoreLearnerRebuildsACheckpointAndTakesUpLaterAdvice) {
  Hyperparameters h;
  h.epsilon = 0.0;
  const Assembly a = two_parts();
  const std::vector<Constraint> trained{before(1, 0)};
  Learner l(a, h, Method::IrlPbrs, 3);
  l.set_constraints(trained);
  l.train_episode();
  l.train_episode();
  const LearnerState stored = l.export_state();
  ASSERT_NE(stored.top_counts, std::vector<std::uint32_t>(stored.top_counts.size(), 0U));

  // The same advice (from other sentences: the source does not matter): counts kept.
  std::vector<Constraint> same = trained;
  same[0].source = 7;
  auto kept = restore_learner(a, Method::IrlPbrs, h, 3, &stored, trained, same, "s.heed");
  ASSERT_TRUE(kept) << kept.error().message;
  EXPECT_EQ(kept->episodes(), 2U);
  EXPECT_EQ(kept->export_state().top_counts, stored.top_counts);
  EXPECT_EQ(kept->export_state().low_counts, stored.low_counts);
  EXPECT_EQ(kept->export_state().rng, stored.rng);

  // Advice after the checkpoint: values kept, counts reset, the new constraints in force.
  const std::vector<Constraint> later{before(0, 1)};
  auto moved = restore_learner(a, Method::IrlPbrs, h, 3, &stored, trained, later, "s.heed");
  ASSERT_TRUE(moved) << moved.error().message;
  EXPECT_EQ(moved->constraints().size(), 1U);
  EXPECT_EQ(moved->constraints()[0].before, 0U);
  EXPECT_EQ(moved->export_state().top_values, stored.top_values);
  EXPECT_EQ(moved->export_state().top_counts, std::vector<std::uint32_t>(stored.top_counts.size(), 0U));

  // No checkpoint: a fresh learner on the current advice.
  auto fresh = restore_learner(a, Method::IrlPbrs, h, 3, nullptr, {}, later, "s.heed");
  ASSERT_TRUE(fresh);
  EXPECT_EQ(fresh->episodes(), 0U);
  EXPECT_EQ(fresh->constraints().size(), 1U);

  // Tables of another shape are refused, naming the file.
  LearnerState bad = stored;
  bad.top_values.pop_back();
  auto refused = restore_learner(a, Method::IrlPbrs, h, 3, &bad, trained, trained, "s.heed");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().source, "s.heed");
  EXPECT_EQ(refused.error().message.rfind("the stored fitness tables do not fit the learner: ", 0), 0U)
      << refused.error().message;
}

TEST(Learner, RejectsBadHyperparameters) {
  const Assembly as = test::builtin("cranfield");
  struct Case {
    Hyperparameters h;
    const char* needle;
  };
  std::vector<Case> cases;
  Hyperparameters h;
  h.omega = 0.4;
  cases.push_back({h, "omega must be in [0.5, 1]"});
  h = {};
  h.omega = 1.01;
  cases.push_back({h, "omega must be in [0.5, 1]"});
  h = {};
  h.gamma = 0.0;
  cases.push_back({h, "gamma must be in (0, 1]"});
  h = {};
  h.gamma = 1.5;
  cases.push_back({h, "gamma must be in (0, 1]"});
  h = {};
  h.epsilon = -0.1;
  cases.push_back({h, "epsilon must be in [0, 1]"});
  h = {};
  h.weight = 0.0;
  cases.push_back({h, "weight w must be positive"});
  h = {};
  h.feedback = -1.0;
  cases.push_back({h, "feedback penalty"});
  for (const auto& c : cases) {
    auto l = Learner::create(as, c.h, Method::IrlPbrs, 1);
    ASSERT_FALSE(l) << c.needle;
    EXPECT_NE(l.error().message.find(c.needle), std::string::npos) << l.error().message;
  }
  EXPECT_THROW(Learner(as, cases[0].h, Method::IrlPbrs, 1), std::invalid_argument);
  Learner ok(as, {}, Method::Improved, 1);
  EXPECT_TRUE(ok.set_epsilon(2.0).has_value());
  EXPECT_EQ(ok.hyperparameters().epsilon, 0.01);
  EXPECT_FALSE(ok.set_epsilon(0.05).has_value());
  EXPECT_EQ(ok.hyperparameters().epsilon, 0.05);
  EXPECT_TRUE(ok.set_omega(0.2).has_value());
  // The feedback baselines need the reference sequence.
  Assembly no_ref = as;
  no_ref.reference.clear();
  auto fb = Learner::create(no_ref, {}, Method::IrlFb, 1);
  ASSERT_FALSE(fb);
  EXPECT_NE(fb.error().message.find("reference sequence"), std::string::npos);
}

TEST(Learner, SameSeedSameRunAndPersistence) {
  const Assembly as = test::builtin("cranfield");
  for (Method m : kAllMethods) {
    const std::uint64_t seed = 42;
    Learner a(as, {}, m, seed), b(as, {}, m, seed);
    a.set_constraints(reference_constraints(as));
    b.set_constraints(reference_constraints(as));
    for (int e = 0; e < 30; ++e) {
      const EpisodeStats x = a.train_episode(), y = b.train_episode();
      ASSERT_EQ(x.steps, y.steps) << to_string(m) << " seed " << seed << " episode " << e;
      ASSERT_EQ(x.ret, y.ret);
    }
    // Export, import into a fresh learner, continue: identical to continuing the original.
    Learner c(as, {}, m, 999);
    c.set_constraints(reference_constraints(as));
    ASSERT_FALSE(c.import_state(a.export_state()).has_value()) << to_string(m);
    for (int e = 0; e < 20; ++e) {
      const EpisodeStats x = a.train_episode(), y = c.train_episode();
      ASSERT_EQ(x.steps, y.steps) << to_string(m) << " seed " << seed << " episode " << e;
      ASSERT_EQ(x.violations, y.violations);
    }
    EXPECT_EQ(a.export_state().top_values, c.export_state().top_values);
    EXPECT_EQ(a.greedy_plan().actions, c.greedy_plan().actions);
  }
  Learner x(as, {}, Method::IrlFb, 1);
  LearnerState wrong = x.export_state();
  wrong.parts = 3;
  EXPECT_TRUE(x.import_state(wrong).has_value());
}

// ---- costs: rewards are minus seconds, the state carries the tool in hand ----------------

/// The exact optimum under the physics and `advice` (all hard), in the learner's own cell.
Optimum optimum_for(const Learner& l, const Assembly& a, const std::vector<Constraint>& advice) {
  std::vector<PartSet> before(a.size());
  for (auto [b, af] : a.physical) before[af].insert(b);
  for (const Constraint& c : advice) before[c.after].insert(c.before);
  return optimal_sequence(l.true_costs(), before, {});
}

TEST(Learner, CostsImprovedPlansTheOptimumAtOnce) {
  const Assembly a = test::builtin("cranfield-cell");
  for (const auto& advice : {std::vector<Constraint>{}, reference_constraints(a),
                             std::vector<Constraint>{before(*a.find("lever"), *a.find("round_peg1"))}}) {
    Learner l(a, Hyperparameters{}, Method::Improved, 1);
    l.set_constraints(advice);
    const Optimum o = optimum_for(l, a, advice);
    ASSERT_TRUE(o.exact());
    l.train_episode();
    const Plan p = l.greedy_plan();
    ASSERT_TRUE(p.valid());
    EXPECT_NEAR(p.seconds, o.seconds, 1e-9);
    EXPECT_NEAR(l.true_costs().sequence_seconds(p.parts), p.seconds, 1e-9);
  }
}

TEST(Learner, CostsIrlPbrsLearnsTheOptimum) {
  const Assembly a = test::builtin("cranfield-cell");
  Learner l(a, Hyperparameters{}, Method::IrlPbrs, 3);
  const Optimum o = optimum_for(l, a, {});
  for (int e = 0; e < 20000; ++e) l.train_episode();
  const Plan p = l.greedy_plan();
  ASSERT_TRUE(p.valid());  // the physics holds: it is part of the cost-aware potential
  EXPECT_LE(p.seconds, 1.01 * o.seconds);
}

TEST(Learner, CostsHardAdviceOutweighsAnySaving) {
  // Advice against the time: the plates' vacuum gripper between the two round pegs.
  const Assembly a = test::builtin("cranfield-cell");
  const std::vector<Constraint> advice = {before(*a.find("round_peg1"), *a.find("spacer")),
                                          before(*a.find("spacer"), *a.find("round_peg2"))};
  for (Method m : {Method::Improved, Method::IrlPbrs}) {
    Learner l(a, Hyperparameters{}, m, 2);
    l.set_constraints(advice);
    for (int e = 0; e < (m == Method::Improved ? 1 : 20000); ++e) l.train_episode();
    const Plan p = l.greedy_plan();
    EXPECT_TRUE(p.valid()) << to_string(m);
    EXPECT_LE(p.seconds, 1.01 * optimum_for(l, a, advice).seconds) << to_string(m);
  }
}

// Issue 26, item 1: a learner that knows the physics plans what the cell can build from the
// first advice on; one that is told nothing (the paper's) meets the advice only, and its
// plan says which physical precedences it breaks.
TEST(Learner, KnownPhysicsShapesTheFirstPlan) {
  const Assembly a = test::builtin("cranfield");
  const std::vector<Constraint> first_plate1 = [&] {
    std::vector<Constraint> cs;
    for (PartIndex o = 0; o < a.size(); ++o)
      if (o != *a.find("plate1")) cs.push_back(before(*a.find("plate1"), o));
    return cs;
  }();
  for (Method m : {Method::Improved, Method::IrlPbrs}) {
    Hyperparameters known;
    known.physics_known = true;
    Learner l(a, known, m, 1);
    for (int e = 0; e < 20000 && !l.converged(20); ++e) l.train_episode();  // no advice yet
    ASSERT_TRUE(l.converged(20)) << to_string(m);
    EXPECT_TRUE(l.greedy_plan().buildable()) << to_string(m);
    l.set_constraints(first_plate1);
    for (int e = 0; e < 20000 && !l.converged(20); ++e) l.train_episode();
    const Plan p = l.greedy_plan();
    ASSERT_TRUE(p.buildable()) << to_string(m);
    EXPECT_EQ(p.parts.front(), *a.find("plate1"));
    EXPECT_EQ(p.parts.back(), *a.find("plate2")) << "plate2 is physically last";
    EXPECT_TRUE(p.physics_violated.empty());

    Learner told(a, Hyperparameters{}, m, 1);
    told.set_constraints(first_plate1);
    for (int e = 0; e < 20000 && !told.converged(20); ++e) told.train_episode();
    const Plan q = told.greedy_plan();
    ASSERT_TRUE(q.valid()) << to_string(m) << ": it meets the advice";
    EXPECT_FALSE(q.buildable()) << to_string(m) << ": but not the physics, which nobody told it";
    ASSERT_FALSE(q.physics_violated.empty());
    for (const Constraint& c : q.physics_violated) {
      const auto at = [&](PartIndex x) { return std::find(q.parts.begin(), q.parts.end(), x) - q.parts.begin(); };
      EXPECT_GT(at(c.before), at(c.after)) << describe(a, c) << " is listed, so the plan breaks it";
    }
  }
}

// Issue 26, item 2: a soft wish that costs more seconds than it weighs is traded for time; a
// plan that misses only such wishes is valid, and the trainer converges on it.
TEST(Learner, ATradedSoftWishIsAValidPlan) {
  const Assembly a = test::builtin("cranfield-cell");
  Constraint wish = before(*a.find("spacer"), *a.find("shaft"));
  wish.soft = true;
  wish.weight = kSoftWeight;
  Learner l(a, Hyperparameters{}, Method::Improved, 1);
  l.set_constraints(std::vector<Constraint>{wish});
  for (int e = 0; e < 5000 && !l.converged(20); ++e) l.train_episode();
  ASSERT_TRUE(l.converged(20));
  const Plan p = l.greedy_plan();
  EXPECT_GT(p.violations, 0U);
  EXPECT_TRUE(p.tradeoff_only);
  EXPECT_TRUE(p.valid());
  ASSERT_EQ(p.violated.size(), 1U);
  EXPECT_TRUE(p.violated.front().soft);
  EXPECT_TRUE(p.physics_violated.empty());
  // Hard advice is never traded: the same pair as hard advice is met.
  Constraint hard = wish;
  hard.soft = false;
  hard.weight = kDefaultWeight;
  l.set_constraints(std::vector<Constraint>{hard});
  for (int e = 0; e < 5000 && !l.converged(20); ++e) l.train_episode();
  const Plan q = l.greedy_plan();
  EXPECT_EQ(q.violations, 0U);
  EXPECT_FALSE(q.tradeoff_only);
  EXPECT_TRUE(q.valid());
}

TEST(Learner, CostsStateRoundTripsWithTheContext) {
  const Assembly a = test::builtin("cranfield-cell");
  Learner l(a, Hyperparameters{}, Method::IrlPbrs, 5);
  for (int e = 0; e < 300; ++e) l.train_episode();
  const LearnerState st = l.export_state();
  Learner back(a, Hyperparameters{}, Method::IrlPbrs, 5);
  ASSERT_FALSE(back.import_state(st));
  EXPECT_EQ(back.greedy_plan().parts, l.greedy_plan().parts);
  EXPECT_EQ(back.greedy_plan().seconds, l.greedy_plan().seconds);
  LearnerState bad = st;
  bad.top_keys[2] = 99;  // a context the cell does not have
  EXPECT_TRUE(back.import_state(bad));
}

TEST(Learner, CostsNeedGammaOne) {
  Hyperparameters h;
  h.gamma = 0.9;
  auto l = Learner::create(test::builtin("cranfield-cell"), h, Method::Improved, 1);
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().message.find("use gamma = 1"), std::string::npos);
}

TEST(Learner, CostsDrawTheCellFromTheSeed) {
  Assembly a = test::builtin("cranfield-cell");
  a.costs.noise = 0.2;
  const Learner l1(a, Hyperparameters{}, Method::Improved, 1), l2(a, Hyperparameters{}, Method::Improved, 2);
  EXPECT_EQ(l1.true_costs().manipulation(0), simulated_costs(a, 1).manipulation(0));
  EXPECT_NE(l1.true_costs().manipulation(0), l2.true_costs().manipulation(0));
}


}  // namespace
}  // namespace heed::learn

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
  EXPECT_EQ(a.seconds, b.seconds);
  EXPECT_EQ(a.penalty, b.penalty);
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

// With costs and failing insertions a value on the greedy path moves in nearly every episode,
// and the summary is kept when the plan's choices are still the greedy ones: it must still be
// the summary a fresh rollout gives, in every episode, for every method.
TEST(LearnerCache, SummaryEqualsRolloutAfterEveryEpisodeWithCosts) {
  const Assembly a = test::builtin("cranfield-cell");
  const auto full = learn::reference_constraints(a);
  const std::vector<Constraint> half(full.begin(), full.begin() + 3);
  for (Method m : learn::kAllMethods) {
    Learner l(a, {}, m, 5);
    l.set_constraints(half);
    for (int e = 0; e < 3000; ++e) {
      if (e == 1500) l.set_constraints(full);
      l.train_episode();
      expect_same(l.greedy_summary(), l.greedy_rollout());
      ASSERT_FALSE(::testing::Test::HasFailure()) << to_string(m) << " episode " << e;
    }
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
