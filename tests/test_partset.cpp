#include "heed/partset.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace heed {
namespace {

TEST(PartSet, InsertEraseContainsAcrossWords) {
  PartSet s;
  EXPECT_TRUE(s.empty());
  s.insert(0);
  s.insert(63);
  s.insert(64);
  s.insert(127);
  EXPECT_EQ(s.size(), 4u);
  EXPECT_TRUE(s.contains(63));
  EXPECT_TRUE(s.contains(64));
  EXPECT_FALSE(s.contains(65));
  s.erase(63);
  EXPECT_FALSE(s.contains(63));
  EXPECT_EQ(s.size(), 3u);
}

TEST(PartSet, FirstNAndSetAlgebra) {
  EXPECT_EQ(PartSet::first_n(0).size(), 0u);
  EXPECT_EQ(PartSet::first_n(9).size(), 9u);
  EXPECT_EQ(PartSet::first_n(64).size(), 64u);
  EXPECT_EQ(PartSet::first_n(80).size(), 80u);
  EXPECT_TRUE(PartSet::first_n(80).contains(79));
  EXPECT_FALSE(PartSet::first_n(80).contains(80));
  const PartSet a = PartSet{}.with(1).with(70), b = PartSet{}.with(70).with(2);
  EXPECT_EQ((a | b).size(), 3u);
  EXPECT_EQ((a & b), PartSet{}.with(70));
  EXPECT_EQ((a - b), PartSet{}.with(1));
  EXPECT_TRUE(a.intersects(b));
  EXPECT_TRUE(PartSet{}.with(70).subset_of(a));
  EXPECT_FALSE(a.subset_of(b));
}

TEST(PartSet, ForEachVisitsInIncreasingOrder) {
  const PartSet s = PartSet{}.with(100).with(3).with(64).with(5);
  std::vector<std::size_t> seen;
  s.for_each([&](std::size_t i) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{3, 5, 64, 100}));
}

TEST(PartSet, EqualSetsHashEqually) {
  EXPECT_EQ(PartSet{}.with(3).with(90).hash(), PartSet{}.with(90).with(3).hash());
  EXPECT_NE(PartSet{}.with(3).hash(), PartSet{}.with(4).hash());
}

}  // namespace
}  // namespace heed
