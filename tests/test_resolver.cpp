// The reference semantics with dialogue context (grammar/resolver.cpp, through the Dialogue):
// pronouns, "the same goes for", follow-ups, instance adjectives, groups, between, ambiguity.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grammar/translator.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

using Strings = std::vector<std::string>;

class Dialog : public ::testing::Test {
 protected:
  Assembly a = test::builtin("cranfield");
  KnowledgeBase kb{a};
  Dialogue d{a};

  /// Says a line that must be accepted; returns its predicates.
  Strings say(const std::string& s) {
    const AdviceOutcome o = give_advice(d, kb, s);
    EXPECT_TRUE(o.ok()) << s << "\n" << o.message();
    return o.predicates_text;
  }
  AdviceOutcome outcome(const std::string& s) { return give_advice(d, kb, s); }
};

TEST_F(Dialog, PronounsReferToThePreviousLineAndSaySo) {
  say("the spacer goes on after both square pegs");
  const AdviceOutcome o = outcome("then put the shaft in after it");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text, Strings{"before({spacer}, {shaft})"});
  EXPECT_EQ(o.translation.resolved, Strings{"'it' = the spacer"});
  EXPECT_EQ(say("the lever goes onto it"), Strings{"before({shaft}, {lever})"});
  EXPECT_FALSE(outcome("the red pegs come after them").ok()) << "nothing plural was placed: refused, not guessed";
}

TEST_F(Dialog, APluralPronounNeedsSomethingPlural) {
  say("the shaft before the lever");
  const AdviceOutcome o = outcome("the spacer after them");
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.message().find("'them': nothing plural was mentioned just before"), std::string::npos) << o.message();
  // Two single parts placed in one line are "those two".
  say("the shaft, then the spacer");
  EXPECT_EQ(say("those two before the lever"), Strings{"before({shaft, spacer}, {lever})"});
}

TEST_F(Dialog, TheSameGoesForRepeatsTheRelation) {
  say("the round pegs before the spacer");
  EXPECT_EQ(say("the same goes for the square pegs"), Strings{"before({square_peg1, square_peg2}, {spacer})"});
  say("the lever after the shaft");
  EXPECT_EQ(say("same for the spacer"), Strings{"before({shaft}, {spacer})"});
}

TEST_F(Dialog, NextFollowsTheEndOfThePreviousLine) {
  say("start with a yellow plate");
  EXPECT_EQ(say("then the two blue pegs"), Strings{"before({plate1}, {square_peg1, square_peg2})"});
  EXPECT_EQ(say("after that, the green spacer"), Strings{"before({square_peg1, square_peg2}, {spacer})"});
  EXPECT_EQ(say("next, the shaft, and after that the lever"),
            (Strings{"before({spacer}, {shaft})", "before({shaft}, {lever})"}));
}

// "the one" with nothing before it to stand for is refused: it used to become the first part
// of the assembly ("the one before the shaft" was plate1 before the shaft).
TEST_F(Dialog, TheOneWithNothingToStandForIsRefused) {
  const AdviceOutcome o = outcome("the one before the shaft");
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.message().find("'the one': nothing was named before it that 'one' could stand for"), std::string::npos)
      << o.message();
  EXPECT_TRUE(kb.history().empty());
  EXPECT_EQ(say("the blue one before the shaft"), Strings{"before({square_peg1}, {shaft})"});
  EXPECT_EQ(say("one red peg before the lever, and the other one after the spacer"),
            (Strings{"before({round_peg1}, {lever})", "before({spacer}, {round_peg2})"}));
}

TEST_F(Dialog, AFollowUpWithNothingBeforeItIsRefused) {
  const AdviceOutcome o = outcome("next, the shaft");
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.message().find("'then' after what?"), std::string::npos) << o.message();
  EXPECT_TRUE(kb.history().empty());
}

TEST_F(Dialog, AnInstanceAdjectiveNamesTheSamePartForTheWholeDialogue) {
  EXPECT_EQ(say("the top plate goes on at the very end"), Strings{"last(plate2)"});
  EXPECT_EQ(say("the spacer before the top plate"), Strings{"before({spacer}, {plate2})"});
  EXPECT_EQ(say("the base plate first"), Strings{"first(plate1)"});
}

