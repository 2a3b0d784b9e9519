// The loader's vocabulary check (src/core/vocabulary.hpp): the same first clash as comparing
// every use with every earlier one, in a bounded number of probes per use (issue 25, item 11:
// the comparison of every pair made 100,000 synonyms take 18.6 s and 200,000 take 44 s).
#include "core/vocabulary.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <string>
#include <vector>

namespace heed::detail {
namespace {

struct TestUse {
  std::string phrase;
  VocabularyIndex::Use use;
};

/// The definition: the first earlier use of the same phrase that clashes.
std::optional<std::size_t> first_clash(const std::vector<TestUse>& uses, std::size_t i) {
  const auto& u = uses[i].use;
  for (std::size_t j = 0; j < i; ++j) {
    if (uses[j].phrase != uses[i].phrase) continue;
    const auto& v = uses[j].use;
    if (u.noun != v.noun) return j;
    if (u.noun && u.kind != v.kind && !(u.synonym && v.synonym)) return j;
  }
  return std::nullopt;
}

TEST(VocabularyIndex, FindsTheSameFirstClashAsComparingEveryPair) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<TestUse> uses;
    const std::size_t n = 1 + rng() % 12;
    for (std::size_t i = 0; i < n; ++i) {
      const bool noun = rng() % 3 != 0;
      uses.push_back({std::string(1, static_cast<char>('a' + rng() % 3)), {noun, noun && rng() % 2 == 0, rng() % 3}});
    }
    VocabularyIndex index;
    for (std::size_t i = 0; i < n; ++i) {
      const auto want = first_clash(uses, i);
      ASSERT_EQ(index.add(uses[i].phrase, uses[i].use, i), want) << "trial " << trial << ", use " << i;
      if (want) break;  // the loader stops at the first clash
    }
  }
}

TEST(VocabularyIndex, ManySynonymsCostAFewProbesEach) {
  // 200,000 synonyms of one kind, then 200,000 more of another kind that share them (allowed),
  // then one name that is one of them: found, in at most four probes per use.
  constexpr std::size_t n = 200'000;
  std::vector<std::string> words;
  for (std::size_t i = 0; i < n; ++i) words.push_back(fmt::format("w{}", i));
  VocabularyIndex index;
  std::size_t added = 0;
  for (std::size_t kind = 0; kind < 2; ++kind)
    for (std::size_t i = 0; i < n; ++i) ASSERT_FALSE(index.add(words[i], {true, true, kind}, added++)) << i;
  EXPECT_EQ(index.add(words[n / 2], {true, false, 2}, added++), n / 2);
  EXPECT_EQ(index.add(words[7], {false, false, 0}, added++), 7U);  // a colour that is a noun
  EXPECT_LE(index.probes(), 4 * added);
}

}  // namespace
}  // namespace heed::detail
