// The question chooser (heed/asking.hpp): exact shares against every permutation, the most
// even split, never a settled pair, completion exactly when no pair is open, estimates from
// the chain, the demonstrations' common order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "heed/asking.hpp"
#include "heed/constraints.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

/// Every sequence of n parts that meets `closure`, counted by brute force: how many put a before b.
std::vector<double> brute_shares(const std::vector<PartSet>& closure) {
  const std::size_t n = closure.size();
  std::vector<PartIndex> seq(n);
  std::iota(seq.begin(), seq.end(), PartIndex{0});
  std::vector<double> count(n * n, 0);
  double total = 0;
  do {
    std::vector<std::size_t> at(n);
    for (std::size_t i = 0; i < n; ++i) at[seq[i]] = i;
    bool ok = true;
    for (std::size_t b = 0; b < n && ok; ++b) closure[b].for_each([&](std::size_t a) { ok = ok && at[a] < at[b]; });
    if (!ok) continue;
    total += 1;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b)
        if (at[a] < at[b]) count[a * n + b] += 1;
  } while (std::next_permutation(seq.begin(), seq.end()));
  for (auto& c : count) c /= total;
  return count;
}

/// A random relation on n parts: each pair (i < j of a random order) with probability p.
std::vector<PartSet> random_closure(std::size_t n, double p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<PartIndex> order(n);
  std::iota(order.begin(), order.end(), PartIndex{0});
  std::shuffle(order.begin(), order.end(), rng);
  std::bernoulli_distribution edge(p);
  std::vector<PartSet> pred(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (edge(rng)) pred[order[j]].insert(order[i]);
  return transitive_closure(pred);
}

AskState state_of(std::vector<PartSet> closure) {
  AskState s;
  s.free.assign(closure.size(), PartSet{});
  s.closure = std::move(closure);
  return s;
}

TEST(Asking, ExactSharesAreThoseOfEveryPermutation) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto closure = random_closure(7, 0.25, seed);
    const auto shares = pair_shares(closure);
    ASSERT_TRUE(shares.exact);
    const auto brute = brute_shares(closure);
    for (std::size_t k = 0; k < brute.size(); ++k) EXPECT_NEAR(shares.before[k], brute[k], 1e-12) << seed << " " << k;
  }
}

TEST(Asking, TheChosenPairSplitsTheSequencesMostEvenly) {
  // Cranfield's physics (840 sequences), and random relations: no open pair is more even.
  std::vector<std::vector<PartSet>> cases;
  const Assembly cranfield = test::builtin("cranfield");
  cases.push_back(transitive_closure(KnowledgeBase(cranfield).predecessors(false, true)));
  for (std::uint64_t seed = 1; seed <= 5; ++seed) cases.push_back(random_closure(8, 0.2, seed));
  for (const auto& closure : cases) {
    const AskState s = state_of(closure);
    const auto q = choose_question(s);
    ASSERT_TRUE(q.has_value());
    const auto brute = brute_shares(closure);
    const std::size_t n = closure.size();
    const double chosen = brute[std::size_t{q->a} * n + q->b];
    EXPECT_NEAR(q->share, chosen, 1e-12);
    EXPECT_GE(q->share, 0.5);  // put with the likelier order first
    for (auto [a, b] : open_pairs(s)) EXPECT_LE(std::abs(chosen - 0.5), std::abs(brute[a * n + b] - 0.5) + 1e-12);
  }
}

TEST(Asking, CranfieldsFirstQuestionHalvesItsSequences) {
  const Assembly cranfield = test::builtin("cranfield");
  AskState s = state_of(transitive_closure(KnowledgeBase(cranfield).predecessors(false, true)));
  const auto q = choose_question(s);
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->share, 0.5);  // the two round pegs: 420 of 840 each way
  EXPECT_EQ(cranfield.parts[q->a].name, cranfield.parts[q->b].name);
  // Identical parts the physics cannot tell apart are not asked about: then the first
  // question is about two different parts, as even a split as is left.
  describe_parts(s, cranfield);
  const auto distinct = choose_question(s);
  ASSERT_TRUE(distinct.has_value());
  EXPECT_NE(cranfield.parts[distinct->a].name, cranfield.parts[distinct->b].name);
  EXPECT_EQ(distinct->open, q->open - 2);  // the round pegs' pair and the square pegs'
}

