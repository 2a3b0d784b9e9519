// Optimal string alignment distance (heed/edit_distance.hpp): the typo reader's and the
// REPL's measure.
#include <gtest/gtest.h>

#include "heed/edit_distance.hpp"

namespace heed {
namespace {

TEST(EditDistance, ExactDistancesOnSmallCases) {
  EXPECT_EQ(edit_distance("", ""), 0U);
  EXPECT_EQ(edit_distance("abc", ""), 3U);
  EXPECT_EQ(edit_distance("", "ab"), 2U);
  EXPECT_EQ(edit_distance("plan", "plan"), 0U);
  EXPECT_EQ(edit_distance("plna", "plan"), 1U);      // one transposition
  EXPECT_EQ(edit_distance("purpel", "purple"), 1U);  // the same
  EXPECT_EQ(edit_distance("ab", "ba"), 1U);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3U);
  EXPECT_EQ(edit_distance("yelow", "yellow"), 1U);   // an insertion
  EXPECT_EQ(edit_distance("spacr", "spacer"), 1U);
  EXPECT_EQ(edit_distance("red", "blue"), 4U);
}

TEST(EditDistance, NoSubstringIsEditedTwice) {
  // "ca" -> "ac" -> "abc" would be 2, but that edits the transposed pair again: 3 here.
  EXPECT_EQ(edit_distance("ca", "abc"), 3U);
  EXPECT_EQ(edit_distance("abc", "ca"), 3U);
}

TEST(EditDistance, IsSymmetric) {
  for (const auto& [a, b] : {std::pair{"lever", "levre"}, std::pair{"shaft", "shift"}, std::pair{"", "x"}})
    EXPECT_EQ(edit_distance(a, b), edit_distance(b, a)) << a << " " << b;
}

}  // namespace
}  // namespace heed
