// The Constraint Translator's semantics: every family of the issue, every reference rule,
// and the paper's two published dialogues, sentence by sentence, on Cranfield.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "grammar/translator.hpp"
#include "heed/counting.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

class Translate : public ::testing::Test {
 protected:
  Assembly a = test::builtin("cranfield");
  KnowledgeBase kb{a};
  Translator tr{a};

  /// Gives advice that must be accepted; returns the predicates, described.
  std::vector<std::string> ok(const std::string& s) {
    const AdviceOutcome o = give_advice(tr, kb, s);
    EXPECT_TRUE(o.ok()) << s << "\n" << o.message();
    return o.predicates_text;
  }
  std::string one(const std::string& s) {
    auto p = ok(s);
    EXPECT_EQ(p.size(), 1u) << s;
    return p.empty() ? "" : p.front();
  }
  /// Gives advice that must be refused; the knowledge base must not change.
  std::string refused(const std::string& s) {
    const auto before = kb.constraints();
    const std::size_t history = kb.history().size();
    const AdviceOutcome o = give_advice(tr, kb, s);
    EXPECT_FALSE(o.ok()) << s;
    EXPECT_EQ(kb.constraints(), before);
    EXPECT_EQ(kb.history().size(), history);
    return o.translation.error ? o.translation.error->message : "";
  }
  std::uint64_t sequences() const { return static_cast<std::uint64_t>(count_sequences(kb, false).value); }
  std::vector<std::string> left_out(const std::string& s) {
    const AdviceOutcome o = give_advice(tr, kb, s);
    EXPECT_TRUE(o.ok()) << o.message();
    return o.left_out_ids;
  }
};

using Strings = std::vector<std::string>;
const std::string kShaftLever = "before({shaft}, {lever})";

TEST_F(Translate, Participant2Gives240) {
  EXPECT_EQ(ok("Start with one yellow block"), Strings{"first(plate1)"});
  EXPECT_EQ(sequences(), 40320u);
  const AdviceOutcome o =
      give_advice(tr, kb, "Place all red, blue and white objects before the green, purple and yellow block");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text,
            Strings{"before({round_peg1, round_peg2, square_peg1, square_peg2, shaft}, {plate2, spacer, lever})"});
  EXPECT_EQ(o.left_out_ids, Strings{"plate1"});
  EXPECT_EQ(o.added.added.size(), 15u);
  EXPECT_EQ(sequences(), 720u);
  EXPECT_EQ(ok("End with a yellow block"), Strings{"last(plate2)"});
  EXPECT_EQ(sequences(), 240u);
  EXPECT_EQ(kb.part_constraint_count(), 25u);
}

TEST_F(Translate, Participant5Gives840With18Constraints) {
  const std::vector<std::pair<std::string, std::uint64_t>> dialogue = {
      {"Start with yellow", 40320}, {"Yellow after red", 13440},  {"Blue before yellow", 8064},
      {"White before yellow", 6720}, {"Green before yellow", 5760}, {"Purple before yellow", 5040},
      {"Green after blue", 1680},   {"Purple after white", 840}};
  for (const auto& [s, n] : dialogue) {
    ok(s);
    EXPECT_EQ(sequences(), n) << s;
  }
  EXPECT_EQ(kb.part_constraint_count(), 18u);
  EXPECT_EQ(kb.history()[0].predicates.size(), 1u);
  EXPECT_EQ(describe(a, kb.history()[0].predicates[0]), "first(plate1)");
  EXPECT_EQ(describe(a, kb.history()[1].predicates[0]), "before({round_peg1, round_peg2}, {plate2})");
}

TEST_F(Translate, PrecedenceFamily) {
  for (const char* s :
       {"the shaft before the lever", "The lever after the shaft.", "the shaft comes before the lever",
        "the shaft goes before the lever", "the shaft is placed before the lever",
        "the shaft must be placed before the lever", "the shaft should go before the lever",
        "place the shaft before the lever", "put the shaft before the lever", "assemble the shaft before the lever",
        "mount the shaft before the lever", "install the shaft before the lever", "insert the shaft before the lever",
        "the lever only after the shaft", "the shaft ahead of the lever", "the shaft prior to the lever",
        "the lever following the shaft", "the shaft precedes the lever", "the lever follows the shaft",
        "Before the lever, place the shaft", "After the shaft, the lever", "after the shaft place the lever",
        "white before purple", "the white part before the purple one", "shaft before pendulum",
        "SHAFT BEFORE LEVER!", "  the   shaft before the lever  ?"})
    EXPECT_EQ(one(s), kShaftLever) << s;
}

TEST_F(Translate, FillersAndPoliteness) {
  for (const char* s : {"please put the shaft before the lever", "I think the shaft goes before the lever",
                        "you should place the shaft before the lever", "always place the shaft before the lever",
                        "I think you should place the shaft before the lever, please",
                        "the shaft should always go before the lever"})
    EXPECT_EQ(one(s), kShaftLever) << s;
}

TEST_F(Translate, KindsPluralsAndQuantifiers) {
  EXPECT_EQ(one("the red pegs before the lever"), "before({round_peg1, round_peg2}, {lever})");
  EXPECT_EQ(one("all blue objects before the spacer"), "before({square_peg1, square_peg2}, {spacer})");
  EXPECT_EQ(one("both square pegs before the spacer"), "before({square_peg1, square_peg2}, {spacer})");
  EXPECT_EQ(one("the two round pegs before the lever"), "before({round_peg1, round_peg2}, {lever})");
  EXPECT_EQ(one("every round peg before the lever"), "before({round_peg1, round_peg2}, {lever})");
  EXPECT_EQ(one("each red piece before the lever"), "before({round_peg1, round_peg2}, {lever})");
  EXPECT_EQ(one("2 red pegs before the lever"), "before({round_peg1, round_peg2}, {lever})");
  EXPECT_EQ(one("the pegs before the shaft"),
            "before({round_peg1, round_peg2, square_peg1, square_peg2}, {shaft})");
  EXPECT_EQ(one("red before the spacer"), "before({round_peg1, round_peg2}, {spacer})");
  EXPECT_EQ(one("the separator before the pendulum"), "before({spacer}, {lever})");
  EXPECT_EQ(one("the red pegs and the shaft before the lever"), "before({round_peg1, round_peg2, shaft}, {lever})");
}

TEST_F(Translate, SingularPicksLowestConsistentPart) {
  EXPECT_EQ(one("a red peg before the shaft"), "before({round_peg1}, {shaft})");
  EXPECT_EQ(one("one blue block before the shaft"), "before({square_peg1}, {shaft})");
  EXPECT_EQ(one("the red peg before the lever"), "before({round_peg1}, {lever})");
  // The lowest-numbered one that does not contradict: round_peg1 is already before the shaft.
  EXPECT_EQ(one("a red peg after the shaft"), "before({shaft}, {round_peg2})");
  EXPECT_EQ(one("a blue peg before a red peg"), "before(square_peg1, round_peg1)");
}

TEST_F(Translate, TheOtherAndTheRemaining) {
  EXPECT_EQ(one("start with a yellow block"), "first(plate1)");
  EXPECT_EQ(one("end with the other yellow block"), "last(plate2)");
  ok("a red peg before the shaft");
  EXPECT_EQ(one("the other red peg after the shaft"), "before({shaft}, {round_peg2})");
  EXPECT_EQ(one("the remaining blue pegs before the spacer"), "before({square_peg1, square_peg2}, {spacer})");
  // "every other part": every part not named on the other side (plate1 is physically first,
  // so it is left out, and plate2 is kept since the physics puts it last anyway).
  const AdviceOutcome o = give_advice(tr, kb, "the spacer before every other part");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text, Strings{"before({spacer}, {plate2, round_peg1, round_peg2, shaft, lever})"});
  EXPECT_EQ(o.left_out_ids, (Strings{"plate1", "square_peg1", "square_peg2"}));
  EXPECT_EQ(one("the lever after all other parts"),
            "before({plate1, round_peg1, round_peg2, square_peg1, square_peg2, shaft, spacer}, {lever})");
}