TEST(Asking, IdenticalPartsAreAskedAboutOnlyOnceTheRelationTellsThemApart) {
  const Assembly cranfield = test::builtin("cranfield");
  const auto id = [&](std::string_view name) { return static_cast<std::size_t>(*cranfield.find(name)); };
  AskState s = state_of(transitive_closure(KnowledgeBase(cranfield).predecessors(false, true)));
  describe_parts(s, cranfield);
  const std::size_t r1 = id("round_peg1"), r2 = id("round_peg2"), p1 = id("plate1"), p2 = id("plate2");
  EXPECT_EQ(s.identical.size(), 3u);  // the plates, the round pegs, the square pegs
  EXPECT_TRUE(interchangeable(s, r1, r2));
  EXPECT_FALSE(interchangeable(s, p1, p2));  // the physics puts plate1 first
  EXPECT_FALSE(interchangeable(s, r1, id("shaft")));
  const auto open = open_pairs(s);
  EXPECT_EQ(std::count(open.begin(), open.end(), std::pair{static_cast<PartIndex>(std::min(r1, r2)), static_cast<PartIndex>(std::max(r1, r2))}), 0);
  // Advice that names one of them ("round_peg1 before X", X unordered with both) tells them apart.
  std::size_t x = 0;
  while (x < cranfield.size() && (x == r1 || x == r2 || s.closure[x].contains(r1) || s.closure[r1].contains(x))) ++x;
  ASSERT_LT(x, cranfield.size());
  std::vector<PartSet> pred = s.closure;
  pred[x].insert(r1);
  s.closure = transitive_closure(pred);
  EXPECT_FALSE(s.closure[x].contains(r2));
  EXPECT_FALSE(interchangeable(s, r1, r2));
  const auto now = open_pairs(s);
  EXPECT_EQ(std::count(now.begin(), now.end(), std::pair{static_cast<PartIndex>(std::min(r1, r2)), static_cast<PartIndex>(std::max(r1, r2))}), 1);
}

TEST(Asking, ASettledPairIsNeverAsked) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    AskState s = state_of(random_closure(7, 0.2, seed));
    // Call every second open pair free; the others stay open.
    const auto open = open_pairs(s);
    for (std::size_t i = 0; i < open.size(); i += 2) {
      s.free[open[i].first].insert(open[i].second);
      s.free[open[i].second].insert(open[i].first);
    }
    const auto q = choose_question(s);
    if (open.size() < 2) continue;
    ASSERT_TRUE(q.has_value());
    EXPECT_FALSE(s.closure[q->b].contains(q->a) || s.closure[q->a].contains(q->b)) << seed;
    EXPECT_FALSE(s.free[q->a].contains(q->b)) << seed;
  }
}

TEST(Asking, CompleteExactlyWhenNoPairIsOpen) {
  // A chain: nothing to ask.
  std::vector<PartSet> chain(5);
  for (std::size_t b = 1; b < 5; ++b) chain[b] = chain[b - 1].with(b - 1);
  EXPECT_FALSE(choose_question(state_of(chain)).has_value());
  // An antichain of three: three open pairs; each called free in turn, complete at the last.
  AskState s = state_of(std::vector<PartSet>(3));
  for (int asked = 0; asked < 3; ++asked) {
    const auto q = choose_question(s);
    ASSERT_TRUE(q.has_value()) << asked;
    EXPECT_EQ(q->open, static_cast<std::size_t>(3 - asked));
    EXPECT_DOUBLE_EQ(q->share, 0.5);
    s.free[q->a].insert(q->b);
    s.free[q->b].insert(q->a);
  }
  EXPECT_TRUE(open_pairs(s).empty());
  EXPECT_FALSE(choose_question(s).has_value());
}

