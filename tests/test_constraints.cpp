#include "heed/constraints.hpp"

#include <gtest/gtest.h>

#include "heed/counting.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

class Cranfield : public ::testing::Test {
 protected:
  Assembly a = test::builtin("cranfield");
  PartIndex id(const char* name) const { return *a.find(name); }
  PartSet set(std::initializer_list<const char*> names) const {
    PartSet s;
    for (auto n : names) s.insert(id(n));
    return s;
  }
};

TEST_F(Cranfield, ExpandFirstLastAndSets) {
  EXPECT_EQ(expand(a, {First{id("plate1")}}, 1.0, false).size(), 8u);
  EXPECT_EQ(expand(a, {Last{id("plate2")}}, 1.0, false).size(), 8u);
  auto s = expand(a, {SetBefore{set({"round_peg1", "round_peg2"}), set({"lever", "round_peg2"})}}, 2.0, false);
  // round_peg2 before itself is dropped: (r1,lever) (r1,r2) (r2,lever)
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(describe(a, s[0]), "before(round_peg1, round_peg2) [w=2]");
  auto act = expand(a, {ActionBefore{set({"lever", "shaft"}), Action::Position, Action::Assemble}}, 1.0, false);
  ASSERT_EQ(act.size(), 2u);
  EXPECT_EQ(describe(a, act[0]), "before(position, assemble) on shaft");
  // duplicates inside one piece of advice are expanded once
  EXPECT_EQ(expand(a, {Before{0, 2}, Before{0, 2}, First{0}}, 1.0, false).size(), 8u);
}

TEST_F(Cranfield, AddIsAtomicAndDuplicatesAreNotAddedTwice) {
  KnowledgeBase kb(a);
  auto r1 = kb.add("Start with one yellow block", {First{id("plate1")}});
  ASSERT_TRUE(r1.ok);
  EXPECT_EQ(r1.added.size(), 8u);
  auto r2 = kb.add("Plate before shaft", {Before{id("plate1"), id("shaft")}, Before{id("shaft"), id("lever")}});
  ASSERT_TRUE(r2.ok);
  EXPECT_EQ(r2.added.size(), 1u);
  EXPECT_EQ(r2.duplicates.size(), 1u);
  EXPECT_EQ(kb.constraints().size(), 9u);
  // the second half contradicts advice 1: nothing of the sentence is added
  const auto kept = kb.constraints();
  auto r3 = kb.add("bad", {Before{id("lever"), id("spacer")}, Before{id("shaft"), id("plate1")}});
  ASSERT_FALSE(r3.ok);
  EXPECT_EQ(kb.constraints(), kept);
  EXPECT_EQ(kb.history().size(), 2u);
}

TEST_F(Cranfield, CycleExplanationNamesTheEarlierAdvice) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("Shaft before spacer", {Before{id("shaft"), id("spacer")}}).ok);
  ASSERT_TRUE(kb.add("Spacer before the red pegs", {Before{id("spacer"), id("round_peg1")}}).ok);
  auto r = kb.add("Round peg before shaft", {Before{id("round_peg1"), id("shaft")}});
  ASSERT_FALSE(r.ok);
  ASSERT_TRUE(r.conflict);
  EXPECT_EQ(r.conflict->message,
            "round_peg1 before shaft contradicts shaft before spacer (advice 1: \"Shaft before spacer\"), then "
            "spacer before round_peg1 (advice 2: \"Spacer before the red pegs\")");
  ASSERT_EQ(r.conflict->path.size(), 2u);
  EXPECT_EQ(r.conflict->path[0].advice, AdviceId{1});
}

TEST_F(Cranfield, PhysicalPrecedenceAndSelfContradictionAreExplained) {
  KnowledgeBase kb(a);
  auto r = kb.add("lever before shaft", {Before{id("lever"), id("shaft")}});
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.conflict->message,
            "lever before shaft contradicts shaft before lever (the assembly's physical precedence)");
  auto s = kb.add("both ways", {Before{id("round_peg1"), id("shaft")}, Before{id("shaft"), id("round_peg1")}});
  ASSERT_FALSE(s.ok);
  EXPECT_EQ(s.conflict->message, "shaft before round_peg1 contradicts round_peg1 before shaft (this same sentence)");
}

TEST_F(Cranfield, RetractRestoresAndSharedConstraintsSurvive) {
  KnowledgeBase kb(a);
  auto r1 = kb.add("one", {Before{id("shaft"), id("spacer")}});
  auto r2 = kb.add("two", {Before{id("shaft"), id("spacer")}, Before{id("round_peg1"), id("spacer")}});
  ASSERT_TRUE(r1.ok && r2.ok);
  EXPECT_EQ(kb.constraints().size(), 2u);
  EXPECT_TRUE(kb.retract(r1.id));
  EXPECT_FALSE(kb.retract(r1.id));
  EXPECT_FALSE(kb.retract(99));
  ASSERT_EQ(kb.constraints().size(), 2u);  // "two" still says shaft before spacer
  EXPECT_EQ(kb.constraints()[0].source, r2.id);
  EXPECT_EQ(kb.active().size(), 1u);
  EXPECT_TRUE(kb.retract(r2.id));
  EXPECT_TRUE(kb.constraints().empty());
  // after retracting, the opposite is accepted
  EXPECT_TRUE(kb.add("three", {Before{id("spacer"), id("shaft")}}).ok);
}

