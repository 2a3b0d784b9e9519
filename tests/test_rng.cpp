// The run's random engine (learn/rng.hpp): exact numbers, so that a seed gives the same run
// with every standard library and compiler. The expected values are from an independent
// implementation of splitmix64 and xoshiro256**.
#include <gtest/gtest.h>

#include <vector>

#include "learn/rng.hpp"

namespace heed::learn {
namespace {

TEST(Rng, Splitmix64MatchesTheReference) {
  std::uint64_t x = 0;
  EXPECT_EQ(splitmix64(x), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(x, 0x9e3779b97f4a7c15ULL);  // the state advanced by the golden gamma
}

TEST(Rng, SeedingAndTheFirstDraws) {
  Rng r(1);
  EXPECT_EQ(r.state(), (Rng::State{0x910a2dec89025cc1ULL, 0xbeeb8da1658eec67ULL, 0xf893a2eefb32555eULL,
                                   0x71c18690ee42c90bULL}));
  EXPECT_EQ(r.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(r.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(r.next(), 0x92f89756082a4514ULL);
}

TEST(Rng, BelowAndChanceUseOneDrawEach) {
  Rng r(1);
  std::vector<std::uint32_t> below;
  for (int i = 0; i < 5; ++i) below.push_back(r.below(10));
  EXPECT_EQ(below, (std::vector<std::uint32_t>{7, 5, 5, 3, 6}));
  Rng c(1);
  std::vector<bool> heads;
  for (int i = 0; i < 5; ++i) heads.push_back(c.chance(std::uint64_t{1} << 63));
  EXPECT_EQ(heads, (std::vector<bool>{false, false, false, true, false}));
  EXPECT_EQ(c.state(), r.state());  // five draws each
}

TEST(Rng, ProbabilityThresholds) {
  EXPECT_EQ(probability_threshold(0.0), 0U);
  EXPECT_EQ(probability_threshold(-1.0), 0U);
  EXPECT_EQ(probability_threshold(0.25), 0x4000000000000000ULL);
  EXPECT_EQ(probability_threshold(1.0), ~std::uint64_t{0});
  Rng r(9);
  EXPECT_FALSE(r.chance(probability_threshold(0.0)));  // never, whatever the draw
}

TEST(Rng, RunSeedsDependOnSeedAndIndexOnly) {
  EXPECT_EQ(run_seed(1, 0), 0xf2c5ebc6a20b2953ULL);
  EXPECT_EQ(run_seed(1, 1), 0x8bca6b3121ea32ebULL);
  EXPECT_NE(run_seed(2, 0), run_seed(1, 0));
}

TEST(Rng, StateRoundTrips) {
  Rng a(5);
  a.next();
  Rng b(0);
  b.set_state(a.state());
  EXPECT_EQ(a.next(), b.next());
  a.reseed(1);
  EXPECT_EQ(a.next(), 0xb3f2af6d0fc710c5ULL);
}

}  // namespace
}  // namespace heed::learn
