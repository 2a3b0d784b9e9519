#include "heed/graph.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace heed {
namespace {

KnowledgeBase participant_two(const Assembly& a) {
  auto id = [&](const char* n) { return *a.find(n); };
  KnowledgeBase kb(a);
  PartSet early, late;
  for (auto n : {"round_peg1", "round_peg2", "square_peg1", "square_peg2", "shaft"}) early.insert(id(n));
  for (auto n : {"spacer", "lever", "plate2"}) late.insert(id(n));
  EXPECT_TRUE(kb.add("Start with one yellow block", {First{id("plate1")}}).ok);
  EXPECT_TRUE(kb.add("Place all red, blue and white objects before the green, purple and yellow block",
                     {SetBefore{early, late}}).ok);
  EXPECT_TRUE(kb.add("End with a yellow block", {Last{id("plate2")}}).ok);
  return kb;
}

TEST(Graph, LayersAndTransitiveReduction) {
  const Assembly a = test::builtin("cranfield");
  const KnowledgeBase kb = participant_two(a);
  const auto g = precedence_graph(kb);
  ASSERT_EQ(g.layers.size(), 4u);
  EXPECT_EQ(g.layers[0], (std::vector<PartIndex>{0}));
  EXPECT_EQ(g.layers[1].size(), 5u);
  EXPECT_EQ(g.layers[2].size(), 2u);  // spacer, lever
  EXPECT_EQ(g.layers[3], (std::vector<PartIndex>{1}));
  // plate1 -> 5 middle parts, 5 x 2 to spacer/lever, spacer/lever -> plate2; no shortcut edges
  EXPECT_EQ(g.edges.size(), 5u + 10u + 2u);
  for (const auto& e : g.edges) EXPECT_FALSE(e.physical);
}

TEST(Graph, PhysicsOnlyEdgesAreMarked) {
  const Assembly a = test::builtin("cranfield");
  KnowledgeBase kb(a);
  const auto g = precedence_graph(kb);
  std::size_t physical = 0;
  for (const auto& e : g.edges) physical += e.physical ? 1 : 0;
  EXPECT_EQ(physical, g.edges.size());
  EXPECT_TRUE(precedence_graph(kb, false).edges.empty());
}

TEST(Graph, TextAndDotGolden) {
  const Assembly a = test::builtin("cranfield");
  const KnowledgeBase kb = participant_two(a);
  const auto g = precedence_graph(kb);
  test::expect_golden("graph_participant2.txt", render_text(a, g));
  test::expect_golden("graph_participant2.dot", render_dot(a, g));
}

}  // namespace
}  // namespace heed