TEST_F(Translate, TheOtherOfTwoIdenticalPartsNeedsNothingSingledOut) {
  // Two identical red pegs make "the other" meaningful on its own: it is one of them.
  EXPECT_EQ(one("the other red peg before the lever"), "before({round_peg1}, {lever})");
  // Of three identical red blocks, "the other" needs one singled out first.
  const Assembly pyramid = test::builtin("pyramid");
  KnowledgeBase kp(pyramid);
  const AdviceOutcome o = give_advice(Translator(pyramid), kp, "the other red block before the yellow block");
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.message().find("no such part has been singled out yet"), std::string::npos) << o.message();
  EXPECT_TRUE(kp.history().empty());
}

TEST_F(Translate, StartAndEndBindOnePartOrTheWholeSet) {
  EXPECT_EQ(one("start with yellow"), "first(plate1)");
  EXPECT_EQ(one("end with yellow"), "last(plate2)");
  KnowledgeBase fresh(a);
  AdviceOutcome o = give_advice(tr, fresh, "start with the red ones");
  EXPECT_FALSE(o.ok()) << "plate1 is physically first";
  o = give_advice(tr, fresh, "the round pegs then the square pegs");
  EXPECT_TRUE(o.ok());
}

TEST_F(Translate, FirstAndLastForms) {
  for (const char* s : {"start with the faceplate", "begin with a plate", "the faceplate first", "first a side plate",
                        "the first part is a yellow plate", "the first one should be a faceplate",
                        "a yellow part comes first", "a plate at the start"}) {
    KnowledgeBase fresh(a);
    const AdviceOutcome o = give_advice(tr, fresh, s);
    ASSERT_TRUE(o.ok()) << s << "\n" << o.message();
    EXPECT_EQ(o.predicates_text, Strings{"first(plate1)"}) << s;
  }
  for (const char* s : {"end with the faceplate", "finish with a plate", "the faceplate last", "a plate comes last",
                        "the last part is a yellow plate", "last the faceplate", "a plate at the end"}) {
    KnowledgeBase fresh(a);
    const AdviceOutcome o = give_advice(tr, fresh, s);
    ASSERT_TRUE(o.ok()) << s << "\n" << o.message();
    EXPECT_EQ(o.predicates_text, Strings{"last(plate2)"}) << s;
  }
}

TEST_F(Translate, PluralStartPutsTheWholeSetFirst) {
  Assembly p = test::builtin("pyramid");
  KnowledgeBase pk(p);
  const AdviceOutcome o = give_advice(pk, "start with the red blocks");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text,
            Strings{"before({left_block, centre_block, right_block}, {middle_left, middle_right, top})"});
  EXPECT_EQ(o.added.added.size() + o.added.duplicates.size(), 9u);
}

TEST_F(Translate, Chains) {
  EXPECT_EQ(ok("the shaft then the spacer then the lever"),
            (Strings{"before({shaft}, {spacer})", "before({spacer}, {lever})"}));
  KnowledgeBase k2(a);
  const AdviceOutcome o = give_advice(tr, k2, "first the square pegs, then the spacer, and finally the lever");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text,
            (Strings{"before({square_peg1, square_peg2}, {spacer})", "before({spacer}, {lever})"}))
      << "a chain does not pin the start";
  KnowledgeBase k3(a);
  const AdviceOutcome l = give_advice(tr, k3, "red, blue and white in that order");
  ASSERT_TRUE(l.ok()) << l.message();
  EXPECT_EQ(l.predicates_text, (Strings{"before({round_peg1, round_peg2}, {square_peg1, square_peg2})",
                                        "before({square_peg1, square_peg2}, {shaft})"}));
  KnowledgeBase k4(a);
  const AdviceOutcome b = give_advice(tr, k4, "begin with a yellow block, then the shaft");
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b.predicates_text, (Strings{"first(plate1)", "before({plate1}, {shaft})"}));
}

TEST_F(Translate, SeveralClauses) {
  EXPECT_EQ(ok("the shaft before the lever and the square pegs before the spacer"),
            (Strings{kShaftLever, "before({square_peg1, square_peg2}, {spacer})"}));
  EXPECT_EQ(ok("start with yellow; the shaft before the lever, and then red before blue").size(), 3u);
  EXPECT_EQ(ok("Start with yellow. End with yellow").size(), 2u);
  EXPECT_EQ(sequences(), 84u);
}

TEST_F(Translate, Negation) {
  for (const char* s : {"don't place the lever before the shaft", "do not put the lever before the shaft",
                        "never place the lever before the shaft", "the lever must not go before the shaft",
                        "the lever should never come before the shaft", "don't put the shaft after the lever"})
    EXPECT_EQ(one(s), kShaftLever) << s;
}

TEST_F(Translate, AnyOrderAddsNothingAndSaysSo) {
  for (const char* s : {"the red pegs and the shaft in any order", "the red pegs and the shaft can go in any order",
                        "the order of the shaft and the spacer does not matter",
                        "the order of red and blue doesn't matter"}) {
    const AdviceOutcome o = give_advice(tr, kb, s);
    ASSERT_TRUE(o.ok()) << s;
    EXPECT_TRUE(o.translation.predicates.empty());
    ASSERT_EQ(o.translation.notes.size(), 1u);
    EXPECT_EQ(o.translation.notes[0].rfind("adds nothing", 0), 0u) << o.translation.notes[0];
    EXPECT_EQ(o.added.id, 0u);
  }
  EXPECT_TRUE(kb.history().empty());
  EXPECT_EQ(sequences(), 362880u);
}

TEST_F(Translate, SoftAdvice) {
  for (const char* s : {"preferably the shaft before the lever", "ideally, the shaft before the lever",
                        "the shaft before the lever if possible"}) {
    KnowledgeBase k(a);
    const AdviceOutcome o = give_advice(tr, k, s);
    ASSERT_TRUE(o.ok()) << s;
    EXPECT_TRUE(o.translation.soft);
    EXPECT_EQ(o.translation.weight, kSoftWeight);
    ASSERT_EQ(k.constraints().size(), 1u);
    EXPECT_TRUE(k.constraints()[0].soft);
    EXPECT_EQ(count_sequences(k, false).value, 362880u) << "soft advice does not change the count";
  }
  ok("the shaft before the lever");
  // Soft advice that hard advice rules out is kept and reported, never a contradiction.
  const AdviceOutcome o = give_advice(tr, kb, "preferably the lever before the shaft");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.added.unsatisfiable.size(), 1u);
  EXPECT_NE(o.message().find("impossible to meet"), std::string::npos);
}

TEST_F(Translate, ActionLevelAdvice) {
  EXPECT_EQ(one("position the part before assembling it"),
            "before(position, assemble) on {plate1, plate2, round_peg1, round_peg2, square_peg1, square_peg2, shaft, "
            "spacer, lever}");
  EXPECT_EQ(one("grasp the blue block before transporting it"), "before(grasp, transport) on {square_peg1, square_peg2}");
  EXPECT_EQ(one("always position before assembling"),
            "before(position, assemble) on {plate1, plate2, round_peg1, round_peg2, square_peg1, square_peg2, shaft, "
            "spacer, lever}");
  EXPECT_EQ(one("assemble the lever after positioning it"), "before(position, assemble) on {lever}");
  EXPECT_EQ(kb.action_constraint_count(), 11u);
  EXPECT_EQ(kb.part_constraint_count(), 0u);
}

TEST_F(Translate, KindReferenceLeavesOutAndSaysWhat) {
  ok("Start with yellow");
  EXPECT_EQ(left_out("Yellow after red"), Strings{"plate1"});
  EXPECT_TRUE(left_out("the shaft before the lever").empty());
}

TEST_F(Translate, ReferenceThatLeavesNothingIsAnError) {
  ok("the shaft before the lever");
  const std::string e = refused("the shaft after purple");
  EXPECT_NE(e.find("contradicts"), std::string::npos) << e;
  EXPECT_NE(refused("the three red pegs before the lever").find("there are 2 such parts (round_peg1, round_peg2), not 3"),
            std::string::npos);
  EXPECT_NE(refused("both yellow plates and the lever before the shaft").find("contradicts"), std::string::npos);
}

TEST_F(Translate, ContradictionNamesTheEarlierAdviceAndChangesNothing) {
  ok("the shaft before the spacer");
  const std::string e = refused("the spacer before the shaft");
  EXPECT_NE(e.find("advice 1: \"the shaft before the spacer\""), std::string::npos) << e;
  EXPECT_EQ(kb.part_constraint_count(), 1u);
}

