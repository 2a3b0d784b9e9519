#include "heed/counting.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unordered_map>

#include "heed/generate.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

std::vector<PartSet> chain(std::size_t n) {
  std::vector<PartSet> pred(n);
  for (std::size_t i = 1; i < n; ++i) pred[i].insert(i - 1);
  return pred;
}

std::string count_text(const std::vector<PartSet>& pred) { return count_sequences(pred).text(); }

TEST(Counting, TinyExactCases) {
  EXPECT_EQ(count_text(std::vector<PartSet>(0)), "1");
  EXPECT_EQ(count_text(std::vector<PartSet>(1)), "1");
  EXPECT_EQ(count_text(std::vector<PartSet>(4)), "24");
  EXPECT_EQ(count_text(chain(5)), "1");
  // a before b, c free: 3
  std::vector<PartSet> p(3);
  p[1].insert(0);
  EXPECT_EQ(count_text(p), "3");
  // a cycle: 0
  std::vector<PartSet> cyc(2);
  cyc[0].insert(1);
  cyc[1].insert(0);
  EXPECT_EQ(count_text(cyc), "0");
}

TEST(Counting, CranfieldPhysicalIs840) {
  const Assembly a = test::builtin("cranfield");
  KnowledgeBase kb(a);
  auto c = count_sequences(kb, true);
  EXPECT_TRUE(c.exact());
  EXPECT_EQ(c.text(), "840");
  EXPECT_EQ(count_sequences(kb, false).text(), "362880");  // 9!
}

TEST(Counting, PyramidIs16) {
  const Assembly a = test::builtin("pyramid");
  KnowledgeBase kb(a);
  EXPECT_EQ(count_sequences(kb, true).text(), "16");
}

TEST(Counting, ParticipantTwoLeaves240) {
  const Assembly a = test::builtin("cranfield");
  auto id = [&](const char* n) { return *a.find(n); };
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("Start with one yellow block", {First{id("plate1")}}).ok);
  PartSet early, late;
  for (auto n : {"round_peg1", "round_peg2", "square_peg1", "square_peg2", "shaft"}) early.insert(id(n));
  for (auto n : {"spacer", "lever", "plate2"}) late.insert(id(n));
  ASSERT_TRUE(kb.add("Place all red, blue and white objects before the green, purple and yellow block",
                     {SetBefore{early, late}})
                  .ok);
  ASSERT_TRUE(kb.add("End with a yellow block", {Last{id("plate2")}}).ok);
  EXPECT_EQ(count_sequences(kb, false).text(), "240");
  EXPECT_EQ(count_sequences(kb, true).text(), "240");
  // 8 + 15 + 2 distinct pairs. Table 1 reports 30 for this participant: the paper counts
  // the predicates its wizard wrote down, before removing the ones that repeat.
  EXPECT_EQ(kb.part_constraint_count(), 25u);
}

TEST(Counting, ParticipantFiveLeaves840With18Constraints) {
  const Assembly a = test::builtin("cranfield");
  auto id = [&](const char* n) { return *a.find(n); };
  const PartIndex p2 = id("plate2");
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("Start with yellow", {First{id("plate1")}}).ok);
  for (auto n : {"round_peg1", "round_peg2", "square_peg1", "square_peg2", "shaft", "spacer", "lever"})
    ASSERT_TRUE(kb.add("x before yellow", {Before{id(n), p2}}).ok);
  ASSERT_TRUE(kb.add("Green after blue", {Before{id("square_peg1"), id("spacer")}, Before{id("square_peg2"), id("spacer")}}).ok);
  ASSERT_TRUE(kb.add("Purple after white", {Before{id("shaft"), id("lever")}}).ok);
  EXPECT_EQ(kb.part_constraint_count(), 18u);
  EXPECT_EQ(count_sequences(kb, false).text(), "840");
}

TEST(Counting, TwentyFivePartsAreExact) {
  // 25 parts in 5 interleaved chains of 5: 25! / (5!)^5
  std::vector<PartSet> pred(25);
  for (std::size_t i = 5; i < 25; ++i) pred[i].insert(i - 5);
  auto c = count_sequences(pred);
  ASSERT_TRUE(c.exact());
  EXPECT_EQ(c.text(), "623360743125120");
  // one connected, indecomposable poset of 26 (a fence): counted by the downset programme
  std::vector<PartSet> fence(26);
  for (std::size_t i = 1; i < 26; ++i) fence[i % 2 == 1 ? i : i - 1].insert(i % 2 == 1 ? i - 1 : i);
  auto f = count_sequences(fence);
  ASSERT_TRUE(f.exact());
  EXPECT_EQ(f.text(), "4087072509293123892361");  // Euler zigzag number E(26)
}

TEST(Counting, GeneratedTwentyFiveWithAdviceIsExact) {
  auto a = generate_assembly({.parts = 25, .kinds = 5, .seed = 7, .relations_per_part = 1.5});
  ASSERT_TRUE(a);
  KnowledgeBase kb(*a);
  auto c = count_sequences(kb, true);
  EXPECT_TRUE(c.exact()) << c.text();
  EXPECT_GT(c.value, 0u);
}