TEST(Asking, AnsweringTheQuestionsOfATotalOrderEndsAtIt) {
  // A worker with a hidden sequence answers truthfully: the answers pin it, and never more
  // questions than there are pairs.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    AskState s = state_of(random_closure(8, 0.15, seed));
    std::vector<PartIndex> hidden;
    {
      std::vector<PartIndex> seq(8);
      std::iota(seq.begin(), seq.end(), PartIndex{0});
      std::mt19937_64 rng(seed);
      do std::shuffle(seq.begin(), seq.end(), rng);
      while ([&] {
        for (std::size_t i = 0; i < 8; ++i)
          for (std::size_t j = i + 1; j < 8; ++j)
            if (s.closure[seq[i]].contains(seq[j])) return true;
        return false;
      }());
      hidden = seq;
    }
    std::vector<std::size_t> at(8);
    for (std::size_t i = 0; i < 8; ++i) at[hidden[i]] = i;
    int questions = 0;
    while (const auto q = choose_question(s)) {
      ++questions;
      std::vector<PartSet> pred = s.closure;
      if (at[q->a] < at[q->b]) pred[q->b].insert(q->a);
      else pred[q->a].insert(q->b);
      s.closure = transitive_closure(pred);
      ASSERT_LE(questions, 28);
    }
    for (std::size_t i = 0; i + 1 < 8; ++i) EXPECT_TRUE(s.closure[hidden[i + 1]].contains(hidden[i])) << seed;
  }
}

TEST(Asking, SampledSharesAreNearTheExactOnes) {
  const auto closure = random_closure(12, 0.12, 3);
  const auto exact = pair_shares(closure);
  ASSERT_TRUE(exact.exact);
  AskOptions o;
  o.max_downsets = 1;  // force the chain
  const auto sampled = pair_shares(closure, o);
  EXPECT_FALSE(sampled.exact);
  EXPECT_GT(sampled.samples, 10'000u);
  double worst = 0;
  for (std::size_t k = 0; k < exact.before.size(); ++k) worst = std::max(worst, std::abs(exact.before[k] - sampled.before[k]));
  EXPECT_LT(worst, 0.03);
  // Seeded: the same seed, the same estimate.
  EXPECT_EQ(pair_shares(closure, o).before, sampled.before);
}

TEST(Asking, DemonstrationsKeepTheOrderCommonToAll) {
  const std::vector<std::vector<PartIndex>> demos{{0, 1, 2, 3}, {1, 0, 2, 3}};
  const auto c = common_order(4, demos);
  EXPECT_TRUE(c[0].empty());
  EXPECT_TRUE(c[1].empty());
  EXPECT_EQ(c[2], PartSet{}.with(0).with(1));
  EXPECT_EQ(c[3], PartSet{}.with(0).with(1).with(2));
  // Asked first: a covering pair of the common order (2 before 3, or 0/1 before 2), put as shown.
  AskState s = state_of(std::vector<PartSet>(4));
  s.candidates = c;
  const auto q = choose_question(s);
  ASSERT_TRUE(q.has_value());
  EXPECT_TRUE(q->candidate);
  EXPECT_TRUE(c[q->b].contains(q->a));
  EXPECT_FALSE(q->a == 0 && q->b == 3);  // 0 before 3 is not a covering pair: 2 lies between
}

}  // namespace
}  // namespace heed

