// The words of asking (repl/ask.hpp): answers, requests for a question, demonstrations.
#include <gtest/gtest.h>

#include "repl/ask.hpp"
#include "support/test_support.hpp"

namespace heed::repl {
namespace {

TEST(AskWords, AnswersInWords) {
  for (const char* yes : {"yes", "Yes.", "  YES please", "yeah", "it must", "y"})
    EXPECT_EQ(answer_word(yes), AnswerWord::Yes) << yes;
  for (const char* no : {"no", "No!", "no, the other way round", "the other way around", "The reverse."})
    EXPECT_EQ(answer_word(no), AnswerWord::No) << no;
  for (const char* either : {"either way", "doesn't matter", "doesn\xE2\x80\x99t matter", "It does not matter.", "any order"})
    EXPECT_EQ(answer_word(either), AnswerWord::Either) << either;
  for (const char* other : {"start with yellow", "no, I meant the square pegs", "yes the shaft first", ""})
    EXPECT_FALSE(answer_word(other).has_value()) << other;
}

TEST(AskWords, RequestsForAQuestion) {
  for (const char* ask : {"what should I tell you?", "Any questions?", "ask me", "Ask me!", "what do you need to know?"})
    EXPECT_TRUE(asks_for_a_question(ask)) << ask;
  EXPECT_FALSE(asks_for_a_question("ask the shaft first"));
}

TEST(AskWords, TheQuestionAndTheSentenceItsAnswerIsRecordedAs) {
  const Assembly a = test::builtin("cranfield");
  PairQuestion q;
  q.a = static_cast<PartIndex>(*a.find("shaft"));
  q.b = static_cast<PartIndex>(*a.find("round_peg1"));
  EXPECT_EQ(question_text(a, q),
            "Must the white shaft go on before one red round peg (round_peg1)? (yes / no, the other way round / either way)");
  EXPECT_EQ(answer_sentence(a, q, AnswerWord::Yes), "shaft before round_peg1");
  EXPECT_EQ(answer_sentence(a, q, AnswerWord::No), "round_peg1 before shaft");
  EXPECT_EQ(answer_sentence(a, q, AnswerWord::Either), "shaft and round_peg1 in either order");
}

TEST(AskWords, DemonstrationsByIdAndByName) {
  const Assembly a = test::builtin("cranfield");
  const auto by_id = read_demonstration(a, "plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2 plate2");
  EXPECT_EQ(by_id.error, "");
  ASSERT_EQ(by_id.sequence.size(), 9u);
  EXPECT_EQ(a.parts[by_id.sequence[1]].id, "square_peg1");
  const auto by_name = read_demonstration(
      a, "the plate, the square pegs, the spacer, the shaft, the lever, the round pegs, then the plate");
  EXPECT_EQ(by_name.error, "");
  EXPECT_EQ(by_name.sequence, by_id.sequence);
  EXPECT_EQ(read_demonstration(a, "plate1 plate1").error, "'plate1' is placed already: a demonstration places every part once");
  EXPECT_EQ(read_demonstration(a, "plate1, the gizmo").error,
            "'gizmo' names no part of cranfield (give part ids or names, in order)");
  EXPECT_NE(read_demonstration(a, "plate1 plate2").error.find("leaves out"), std::string::npos);
  EXPECT_EQ(watch_words("watch: the plate, the shaft"), " the plate, the shaft");
  EXPECT_FALSE(watch_words("the plate first").has_value());
}

}  // namespace
}  // namespace heed::repl