TEST_F(Cranfield, SoftAdviceNeverContradictsAndIsReportedWhenImpossible) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("shaft before spacer", {Before{id("shaft"), id("spacer")}}).ok);
  auto r = kb.add("preferably spacer before shaft", {Before{id("spacer"), id("shaft")}}, kSoftWeight, true);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.unsatisfiable.size(), 1u);
  EXPECT_EQ(describe(a, r.unsatisfiable[0]), "before(spacer, shaft) [soft, w=0.25]");
  // soft advice does not change the count
  EXPECT_EQ(count_sequences(kb, true).digits, "756");  // 840 with shaft before spacer (brute force)
  EXPECT_EQ(kb.part_constraint_count(), 2u);
}

// A soft wish that cannot be met does not steer the learner (KnowledgeBase::steering()), and
// each answer says once which wishes it made impossible.
TEST_F(Cranfield, SoftWishesThatCannotBeMetDoNotSteer) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("the spacer before the red pegs", {SetBefore{set({"spacer"}), set({"round_peg1", "round_peg2"})}}).ok);
  auto r = kb.add("preferably the red pegs before the spacer",
                  {SetBefore{set({"round_peg1", "round_peg2"}), set({"spacer"})}}, kSoftWeight, true);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.unsatisfiable.size(), 2u);
  EXPECT_TRUE(r.against_wishes.empty());
  EXPECT_EQ(kb.constraints().size(), 4u);
  EXPECT_EQ(kb.steering().size(), 2u) << "the hard advice only";
  EXPECT_EQ(kb.unmet_wishes().size(), 2u);
  // against the physics: the shaft is physically before the lever
  r = kb.add("preferably the lever before the shaft", {Before{id("lever"), id("shaft")}}, kSoftWeight, true);
  EXPECT_EQ(r.unsatisfiable.size(), 1u);
  EXPECT_EQ(kb.unmet_wishes().size(), 3u);
  // against an earlier wish: the earlier one wins
  r = kb.add("preferably the square pegs before the lever", {SetBefore{set({"square_peg1", "square_peg2"}), set({"lever"})}},
             kSoftWeight, true);
  EXPECT_TRUE(r.unsatisfiable.empty());
  EXPECT_TRUE(r.against_wishes.empty());
  EXPECT_EQ(kb.steering().size(), 4u);
  r = kb.add("preferably the lever before square_peg1", {Before{id("lever"), id("square_peg1")}}, kSoftWeight, true);
  EXPECT_TRUE(r.unsatisfiable.empty()) << "hard advice and physics allow it";
  ASSERT_EQ(r.against_wishes.size(), 1u);
  EXPECT_EQ(describe(a, r.against_wishes[0]), "before(lever, square_peg1) [soft, w=0.25]");
  EXPECT_EQ(kb.steering().size(), 4u);
  EXPECT_EQ(kb.unmet_wishes().size(), 4u);
  // hard advice that rules out an earlier wish says so, and taking it back brings the wish back
  r = kb.add("the lever before the square pegs", {SetBefore{set({"lever"}), set({"square_peg1", "square_peg2"})}});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.now_unmet.size(), 2u);
  EXPECT_EQ(kb.unmet_wishes().size(), 5u) << "square pegs before the lever (2) out; lever before square_peg1 is now hard";
  ASSERT_TRUE(kb.retract(r.id));
  EXPECT_EQ(kb.steering().size(), 4u);
  // whatever the advice, the steering constraints can all be met together
  std::vector<PartSet> pred(a.size());
  for (auto [b, af] : a.physical) pred[af].insert(b);
  for (const auto& c : kb.steering())
    if (c.level == Constraint::Level::Part) pred[c.after].insert(c.before);
  EXPECT_TRUE(topological_sequence(pred).has_value());
}

TEST_F(Cranfield, HardAdviceSupersedesTheSameSoftAdvice) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("soft", {Before{id("shaft"), id("spacer")}}, kSoftWeight, true).ok);
  auto r = kb.add("hard", {Before{id("shaft"), id("spacer")}});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.added.size(), 1u);
  ASSERT_EQ(kb.constraints().size(), 1u);
  EXPECT_FALSE(kb.constraints()[0].soft);
}

TEST_F(Cranfield, ActionAdviceIsCheckedAgainstTheRecipe) {
  KnowledgeBase kb(a);
  auto ok = kb.add("position before assembling", {ActionBefore{a.all(), Action::Position, Action::Assemble}});
  ASSERT_TRUE(ok.ok);
  EXPECT_EQ(kb.action_constraint_count(), 9u);
  auto bad = kb.add("assemble the lever before positioning it",
                    {ActionBefore{set({"lever"}), Action::Assemble, Action::Position}});
  ASSERT_FALSE(bad.ok);
  EXPECT_EQ(bad.conflict->message,
            "lever assemble before position contradicts the recipe of lever (grasp, transport, position, assemble, "
            "release)");
}

TEST_F(Cranfield, ImpliesBeforeUsesTheClosure) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("x", {Before{id("round_peg1"), id("square_peg1")}}).ok);
  EXPECT_TRUE(kb.implies_before(id("round_peg1"), id("spacer")));         // via physics
  EXPECT_FALSE(kb.implies_before(id("round_peg1"), id("spacer"), false));  // advice only
  EXPECT_TRUE(kb.contradicts(id("spacer"), id("round_peg1")));
  EXPECT_FALSE(kb.contradicts(id("round_peg2"), id("round_peg1")));
}

}  // namespace
}  // namespace heed