namespace heed {
namespace {

TEST(AskingSets, ASetIsAskedOnlyAfterEitherWayAndOnlyWhenWorthMore) {
  AskState s = state_of(std::vector<PartSet>(6));  // an antichain: 15 open pairs
  const auto pair = choose_question(s);
  ASSERT_TRUE(pair.has_value());
  EXPECT_FALSE(choose_set_question(s, *pair).has_value());  // no "either way" yet
  s.free_rate = 0.5;  // a pair's three answers tell more than any set's two
  EXPECT_FALSE(choose_set_question(s, *pair).has_value());
  s.free_rate = 0.9;
  const auto set = choose_set_question(s, *pair);
  ASSERT_TRUE(set.has_value());
  EXPECT_GE(set->open, 2u);
  EXPECT_LE(set->open, 13u);  // at most twice the pairs at which "no" is an even chance: round(2 log 0.5 / log 0.9)
  EXPECT_NEAR(set->p_free, std::pow(0.9, static_cast<double>(set->open)), 1e-12);
  // Never a set holding one the worker said matters, nor one with an ordered pair.
  s.matter.push_back(set->parts);
  const auto next = choose_set_question(s, *pair);
  ASSERT_TRUE(next.has_value());
  EXPECT_FALSE(set->parts.subset_of(next->parts));
  std::vector<PartSet> chain(6);
  chain[1].insert(0);
  AskState ordered = state_of(chain);
  ordered.free_rate = 0.9;
  const auto q = choose_set_question(ordered, *choose_question(ordered));
  ASSERT_TRUE(q.has_value());
  EXPECT_FALSE(q->parts.contains(0) && q->parts.contains(1));
}

TEST(AskingSets, AYesIsNarrowedDownByHalves) {
  AskState s = state_of(std::vector<PartSet>(8));  // an antichain: 28 open pairs
  s.free_rate = 0.9;
  const auto pair = choose_question(s);
  ASSERT_TRUE(pair.has_value());
  const auto first = choose_set_question(s, *pair);
  ASSERT_TRUE(first.has_value());
  s.matter.push_back(first->parts);  // "yes": some pair among them is ordered
  const auto next = choose_set_question(s, *pair);
  ASSERT_TRUE(next.has_value());
  // The next set is a half of the one that matters, with the chance of "no" given that "yes".
  std::vector<std::size_t> members;
  first->parts.for_each([&](std::size_t x) { members.push_back(x); });
  PartSet low, high;
  for (std::size_t i = 0; i < members.size(); ++i) (i < members.size() / 2 ? low : high).insert(members[i]);
  EXPECT_TRUE(next->parts == low || next->parts == high) << next->parts.size();
  const double r = 0.9, k = static_cast<double>(next->open), m = static_cast<double>(first->open);
  EXPECT_NEAR(next->p_free, std::pow(r, k) * (1 - std::pow(r, m - k)) / (1 - std::pow(r, m)), 1e-12);
  EXPECT_LT(next->p_free, std::pow(r, k));  // less likely "no" than before the "yes"
  // Both halves "no": the pair questions are left; a set holding every open pair of the one
  // that matters is never asked (its "no" is impossible).
  for (const PartSet& h : {low, high})
    h.for_each([&](std::size_t a) { s.free[a] = s.free[a] | (h - PartSet{}.with(a)); });
  const auto after = choose_set_question(s, *pair);
  if (after) {
    EXPECT_FALSE(first->parts.subset_of(after->parts));
  }
}

TEST(AskingSets, ASetIsALayerOfTheRelationOrWithinOne) {
  // Two layers of four parts, each lower part before each upper one: the only sets with open
  // pairs are within a layer, and at this free rate a whole layer is worth asking about.
  std::vector<PartSet> pred(8);
  for (std::size_t b = 4; b < 8; ++b) pred[b] = PartSet::first_n(4);
  AskState s = state_of(transitive_closure(pred));
  s.free_rate = 0.9;
  const auto pair = choose_question(s);
  ASSERT_TRUE(pair.has_value());
  const auto set = choose_set_question(s, *pair);
  ASSERT_TRUE(set.has_value());
  const PartSet lower = PartSet::first_n(4), upper = PartSet::first_n(8) - lower;
  EXPECT_TRUE(set->parts.subset_of(lower) || set->parts.subset_of(upper));
  EXPECT_EQ(set->parts.size(), 4u);
  EXPECT_EQ(set->open, 6u);
}

TEST(AskingDemonstrations, BothOrdersShownMeanBothAreAllowed) {
  const std::vector<std::vector<PartIndex>> demos{{0, 1, 2, 3}, {1, 0, 2, 3}, {0, 1, 3, 2}};
  const auto free = demonstrated_free(4, demos);
  EXPECT_EQ(free[0], PartSet{}.with(1));
  EXPECT_EQ(free[1], PartSet{}.with(0));
  EXPECT_EQ(free[2], PartSet{}.with(3));
  EXPECT_EQ(free[3], PartSet{}.with(2));
  EXPECT_TRUE(demonstrated_free(4, {{0, 1, 2, 3}})[0].empty());
  // Demonstrated pairs go first only until the worker says "either way" to one.
  AskState s = state_of(std::vector<PartSet>(4));
  s.candidates = common_order(4, {{0, 1, 2, 3}});
  EXPECT_TRUE(choose_question(s)->candidate);
  s.free_rate = free_rate_of(1, 1);
  EXPECT_DOUBLE_EQ(s.free_rate, 2.0 / 3.0);
  EXPECT_FALSE(choose_question(s)->candidate);
  EXPECT_DOUBLE_EQ(free_rate_of(0, 5), 0.0);
}

}  // namespace
}  // namespace heed

