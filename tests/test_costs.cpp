// The cost model and the exact optimum (heed/costs.hpp): hand-computed optima on tiny
// instances, and the dynamic programme against brute force on generated assemblies.
#include "heed/costs.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "heed/generate.hpp"

#include "support/test_support.hpp"

namespace heed {
namespace {

Assembly parse(std::string_view text) {
  auto a = parse_assembly(text, "tiny.toml");
  if (!a) throw std::runtime_error(format_as(a.error()));
  return *a;
}

// Three parts, 1 s per action (5 s a part), a tool change of 10 s, no travel: a and c share a
// tool, b needs another.
constexpr std::string_view kTools = R"(
[costs]
durations = { grasp = 1, transport = 1, position = 1, assemble = 1, release = 1 }
tool_change = 10
[[part]]
id = "a"
colour = "red"
name = "peg"
tool = "x"
[[part]]
id = "b"
colour = "blue"
name = "box"
tool = "y"
[[part]]
id = "c"
colour = "green"
name = "pin"
tool = "x"
)";

// Two parts, only Assemble takes time (2 s); a's feeder is 5 m from home, b's at home, 1 m/s;
// a's insertion fails half the time (4 s expected).
constexpr std::string_view kTravel = R"(
[costs]
durations = { grasp = 0, transport = 0, position = 0, assemble = 2, release = 0 }
speed = 1
home = [0, 0]
[[part]]
id = "a"
colour = "red"
name = "peg"
feeder = [3, 4]
failure = 0.5
[[part]]
id = "b"
colour = "blue"
name = "box"
feeder = [0, 0]
)";

std::vector<PartSet> no_precedence(std::size_t n) { return std::vector<PartSet>(n); }

TEST(Costs, ModelOfTheTinyCells) {
  const CostModel t(parse(kTools));
  ASSERT_TRUE(t.present());
  EXPECT_EQ(t.contexts(), 3u);  // start, tool x, tool y (no feeders: all at [0, 0])
  EXPECT_EQ(t.manipulation(0), 5.0);
  EXPECT_EQ(t.setup(0, 1), 0.0);                     // the first tool is free
  EXPECT_EQ(t.setup(t.context_after(0), 1), 10.0);   // x -> y
  EXPECT_EQ(t.setup(t.context_after(0), 2), 0.0);    // x -> x
  EXPECT_EQ(t.sequence_seconds({0, 1, 2}), 35.0);
  EXPECT_EQ(t.sequence_seconds({0, 2, 1}), 25.0);

  const CostModel v(parse(kTravel));
  EXPECT_EQ(v.manipulation(0), 4.0);  // 2 s / (1 - 0.5)
  EXPECT_EQ(v.manipulation(1), 2.0);
  EXPECT_EQ(v.setup(0, 0), 5.0);
  EXPECT_EQ(v.sequence_seconds({0, 1}), 16.0);  // 5 + 4, back 5 + 2
  EXPECT_EQ(v.sequence_seconds({1, 0}), 11.0);  // 0 + 2, then 5 + 4

  EXPECT_FALSE(CostModel(test::builtin("cranfield")).present());
}

TEST(Costs, OptimumOfThreePartsWithTwoTools) {
  const CostModel m(parse(kTools));
  Optimum o = optimal_sequence(m, no_precedence(3), {});
  ASSERT_TRUE(o.exact());
  EXPECT_EQ(o.seconds, 25.0);
  EXPECT_EQ(o.objective, 25.0);
  EXPECT_EQ(o.sequence, (std::vector<PartIndex>{0, 2, 1}));  // a, c (same tool), b
  // b before c: a b c takes 35 s; b a c and b c a 25 s; the lowest index first: b a c.
  std::vector<PartSet> before(3);
  before[2].insert(1);
  o = optimal_sequence(m, before, {});
  EXPECT_EQ(o.seconds, 25.0);
  EXPECT_EQ(o.sequence, (std::vector<PartIndex>{1, 0, 2}));
  // b before a and a before c: b a c, one change.
  before = std::vector<PartSet>(3);
  before[0].insert(1);
  before[2].insert(0);
  o = optimal_sequence(m, before, {});
  EXPECT_EQ(o.seconds, 25.0);
  EXPECT_EQ(o.sequence, (std::vector<PartIndex>{1, 0, 2}));
  // a before b before c: two changes, 35 s, the only order.
  before = std::vector<PartSet>(3);
  before[1].insert(0);
  before[2].insert(1);
  o = optimal_sequence(m, before, {});
  EXPECT_EQ(o.seconds, 35.0);
  EXPECT_EQ(o.sequence, (std::vector<PartIndex>{0, 1, 2}));
}

