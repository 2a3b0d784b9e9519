// The time reasons of a part's place (repl/cost_report.hpp), on a cell computed by hand.
#include "repl/cost_report.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace heed::repl {
namespace {

// Three parts of 5 s each (1 s per action); a and c share tool x, b needs y; a change takes 10 s.
CostModel tools() {
  auto a = parse_assembly(R"(
[costs]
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
)", "tiny.toml");
  if (!a) throw std::runtime_error(format_as(a.error()));
  return CostModel(*a);
}

TEST(CostReport, BestOtherPlaceByHand) {
  const CostModel m = tools();
  const std::vector<PartIndex> plan = {0, 2, 1};  // a c b: 25 s, one change
  // c can go first at no extra time (c a b, 25 s); after b it adds a change (35 s).
  TimeReason r = time_reason(m, std::vector<PartSet>(3), plan, 2);
  ASSERT_TRUE(r.movable);
  EXPECT_EQ(r.best_position, 0u);
  EXPECT_EQ(r.extra_seconds, 0.0);
  EXPECT_EQ(r.order, (std::vector<PartIndex>{2, 0, 1}));
  // With a before c, c's only other place is last: 10 s and one tool change more.
  std::vector<PartSet> before(3);
  before[2].insert(0);
  r = time_reason(m, before, plan, 2);
  ASSERT_TRUE(r.movable);
  EXPECT_EQ(r.order, (std::vector<PartIndex>{0, 1, 2}));
  EXPECT_EQ(r.extra_seconds, 10.0);
  EXPECT_EQ(r.extra_tool_changes, 1);
  EXPECT_EQ(r.extra_travel, 0.0);
  // a before c before b: c has no other place.
  before[1].insert(2);
  r = time_reason(m, before, plan, 2);
  EXPECT_FALSE(r.movable);
}

}  // namespace
}  // namespace heed::repl
