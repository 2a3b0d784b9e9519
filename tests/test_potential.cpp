#include "heed/potential.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace heed {
namespace {

class PotentialTest : public ::testing::Test {
 protected:
  Assembly a = test::builtin("cranfield");
  PartIndex id(const char* n) const { return *a.find(n); }
  PartSet set(std::initializer_list<const char*> names) const {
    PartSet s;
    for (auto n : names) s.insert(id(n));
    return s;
  }
};

TEST_F(PotentialTest, PhiIsMinusTheWeightOfViolatedConstraints) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("a", {Before{id("shaft"), id("spacer")}}).ok);
  ASSERT_TRUE(kb.add("b", {Before{id("round_peg1"), id("spacer")}}, 2.0).ok);
  const Potential pot(a, kb.constraints());
  EXPECT_EQ(pot.part_constraints(), 2u);
  EXPECT_DOUBLE_EQ(pot.phi({}), 0.0);
  EXPECT_DOUBLE_EQ(pot.phi(set({"spacer"})), -3.0);
  EXPECT_EQ(pot.violated(set({"spacer"})), 2u);
  EXPECT_DOUBLE_EQ(pot.phi(set({"spacer", "shaft"})), -2.0);
  EXPECT_DOUBLE_EQ(pot.phi(set({"spacer", "shaft", "round_peg1"})), 0.0);
  EXPECT_DOUBLE_EQ(pot.phi(set({"shaft"})), 0.0);
}

TEST_F(PotentialTest, DeltaFinishMatchesTheFullEvaluation) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("x", {First{id("plate1")}, Before{id("shaft"), id("lever")}, Before{id("lever"), id("spacer")}}).ok);
  const Potential pot(a, kb.constraints());
  // every state and part of a 9-part assembly
  for (std::uint32_t m = 0; m < (1u << 9); ++m) {
    PartSet f;
    for (std::size_t i = 0; i < 9; ++i)
      if (m >> i & 1) f.insert(i);
    for (PartIndex x = 0; x < 9; ++x) {
      if (f.contains(x)) continue;
      ASSERT_DOUBLE_EQ(pot.phi(f.with(x)) - pot.phi(f), pot.delta_finish(f, x));
      ASSERT_EQ(pot.finishing_violates(f, x), pot.newly_violated(f, x) > 0);
    }
  }
  EXPECT_DOUBLE_EQ(pot.newly_violated_weight(set({}), id("spacer")), 2.0);  // plate1, lever
  EXPECT_EQ(pot.required_before(id("spacer")), set({"plate1", "lever"}));
}

TEST_F(PotentialTest, LowLevelFollowsTheRecipePrefix) {
  KnowledgeBase kb(a);
  ASSERT_TRUE(kb.add("position before assembling", {ActionBefore{set({"lever"}), Action::Position, Action::Assemble}}).ok);
  const Potential pot(a, kb.constraints());
  const PartIndex lever = id("lever");
  // the recipe applies position before assemble, so no state violates it
  for (std::uint8_t s = 0; s < kLowStates; ++s) EXPECT_DOUBLE_EQ(pot.phi_low(lever, s), 0.0);
  // look-ahead: attempting assemble before position has been applied costs w
  EXPECT_DOUBLE_EQ(pot.phi_low_action(lever, kLowDefault, Action::Assemble), -1.0);
  EXPECT_DOUBLE_EQ(pot.phi_low_action(lever, low_state_after(Action::Transport), Action::Assemble), -1.0);
  EXPECT_DOUBLE_EQ(pot.phi_low_action(lever, low_state_after(Action::Position), Action::Assemble), 0.0);
  EXPECT_DOUBLE_EQ(pot.phi_low_action(lever, kLowDefault, Action::Position), 0.0);
  EXPECT_DOUBLE_EQ(pot.phi_low_action(id("shaft"), kLowDefault, Action::Assemble), 0.0);
}

TEST_F(PotentialTest, LowLevelViolationWithACustomRecipe) {
  // a part whose recipe assembles without positioning: "position before assemble" can
  // never hold once it is assembled
  auto b = parse_assembly(R"(
[[part]]
id = "x"
colour = "red"
name = "peg"
recipe = ["grasp", "transport", "assemble", "release"]
)", "t");
  ASSERT_TRUE(b) << format_as(b.error());
  Constraint c;
  c.level = Constraint::Level::Action;
  c.part = 0;
  c.p = Action::Position;
  c.q = Action::Assemble;
  const Potential pot(*b, {c});
  EXPECT_DOUBLE_EQ(pot.phi_low(0, low_state_after(Action::Transport)), 0.0);
  EXPECT_DOUBLE_EQ(pot.phi_low(0, low_state_after(Action::Assemble)), -1.0);
  EXPECT_DOUBLE_EQ(pot.phi_low(0, low_state_after(Action::Release)), -1.0);
}

}  // namespace
}  // namespace heed
