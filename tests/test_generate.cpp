#include "heed/generate.hpp"

#include <gtest/gtest.h>

#include "heed/constraints.hpp"
#include "heed/counting.hpp"

namespace heed {
namespace {

TEST(Generate, SameSeedSameAssembly) {
  auto a = generate_assembly({.parts = 30, .kinds = 6, .seed = 42});
  auto b = generate_assembly({.parts = 30, .kinds = 6, .seed = 42});
  auto c = generate_assembly({.parts = 30, .kinds = 6, .seed = 43});
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(to_toml(*a), to_toml(*b));
  EXPECT_NE(to_toml(*a), to_toml(*c));
}

TEST(Generate, ProducesALoadableAcyclicAssembly) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto a = generate_assembly({.parts = 40, .kinds = 8, .seed = seed, .relations_per_part = 1.5});
    ASSERT_TRUE(a) << "seed " << seed;
    EXPECT_EQ(a->size(), 40u);
    EXPECT_EQ(a->colours().size(), 8u);
    EXPECT_EQ(a->physical.size(), 60u) << "seed " << seed;
    // what it writes, the loader accepts (ids unique, relation acyclic, reference valid)
    auto again = parse_assembly(to_toml(*a), "generated");
    ASSERT_TRUE(again) << "seed " << seed << ": " << format_as(again.error());
    EXPECT_EQ(again->reference, a->reference);
  }
}

TEST(Generate, SeveralPartsPerKind) {
  auto a = generate_assembly({.parts = 10, .kinds = 3, .seed = 5});
  ASSERT_TRUE(a);
  EXPECT_EQ(a->parts[0].id, a->parts[0].colour + "_" + a->parts[0].name + "1");
}

TEST(Generate, RejectsBadSizes) {
  EXPECT_EQ(format_as(generate_assembly({.parts = 0}).error()), "--parts: must be between 1 and 128, not 0");
  EXPECT_EQ(format_as(generate_assembly({.parts = 5, .kinds = 6}).error()),
            "--kinds: must be between 1 and 5 (the number of parts, at most 192), not 6");
  EXPECT_FALSE(generate_assembly({.parts = 500}));
}

}  // namespace
}  // namespace heed