TEST_F(Dialog, InstanceAdjectivesPickThePartWhoseIdNamesThem) {
  const Assembly p = test::builtin("pyramid");
  KnowledgeBase k(p);
  Dialogue dp(p);
  const AdviceOutcome o = give_advice(dp, k, "start with the centre red block");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text, Strings{"first(centre_block)"});
  const AdviceOutcome r = give_advice(dp, k, "the right red block after the left one");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r.predicates_text, Strings{"before(left_block, right_block)"});
}

TEST_F(Dialog, EverythingExceptAndBetween) {
  EXPECT_EQ(say("everything except the plates before the lever"),
            Strings{"before({round_peg1, round_peg2, square_peg1, square_peg2, shaft, spacer}, {lever})"});
  KnowledgeBase k2(a);
  Dialogue d2(a);
  const AdviceOutcome b = give_advice(d2, k2, "the spacer goes between the blue pegs and the shaft");
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b.predicates_text,
            (Strings{"before({square_peg1, square_peg2}, {spacer})", "before({spacer}, {shaft})"}));
}

TEST_F(Dialog, APartBeforeItselfIsRefused) {
  const AdviceOutcome o = outcome("the shaft before the shaft");
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.message().find("this puts the white shaft before itself"), std::string::npos) << o.message();
  EXPECT_TRUE(kb.history().empty());
}

TEST_F(Dialog, TwoReadingsThatDifferAreListedNotGuessed) {
  say("the shaft and the spacer before the red pegs");
  const Translation t = d.understand("it goes before the lever", kb);
  ASSERT_FALSE(t.ok);
  ASSERT_EQ(t.readings_to_pick.size(), 2u);
  EXPECT_EQ(t.readings_to_pick[0].echo, "the green spacer before the purple lever");
  EXPECT_EQ(t.readings_to_pick[1].echo, "the white shaft before the purple lever");
  EXPECT_NE(t.error->message.find("this can be read two ways"), std::string::npos);
}

TEST_F(Dialog, CorrectionsInWordsTakeAdviceBack) {
  say("the shaft before the spacer");
  say("the red pegs before the lever");
  AdviceOutcome o = outcome("cancel that");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{2});
  o = outcome("forget what I said about the shaft");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{1});
  EXPECT_TRUE(kb.active().empty());
  say("the round pegs before the shaft");
  o = outcome("no, I meant the square pegs");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{3});
  EXPECT_EQ(o.predicates_text, Strings{"before({square_peg1, square_peg2}, {shaft})"});
  o = outcome("no, the spacer before the shaft");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{4}) << "the latest advice about the same parts";
  o = outcome("delete advice 5");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{5});
  o = outcome("undo that");
  EXPECT_FALSE(o.ok());
  EXPECT_EQ(o.message(), "there is no advice to take back yet");
}

TEST_F(Dialog, APartPutInFrontIsTakenUpByItsPronoun) {
  EXPECT_EQ(say("the lever, wait for the shaft before that"), Strings{"before({shaft}, {lever})"});
  EXPECT_EQ(say("base faceplate is the datum part, it has to be first"), Strings{"first(plate1)"});
  // Within one sentence, "it" is the part of that sentence that agrees, not the line before.
  EXPECT_EQ(say("both square pegs precede the spacer, it seats on them"),
            Strings{"before({square_peg1, square_peg2}, {spacer})"});
}

TEST_F(Dialog, AQuantifierInAClauseOfItsOwn) {
  const AdviceOutcome all = outcome("blue square peg is before of green spacer, both of them");
  ASSERT_TRUE(all.ok()) << all.message();
  EXPECT_EQ(all.predicates_text, Strings{"before({square_peg1, square_peg2}, {spacer})"});
  EXPECT_EQ(all.translation.ignored, Strings{"both of them"});
  EXPECT_EQ(say("red peg before the shaft, only one of them"), Strings{"before({round_peg1}, {shaft})"});
  // "I mean both": the quantifier goes with the reference it replaces.
  const AdviceOutcome both = outcome("no, sorry, I mean both red pegs");
  ASSERT_TRUE(both.ok()) << both.message();
  EXPECT_EQ(both.retracted, std::vector<AdviceId>{2});
  EXPECT_EQ(both.predicates_text, Strings{"before({round_peg1, round_peg2}, {shaft})"});
}