TEST_F(Translate, SentenceIsAtomic) {
  const std::string e = refused("the shaft before the spacer and the spacer before the shaft");
  EXPECT_NE(e.find("this same sentence"), std::string::npos) << e;
  EXPECT_EQ(kb.part_constraint_count(), 0u);
}

TEST_F(Translate, TranslateDoesNotChangeTheKnowledgeBase) {
  const Translation t = translate("Start with yellow", kb);
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.predicates.size(), 1u);
  EXPECT_TRUE(kb.history().empty());
}

TEST_F(Translate, AnyBytesGiveAMessage) {
  for (const std::string& s : {std::string(), std::string("   "), std::string(100000, 'a'), std::string("red \xff before"),
                              std::string("red\x01 before blue"), std::string(".,;"), std::string("\xe2\x80"),
                              std::string("preferably")}) {
    const Translation t = translate(s, kb);
    EXPECT_FALSE(t.ok);
    ASSERT_TRUE(t.error.has_value());
    EXPECT_FALSE(t.error->message.empty());
  }
}

TEST_F(Translate, PartIdsAsHeedPrintsThemNameOnePart) {
  EXPECT_EQ(one("square_peg1 before the shaft"), "before({square_peg1}, {shaft})");
  EXPECT_EQ(one("Round_Peg2 after the lever"), "before({lever}, {round_peg2})");
}

TEST_F(Translate, WorksForAnotherAssemblyWithoutRecompiling) {
  Assembly p = test::builtin("pyramid");
  KnowledgeBase pk(p);
  const AdviceOutcome o = give_advice(pk, "the blue cubes before the yellow brick");
  ASSERT_TRUE(o.ok()) << o.message();
  EXPECT_EQ(o.predicates_text, Strings{"before({middle_left, middle_right}, {top})"});
}

TEST_F(Translate, ExpectationMessagesNameWhatWasExpectedInWords) {
  // Every expectation point names a rule, so a message never shows a parser's type.
  for (const char* s : {"After the round pegs are done, close it up with the other yellow plate.",
                        "after the shaft", "before the lever,", "start with", "the shaft before",
                        "between the shaft and", "except the plates before", "first the shaft, then",
                        "everything except the!plates before the lever"}) {
    const AdviceOutcome o = give_advice(tr, kb, s);
    if (o.ok()) continue;
    EXPECT_EQ(o.message().find("boost"), std::string::npos) << s << "\n" << o.message();
    EXPECT_EQ(o.message().find("N5"), std::string::npos) << s << "\n" << o.message();
  }
}

/// What the last of a dialogue's lines did.
struct Said {
  bool ok = false, soft = false;
  std::vector<std::string> predicates, ignored;
  std::string echo, error;
};
/// Several lines said in order to one dialogue on a built-in assembly; `advice` gets the text
/// of the advice in force at the end.
Said say_all(const std::string& assembly, const std::vector<std::string>& lines, std::vector<std::string>* advice = nullptr) {
  const Assembly a = test::builtin(assembly);
  KnowledgeBase kb{a};
  Dialogue dialogue{a};
  Said out;
  for (const auto& line : lines) {
    const AdviceOutcome o = give_advice(dialogue, kb, line);
    out.ok = o.ok();
    out.soft = o.translation.soft;
    out.predicates = o.predicates_text;
    out.ignored = o.translation.ignored;
    out.echo = o.translation.echo;
    out.error = o.translation.error ? o.translation.error->message : "";
  }
  if (advice != nullptr)
    for (const Advice* h : kb.active()) advice->push_back(h->text);
  return out;
}
/// One sentence said alone to a fresh dialogue.
Said say(const std::string& assembly, const std::string& sentence) { return say_all(assembly, {sentence}); }

/// A sentence said alone must be accepted with exactly these predicates.
void expect_reading(const std::string& assembly, const std::string& sentence, const std::vector<std::string>& predicates) {
  const Said r = say(assembly, sentence);
  ASSERT_TRUE(r.ok) << assembly << ": " << sentence << ": " << r.error;
  EXPECT_EQ(r.predicates, predicates) << assembly << ": " << sentence;
}

/// The sentence is refused, and the refusal says `why` (a fragment of the message).
void expect_refusal(const std::string& assembly, const std::string& sentence, const std::string& why) {
  const Said r = say(assembly, sentence);
  EXPECT_FALSE(r.ok) << assembly << ": " << sentence;
  EXPECT_NE(r.error.find(why), std::string::npos) << assembly << ": " << sentence << ": " << r.error;
}

// Class 1 of issue 22: an ordinary English word no list names is skipped by its class (an
// adjective or a modifier inside a reference, a verb, a frame word) and said as ignored; a
// noun at the head of a reference, or a colour, that the assembly does not have is refused.
TEST(EnglishWords, AdjectivesInsideAReferenceAreSkippedAndSaid) {
  expect_reading("cranfield", "the thick white shaft before the purple lever", {"before({shaft}, {lever})"});
  EXPECT_EQ(say("cranfield", "the thick white shaft before the purple lever").ignored, std::vector<std::string>{"thick"});
  expect_reading("gearbox", "the shiny drive shaft before the tiny pinion", {"before({shaft}, {gear_small})"});
  EXPECT_EQ(say("gearbox", "the shiny drive shaft before the tiny pinion").ignored,
            (std::vector<std::string>{"shiny", "tiny"}));
}

// A noun that is an adverb too, at the end of a clause, says when: skipped ("today").
TEST(EnglishWords, AnAdverbAtTheEndSaysWhen) {
  expect_reading("pyramid", "the left blue before the right blue today", {"before(middle_left, middle_right)"});
  expect_reading("shipping-box", "the lead before the adapter tomorrow", {"before({cable}, {charger})"});
  EXPECT_FALSE(say("cranfield", "the shaft before the spring").ok);  // a noun only: could be a part
}

TEST(EnglishWords, FrameWordsAndVerbsAreSkipped) {
  expect_reading("cranfield", "I'd be grateful if the shaft went in before the lever", {"before({shaft}, {lever})"});
  expect_reading("wheel-hub", "hey, the bearing goes in prior to the hub, cheers", {"before({bearing}, {hub})"});
}

TEST(EnglishWords, APartOrColourTheAssemblyLacksIsRefused) {
  const Said spring = say("cranfield", "the tiny spring before the lever");
  EXPECT_FALSE(spring.ok);
  EXPECT_NE(spring.error.find("unknown word 'spring'"), std::string::npos) << spring.error;
  const Said magenta = say("gearbox", "the magenta gasket before the cover");
  EXPECT_FALSE(magenta.ok);
  EXPECT_NE(magenta.error.find("unknown word 'magenta'"), std::string::npos) << magenta.error;
  EXPECT_NE(magenta.error.find("the colours here are"), std::string::npos) << magenta.error;
}

// Class 7: a word that changes the meaning is understood or the line is refused; adjacency,
// which Heed does not represent, is refused with that reason.
TEST(EnglishWords, AdjacencyIsRefusedWithTheReason) {
  for (const auto& [assembly, sentence] : std::vector<std::pair<std::string, std::string>>{
           {"cranfield", "the spacer immediately after the shaft"},
           {"wheel-hub", "the caliper right before the wheel"},
           {"sink-unit", "the trap straight after the waste outlet"}}) {
    const Said s = say(assembly, sentence);
    EXPECT_FALSE(s.ok) << sentence;
    EXPECT_NE(s.error.find("side by side"), std::string::npos) << s.error;
  }
}

// An instance adjective that several ids have ("right": right_block and middle_right) picks
// one of those, never a part whose id says otherwise (it picked left_block); "the right one"
// after "the left blue" is the right blue.
TEST(EnglishWords, AnInstanceAdjectiveNeverPicksAPartItDoesNotName) {
  expect_reading("pyramid", "the right block first", {"first(right_block)"});
  expect_reading("pyramid", "the right one first", {"first(right_block)"});
  expect_reading("pyramid", "the left blue before the right one", {"before(middle_left, middle_right)"});
  expect_reading("bookshelf", "the left side panel before the right one", {"before(side_left, side_right)"});
  EXPECT_FALSE(say("pyramid", "the right blue first").ok);  // the physics: a blue rests on two reds
}

