// The parser and its syntax tree (grammar/front.hpp: normalise + parse_advice), no Spirit here.
#include <gtest/gtest.h>

#include <string>

#include "grammar/front.hpp"
#include "grammar/translator.hpp"
#include "heed/constraints.hpp"
#include "support/test_support.hpp"

namespace heed::grammar {
namespace {

class Grammar : public ::testing::Test {
 protected:
  Assembly a = test::builtin("cranfield");
  Vocabulary v = make_vocabulary(a);

  Expected<ast::Sentence> parse(const std::string& s) {
    auto n = normalise(s, v);
    if (!n) return n.error();
    return parse_advice(*n, v);
  }
  int colour(const std::string& c) const {
    for (std::size_t i = 0; i < v.colours.size(); ++i)
      if (v.colours[i] == c) return static_cast<int>(i);
    return -99;
  }
};

TEST_F(Grammar, NormaliseKeepsColumns) {
  auto n = normalise("  Red,BLUE  before  yellow.", v);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(n->text, "red , blue before yellow");
  EXPECT_EQ(n->column_at(0), 3);
  EXPECT_EQ(n->column_at(6), 7);
  EXPECT_EQ(n->column_at(11), 13);
  EXPECT_FALSE(n->soft);
  auto s = normalise("Ideally red before blue if possible", v);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->soft);
  EXPECT_EQ(s->text, "red before blue");
}

TEST_F(Grammar, PrecedenceTree) {
  auto t = parse("Place all red, blue and white objects before the green, purple and yellow block");
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->clauses.size(), 1u);
  const auto* p = std::get_if<ast::Precedence>(&t->clauses[0].body);
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->lhs.size(), 1u);
  EXPECT_EQ(p->lhs[0].det, ast::Det::All);
  EXPECT_EQ(p->lhs[0].colours, (std::vector<int>{colour("red"), colour("blue"), colour("white")}));
  EXPECT_EQ(p->lhs[0].noun.kind, ast::kGeneric);
  EXPECT_TRUE(p->lhs[0].noun.plural);
  EXPECT_EQ(p->rel, ast::Rel::Before);
  ASSERT_EQ(p->rhs.size(), 1u);
  EXPECT_EQ(p->rhs[0].det, ast::Det::The);
  EXPECT_EQ(p->rhs[0].colours.size(), 3u);
  EXPECT_FALSE(p->rhs[0].noun.plural);
}

TEST_F(Grammar, ClauseKinds) {
  auto kinds = [&](const std::string& s) {
    auto t = parse(s);
    std::string out;
    if (!t) return "error: " + t.error().message;
    for (const auto& c : t->clauses) out += std::to_string(c.body.index());
    return out;
  };
  // ClauseBody: 0 Precedence, 1 Fronted, 2 Edge, 3 Chain, 4 AnyOrder, 5 ActionOrder.
  EXPECT_EQ(kinds("red before blue"), "0");
  EXPECT_EQ(kinds("before the lever, the shaft"), "1");
  EXPECT_EQ(kinds("start with yellow"), "2");
  EXPECT_EQ(kinds("the lever last"), "2");
  EXPECT_EQ(kinds("red then blue then white"), "3");
  EXPECT_EQ(kinds("red, blue and white in that order"), "3");
  EXPECT_EQ(kinds("red and blue in any order"), "4");
  EXPECT_EQ(kinds("grasp before transporting"), "5");
  EXPECT_EQ(kinds("start with yellow, red before blue and then the lever last"), "202");
  EXPECT_EQ(kinds("start with yellow and then red before blue"), "20");
  EXPECT_EQ(kinds("start with yellow and then red"), "3");
}

TEST_F(Grammar, RefsWithNumbersAndOther) {
  auto t = parse("the two red pegs before the other square peg");
  ASSERT_TRUE(t) << t.error().message;
  const auto& p = std::get<ast::Precedence>(t->clauses[0].body);
  EXPECT_EQ(p.lhs[0].number, 2u);
  EXPECT_EQ(p.lhs[0].det, ast::Det::The);
  EXPECT_EQ(p.rhs[0].det, ast::Det::Other);
  EXPECT_EQ(v.kinds[static_cast<std::size_t>(p.rhs[0].noun.kind)].singular, "square peg");
}

TEST_F(Grammar, ExpectationPointsAfterKeywords) {
  auto t = parse("start with before");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().column, 12);
  EXPECT_EQ(t.error().message.rfind("expected a part (such as 'the shaft' or 'yellow') at column 12, found 'before'", 0), 0u)
      << t.error().message;
  auto u = parse("red before blue green");
  ASSERT_FALSE(u);
  EXPECT_EQ(u.error().column, 17);
  // The example is the loaded assembly's (issue 26, item 5: the gearbox was told 'the red peg').
  const Assembly gearbox = test::builtin("gearbox");
  const Vocabulary gv = make_vocabulary(gearbox);
  const auto gn = normalise("start with before", gv);
  ASSERT_TRUE(gn) << gn.error().message;
  const auto g = parse_advice(*gn, gv);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("such as 'the housing' or 'grey'"), std::string::npos) << g.error().message;
}

TEST_F(Grammar, UnknownWordsGetSuggestions) {
  EXPECT_EQ(suggestions("purpel", v), std::vector<std::string>{"purple"});
  EXPECT_EQ(suggestions("shfat", v), std::vector<std::string>{"shaft"});
  // An unknown word next to a part could name a part: the Translator refuses it, pointing at it.
  const KnowledgeBase kb(a);
  const Translation t = Translator(a).translate("Magenta before yellow", kb);
  ASSERT_FALSE(t.ok);
  ASSERT_TRUE(t.error);
  EXPECT_EQ(t.error->column, 1);
  EXPECT_EQ(t.error->message.rfind("unknown word 'magenta' at column 1: the colours here are yellow, red, blue", 0), 0u)
      << t.error->message;
  EXPECT_NE(t.error->message.find("\n  Magenta before yellow\n  ^^^^^^^"), std::string::npos) << t.error->message;
}

TEST_F(Grammar, CaretCountsCodePoints) {
  const KnowledgeBase kb(a);
  const Translation t = Translator(a).translate("r\xc3\xa9" "dd before blue", kb);
  ASSERT_FALSE(t.ok);
  ASSERT_TRUE(t.error);
  EXPECT_EQ(t.error->column, 1);
  EXPECT_NE(t.error->message.find("\n  ^^^^"), std::string::npos) << t.error->message;
  EXPECT_EQ(t.error->message.find("\n  ^^^^^"), std::string::npos) << "four code points, five bytes";
}

}  // namespace
}  // namespace heed::grammar
