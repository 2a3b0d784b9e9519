// The simulated environment's transition rules (docs/learning.md, "Environment").
#include <gtest/gtest.h>

#include "heed/learn/environment.hpp"
#include "support/test_support.hpp"

namespace heed::learn {
namespace {

constexpr std::uint8_t bit(Action a) { return static_cast<std::uint8_t>(1U << static_cast<unsigned>(a)); }

TEST(Environment, DefaultRecipeChain) {
  const Assembly as = test::builtin("cranfield");
  auto env = Environment::create(as);
  ASSERT_TRUE(env) << env.error().message;
  EXPECT_EQ(env->parts(), 9U);
  EXPECT_EQ(env->recipe_classes(), 1U);  // all nine parts share the default recipe
  EXPECT_EQ(env->shortest_episode(), 45U);
  EXPECT_EQ(env->step_cap(), 900U);  // 20 x 45
  const PartIndex t = 0;
  // Default state: not holding, so Grasp, Position and Assemble are offered.
  const LowInfo& s0 = env->low(t, kLowDefault);
  EXPECT_FALSE(s0.holding);
  EXPECT_EQ(s0.legal, bit(Action::Grasp) | bit(Action::Position) | bit(Action::Assemble));
  EXPECT_EQ(s0.next, static_cast<std::uint8_t>(Action::Grasp));
  // The next recipe action is applied: the state becomes "after Grasp", reward -1.
  LowStep st = env->step(t, kLowDefault, Action::Grasp);
  EXPECT_TRUE(st.applied);
  EXPECT_FALSE(st.finished);
  EXPECT_EQ(st.low, low_state_after(Action::Grasp));
  EXPECT_EQ(st.reward, -1.0);
  // Any other legal action is wasted: state unchanged, reward -1.
  st = env->step(t, low_state_after(Action::Grasp), Action::Assemble);
  EXPECT_FALSE(st.applied);
  EXPECT_EQ(st.low, low_state_after(Action::Grasp));
  EXPECT_EQ(st.reward, -1.0);
  // Holding after Grasp: Transport, Position, Assemble, Release offered, Grasp not.
  const LowInfo& s1 = env->low(t, low_state_after(Action::Grasp));
  EXPECT_TRUE(s1.holding);
  EXPECT_EQ(s1.legal, bit(Action::Transport) | bit(Action::Position) | bit(Action::Assemble) | bit(Action::Release));
  // Release, the last action, finishes the part: -1 + 1 = 0.
  st = env->step(t, low_state_after(Action::Assemble), Action::Release);
  EXPECT_TRUE(st.applied);
  EXPECT_TRUE(st.finished);
  EXPECT_EQ(st.reward, 0.0);
  EXPECT_FALSE(env->low(t, low_state_after(Action::Release)).holding);
  EXPECT_EQ(env->optimal_return(t), -4.0);
}

TEST(Environment, RecipeClassesAndShortRecipes) {
  Assembly as;
  as.name = "tiny";
  as.parts.resize(3);
  as.parts[0].id = "a";
  as.parts[0].recipe = {Action::Grasp, Action::Release};
  as.parts[1].id = "b";
  as.parts[1].recipe = {Action::Position, Action::Assemble};  // never held
  as.parts[2].id = "c";
  as.parts[2].recipe = {Action::Grasp, Action::Release};
  auto env = Environment::create(as, 50);
  ASSERT_TRUE(env) << env.error().message;
  EXPECT_EQ(env->recipe_classes(), 2U);
  EXPECT_EQ(env->recipe_class(0), env->recipe_class(2));
  EXPECT_NE(env->recipe_class(0), env->recipe_class(1));
  EXPECT_EQ(env->step_cap(), 50U);
  EXPECT_EQ(env->low(1, kLowDefault).next, static_cast<std::uint8_t>(Action::Position));
  EXPECT_TRUE(env->step(1, low_state_after(Action::Position), Action::Assemble).finished);
  // Transport is never offered to a part that is not held.
  EXPECT_EQ(env->low(1, kLowDefault).legal & bit(Action::Transport), 0);
}

TEST(Environment, RejectsUnusableAssemblies) {
  Assembly empty;
  EXPECT_FALSE(Environment::create(empty));
  Assembly bad;
  bad.parts.resize(1);
  bad.parts[0].id = "x";
  bad.parts[0].recipe = {Action::Transport};
  auto e = Environment::create(bad);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("cannot be executed"), std::string::npos) << e.error().message;
  Assembly ok = test::builtin("cranfield");
  auto capped = Environment::create(ok, 10);
  ASSERT_FALSE(capped);
  EXPECT_NE(capped.error().message.find("step cap"), std::string::npos);
}

TEST(Environment, ReferenceConstraints) {
  const Assembly as = test::builtin("cranfield");
  const auto cs = reference_constraints(as);
  ASSERT_EQ(cs.size(), 8U);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    EXPECT_EQ(cs[i].before, as.reference[i]);
    EXPECT_EQ(cs[i].after, as.reference[i + 1]);
  }
  EXPECT_EQ(physical_constraints(as).size(), as.physical.size());
}

}  // namespace
}  // namespace heed::learn