// Among parts that are not identical, a place adjective that no id or name has picks nothing:
// "the bottom panel" (side, base, top and back panels) and "the bottom board" (the only board
// is the top board) were read as a guessed panel and as the top board. "Middle" is "centre".
TEST(EnglishWords, APlaceNoPartHasIsRefused) {
  expect_refusal("bookshelf", "the dowels before the bottom board", "'bottom' does not say which part here");
  expect_refusal("bookshelf", "the dowels before the bottom panel", "'bottom' does not say which part here");
  expect_reading("pyramid", "the middle red first", {"first(centre_block)"});
  expect_reading("cranfield", "the top plate last", {"last(plate2)"});  // identical plates: bound by the dialogue
}

TEST(EnglishWords, MeaningfulWordsThatCannotBeReadAreNotDropped) {
  const Said s = say("cranfield", "the spacer before the lever, alternately");
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.error.find("'alternately' may change what this means"), std::string::npos) << s.error;
}

// Class 4: a collective name of the assembly means every part it lists, in the singular too.
TEST(Groups, ACollectiveNameMeansEveryPartOfTheGroup) {
  expect_reading("control-board", "the hardware before the processor", {"before({standoff1, standoff2, standoff3, standoff4}, {chip})"});
  const Said b = say("wheel-hub", "the brakes before the bearing");
  EXPECT_FALSE(b.ok);  // the disc comes after the hub, which comes after the bearing
  expect_reading("shipping-box", "the paperwork before the accessories", {"before({manual, card}, {charger, cable})"});
}

// Class 3: lists. A comma list before "then" is a chain; a checklist's marker makes the first
// step first and a later one a follow-up of the step before.
TEST(Lists, ACommaListBeforeThenIsAChain) {
  expect_reading("gearbox", "seal, lid, then all the fasteners", {"before({gasket}, {cover})", "before({cover}, {bolt1, bolt2, bolt3, bolt4})"});
  expect_reading("sink-unit", "the seal, the waste outlet, then the trap", {"before({seal}, {waste})", "before({waste}, {trap})"});
  // Without a "then" a comma list stays one set.
  const Said c = say("cranfield", "the shaft, the spacer and the lever before the red pegs");
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.predicates.size(), 1u);
}

// A bare list of three parts or more, commas only, is the sequence in that order; an "and",
// a choice, a freedom or a negation keeps it something else.
TEST(Lists, ABareCommaListOfThreeIsTheSequence) {
  expect_reading("cranfield", "so blues, spacer, reds",
                 {"before({square_peg1, square_peg2}, {spacer})", "before({spacer}, {round_peg1, round_peg2})"});
  expect_reading("gearbox", "Housing, bearings, shaft.", {"before({housing}, {bearing1, bearing2})", "before({bearing1, bearing2}, {shaft})"});
  expect_reading("wheel-hub", "the order: upright, bearing, hub",
                 {"before({knuckle}, {bearing})", "before({bearing}, {hub})"});
  EXPECT_TRUE(say("gearbox", "housing, bearings, shaft, in any order").predicates.empty());  // a freedom
  EXPECT_FALSE(say("cranfield", "the shaft, the lever or the spacer").ok);
  EXPECT_FALSE(say("cranfield", "shaft, lever").ok);  // two are no sequence said
}

// A "but" that opens the line joins it to the one before, and is listed as ignored; "but not
// X" restricts what was said and is not read without it.
TEST(Lists, AnOpeningButIsListedAsIgnored) {
  const Said s = say("shipping-box", "but the extras must go after the partition");
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(s.predicates, std::vector<std::string>{"before({divider}, {charger, cable})"});
  EXPECT_EQ(s.ignored, std::vector<std::string>{"but"});
  expect_reading("cranfield", "but keep the spacer after the shaft", {"before({shaft}, {spacer})"});
  EXPECT_FALSE(say("cranfield", "but not the lever").ok);
}

// ", in that order" after a list makes it a chain, with commas or "and"; after a chain it says
// it again. Before the list ("in this order: board, chip, fan") the list is read as before.
TEST(Lists, InThatOrderAfterAListIsAChain) {
  expect_reading("shipping-box", "The foam, the speaker and the divider go in as usual, in that order.",
                 {"before({tray}, {speaker})", "before({speaker}, {divider})"});
  expect_reading("control-board", "the chip, the heatsink, the fan, in this order",
                 {"before({chip}, {heatsink})", "before({heatsink}, {fan})"});
  expect_reading("wheel-hub", "the bearing then the hub, in that order", {"before({bearing}, {hub})"});
  expect_reading("control-board", "in this order: board, chip, fan", {"before({board}, {chip})", "before({chip}, {fan})"});
}

// Class 2: "not allowed" and "nothing else is allowed to" are prohibitions.
TEST(Edges, NotAllowedAndNothingElseIsAllowed) {
  expect_reading("wheel-hub", "Pads: not allowed before the disc.", {"before({disc}, {pad1, pad2})"});
  expect_reading("gearbox", "the cover: not permitted before the gears", {"before({gear_large, gear_small}, {cover})"});
  expect_reading("gearbox", "nothing else is allowed to go before the housing",
                 {"before({housing}, {bearing1, bearing2, shaft, gear_large, gear_small, gasket, cover, bolt1, bolt2, bolt3, bolt4, oil_plug})"});
}

// A sentence after the advice that says it is only a wish makes it soft; after two sentences
// of advice it cannot say which, and nothing is read.
TEST(Remarks, AnAdviceCalledOnlyAWishIsSoft) {
  const Said s = say("bookshelf", "the lower shelf before the upper shelf. This is not a hard requirement.");
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_TRUE(s.soft);
  EXPECT_EQ(s.predicates, std::vector<std::string>{"before(shelf1, shelf2)"});
  EXPECT_TRUE(s.ignored.empty());
  const Said g = say("gearbox", "the seal before the cover, but it is not essential");
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_TRUE(g.soft);
  EXPECT_FALSE(say("shipping-box", "The manual after the speaker. I would prefer the manual before the card, but this is only a preference.").soft);
}

// Class 1: a noun that names no thing (WordNet: a person, a feeling, an act, ...) is no part
// and is skipped; one that could be a thing the assembly lacks is still refused. A time said
// with "this" ("this time") is when the advice holds.
TEST(EnglishWords, ANounThatNamesNoThingIsSkipped) {
  const Said g = say("gearbox", "the seal before the cover, the foreman wants it that way");
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(g.ignored, std::vector<std::string>{"the foreman wants it that way"});
  expect_reading("shipping-box", "the lead before the adapter this time, the customer wants it that way", {"before({cable}, {charger})"});
  expect_reading("gearbox", "the seal before the cover this time", {"before({gasket}, {cover})"});
  expect_refusal("gearbox", "the spring before the cover", "unknown word 'spring'");
}

// Class 6: "the moment X is in" is "once"; a condition that orders ("as long as the fan is
// after the heatsink") is the advice, beside a freedom or a remark.
TEST(Conditions, TheMomentAndAsLongAs) {
  expect_reading("wheel-hub", "The moment the bearing's in, the hub can go on.", {"before({bearing}, {hub})"});
  expect_reading("gearbox", "the cover, the moment the gears are in", {"before({gear_large, gear_small}, {cover})"});
  expect_reading("control-board", "as long as the fan is after the heatsink, I'm happy", {"before({heatsink}, {fan})"});
  expect_reading("wheel-hub", "As long as the bearing is pressed in before the hub goes on, I'm happy.", {"before({bearing}, {hub})"});
}

// A bare list with a relation after it could be one set or the sequence: refused with both.
// A list said with a verb of its own ("we need ...") is no sequence.
TEST(Lists, AListThenARelationIsRefusedAsAmbiguous) {
  expect_refusal("wheel-hub", "disc, pads, caliper, after the hub", "'disc, pads, caliper': one set or a sequence?");
  expect_refusal("gearbox", "seal, cover, bolts, after the gears", "one set or a sequence?");
  expect_reading("wheel-hub", "disc, pads and caliper after the hub", {"before({hub}, {disc, pad1, pad2, caliper})"});
  EXPECT_FALSE(say("gearbox", "we need the bolts, the seal, the cover today").ok);
}