TEST_F(Dialog, TheOthersAreTheOnesNotChosen) {
  Assembly g = test::builtin("gearbox");
  KnowledgeBase gkb{g};
  Dialogue gd{g};
  for (const char* s : {"among the bolts, one goes in before all the others", "one bolt before all the other bolts"}) {
    const AdviceOutcome o = give_advice(gd, gkb, s);
    ASSERT_TRUE(o.ok()) << s << "\n" << o.message();
    EXPECT_EQ(o.predicates_text, Strings{"before({bolt1}, {bolt2, bolt3, bolt4})"}) << s;
  }
  // "every part except the top plate": the excepted plate is one that can stand after.
  EXPECT_EQ(say("the lever is the last thing before the top plate"),
            Strings{"before({plate1, round_peg1, round_peg2, square_peg1, square_peg2, shaft, spacer}, {lever})"});
}

TEST_F(Dialog, CorrectionsThatSwapAPartOrTurnARelation) {
  say("wait for the lever before you do the red pegs");
  AdviceOutcome o = outcome("actually, wait for the spacer instead of the lever before the red pegs");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{1});
  EXPECT_EQ(o.predicates_text, Strings{"before({spacer}, {round_peg1, round_peg2})"});
  EXPECT_EQ(kb.history().back().text, "wait for the spacer before the red pegs") << "what is recorded stands alone";
  say("round pegs before the shaft");
  o = outcome("actually I meant after the shaft, not before");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{3});
  EXPECT_EQ(o.predicates_text, Strings{"before({shaft}, {round_peg1, round_peg2})"});
  // only the part named changes sides
  say("the square pegs before the lever and the spacer");
  o = outcome("no, I meant after the lever, not before");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text,
            (Strings{"before({square_peg1, square_peg2}, {spacer})", "before({lever}, {square_peg1, square_peg2})"}));
}

TEST_F(Dialog, ScenesConditionsAndGroupNames) {
  EXPECT_EQ(say("for to put the red pegs you need first the spacer"), Strings{"before({spacer}, {round_peg1, round_peg2})"});
  EXPECT_EQ(say("after the round pegs are done, close it up with the other yellow plate"),
            Strings{"before({round_peg1, round_peg2}, {plate2})"});
  EXPECT_EQ(say("the dowel pins, i.e. the red round pegs, ought to precede the lever"),
            Strings{"before({round_peg1, round_peg2}, {lever})"});
  Assembly p = test::builtin("pyramid");
  KnowledgeBase pkb{p};
  Dialogue pd{p};
  AdviceOutcome o = give_advice(pd, pkb, "bottom row first, all of it, then everything else");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text,
            Strings{"before({left_block, centre_block, right_block}, {middle_left, middle_right, top})"})
      << "a row is all its blocks, and said twice it is kept once";
  o = give_advice(pd, pkb, "within the bottom row, the centre block comes before the rest of the reds");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text, Strings{"before({centre_block}, {left_block, right_block})"});
  o = give_advice(pd, pkb, "the centre and left reds can go in either way round");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_TRUE(o.predicates_text.empty());
  o = give_advice(pd, pkb, "when the blue blocks go on, either one first is fine");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_TRUE(o.predicates_text.empty());
}

TEST_F(Dialog, ForgetAboutAPartPrefersTheAdviceThatNamesIt) {
  say("the shaft before the lever");
  say("the spacer after every other part except the top plate");
  const AdviceOutcome o = outcome("forget the one about the shaft");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.retracted, std::vector<AdviceId>{1}) << "advice 2 orders the shaft only through 'everything'";
}

TEST_F(Dialog, QuestionsAndTalkAreNeitherAdviceNorErrors) {
  const AdviceOutcome q = outcome("how many sequences are left?");
  EXPECT_FALSE(q.ok());
  EXPECT_TRUE(q.informational());
  EXPECT_EQ(q.translation.intent, Intent::Question);
  EXPECT_EQ(q.translation.question.kind, Question::Kind::Count);
  const AdviceOutcome w = outcome("why is the spacer before the lever?");
  EXPECT_EQ(w.translation.question.kind, Question::Kind::Why);
  EXPECT_EQ(w.translation.question.a, std::vector<PartIndex>{7});
  EXPECT_EQ(w.translation.question.b, std::vector<PartIndex>{8});
  const AdviceOutcome hi = outcome("good morning!");
  EXPECT_TRUE(hi.informational());
  EXPECT_EQ(hi.translation.intent, Intent::Chat);
  // A request with a question mark is advice.
  EXPECT_EQ(say("Could you please always start with one of the yellow faceplates?"), Strings{"first(plate1)"});
  EXPECT_TRUE(kb.history().size() == 1);
}

}  // namespace
}  // namespace heed