TEST(Counting, BeyondTheLimitIsALabelledBound) {
  // 80 parts as a crown: each upper part rests on two neighbours below; connected, with no
  // part before or after all others, and more sets of parts than a budget of 10 000.
  const auto pred = test::crown(40, 2);
  auto c = count_sequences(pred, CountOptions{.max_states = 10'000, .max_samples = 0});
  EXPECT_EQ(c.kind, SequenceCount::Kind::UpperBound);
  EXPECT_EQ(c.text().rfind("at most ", 0), 0u) << c.text();
  // chains of two (a lower and an upper part): the bound is 80! / 2^40
  EXPECT_NEAR(std::log(c.approx), std::lgamma(81.0) - 40 * std::log(2.0), 1e-6);
  // and at least 40! * 40!: the lower parts in any order, then the upper ones
  EXPECT_NEAR(c.lower_log10, 2 * std::lgamma(41.0) / std::log(10.0), 1e-6);
  EXPECT_NE(c.text().find(" and at least "), std::string::npos) << c.text();
}

// With the default budget the crown is counted exactly: once its first part is placed, the
// ring is a path, and a path keeps splitting into shorter ones.
TEST(Counting, TheCrownIsCountedExactlyByTheRecursion) {
  const auto pred = test::crown(40, 2);
  const auto c = count_sequences(pred);
  ASSERT_TRUE(c.exact()) << c.text();
  EXPECT_LT(c.states, 400'000u);
  // between the bounds
  EXPECT_LT(c.log10, (std::lgamma(81.0) - 40 * std::log(2.0)) / std::log(10.0));
  EXPECT_GT(c.log10, 2 * std::lgamma(41.0) / std::log(10.0));
}

// Beyond the budget: an estimate with its interval, the same for the same seed and different
// for another.
TEST(Counting, BeyondTheBudgetIsASeededEstimate) {
  const auto pred = test::crown(40, 3);  // too many sets of parts for the exact recursion's budget
  const CountOptions small{.max_states = 20'000};  // the budget spent sooner: the same kind of answer
  const auto c = count_sequences(pred, small);
  ASSERT_EQ(c.kind, SequenceCount::Kind::Estimate) << c.text();
  EXPECT_LE(c.rel_error, 0.15);
  EXPECT_GE(c.samples, 1000u);
  EXPECT_EQ(c.text().rfind("\u2248 ", 0), 0u) << c.text();
  EXPECT_NE(c.text().find("% at 95% confidence"), std::string::npos) << c.text();
  // between the proven bounds: 40! 40! (all lower parts first) and 80! / 2^40 (the crown of two)
  EXPECT_LT(c.log10, (std::lgamma(81.0) - 40 * std::log(2.0)) / std::log(10.0));
  EXPECT_GT(c.log10, 2 * std::lgamma(41.0) / std::log(10.0));
  const auto again = count_sequences(pred, small);
  EXPECT_EQ(again.log10, c.log10);
  EXPECT_EQ(again.samples, c.samples);
  const auto other = count_sequences(pred, CountOptions{.max_states = 20'000, .seed = 2});
  EXPECT_NE(other.log10, c.log10);
  EXPECT_NEAR(other.log10, c.log10, 0.05);
}

// The interval means what it says: with the exact count known, at least 95 of 100 seeded
// estimates (the exact programme forbidden, so that every piece is sampled; a wider target, to
// keep the test quick) contain it.
TEST(Counting, EstimatesIntervalsContainTheExactCount) {
  for (std::uint64_t g : {7u, 11u}) {
    auto a = generate_assembly({.parts = 36, .kinds = 4, .seed = g, .relations_per_part = 1.2});
    ASSERT_TRUE(a);
    KnowledgeBase kb(*a);
    const auto exact = count_sequences(kb, true);
    ASSERT_TRUE(exact.exact()) << exact.text();
    const long double truth = static_cast<long double>(exact.value);
    int covered = 0, estimated = 0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      const auto c = count_sequences(
          kb, true, CountOptions{.max_states = 0, .target_rel_error = 0.1, .max_samples = 20'000, .seed = seed});
      if (c.kind != SequenceCount::Kind::Estimate) continue;
      ++estimated;
      const long double v = std::pow(10.0L, static_cast<long double>(c.log10));
      if (truth >= v * (1 - c.rel_error) && truth <= v * (1 + c.rel_error)) ++covered;
    }
    EXPECT_EQ(estimated, 100) << "generated assembly " << g << " has a piece the dense programme cannot take";
    EXPECT_GE(covered, 95) << "generated assembly " << g << ": exact " << exact.text();
  }
}

TEST(Counting, DecompositionKeepsLargeSimpleCasesExact) {
  // one part before all others, the rest free: 24!, without enumerating 2^24 downsets
  std::vector<PartSet> star(25);
  for (std::size_t i = 1; i < 25; ++i) star[i].insert(0);
  auto s = count_sequences(star);
  ASSERT_TRUE(s.exact());
  EXPECT_EQ(s.text(), "620448401733239439360000");
  EXPECT_LT(s.states, 1000u);
}

// Counts beyond 128 bits are exact too: every digit, and a short text that says so.
TEST(Counting, BeyondOneHundredTwentyEightBitsTheCountIsStillExact) {
  auto c = count_sequences(std::vector<PartSet>(40));  // 40! > 2^128
  ASSERT_TRUE(c.exact()) << c.text();
  EXPECT_TRUE(c.big);
  EXPECT_FALSE(c.fits_u64());
  EXPECT_EQ(c.digits, "815915283247897734345611269596115894272000000000");
  EXPECT_EQ(c.text(), "8.159e+47 (exact, 48 digits)");
  EXPECT_NEAR(c.approx / 8.159152832478977e47, 1.0, 1e-9);
  EXPECT_NEAR(c.log10, 47.9116450682, 1e-9);
}

// Independent chains of 1, 2, ..., 30 parts (465 in all) interleave freely: the count is the
// multinomial 465! / (1! 2! ... 30!), computed here on its own. (A first version read a
// factorial table while it grew and divided by garbage, or by zero, on big assemblies.)
TEST(Counting, IndependentChainsGiveTheMultinomialExactly) {
  std::vector<PartSet> pred;
  boost::multiprecision::cpp_int expected = 1;
  std::size_t placed = 0;
  for (std::size_t len = 1; len <= 30; ++len) {
    for (std::size_t k = 0; k < len; ++k) {
      pred.emplace_back();
      if (k > 0) pred.back().insert(pred.size() - 2);
      ++placed;
      expected = expected * placed / (k + 1);  // C(placed, len) built up a factor at a time
    }
  }
  const auto c = count_sequences(pred);
  ASSERT_TRUE(c.exact()) << c.text();
  EXPECT_EQ(c.digits, expected.str());
}

// A fence (p1 < p2 > p3 < p4 ...) is connected and has no part before or after all others,
// so beyond 20 parts only the recursion over sets counts it: its sequences are the alternating
// permutations, Euler's zigzag numbers (OEIS A000111): 61 for 6 parts, and for 50 a number of
// 55 digits.
TEST(Counting, AFenceHasEulersZigzagNumberOfSequences) {
  auto fence = [](std::size_t n) {
    std::vector<PartSet> pred(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (i % 2 == 0) pred[i + 1].insert(i);
      else pred[i].insert(i + 1);
    }
    return pred;
  };
  EXPECT_EQ(count_sequences(fence(6)).digits, "61");
  EXPECT_EQ(count_sequences(fence(9)).digits, "7936");
  const auto c = count_sequences(fence(50));
  ASSERT_TRUE(c.exact()) << c.text();
  EXPECT_EQ(c.digits, "6053285248188621896314383785111649088103498225146815121");
  EXPECT_GT(c.states, 0u);
  EXPECT_LT(c.states, 10'000u);  // a fence splits into two fences: its sets are its intervals
}

// The recursion against a plain programme over downsets (written here, in 128 bits) on random
// relations of 21 to 24 parts (two per part): the same number every time.
TEST(Counting, TheRecursionAgreesWithAProgrammeOverDownsets) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t n = 21 + static_cast<std::size_t>(rng() % 4);
    std::vector<PartSet> pred(n);
    for (std::size_t k = 0; k < 2 * n; ++k) {
      const std::size_t i = rng() % n, j = rng() % n;
      if (i < j) pred[j].insert(i);  // from lower to higher index: acyclic
    }
    std::unordered_map<std::uint64_t, u128> layer{{0, 1}}, next;
    for (std::size_t step = 0; step < n; ++step) {
      next.clear();
      for (const auto& [set, ways] : layer)
        for (std::size_t x = 0; x < n; ++x) {
          const std::uint64_t bit = std::uint64_t{1} << x;
          if ((set & bit) == 0 && (pred[x].word(0) & ~set) == 0) next[set | bit] += ways;
        }
      std::swap(layer, next);
    }
    const auto c = count_sequences(pred);
    ASSERT_TRUE(c.exact()) << c.text();
    EXPECT_EQ(to_decimal(layer.begin()->second), c.digits) << "trial " << trial << ", " << n << " parts";
  }
}

TEST(Counting, TopologicalSequencePrefersLowIndices) {
  const Assembly a = test::builtin("cranfield");
  KnowledgeBase kb(a);
  auto seq = topological_sequence(kb.predecessors(true, true));
  ASSERT_TRUE(seq);
  std::vector<std::string> ids;
  for (auto i : *seq) ids.push_back(a.parts[i].id);
  EXPECT_EQ(ids, (std::vector<std::string>{"plate1", "round_peg1", "round_peg2", "square_peg1", "square_peg2",
                                           "shaft", "spacer", "lever", "plate2"}));
}

}  // namespace
}  // namespace heed
