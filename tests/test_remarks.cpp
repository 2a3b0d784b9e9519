// remark_boundaries(), softening_boundaries(), before_separator() and after_separator() (grammar/remarks.cpp): a remark after the advice.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grammar/front.hpp"
#include "grammar/remarks.hpp"
#include "support/test_support.hpp"

namespace heed::grammar {
namespace {

/// The sentence before each boundary that `boundaries` finds, latest first, on a built-in
/// assembly.
template <class Boundaries>
std::vector<std::string> before_each(const std::string& assembly, const std::string& sentence, Boundaries boundaries) {
  const Assembly a = test::builtin(assembly);
  const Vocabulary v = make_vocabulary(a);
  auto lx = lex(sentence, v);
  if (!lx) return {"error: " + lx.error().message};
  auto n = canonicalise(*lx, 0, lx->words.size(), v);
  if (!n) return {"error: " + n.error().message};
  std::vector<std::string> out;
  for (const std::size_t at : boundaries(*n, *lx, v)) out.push_back(before_separator(*n, at).text);
  return out;
}

/// The sentence before each remark boundary.
std::vector<std::string> cuts(const std::string& assembly, const std::string& sentence) {
  return before_each(assembly, sentence, [](const Normalised& n, const Lexed& lx, const Vocabulary& v) {
    return remark_boundaries(n, lx, v);
  });
}

/// The sentence before each softening boundary.
std::vector<std::string> softened(const std::string& assembly, const std::string& sentence) {
  return before_each(assembly, sentence, [](const Normalised& n, const Lexed& lx, const Vocabulary&) {
    return softening_boundaries(n, lx);
  });
}

using Strings = std::vector<std::string>;

TEST(Remarks, ARemarkAfterTheAdviceIsCutOff) {
  EXPECT_EQ(cuts("wheel-hub", "The wheel must never come before the brake caliper, this is important."),
            (Strings{"the wheel never before the brake caliper"}));
  EXPECT_EQ(cuts("gearbox", "Never put the seal in before both gears are on. Last week somebody did that and it leaked."),
            (Strings{"never the seal before both gears"}));
}

TEST(Remarks, ARemarkThatTheAdviceIsOnlyAWishSoftensIt) {
  EXPECT_EQ(softened("bookshelf", "the lower shelf before the upper shelf. This is not a hard requirement."),
            (Strings{"the ^lower shelf before the ^upper shelf"}));
  EXPECT_EQ(softened("gearbox", "the seal before the cover, but this is only a preference and not a strict rule"),
            (Strings{"the seal before the cover"}));
  // Firmness said, or a remark about something else: nothing softens.
  EXPECT_EQ(softened("gearbox", "the seal before the cover, this is important"), Strings{});
  EXPECT_EQ(softened("gearbox", "the seal before the cover, it is not the bolts"), Strings{});
}

TEST(Remarks, TheRemarkIsWhatFollowsTheSeparator) {
  const Assembly a = test::builtin("wheel-hub");
  const Vocabulary v = make_vocabulary(a);
  auto lx = lex("The wheel must never come before the brake caliper, this is important.", v);
  ASSERT_TRUE(lx);
  auto n = canonicalise(*lx, 0, lx->words.size(), v);
  ASSERT_TRUE(n);
  const auto at = remark_boundaries(*n, *lx, v);
  ASSERT_EQ(at.size(), 1u);
  const Normalised cut = before_separator(*n, at[0]);
  const Normalised remark = after_separator(*n, at[0]);
  EXPECT_EQ(remark.original_slice(0, remark.text.size()), "this is important");
  EXPECT_EQ(cut.original_slice(0, cut.text.size()), "The wheel must never come before the brake caliper");
}

TEST(Remarks, WhatOrdersFreesHedgesOrAsksIsNoRemark) {
  EXPECT_EQ(cuts("cranfield", "the shaft before the lever, not the pegs"), Strings{});           // a part
  EXPECT_EQ(cuts("cranfield", "the shaft before the lever, in this order"), Strings{});          // an order
  EXPECT_EQ(cuts("cranfield", "the shaft before the lever, or the other way round"), Strings{}); // a choice
  EXPECT_EQ(cuts("cranfield", "the shaft before the lever, but it is not important"), Strings{}); // a hedge
  EXPECT_EQ(cuts("cranfield", "the shaft before the lever, is that allowed?"), Strings{});       // a question
  EXPECT_EQ(cuts("cranfield", "the shaft before the lever, maybe"), Strings{});
  EXPECT_EQ(cuts("cranfield", "the shaft before the lever, unless it rains"), Strings{});
  EXPECT_EQ(cuts("wheel-hub", "The wheel must never come before the brake calipr, this is important."),
            (Strings{"the wheel never before the brake caliper"}));  // a typo before the remark is still read
  EXPECT_EQ(cuts("wheel-hub", "The wheel must never come before the brake caliper, says zorblat."),
            Strings{});  // a word nobody knows could be a part
}

TEST(Remarks, SentencesAfterTheFirstAreFoundAndCut) {
  const Assembly a = test::builtin("cranfield");
  const Vocabulary v = make_vocabulary(a);
  auto n = normalise("The shaft before the lever. The pegs, in any order. Thanks", v);
  ASSERT_TRUE(n) << n.error().message;
  const auto at = sentence_boundaries(*n);
  ASSERT_EQ(at.size(), 1u) << n->text;  // "Thanks" is dropped with its full stop
  EXPECT_EQ(after_separator(*n, at[0]).text, "the pegs , anyorder");
  EXPECT_EQ(after_separator(*n, at[0]).original_slice(0, after_separator(*n, at[0]).text.size()), "The pegs, in any order");
  EXPECT_EQ(before_separator(*n, at[0]).text, "the shaft before the lever");
}

}  // namespace
}  // namespace heed::grammar
