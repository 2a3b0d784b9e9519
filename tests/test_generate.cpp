#include "heed/generate.hpp"

#include <gtest/gtest.h>

#include "heed/constraints.hpp"
#include "heed/counting.hpp"

#include <set>
#include <string>
#include <utility>
#include <vector>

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
  EXPECT_EQ(format_as(generate_assembly({.parts = 0}).error()), "--parts must be between 1 and 1024, not 0");
  EXPECT_EQ(format_as(generate_assembly({.parts = 5, .kinds = 6}).error()),
            "--kinds must be between 1 and 5 (no more kinds than the 5 parts), not 6");
  EXPECT_FALSE(generate_assembly({.parts = 1025}));
  EXPECT_EQ(format_as(generate_assembly({.parts = 500, .kinds = 193}).error()),
            "--kinds must be between 1 and 192 (the distinct colour and name pairs), not 193");
}

// The most parts a set can hold: an assembly that loads, with every part id distinct.
TEST(Generate, AThousandAndTwentyFourParts) {
  auto a = generate_assembly({.parts = 1024, .kinds = 192, .seed = 3});
  ASSERT_TRUE(a);
  ASSERT_EQ(a->parts.size(), 1024u);
  auto again = parse_assembly(to_toml(*a), "generated");
  ASSERT_TRUE(again) << format_as(again.error());
  EXPECT_EQ(again->parts.size(), 1024u);
  EXPECT_EQ(again->parts.back().id, a->parts.back().id);
}

TEST(GenerateAdvice, PinnedForASeed) {
  auto a = generate_assembly({.parts = 8, .kinds = 3, .seed = 3});
  ASSERT_TRUE(a);
  auto c = generate_advice(*a, {.per_part = 1.5, .seed = 7});
  ASSERT_TRUE(c);
  std::vector<std::pair<std::string, std::string>> got;
  for (const auto& k : *c) got.emplace_back(a->parts[k.before].id, a->parts[k.after].id);
  const std::vector<std::pair<std::string, std::string>> want = {
      {"green_shaft1", "blue_plate4"}, {"blue_plate3", "red_peg"},      {"blue_plate2", "green_shaft2"},
      {"blue_plate1", "green_shaft3"}, {"blue_plate1", "blue_plate2"},  {"green_shaft2", "green_shaft3"},
      {"blue_plate3", "blue_plate4"},  {"red_peg", "green_shaft1"},     {"green_shaft3", "blue_plate3"},
      {"blue_plate3", "green_shaft1"}, {"blue_plate2", "red_peg"},      {"red_peg", "blue_plate4"}};
  EXPECT_EQ(got, want);
}

TEST(GenerateAdvice, ConsistentDistinctAndSized) {
  for (std::size_t n : {2, 10, 20, 40, 80, 128}) {
    auto a = generate_assembly({.parts = n, .kinds = std::min<std::size_t>(n, 8), .seed = n});
    ASSERT_TRUE(a);
    auto c = generate_advice(*a, {.seed = 11});
    ASSERT_TRUE(c);
    EXPECT_EQ(c->size(), std::min(n * (n - 1) / 2, (3 * n + 1) / 2)) << n;
    std::vector<std::size_t> pos(n);
    for (std::size_t i = 0; i < n; ++i) pos[a->reference[i]] = i;
    std::set<std::pair<PartIndex, PartIndex>> seen;
    for (const auto& k : *c) {
      EXPECT_EQ(k.level, Constraint::Level::Part);
      EXPECT_EQ(k.weight, kDefaultWeight);
      EXPECT_LT(pos[k.before], pos[k.after]);  // the hidden order satisfies it
      EXPECT_TRUE(seen.insert({k.before, k.after}).second);
    }
    // the knowledge base accepts all of it as one piece of advice (no cycle)
    KnowledgeBase kb(*a);
    std::vector<Predicate> preds;
    for (const auto& k : *c) preds.push_back(Before{k.before, k.after});
    EXPECT_TRUE(kb.add("generated", preds).ok) << n;
  }
  auto a = generate_assembly({.parts = 40, .kinds = 8, .seed = 1});
  ASSERT_TRUE(a);
  auto x = generate_advice(*a, {.seed = 5}), y = generate_advice(*a, {.seed = 5}), z = generate_advice(*a, {.seed = 6});
  ASSERT_TRUE(x && y && z);
  auto pairs = [](const std::vector<Constraint>& v) {
    std::vector<std::pair<PartIndex, PartIndex>> p;
    for (const auto& k : v) p.emplace_back(k.before, k.after);
    return p;
  };
  EXPECT_EQ(pairs(*x), pairs(*y));
  EXPECT_NE(pairs(*x), pairs(*z));
  // every pair when asked for more than there are
  auto all = generate_advice(*a, {.per_part = 64.0});
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 40u * 39u / 2u);
}

TEST(GenerateAdvice, NeedsACompleteReference) {
  auto a = generate_assembly({.parts = 5, .kinds = 2, .seed = 1});
  ASSERT_TRUE(a);
  a->reference.pop_back();
  auto c = generate_advice(*a);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().message, "generated-5-2-1 has no reference order naming every part to draw advice from");
  a = generate_assembly({.parts = 5, .kinds = 2, .seed = 1});
  EXPECT_EQ(format_as(generate_advice(*a, {.per_part = -1.0}).error()), "--advice: must be between 0 and 64 per part");
}

}  // namespace
}  // namespace heed
