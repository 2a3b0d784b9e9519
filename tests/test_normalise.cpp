// Normalisation (grammar/normalise.cpp): what the grammar reads of the way workers type.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grammar/front.hpp"
#include "support/test_support.hpp"

namespace heed::grammar {
namespace {

class Normalise : public ::testing::Test {
 protected:
  Assembly a = test::builtin("cranfield");
  Vocabulary v = make_vocabulary(a);

  std::string text(const std::string& s) {
    auto n = normalise(s, v);
    return n ? n->text : "error: " + n.error().message;
  }
  std::vector<std::string> words(const std::string& s) {
    auto l = lex(s, v);
    std::vector<std::string> out;
    if (!l) return {"error: " + l.error().message};
    for (const auto& w : l->words) out.push_back(w.text);
    return out;
  }
};

using Strings = std::vector<std::string>;

TEST_F(Normalise, ContractionsWithAndWithoutTheApostrophe) {
  EXPECT_EQ(words("don't"), (Strings{"do", "not"}));
  EXPECT_EQ(words("dont"), (Strings{"do", "not"}));
  EXPECT_EQ(words("can't"), (Strings{"can", "not"}));
  EXPECT_EQ(words("won\u2019t"), (Strings{"will", "not"}));
  EXPECT_EQ(words("I'd"), (Strings{"i", "would"}));
  EXPECT_EQ(words("they're"), (Strings{"they", "are"}));
  EXPECT_EQ(words("it's"), (Strings{"it", "is"}));
  EXPECT_EQ(words("the shaft's"), (Strings{"the", "shaft"}));
}

TEST_F(Normalise, VerbFormsAndSpellingsAreReadAsTheirBase) {
  EXPECT_EQ(words("placing placed places fitted fits goes went"),
            (Strings{"place", "place", "place", "fit", "fit", "go", "go"}));
  EXPECT_EQ(words("precedes following"), (Strings{"precede", "follow"}));
  // The assembly's own words are never reduced: "bearing" stays a bearing.
  const Assembly g = test::builtin("gearbox");
  const Vocabulary gv = make_vocabulary(g);
  auto l = lex("bearings housing", gv);
  ASSERT_TRUE(l);
  EXPECT_EQ(l->words[0].text, "bearings");
  EXPECT_EQ(l->words[1].text, "housing");
  auto gray = lex("gray", gv);
  ASSERT_TRUE(gray);
  EXPECT_EQ(gray->words[0].text, "grey") << "the gearbox says grey";
}

TEST_F(Normalise, ATypoCloseToOneKnownWordIsReadAsItAndSaid) {
  auto l = lex("Green befor purpel", v);
  ASSERT_TRUE(l) << l.error().message;
  EXPECT_EQ(l->words[1].text, "before");
  EXPECT_EQ(l->words[2].text, "purple");
  EXPECT_EQ(l->readings, (Strings{"read 'befor' as 'before'", "read 'purpel' as 'purple'"}));
  // A swap of two letters wins over other edits: "teh" is "the", not "ten".
  EXPECT_EQ(words("teh"), (Strings{"the"}));
}

TEST_F(Normalise, ATypoAsCloseToTwoWordsIsRefusedWithBoth) {
  auto l = lex("Green before mater", v);
  ASSERT_FALSE(l);
  EXPECT_EQ(l.error().column, 14);
  EXPECT_EQ(l.error().message.rfind("unknown word 'mater' at column 14: did you mean 'later' or 'matter'?", 0), 0u)
      << l.error().message;
}

TEST_F(Normalise, FramesModalsAndFillersAreDroppedAndTheDroppedFramesListed) {
  auto n = normalise("Would you mind putting both blue square pegs in before the green spacer, please?", v);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(n->text, "both blue square pegs before the green spacer");
  EXPECT_EQ(n->ignored, (Strings{"Would you mind", "please"}));
  EXPECT_EQ(text("the shaft has to go in before the lever"), "the shaft before the lever");
  EXPECT_EQ(text("I need the robot to put the shaft in front of the lever"), "the shaft before the lever");
  EXPECT_EQ(text("shaft before lever, thanks"), "shaft before lever") << "'thanks' is not the verb 'thank'";
  EXPECT_EQ(text("hold off on the lever until the shaft is in"), "the lever after the shaft");
}

TEST_F(Normalise, AbbreviationsAppositionsAndQuantifierClauses) {
  auto n = normalise("the dowel pins, i.e. the red round pegs, precede the shaft", v);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(n->text, "the dowel pins , precede the shaft");
  EXPECT_EQ(n->ignored, (Strings{"i.e. the red round pegs"}));
  EXPECT_EQ(text("red peg before the shaft, only one of them"), "one red peg before the shaft");
  EXPECT_EQ(text("the lever, wait for the shaft before that"), "the shaft before the lever");
  EXPECT_EQ(text("to fit the lever you need the shaft first"), "the shaft before the lever");
  EXPECT_EQ(text("the centre and left pegs in any order"), "the ^centre pegs and ^left pegs anyorder");
}

TEST_F(Normalise, TimeWordsBecomeRelations) {
  EXPECT_EQ(text("the lever shouldn't go on until the shaft is in"), "the lever after the shaft");
  EXPECT_EQ(text("once the spacer is seated, the shaft goes in"), "after the spacer , the shaft");
  EXPECT_EQ(text("wait for the shaft before you do the lever"), "the shaft before the lever");
  EXPECT_EQ(text("the spacer has to wait for the blue pegs"), "the spacer after the blue pegs");
  EXPECT_EQ(text("the lever is after of the shaft"), "the lever after the shaft");
}

TEST_F(Normalise, FreedomsPreferencesAndGroups) {
  EXPECT_EQ(text("the red pegs can go in whenever you like"), "the red pegs anyorder");
  auto soft = normalise("I'd prefer the spacer before the lever, if it's easy", v);
  ASSERT_TRUE(soft);
  EXPECT_TRUE(soft->soft);
  EXPECT_EQ(soft->text, "the spacer before the lever");
  EXPECT_EQ(text("everything else after the shaft"), "every other part after the shaft");
  EXPECT_EQ(text("anything except the plates before the lever"), "every other part except the plates before the lever");
  EXPECT_EQ(text("the top plate last"), "the ^top plate last");
}

TEST_F(Normalise, AWordTheLexiconDoesNotKnowIsKeptAsUnknown) {
  auto n = normalise("the gizmo before the lever", v);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->text, "the before the lever");
  ASSERT_EQ(n->unknown.size(), 1u);
  EXPECT_EQ(n->unknown[0].text, "gizmo");
  EXPECT_EQ(n->unknown[0].column, 5);
}

}  // namespace
}  // namespace heed::grammar
