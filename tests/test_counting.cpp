#include "heed/counting.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  // part before or after all others, and far too many downsets to enumerate.
  std::vector<PartSet> pred(80);
  for (std::size_t i = 0; i < 40; ++i) {
    pred[40 + i].insert(i);
    pred[40 + i].insert((i + 1) % 40);
  }
  auto c = count_sequences(pred, CountOptions{.max_states_per_layer = 10'000, .max_samples = 0});
  EXPECT_EQ(c.kind, SequenceCount::Kind::UpperBound);
  EXPECT_EQ(c.text().rfind("at most ", 0), 0u) << c.text();
  // chains of two (a lower and an upper part): the bound is 80! / 2^40
  EXPECT_NEAR(std::log(c.approx), std::lgamma(81.0) - 40 * std::log(2.0), 1e-6);
  // and at least 40! * 40!: the lower parts in any order, then the upper ones
  EXPECT_NEAR(c.lower_log10, 2 * std::lgamma(41.0) / std::log(10.0), 1e-6);
  EXPECT_NE(c.text().find(" and at least "), std::string::npos) << c.text();
}

// The same crown with sampling allowed (the default): an estimate with its interval, the same
// for the same seed and different for another.
TEST(Counting, BeyondTheBudgetIsASeededEstimate) {
  std::vector<PartSet> pred(80);
  for (std::size_t i = 0; i < 40; ++i) {
    pred[40 + i].insert(i);
    pred[40 + i].insert((i + 1) % 40);
  }
  const auto c = count_sequences(pred);
  ASSERT_EQ(c.kind, SequenceCount::Kind::Estimate) << c.text();
  EXPECT_LE(c.rel_error, 0.05);
  EXPECT_GE(c.samples, 1000u);
  EXPECT_EQ(c.text().rfind("\u2248 ", 0), 0u) << c.text();
  EXPECT_NE(c.text().find("% at 95% confidence"), std::string::npos) << c.text();
  // between the proven bounds
  EXPECT_LT(c.log10, (std::lgamma(81.0) - 40 * std::log(2.0)) / std::log(10.0));
  EXPECT_GT(c.log10, 2 * std::lgamma(41.0) / std::log(10.0));
  const auto again = count_sequences(pred);
  EXPECT_EQ(again.log10, c.log10);
  EXPECT_EQ(again.samples, c.samples);
  const auto other = count_sequences(pred, CountOptions{.seed = 2});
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

TEST(Counting, OverflowIsApproximateNotWrong) {
  auto c = count_sequences(std::vector<PartSet>(40));  // 40! > 2^128
  EXPECT_EQ(c.kind, SequenceCount::Kind::Approximate);
  EXPECT_NEAR(c.approx / 8.159152832478977e47, 1.0, 1e-9);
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