// Class 2: "next" at the end of a clause says what comes next, it joins nothing; "last X, Y
// then Z" ends the list before Y; "kick off with" and "finish off with" are the edges.
TEST(Edges, NextAtTheEndAndTheListOfAnEdge) {
  expect_reading("gearbox", "start with the housing, bearings next",
                 {"before({housing}, {bearing1, bearing2, shaft, gear_large, gear_small, gasket, cover, bolt1, bolt2, bolt3, bolt4, oil_plug})",
                  "before({housing}, {bearing1, bearing2})"});
  expect_reading("sink-unit", "finish off with the trap and the pipe, trap then pipe",
                 {"before({basin, tap, hose1, hose2, valve1, valve2, seal, waste}, {trap, pipe})", "before({trap}, {pipe})"});
  expect_reading("sink-unit", "kick off with the basin", {"before({basin}, {tap, hose1, hose2, valve1, valve2, seal, waste, trap, pipe})"});
  expect_reading("sink-unit", "last thing is the valves", {"before({basin, tap, hose1, hose2, seal, waste, trap, pipe}, {valve1, valve2})"});
  expect_reading("gearbox", "last thing is the oil plug",
                 {"before({housing, bearing1, bearing2, shaft, gear_large, gear_small, gasket, cover, bolt1, bolt2, bolt3, bolt4}, {oil_plug})"});
}

// A heading that says the list is no order ("job today: enclosure, standoffs, board") keeps
// it from being a sequence; "the order:" makes it one.
TEST(Lists, AnInventoryIsNoSequence) {
  EXPECT_FALSE(say("control-board", "controller job today: enclosure, standoffs, board, chip").ok);
  expect_reading("control-board", "the order: enclosure, standoffs, board",
                 {"before({enclosure}, {standoff1, standoff2, standoff3, standoff4})",
                  "before({standoff1, standoff2, standoff3, standoff4}, {board})"});
}

// Class 7: a verb made of a part's name ("before the box is taped") says that part is on; it
// is never skipped. A pronoun inside a reason is no place for a fronted part.
TEST(EnglishWords, AVerbMadeOfAPartsNameIsNeverSkipped) {
  expect_refusal("shipping-box", "the shipping label never goes on before the box is taped", "'taped' may change what this means");
  expect_refusal("gearbox", "the plug once the cover is bolted down", "'bolted' may change what this means");
  expect_reading("control-board",
                 "The processor, the black square one, comes before the silver heatsink, because the heatsink clamps down on top of it.",
                 {"before({chip}, {heatsink})"});
}

// "The other one" is the other part of the kind last singled out, never every other part; with
// nothing singled out it is refused.
TEST(Dialogue, TheOtherOneIsOneOtherPart) {
  const Said s = say_all("shipping-box", {"one sachet after the tray", "The other one goes in after the paperwork."});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(s.predicates, std::vector<std::string>{"before({manual, card}, {sachet2})"});
  EXPECT_FALSE(say("shipping-box", "The other one goes in after the paperwork.").ok);
  const Said p = say_all("pyramid", {"the left red first", "then the other one"});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.predicates, std::vector<std::string>{"before(left_block, centre_block)"});
}

// A part in front, then an edge alone ("The back panel: nailed last") or a quantifier standing
// for it ("shelves: both after the plinth"), is that part's advice.
TEST(Edges, APartInFrontThenItsEdgeOrItsRelation) {
  expect_reading("bookshelf", "The back panel: nailed last.",
                 {"before({side_left, side_right, base, top_panel, shelf1, shelf2, dowel1, dowel2, dowel3, dowel4, cam1, cam2, cam3, cam4}, {back})"});
  expect_reading("control-board", "the lid, last",
                 {"before({enclosure, standoff1, standoff2, standoff3, standoff4, board, chip, heatsink, fan, cable}, {lid})"});
  expect_reading("bookshelf", "shelves: both after the plinth", {"before({base}, {shelf1, shelf2})"});
  expect_reading("wheel-hub", "the nuts: all after the wheel", {"before({wheel}, {nut1, nut2, nut3, nut4, nut5})"});
  expect_reading("gearbox", "the drain plug, wait for all four bolts before that", {"before({bolt1, bolt2, bolt3, bolt4}, {oil_plug})"});
}

// Opening a part is placing it; "the order ... open" is no placing (and stays unread).
TEST(Verbs, OpeningAPartIsPlacingIt) {
  expect_reading("shipping-box", "box open 1st", {"before({carton}, {tray, speaker, divider, charger, cable, manual, card, sachet1, sachet2, tape, label})"});
  expect_reading("control-board", "open the case first",
                 {"before({enclosure}, {standoff1, standoff2, standoff3, standoff4, board, chip, heatsink, fan, cable, lid})"});
  EXPECT_FALSE(say("shipping-box", "the order of the sachets is open").ok);
}

// "after X, Y first" puts Y before every other part; "after X, Y first, then Z" is a chain,
// as "Y first, then Z" is.
TEST(Lists, AFrontedFirstThenIsAChain) {
  expect_reading("shipping-box", "after the carton, tray first then the speaker", {"before({carton}, {tray})", "before({tray}, {speaker})"});
  expect_reading("control-board", "after the case, the standoffs first, then the board",
                 {"before({enclosure}, {standoff1, standoff2, standoff3, standoff4})",
                  "before({standoff1, standoff2, standoff3, standoff4}, {board})"});
  expect_reading("cranfield", "once the bottom plate is down, the square pegs first",
                 {"before({plate1}, {square_peg1, square_peg2})",
                  "before({square_peg1, square_peg2}, {plate2, round_peg1, round_peg2, shaft, spacer, lever})"});
}

// One subject, two relations (issue 26, item 15: the parser stopped at the end of the line):
// "X after Y and (but) before Z" is X after Y and X before Z. A subject that could name a
// different part when said twice ("one red peg") is not shared: the line stays refused.
TEST(Lists, OneSubjectWithTwoRelations) {
  const std::vector<std::string> pegs = {"before({shaft}, {round_peg1, round_peg2, square_peg1, square_peg2})",
                                         "before({round_peg1, round_peg2, square_peg1, square_peg2}, {lever})"};
  expect_reading("cranfield", "the pegs after the shaft but before the lever", pegs);
  expect_reading("cranfield", "the pegs after the shaft and before the lever", pegs);
  expect_reading("cranfield", "put the spacer before the lever and after the shaft",
                 {"before({spacer}, {lever})", "before({shaft}, {spacer})"});
  EXPECT_FALSE(say("cranfield", "one red peg after the shaft and before the lever").ok);
  // Two subjects stay two: "the red pegs before the spacer and the lever after the shaft".
  expect_reading("cranfield", "the red pegs before the spacer and the lever after the shaft",
                 {"before({round_peg1, round_peg2}, {spacer})", "before({shaft}, {lever})"});
}

TEST(Lists, ChecklistMarkersMakeSteps) {
  const Said first = say("control-board", "Step 1: housing");
  ASSERT_TRUE(first.ok) << first.error;
  EXPECT_EQ(first.predicates,
            std::vector<std::string>{"before({enclosure}, {standoff1, standoff2, standoff3, standoff4, board, chip, heatsink, fan, cable, lid})"});
  const Said next = say_all("cranfield", {"the shaft before the spacer", "2) the lever"});
  ASSERT_TRUE(next.ok) << next.error;
  EXPECT_EQ(next.predicates, std::vector<std::string>{"before({spacer}, {lever})"});
  // A marker on a line that says its own order is only dropped; a count is no marker.
  expect_reading("gearbox", "3. the gasket before the cover", {"before({gasket}, {cover})"});
  expect_reading("gearbox", "4 bolts after the cover", {"before({cover}, {bolt1, bolt2, bolt3, bolt4})"});
}

// Class 5: dialogue. New advice after "scrap that," is applied, not read as what to take back.
TEST(Dialogue, ARetractionFollowedByNewAdviceAppliesIt) {
  std::vector<std::string> advice;
  const Said b = say_all("bookshelf", {"the shelves before the top panel", "scrap that, the top panel before the shelves"}, &advice);
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(b.predicates, std::vector<std::string>{"before({top_panel}, {shelf1, shelf2})"});
  EXPECT_EQ(advice.size(), 1u);
  advice.clear();
  const Said c = say_all("cranfield", {"the shaft before the spacer", "cancel that, the spacer before the shaft"}, &advice);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.predicates, std::vector<std::string>{"before({spacer}, {shaft})"});
  EXPECT_EQ(advice.size(), 1u);
}

