// Action selection (learn/policy.hpp): greedy with ties to the lowest index, epsilon-greedy
// exploration drawing from the run's engine.
#include <gtest/gtest.h>

#include <vector>

#include "learn/policy.hpp"

namespace heed::learn {
namespace {

TEST(Policy, ArgmaxTakesTheLargestMemberAndTheFirstOnTies) {
  const std::vector<double> v{1.0, 5.0, 9.0, 5.0};
  auto value = [&](std::size_t i) { return v[i]; };
  EXPECT_EQ(argmax_ordered(std::uint64_t{0b1011}, value), 1U);  // 2 (value 9) is not allowed; 1 and 3 tie
  EXPECT_EQ(argmax_ordered(std::uint64_t{0b1111}, value), 2U);
  EXPECT_EQ(argmax_ordered(std::uint64_t{0b1000}, value), 3U);
  PartSet s;
  s.insert(2);
  s.insert(5);
  s.insert(70);
  auto big = [](std::size_t i) { return i == 70 ? 4.0 : 3.0; };
  EXPECT_EQ(argmax_ordered(s, big), 70U);
  auto flat = [](std::size_t) { return -1.0; };
  EXPECT_EQ(argmax_ordered(s, flat), 2U);
}

TEST(Policy, MembersByRank) {
  EXPECT_EQ(nth_member(std::uint64_t{0b101100}, 0), 2U);
  EXPECT_EQ(nth_member(std::uint64_t{0b101100}, 1), 3U);
  EXPECT_EQ(nth_member(std::uint64_t{0b101100}, 2), 5U);
  EXPECT_EQ(member_count(std::uint64_t{0b101100}), 3U);
  PartSet s;
  s.insert(1);
  s.insert(64);
  s.insert(65);
  EXPECT_EQ(nth_member(s, 0), 1U);
  EXPECT_EQ(nth_member(s, 1), 64U);
  EXPECT_EQ(nth_member(s, 2), 65U);
  EXPECT_EQ(member_count(s), 3U);
}

TEST(Policy, GreedyDrawsNothing) {
  const EpsilonGreedy greedy(0.0);
  Rng r(1);
  const auto before = r.state();
  auto value = [](std::size_t i) { return static_cast<double>(i); };
  EXPECT_FALSE(greedy.explore(r));
  EXPECT_EQ(greedy.select(std::uint64_t{0b0111}, value, r), 2U);
  EXPECT_EQ(r.state(), before);
}

TEST(Policy, ExplorationDrawsOnceToDecideAndOnceToPick) {
  auto value = [](std::size_t i) { return static_cast<double>(i); };
  // Rng(1) draws 0xb3f2af6d0fc710c5, then 0x853b559647364cea (below(3) = 1).
  const EpsilonGreedy always(1.0);
  Rng r(1);
  EXPECT_EQ(always.select(std::uint64_t{0b1110}, value, r), 2U);  // the member of rank 1 of {1, 2, 3}
  EXPECT_EQ(r.next(), 0x92f89756082a4514ULL);                     // two draws were used
  // With epsilon 0.5 the first draw (above 2^63) says exploit: the greedy choice, one draw.
  const EpsilonGreedy half(0.5);
  Rng h(1);
  EXPECT_EQ(half.select(std::uint64_t{0b1110}, value, h), 3U);
  EXPECT_EQ(h.next(), 0x853b559647364ceaULL);
  // select_known() takes the greedy choice from the caller and draws the same.
  Rng k(1);
  EXPECT_EQ(half.select_known(std::uint64_t{0b1110}, [] { return std::size_t{1}; }, k), 1U);
  EXPECT_EQ(k.state(), [] {
    Rng x(1);
    x.next();
    return x.state();
  }());
}

}  // namespace
}  // namespace heed::learn
