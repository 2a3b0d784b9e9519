// Answers to questions (src/repl/questions.cpp): exact facts on Cranfield.
#include <gtest/gtest.h>

#include <cmath>

#include "grammar/translator.hpp"
#include "repl/questions.hpp"
#include "support/test_support.hpp"

namespace heed::repl {
namespace {

class Questions : public ::testing::Test {
 protected:
  Assembly a = test::builtin("cranfield");
  KnowledgeBase kb{a};
  Dialogue d{a};
  Answer ask(const std::string& s) {
    const Translation t = d.understand(s, kb);
    EXPECT_EQ(t.intent, Intent::Question) << s;
    return answer(t.question, kb);
  }
  void say(const std::string& s) { ASSERT_TRUE(give_advice(d, kb, s).ok()) << s; }
};

TEST_F(Questions, HowManyAreLeft) {
  EXPECT_EQ(ask("how many sequences are left?").text,
            "840 sequences meet the advice and the physical precedence (840 physically possible without advice)");
  say("the shaft then the spacer then the lever");
  // B1, B2, W before G before P, the round pegs anywhere: 3! orders times 7 * 6 places = 252.
  EXPECT_EQ(ask("how many ways are there now?").json["sequences"], 252);
  EXPECT_EQ(ask("how many ways are there now?").json["sequences_kind"], "exact");
}

SequenceCount exact(std::uint64_t v) {
  SequenceCount c;
  c.value = v;
  c.digits = std::to_string(v);
  c.approx = static_cast<double>(v);
  c.log10 = std::log10(c.approx);
  return c;
}

// Issue 26, item 4: in a terminal an answer never waits for a count; it says what it knows
// and that the count follows. Item 13: one sequence "meets".
TEST_F(Questions, CountsNotKnownYetAreSaidToFollow) {
  const Translation t = d.understand("how many are left?", kb);
  const KnownCounts none;
  const Answer unknown = answer(t.question, kb, nullptr, &none);
  EXPECT_TRUE(unknown.counting);
  EXPECT_EQ(unknown.text,
            "counting… sequences meet the advice and the physical precedence (counting… physically possible without "
            "advice); the count follows when it is ready");
  EXPECT_TRUE(unknown.json["sequences"].is_null());
  EXPECT_EQ(unknown.json["sequences_kind"], "counting");
  const KnownCounts half{exact(1), std::nullopt, exact(840)};
  const Answer b = answer(t.question, kb, nullptr, &half);
  EXPECT_FALSE(b.counting);
  EXPECT_EQ(b.text, "1 sequence meets the advice and the physical precedence (840 physically possible without advice)");
  EXPECT_EQ(b.json["physical_sequences"], 840);
  EXPECT_TRUE(b.json["advice_only_sequences"].is_null());
  const Answer judge = answer(d.understand("is that too strict?", kb).question, kb, nullptr, &none);
  EXPECT_TRUE(judge.counting);
  EXPECT_NE(judge.text.find("the advice rules out (counting…) of counting… physically valid sequences"), std::string::npos)
      << judge.text;
}

// Issue 26, item 16: a question with a false premise was answered as if it were true.
TEST_F(Questions, AFalsePremiseIsSaidFirst) {
  const Answer r = ask("why is the lever before the shaft?");
  EXPECT_EQ(r.text, "lever does not come before shaft: shaft comes before lever because: shaft before lever (the "
                    "physical precedence)");
  EXPECT_FALSE(r.json["premise_true"].get<bool>());
  EXPECT_TRUE(ask("why is the shaft before the lever?").json["premise_true"].get<bool>());
}

TEST_F(Questions, WhyNamesTheAdviceAndThePhysics) {
  say("the spacer before the shaft");
  EXPECT_EQ(ask("why is the spacer before the lever?").text,
            "spacer comes before lever because: spacer before shaft (advice 1: \"the spacer before the shaft\"); "
            "shaft before lever (the physical precedence)");
  EXPECT_EQ(ask("why must the red pegs go before the lever?").text,
            "nothing orders round_peg1 and lever: either may come first");
}

TEST_F(Questions, FirstAfterAndWhatIsFree) {
  EXPECT_EQ(ask("what comes first?").text, "plate1 must come first");
  EXPECT_EQ(ask("what comes after the shaft?").json["must_come_after"], (nlohmann::json{"plate2", "lever"}));
  say("the red pegs before the blue pegs");
  const Answer free = ask("what is still free?");
  // Of the 21 pairs among the seven middle parts, 9 are ordered (R<B: 4, B<G: 2, R<G: 2, W<P: 1).
  EXPECT_EQ(free.json["free_pairs"], 12);
  EXPECT_EQ(free.json["unmentioned"], (nlohmann::json{"plate1", "plate2", "shaft", "spacer", "lever"}));
}

TEST_F(Questions, OverAndUnderConstrainingAreJudgedAgainstThePhysics) {
  say("the shaft before the spacer");
  const Answer j = ask("is that too strict?");
  // With W < G: 18 orders of B1, B2, W, G, P times 42 places for the round pegs = 756 of 840.
  EXPECT_EQ(j.json["ruled_out"], "84");
  EXPECT_EQ(j.json["over"], (nlohmann::json{"shaft before spacer"}));
  EXPECT_EQ(j.json["under"].size(), 3u);
  EXPECT_NE(j.text.find("the advice alone would still allow physically impossible orders"), std::string::npos);
}

}  // namespace
}  // namespace heed::repl
