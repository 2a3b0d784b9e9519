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

// Sets reach 1,024 parts; a set that once held a high part and lost it equals (and hashes
// like) one that never held it, and the algebra is right across words.
TEST(PartSet, UpToAThousandAndTwentyFourParts) {
  EXPECT_EQ(kMaxParts, 1024u);
  EXPECT_EQ(PartSet::first_n(1024).size(), 1024u);
  EXPECT_TRUE(PartSet::first_n(1024).contains(1023));
  EXPECT_EQ(PartSet::first_n(700).size(), 700u);
  PartSet high = PartSet{}.with(3).with(1000);
  EXPECT_EQ(high.size(), 2u);
  EXPECT_TRUE(high.contains(1000));
  high.erase(1000);
  EXPECT_EQ(high, PartSet{}.with(3));
  EXPECT_EQ(PartSet{}.with(3), high);
  EXPECT_EQ(high.hash(), PartSet{}.with(3).hash());
  const PartSet a = PartSet{}.with(1).with(500).with(1023), b = PartSet{}.with(500).with(2);
  EXPECT_EQ((a | b), PartSet{}.with(1).with(2).with(500).with(1023));
  EXPECT_EQ((b | a), (a | b));
  EXPECT_EQ((a & b), PartSet{}.with(500));
  EXPECT_EQ((b & a), PartSet{}.with(500));
  EXPECT_EQ((a - b), PartSet{}.with(1).with(1023));
  EXPECT_EQ((b - a), PartSet{}.with(2));
  EXPECT_TRUE(PartSet{}.with(1023).subset_of(a));
  EXPECT_FALSE(PartSet{}.with(1022).subset_of(a));
  EXPECT_FALSE(a.subset_of(PartSet{}.with(1)));
  EXPECT_TRUE(a.intersects(PartSet{}.with(1023)));
  EXPECT_FALSE(a.intersects(PartSet{}.with(1022)));
  EXPECT_TRUE((PartSet::first_n(1024) - PartSet::first_n(1024)).empty());
  std::vector<std::size_t> seen;
  a.for_each([&](std::size_t i) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 500, 1023}));
}

}  // namespace
}  // namespace heed