// Class 4 and the references: the first word of a two-word name has a plural of its own.
TEST(Groups, TheFirstWordOfANameHasAPlural) {
  expect_reading("cranfield", "the spacer after the squares", {"before({square_peg1, square_peg2}, {spacer})"});
  expect_reading("control-board", "the board after the spacers", {"before({standoff1, standoff2, standoff3, standoff4}, {board})"});
}

// Preferences said as hedges are soft advice.
TEST(EnglishWords, HedgesMakeAPreference) {
  for (const auto& [assembly, sentence] : std::vector<std::pair<std::string, std::string>>{
           {"shipping-box", "the extras before the paperwork if poss"},
           {"cranfield", "the shaft before the spacer if that's ok"},
           {"sink-unit", "the tap before the seal, not a big deal though"}}) {
    const Said h = say(assembly, sentence);
    ASSERT_TRUE(h.ok) << sentence << ": " << h.error;
    EXPECT_TRUE(h.soft) << sentence;
  }
}

TEST(Lists, ASlashBetweenTwoPartsListsThem) {
  expect_reading("shipping-box", "charger/cable go in after the divider", {"before({divider}, {charger, cable})"});
  expect_reading("cranfield", "shaft/spacer before the lever", {"before({shaft, spacer}, {lever})"});
}

// Negation: an indefinite under it means any part of its kind; a prohibition is a negation.
TEST(EnglishWords, AnIndefiniteUnderANegationMeansAny) {
  expect_reading("pyramid", "never the yellow before a blue", {"before({middle_left, middle_right}, {top})"});
  expect_reading("cranfield", "don't put the lever before a red peg", {"before({round_peg1, round_peg2}, {lever})"});
}

TEST(EnglishWords, AProhibitionIsANegation) {
  expect_reading("wheel-hub", "It is forbidden to put the wheel on before the caliper.", {"before({caliper}, {wheel})"});
  expect_reading("sink-unit", "it is not allowed to fit the pipe before the trap", {"before({trap}, {pipe})"});
}

// Class 5: a correction of a line that was refused, or with nothing to take back, says only its
// new advice.
TEST(Dialogue, ACorrectionWithNothingToTakeBackSaysItsNewAdvice) {
  std::vector<std::string> advice;
  const Said first = say_all("control-board", {"scrap that, the fan before the cable"}, &advice);
  ASSERT_TRUE(first.ok) << first.error;
  EXPECT_EQ(first.predicates, std::vector<std::string>{"before({fan}, {cable})"});
  EXPECT_EQ(advice.size(), 1u);
  advice.clear();
  const Said after = say_all("cranfield", {"the shaft before the spacer", "the magenta peg first", "no wait scrap that, the lever before the spacer"}, &advice);
  ASSERT_TRUE(after.ok) << after.error;
  EXPECT_EQ(after.predicates, std::vector<std::string>{"before({lever}, {spacer})"});
  EXPECT_EQ(advice.size(), 2u);  // the shaft before the spacer stays
}

// Class 2: edges said other ways.
// Issue 26, item 5: the sentences an error suggests are accepted on the loaded assembly (the
// hint used to suggest 'the spacer last', which the physics refuses, and 'the block then the
// block' on the pyramid), with the article the colour needs.
TEST(Hints, EverySuggestedSentenceIsAcceptedOnItsAssembly) {
  for (const std::string& name : builtin_assembly_names()) {
    const Assembly a = test::builtin(name);
    const Translator t(a);
    KnowledgeBase none(a);
    const Translation r = t.translate("the of before", none);
    ASSERT_TRUE(r.error) << name;
    const std::string& m = r.error->message;
    const auto at = m.find("say for example ");
    ASSERT_NE(at, std::string::npos) << name << ": " << m;
    std::vector<std::string> said;
    for (std::size_t q = m.find('\'', at); q != std::string::npos; q = m.find('\'', q + 1)) {
      const std::size_t end = m.find('\'', q + 1);
      ASSERT_NE(end, std::string::npos) << m;
      said.push_back(m.substr(q + 1, end - q - 1));
      q = end;
    }
    EXPECT_GE(said.size(), 2U) << name << ": " << m;
    for (const auto& sentence : said) {
      KnowledgeBase kb(a);
      const AdviceOutcome o = give_advice(t, kb, sentence);
      EXPECT_TRUE(o.ok()) << name << ": '" << sentence << "': " << o.message();
      EXPECT_TRUE(o.left_out_ids.empty()) << name << ": '" << sentence << "'";
      for (const char* wrong : {" a a", " a e", " a i", " a o"}) EXPECT_EQ(sentence.find(wrong), std::string::npos) << sentence;
    }
  }
  // The empty line's hint is the assembly's too.
  const Assembly pyramid = test::builtin("pyramid");
  const Translation empty = Translator(pyramid).translate("   ", KnowledgeBase(pyramid));
  ASSERT_TRUE(empty.error);
  EXPECT_EQ(empty.error->message.find("shaft"), std::string::npos) << empty.error->message;
}

// Issue 26, item 15: a caret line underlines what was said: "it", not "it goes "; a line
// not understood at all is underlined whole, not at its first word.
TEST(Hints, CaretsUnderlineWhatWasSaid) {
  const Assembly a = test::builtin("cranfield");
  const Translator t(a);
  const KnowledgeBase kb(a);
  const auto it = t.translate("it goes before the lever", kb);
  ASSERT_TRUE(it.error);
  EXPECT_EQ(it.error->column, 1);
  EXPECT_TRUE(it.error->message.ends_with("\n  it goes before the lever\n  ^^")) << it.error->message;
  const auto none = t.translate("the order of the shaft and the lever", kb);
  ASSERT_TRUE(none.error);
  EXPECT_NE(none.error->message.find("\n  the order of the shaft and the lever\n  " + std::string(36, '^')),
            std::string::npos)
      << none.error->message;
}

// Issue 26, item 19: a line of nothing but a word nobody knows (a thousand letters of it) was
// answered as if nothing had been said; it is an unknown word, shown by its start and length.
TEST(Hints, ALineOfAnUnknownWordSaysSo) {
  const Assembly a = test::builtin("cranfield");
  const Translator t(a);
  const KnowledgeBase kb(a);
  const auto one = t.translate("xqzt", kb);
  EXPECT_NE(one.intent, Intent::Chat);
  ASSERT_TRUE(one.error);
  EXPECT_EQ(one.error->message.rfind("unknown word 'xqzt' at column 1", 0), 0U) << one.error->message;
  const auto run = t.translate(std::string(1000, 'x'), kb);
  ASSERT_TRUE(run.error);
  EXPECT_EQ(run.error->message.rfind("unknown word 'xxxxxxxxxxxxxxxxxxxxxxxx…' (1000 characters) at column 1", 0), 0U)
      << run.error->message.substr(0, 200);
  const auto last_line = run.error->message.substr(run.error->message.rfind('\n') + 1);
  EXPECT_LE(last_line.size(), 80U) << "the carets stay under the 72 cells shown";
  EXPECT_EQ(t.translate("hello", kb).intent, Intent::Chat) << "an English word alone is still talk";
}

TEST(Edges, SaidOtherWays) {
  for (const auto& [assembly, sentence, predicate] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"wheel-hub", "nothing may precede the knuckle", "first"},
           {"control-board", "first thing is the enclosure", "first"},
           {"wheel-hub", "the cap is the closing part", "last"},
           {"control-board", "lid to finish", "last"},
           {"sink-unit", "the waste pipe at the finish", "last"},
           {"shipping-box", "nothing goes after the label", "last"}}) {
    const Said e = say(assembly, sentence);
    ASSERT_TRUE(e.ok) << sentence << ": " << e.error;
    EXPECT_NE(e.echo.find(" " + predicate), std::string::npos) << sentence << ": " << e.echo;
  }
  const Said any = say("cranfield", "the lever may not precede any other part");
  ASSERT_TRUE(any.ok) << any.error;
  ASSERT_EQ(any.predicates.size(), 1u);
  EXPECT_NE(any.predicates[0].find("{lever})"), std::string::npos) << any.predicates[0];
}