#include "heed/generate.hpp"

namespace heed {
namespace {

TEST(AskingCosts, AmongNearEqualSplitsTheQuestionThatCanChangeTheOptimalPlan) {
  std::size_t preferred = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    GenerateOptions g;
    g.parts = 8;
    g.seed = seed;
    g.costs = true;
    const Assembly a = *generate_assembly(g);
    const CostModel model(a);
    ASSERT_TRUE(model.present());
    AskState s = state_of(transitive_closure(KnowledgeBase(a).predecessors(false, true)));
    const auto plain = choose_question(s);
    AskCosts costs;
    costs.model = &model;
    s.costs = &costs;
    const auto q = choose_question(s);
    ASSERT_TRUE(plain && q) << seed;
    const PairShares shares = pair_shares(s.closure);
    const Optimum now = optimal_sequence(model, s.closure, {}, costs.optimum);
    ASSERT_TRUE(now.exact());
    std::vector<std::size_t> at(a.size());
    for (std::size_t i = 0; i < now.sequence.size(); ++i) at[now.sequence[i]] = i;
    const auto slower = [&](PartIndex x, PartIndex y) {  // the optimum with the plan's order of x, y reversed
      const PartIndex first = at[x] < at[y] ? x : y, second = first == x ? y : x;
      std::vector<PartSet> other = s.closure;
      other[first].insert(second);
      return optimal_sequence(model, other, {}, costs.optimum).objective - now.objective;
    };
    const double best_gap = std::abs(plain->share - 0.5), gap = std::abs(q->share - 0.5);
    EXPECT_LE(gap, best_gap + costs.near + 1e-12) << seed;
    if (!q->changes_plan) {
      EXPECT_EQ(std::pair(q->a, q->b), std::pair(plain->a, plain->b)) << seed;
      continue;
    }
    EXPECT_NEAR(q->slower_by, slower(q->a, q->b), 1e-9) << seed;
    EXPECT_GT(q->slower_by, 0.0);
    EXPECT_TRUE(at[q->slow_first] > at[q->a == q->slow_first ? q->b : q->a]) << seed;  // the plan puts it second
    // Every pair more even than the chosen one leaves the optimum as it is.
    for (auto [x, y] : open_pairs(s)) {
      if (std::abs(shares.share(x, y) - 0.5) < gap - 1e-12) {
        EXPECT_LE(slower(x, y), 1e-9) << seed << ": " << x << ", " << y;
      }
    }
    preferred += std::pair(q->a, q->b) != std::pair(plain->a, plain->b) && std::pair(q->b, q->a) != std::pair(plain->a, plain->b) ? 1 : 0;
  }
  EXPECT_GT(preferred, 0u);  // some seed's most even pair cannot change the plan, and another is asked
}

}  // namespace
}  // namespace heed