TEST(Costs, OptimumWithTravelFailuresAndASoftWish) {
  const CostModel m(parse(kTravel));
  Optimum o = optimal_sequence(m, no_precedence(2), {});
  EXPECT_EQ(o.seconds, 11.0);
  EXPECT_EQ(o.sequence, (std::vector<PartIndex>{1, 0}));
  // "preferably a before b" (weight 0.25) costs 2.5 s when missed: b a (11 + 2.5) still wins.
  Constraint wish;
  wish.before = 0;
  wish.after = 1;
  wish.soft = true;
  wish.weight = kSoftWeight;
  o = optimal_sequence(m, no_precedence(2), {wish});
  EXPECT_EQ(o.objective, 13.5);
  EXPECT_EQ(o.seconds, 11.0);
  EXPECT_EQ(o.sequence, (std::vector<PartIndex>{1, 0}));
  // At weight 1 (10 s) the wish wins: a b, 16 s.
  wish.weight = 1.0;
  o = optimal_sequence(m, no_precedence(2), {wish});
  EXPECT_EQ(o.objective, 16.0);
  EXPECT_EQ(o.sequence, (std::vector<PartIndex>{0, 1}));
  EXPECT_EQ(soft_penalty({1, 0}, {wish}, 10.0), 10.0);
  EXPECT_EQ(soft_penalty({0, 1}, {wish}, 10.0), 0.0);
}

TEST(Costs, OverTheBudgetSaysSo) {
  const CostModel m(parse(kTools));
  OptimumOptions o;
  o.max_states = 5;  // 8 downsets x 3 contexts are needed
  const Optimum r = optimal_sequence(m, no_precedence(3), {}, o);
  EXPECT_EQ(r.kind, Optimum::Kind::OverBudget);
  EXPECT_TRUE(r.sequence.empty());
  EXPECT_EQ(optimal_sequence(CostModel(test::builtin("cranfield")), no_precedence(9), {}).kind, Optimum::Kind::NoCosts);
}

TEST(Costs, DescribesTheGap) {
  Optimum o;
  o.kind = Optimum::Kind::Exact;
  o.seconds = o.objective = 42.5;
  EXPECT_EQ(describe_seconds(42.5, &o, 42.5), "42.5 s, optimal");
  EXPECT_EQ(describe_seconds(44.0, &o, 44.0), "44.0 s, 3.5% above the optimum 42.5 s");
  EXPECT_EQ(describe_seconds(44.0, nullptr, 44.0), "44.0 s");
}

/// Every order that meets `before`, by brute force.
double brute_force(const CostModel& m, const std::vector<PartSet>& before) {
  std::vector<PartIndex> order(m.parts());
  std::iota(order.begin(), order.end(), PartIndex{0});
  double best = 1e300;
  do {
    PartSet done;
    bool ok = true;
    for (PartIndex t : order) {
      ok = ok && before[t].subset_of(done);
      done.insert(t);
    }
    if (ok) best = std::min(best, m.sequence_seconds(order));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(Costs, OptimumEqualsBruteForceOnGeneratedCells) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    GenerateOptions g;
    g.parts = 7;
    g.kinds = 4;
    g.seed = seed;
    g.relations_per_part = 0.5;
    g.costs = true;
    auto a = generate_assembly(g);
    ASSERT_TRUE(a);
    // Through the file format, as a user would load it.
    const Assembly loaded = parse(to_toml(*a));
    const CostModel m(loaded);
    std::vector<PartSet> before(loaded.size());
    for (auto [b, af] : loaded.physical) before[af].insert(b);
    const Optimum o = optimal_sequence(m, before, {});
    ASSERT_TRUE(o.exact());
    EXPECT_NEAR(o.seconds, brute_force(m, before), 1e-9) << "seed " << seed;
    EXPECT_NEAR(m.sequence_seconds(o.sequence), o.seconds, 1e-12);
  }
}

TEST(Costs, DrawnCellsAreSeededAndAround) {
  const CostModel est(test::builtin("cranfield-cell"));
  EXPECT_EQ(est.drawn(7).manipulation(0), est.manipulation(0));  // no noise in the file
  Assembly noisy = test::builtin("cranfield-cell");
  noisy.costs.noise = 0.2;
  const CostModel m(noisy);
  const CostModel d1 = m.drawn(1), d2 = m.drawn(1), d3 = m.drawn(2);
  EXPECT_EQ(d1.manipulation(0), d2.manipulation(0));
  EXPECT_NE(d1.manipulation(0), d3.manipulation(0));
  for (Action a : kAllActions) {
    EXPECT_GE(d1.action(a), 0.8 * m.action(a));
    EXPECT_LE(d1.action(a), 1.2 * m.action(a));
  }
}

}  // namespace
}  // namespace heed