// "X first, then Y" orders the two, as "first X, then Y" does; "start with X" pins X.
TEST(Lists, XFirstThenYOrdersTheTwoOnly) {
  expect_reading("gearbox", "Small gear first, then the big one.", {"before({gear_small}, {gear_large})"});
  expect_reading("shipping-box", "booklet 1st then card", {"before({manual}, {card})"});
  // "start with the pinion" pins it first of all, which the gearbox's housing forbids.
  EXPECT_FALSE(say("gearbox", "start with the pinion, then the big gear").ok);
}

// A quantifier in a clause of its own restates the kind; two names of one part name it once.
TEST(Lists, AQuantifierAloneAndTwoNamesOfOnePartAddNothing) {
  expect_reading("gearbox", "Screws last. All four.", {"before({housing, bearing1, bearing2, shaft, gear_large, gear_small, gasket, cover, oil_plug}, {bolt1, bolt2, bolt3, bolt4})"});
  expect_reading("sink-unit", "the flexi hoses before the valves", {"before({hose1, hose2}, {valve1, valve2})"});
  expect_reading("sink-unit", "Start with the sink bowl.", {"before({basin}, {tap, hose1, hose2, valve1, valve2, seal, waste, trap, pipe})"});
  expect_reading("gearbox", "the drive shaft before the gears", {"before({shaft}, {gear_large, gear_small})"});  // one name
}

// A trailing remark that names no part and says no order or firmness is skipped and said; a
// clause-final "after" follows what came before.
TEST(EnglishWords, RemarksAreSkippedAndAFinalAfterFollows) {
  expect_reading("gearbox", "Housing always first, you know that.",
                 {"before({housing}, {bearing1, bearing2, shaft, gear_large, gear_small, gasket, cover, bolt1, bolt2, bolt3, bolt4, oil_plug})"});
  EXPECT_EQ(say("bookshelf", "cams then back, same as always").predicates,
            std::vector<std::string>{"before({cam1, cam2, cam3, cam4}, {back})"});
  expect_reading("pyramid", "the centre red first, the left blue after",
                 {"first(centre_block)", "before(centre_block, middle_left)"});
  // A clause that says how firm the advice is is no remark.
  EXPECT_TRUE(say("sink-unit", "the tap before the seal, my preference only").soft);
}

// "nothing ... before X" is X first, "nothing ... after X" X last (it used to read as the
// opposite once a word stood between "nothing" and the relation); a negation said again alone
// is emphasis.
TEST(Edges, NothingBeforeIsFirstAndNothingAfterIsLast) {
  EXPECT_NE(say("cranfield", "nothing goes on before the shaft").echo.find("the white shaft before every part except"),
            std::string::npos);
  EXPECT_NE(say("cranfield", "nothing else goes in after the lever").echo.find("before the purple lever"), std::string::npos);
  expect_reading("wheel-hub", "No lug nut before the wheel. Not one.", {"before({wheel}, {nut1, nut2, nut3, nut4, nut5})"});
}

// Arrows and ">" say a sequence; a heading before a colon that names no part is a label.
TEST(Lists, ArrowsAndHeadingsBeforeAColon) {
  expect_reading("control-board", "board -> chip \u2192 heatsink", {"before({board}, {chip})", "before({chip}, {heatsink})"});
  expect_reading("sink-unit", "today's plan: seal > waste outlet", {"before({seal}, {waste})"});
  EXPECT_EQ(say("sink-unit", "today's plan: seal > waste outlet").ignored.front(), "today's plan");
}


// Freedoms the grammar cannot read as a whole (grammar/freedom.cpp): accepted, adding nothing,
// naming the parts when it can; never under a condition, a negation or another order.
TEST(Freedoms, SaidOtherWaysAddNothing) {
  for (const auto& [assembly, sentence] : std::vector<std::pair<std::string, std::string>>{
           {"wheel-hub", "For the nuts I have no preference, take them how you want."},
           {"wheel-hub", "In which order the nuts come is equal to me."},
           {"sink-unit", "Whether the U bend comes before the tap or after it, not important."},
           {"bookshelf", "the top can go on before the shelves or after, idc"},
           {"shipping-box", "it doesn't matter. ok thanks, let's go"}}) {
    const Said s = say(assembly, sentence);
    EXPECT_TRUE(s.ok) << sentence << ": " << s.error;
    EXPECT_TRUE(s.predicates.empty()) << sentence;
  }
  EXPECT_EQ(say("wheel-hub", "For the nuts I have no preference, take them how you want.").echo,
            "the order of 'the nuts' is left free");
  EXPECT_EQ(say("wheel-hub", "Either is fine, they're identical.").echo, "the order is left free");
}

TEST(Freedoms, WhicheverWayAndHowYouLike) {
  for (const auto& [assembly, sentence] : std::vector<std::pair<std::string, std::string>>{
           {"pyramid", "Order of the two blues doesn't matter to me, do them whichever way is quicker."},
           {"wheel-hub", "the nuts, do them how you like"}}) {
    const Said s = say(assembly, sentence);
    EXPECT_TRUE(s.ok) << sentence << ": " << s.error;
    EXPECT_TRUE(s.predicates.empty()) << sentence;
  }
}

TEST(Freedoms, AConditionOrACorrectionIsNoFreedom) {
  EXPECT_FALSE(say("cranfield", "doesn't matter where the spacer goes as long as both blue ones are in").ok);
  EXPECT_FALSE(say("sink-unit", "hmm actually it can, I don't mind really. ignore that one").ok);
  EXPECT_FALSE(say("gearbox", "Plug doesn't matter, just not before the housing, obviously.").ok);
}

// A remark after the advice (grammar/remarks.cpp) is skipped and said as ignored; one that
// hedges, asks or names a part is not.
TEST(Remarks, ARemarkAfterTheAdviceIsIgnored) {
  const Said w = say("wheel-hub", "The wheel must never come before the brake caliper, this is important.");
  ASSERT_TRUE(w.ok) << w.error;
  EXPECT_EQ(w.predicates, std::vector<std::string>{"before({caliper}, {wheel})"});
  EXPECT_EQ(w.ignored.back(), "this is important");
  expect_reading("gearbox", "Never put the seal in before both gears are on. Last week somebody did that and it leaked.",
                 {"before({gear_large, gear_small}, {gasket})"});
  EXPECT_FALSE(say("cranfield", "the shaft before the lever, but it is not important").ok);
  EXPECT_FALSE(say("shipping-box", "and can the divider go in after the paperwork, is that allowed?").ok);
}

// An instance adjective with a plural ("the outer reds") names the parts whose ids have it, or
// the line is refused: one part picked would be a guess.
TEST(EnglishWords, AnAdjectiveWithAPluralNamesPartsByIdOrIsRefused) {
  const Said outer = say("pyramid", "the outer reds first");
  EXPECT_FALSE(outer.ok);
  EXPECT_NE(outer.error.find("'outer' does not say which"), std::string::npos) << outer.error;
  EXPECT_FALSE(say("bookshelf", "bottom board then the two middle ones").ok);
  expect_reading("pyramid", "the middle blocks before the yellow block", {"before({middle_left, middle_right}, {top})"});
}

// A name before the name of a group that holds its parts narrows it: "the shelf boards".
TEST(Groups, ANameBeforeAGroupNarrowsIt) {
  expect_reading("bookshelf", "the two shelf boards before the back panel", {"before({shelf1, shelf2}, {back})"});
  expect_reading("control-board", "the standoff hardware before the board", {"before({standoff1, standoff2, standoff3, standoff4}, {board})"});
}

// "it scratched" is no correction; "scratch that" and "scratch the gear one" are.
TEST(Dialogue, ScratchTakesBackOnlyWhenItPointsOrBegins) {
  const Said s = say_all("control-board", {"the lid last", "the board before the chip, because it scratched last time"});
  EXPECT_TRUE(s.ok) << s.error;
  EXPECT_EQ(s.predicates, std::vector<std::string>{"before({board}, {chip})"});
  std::vector<std::string> advice;
  say_all("gearbox", {"the gasket before the cover", "scratch that"}, &advice);
  EXPECT_TRUE(advice.empty());
}

// "Remove rule three" takes back the advice labelled "Rule three:", a remark after it or not.
TEST(Dialogue, RemoveRuleNTakesBackThatRule) {
  std::vector<std::string> advice;
  say_all("pyramid", {"Rule one: yellow last", "Rule three: the left red before the right red",
                      "Remove rule three, the auditor says so."}, &advice);
  EXPECT_EQ(advice, std::vector<std::string>{"Rule one: yellow last"});
  advice.clear();
  say_all("gearbox", {"Rule two: the seal before the cover", "drop rule two"}, &advice);
  EXPECT_TRUE(advice.empty());
}

// A heading that says the advice is a wish makes it soft: "Preference: ...".
TEST(EnglishWords, AWishHeadingMakesAPreference) {
  const Said s = say("bookshelf", "Preference: the lower shelf before the upper shelf.");
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_TRUE(s.soft);
}

// Conditions said as what is missing (class 6): "never X while Y is (still) missing" is X after
// every Y; under a negation, "X without Y" is X after Y.
TEST(Conditions, WhileMissingAndWithout) {
  expect_reading("wheel-hub", "Don't you dare fit the caliper while either pad is still missing.",
                 {"before({pad1, pad2}, {caliper})"});
  expect_reading("wheel-hub", "The cap must never go on while even one of the nuts is still missing.",
                 {"before({nut1, nut2, nut3, nut4, nut5}, {cap})"});
  expect_reading("bookshelf", "never fit the back panel while a cam lock is outstanding",
                 {"before({cam1, cam2, cam3, cam4}, {back})"});
  expect_reading("shipping-box", "never put the tape on while the card is still waiting", {"before({card}, {tape})"});
  expect_reading("wheel-hub", "The hub can't go in without the bearing.", {"before({bearing}, {hub})"});
  expect_reading("cranfield", "the lever cannot go on without the shaft", {"before({shaft}, {lever})"});
  // Without a negation, "without" stays unread: the line is refused.
  EXPECT_FALSE(say("wheel-hub", "place the five nuts one after another without a pause").ok);
}

// Formal and quantified wordings: "subsequent to" is after; "every single" is every; "none of
// the X before Y" negates.
TEST(EnglishWords, SubsequentToEverySingleAndNoneOf) {
  expect_reading("bookshelf", "Shelves subsequent to the top panel.", {"before({top_panel}, {shelf1, shelf2})"});
  expect_reading("gearbox", "the cover subsequent to the gasket", {"before({gasket}, {cover})"});
  expect_reading("wheel-hub", "The fasteners come after the alloy, every single one of them.",
                 {"before({wheel}, {nut1, nut2, nut3, nut4, nut5})"});
  expect_reading("wheel-hub", "None of the nuts before the wheel", {"before({wheel}, {nut1, nut2, nut3, nut4, nut5})"});
  expect_reading("gearbox", "none of the bolts before the cover", {"before({cover}, {bolt1, bolt2, bolt3, bolt4})"});
}

// "after the last bolt" is after every bolt and "before the first" before every one (but "after
// the first plate" is that plate); an emphasis between commas leaves the negation whole; "over"
// after a verb of placing is after.
TEST(EnglishWords, LastAndFirstOfAKindEmphasisAndOver) {
  expect_reading("gearbox", "the plug after the last bolt", {"before({bolt1, bolt2, bolt3, bolt4}, {oil_plug})"});
  expect_reading("wheel-hub", "the cap after the last nut", {"before({nut1, nut2, nut3, nut4, nut5}, {cap})"});
  expect_reading("gearbox", "the cover before the first bolt", {"before({cover}, {bolt1, bolt2, bolt3, bolt4})"});
  expect_reading("cranfield", "the shaft after the first plate", {"before({plate1}, {shaft})"});
  expect_reading("bookshelf", "The backboard shall not, under any circumstances, be nailed before the cams are tightened.",
                 {"before({cam1, cam2, cam3, cam4}, {back})"});
  expect_reading("wheel-hub", "Under no circumstances does the hub go on ahead of the bearing.", {"before({bearing}, {hub})"});
  expect_reading("cranfield", "the spacer goes over the blue pegs", {"before({square_peg1, square_peg2}, {spacer})"});
}

// A collective name's singular after a quantifier is the whole group ("every electronic part",
// "every fitting"); alone it is no noun ("the brake saddle" is no brake part).
TEST(Groups, AGroupsSingularAfterAQuantifierIsTheGroup) {
  expect_reading("control-board", "the cover after every electronic part",
                 {"before({board, chip, fan, cable}, {lid})"});
  expect_reading("bookshelf", "the back panel after every fitting",
                 {"before({dowel1, dowel2, dowel3, dowel4, cam1, cam2, cam3, cam4}, {back})"});
  EXPECT_FALSE(say("wheel-hub", "the wheel never before the brake saddle").ok);
}

// ", never before it" after "X after Y" says it again (and ", not after them" after "before").
TEST(Lists, TheOppositeDeniedSaysItAgain) {
  expect_reading("wheel-hub", "Nuts after the wheel, never before it.", {"before({wheel}, {nut1, nut2, nut3, nut4, nut5})"});
  expect_reading("shipping-box", "Lastly, the label goes on after the tape, and under no circumstances before.",
                 {"before({tape}, {label})"});
  expect_reading("cranfield", "the spacer before the lever, not after it", {"before({spacer}, {lever})"});
}

// "X last among the Ys" and "X is the last of the Ys" put X after all the other Ys ("first":
// before them).
TEST(Edges, LastAmongAKind) {
  expect_reading("control-board", "- Cable is the last of the electronics.", {"before({board, chip, fan}, {cable})"});
  expect_reading("bookshelf", "The top board shall be fitted last among the oak panels.",
                 {"before({side_left, base, shelf1, shelf2}, {top_panel})"});
  expect_reading("gearbox", "the large gear first among the gears", {"before({gear_large}, {gear_small})"});
}

// Advice, then a freedom in a sentence of its own: the advice, and the freedom said as a note.
TEST(Freedoms, AFreedomAfterTheAdviceIsANote) {
  const Said s = say("shipping-box",
                     "The speaker goes into the foam. The order of the charger and the USB lead does not matter to me.");
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(s.predicates, std::vector<std::string>{"before({tray}, {speaker})"});
  expect_reading("bookshelf", "Both shelves shall be installed subsequent to the base panel. Their relative order is immaterial.",
                 {"before({base}, {shelf1, shelf2})"});
  // A freedom under a condition is no note: refused.
  EXPECT_FALSE(say("cranfield", "the shaft before the lever. the pegs can go anywhere as long as the spacer is in").ok);
}

// A specification's wordings: an edge said as the job's step, a topic in front, a freedom of
// no consequence, a preference "it is preferred that".
TEST(EnglishWords, ASpecificationsWordings) {
  expect_reading("bookshelf", "The hardboard back shall be nailed on as the final operation.",
                 {"before({side_left, side_right, base, top_panel, shelf1, shelf2, dowel1, dowel2, dowel3, dowel4, cam1, cam2, "
                  "cam3, cam4}, {back})"});
  expect_reading("gearbox", "the oil plug is the final item", {"before({housing, bearing1, bearing2, shaft, gear_large, gear_small, gasket, cover, bolt1, bolt2, bolt3, bolt4}, {oil_plug})"});
  expect_reading("bookshelf", "With respect to the floor panel: it shall be fitted before either shelf.",
                 {"before({base}, {shelf1, shelf2})"});
  for (const auto& [assembly, sentence] : std::vector<std::pair<std::string, std::string>>{
           {"bookshelf", "The sequence of the two shelves relative to one another is of no consequence."},
           {"bookshelf", "There is no requirement regarding which cam is tightened first."}}) {
    const Said s = say(assembly, sentence);
    EXPECT_TRUE(s.ok && s.predicates.empty()) << sentence << ": " << s.error;
  }
  const Said p = say("bookshelf", "It is my preference that the top panel follow the shelves, though this is not mandatory.");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_TRUE(p.soft);
}

// Two words that, written as one, are a name of the assembly are that name.
TEST(EnglishWords, ANameSplitInTwoIsTheName) {
  expect_reading("bookshelf", "the back board goes on last",
                 {"before({side_left, side_right, base, top_panel, shelf1, shelf2, dowel1, dowel2, dowel3, dowel4, cam1, cam2, "
                  "cam3, cam4}, {back})"});
  expect_reading("control-board", "the heat sink after the chip", {"before({chip}, {heatsink})"});
  expect_reading("bookshelf", "the cam locks before the back board", {"before({cam1, cam2, cam3, cam4}, {back})"});
}

}  // namespace
}  // namespace heed
