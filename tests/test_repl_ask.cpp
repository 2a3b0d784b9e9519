// Asking and watching in the REPL, end to end through pipes (issue 23): :ask and its words,
// each kind of answer recorded as the equivalent sentence would be, "either way" never asked
// again, completion said exactly when no pair is open, demonstrations, determinism.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <string>

#include "support/test_support.hpp"

namespace heed {
namespace {

using test::json_lines;
using test::run_heed;

nlohmann::json last_question(const std::vector<nlohmann::json>& lines) {
  for (auto it = lines.rbegin(); it != lines.rend(); ++it)
    if (it->contains("question") && it->at("question").is_object()) return it->at("question");
  return {};
}

TEST(ReplAsk, EachAnswerChangesTheAdviceAsTheSentenceWould) {
  const auto asked = run_heed({"--json"}, ":ask\n");
  ASSERT_EQ(asked.status, 0) << asked.err;
  const auto q = last_question(json_lines(asked.out));
  ASSERT_TRUE(q.is_object()) << asked.out;
  const std::string a = q["a"], b = q["b"];
  struct Case {
    std::string answer, sentence;
  };
  for (const Case& c : {Case{"yes", a + " before " + b}, Case{"no, the other way round", b + " before " + a},
                        Case{"No", b + " before " + a}, Case{"Yes.", a + " before " + b}}) {
    const auto by_answer = json_lines(run_heed({"--json"}, ":ask\n" + c.answer + "\n:advice\n").out);
    const auto by_sentence = json_lines(run_heed({"--json"}, c.sentence + "\n:advice\n").out);
    ASSERT_EQ(by_answer.size(), 3u);
    ASSERT_EQ(by_sentence.size(), 2u);
    EXPECT_TRUE(by_answer[1]["ok"].get<bool>()) << by_answer[1].dump();
    EXPECT_EQ(by_answer[1]["added"], by_sentence[0]["added"]) << c.answer;
    EXPECT_EQ(by_answer[1]["sequences"], by_sentence[0]["sequences"]) << c.answer;
    EXPECT_EQ(by_answer[1]["physical_sequences"], by_sentence[0]["physical_sequences"]) << c.answer;
    EXPECT_EQ(by_answer[1]["advice_id"], 1);
    EXPECT_EQ(by_answer[2]["advice"][0]["sentence"], c.sentence);  // recorded as the sentence it means
  }
}

TEST(ReplAsk, AnEitherWayPairIsNeverAskedAgainAndCanBeUndone) {
  // Either way to the first question, then yes to every other one until teaching is complete.
  std::string script = ":ask\neither way\n";
  for (int i = 0; i < 40; ++i) script += ":ask\nyes\n";
  const auto r = run_heed({"--json"}, script + ":advice\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = json_lines(r.out);
  const auto first = lines[0]["question"];
  EXPECT_EQ(lines[1]["free"], nlohmann::json::array({nlohmann::json::array({first["a"], first["b"]})}));
  EXPECT_EQ(lines[1]["kind"], "advice");
  std::size_t complete_said = 0, questions = 0;
  for (std::size_t i = 2; i < lines.size(); ++i) {
    if (lines[i].value("teaching_complete", false)) ++complete_said;
    if (!lines[i].contains("question") || !lines[i]["question"].is_object()) continue;
    ++questions;
    const auto& q = lines[i]["question"];
    const std::set<std::string> pair{q["a"], q["b"]}, free{first["a"], first["b"]};
    EXPECT_NE(pair, free) << "asked again: " << q.dump();
  }
  EXPECT_GT(questions, 3u);
  // Said once by the answer that closed the last pair, and by every :ask after it.
  const auto advice = lines.back()["advice"];
  EXPECT_EQ(advice[0]["free"], lines[1]["free"]);
  EXPECT_GE(complete_said, 2u);

  // :undo takes the free pair back: it is asked again.
  const auto undone = json_lines(run_heed({"--json"}, ":ask\neither way\n:undo\n:ask\n").out);
  ASSERT_EQ(undone.size(), 4u);
  EXPECT_EQ(undone[2]["retracted"], 1);
  EXPECT_EQ(undone[3]["question"]["a"], first["a"]);
  EXPECT_EQ(undone[3]["question"]["b"], first["b"]);
}

TEST(ReplAsk, TeachingIsCompleteExactlyWhenEveryOpenPairIsFree) {
  // Cranfield's physics leaves some pairs open; "it doesn't matter" to each question: the last answer says
  // that teaching is complete, with the 840 sequences of the physics, and none before it.
  std::string script;
  for (int i = 0; i < 40; ++i) script += "what should I tell you?\ndoesn't matter\n";
  const auto r = run_heed({}, script);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto at = r.out.find("teaching is complete");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("teaching is complete: no pair is left open (the rest may go either way); 840 sequences meet the advice"),
            std::string::npos)
      << r.out;
  const auto json = json_lines(run_heed({"--json"}, script).out);
  std::size_t first_complete = json.size(), questions = 0;
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i].contains("question") && json[i]["question"].is_object()) ++questions;
    if (json[i].value("teaching_complete", false) && first_complete == json.size()) first_complete = i;
  }
  ASSERT_LT(first_complete, json.size());
  EXPECT_EQ(json[first_complete]["kind"], "advice");  // said by the answer that closed the last pair
  EXPECT_TRUE(json[first_complete - 1]["question"].is_object());
  // Fewer questions than open pairs: after a few "either way"s Heed asks about sets.
  EXPECT_LT(questions, json[0]["question"]["open_pairs"].get<std::size_t>());
  EXPECT_TRUE(json[first_complete + 1].value("teaching_complete", false));  // :ask then says so
}

TEST(ReplAsk, AfterSeveralEitherWaysASetIsAskedAndNoFreesItsPairs) {
  const auto lines = json_lines(
      run_heed({"--json"}, ":ask\neither way\n:ask\neither way\n:ask\neither way\n:ask\neither way\n:ask\nno\n:advice\n").out);
  ASSERT_EQ(lines.size(), 11u);
  const auto& q = lines[8]["question"];
  ASSERT_EQ(q["kind"], "set") << lines[8].dump();
  EXPECT_EQ(lines[9]["kind"], "advice");
  // "no" frees every pair among them not free yet: the open ones, and a pair of identical
  // parts the relation cannot tell apart (never asked, but not to be asked later either).
  std::set<std::set<std::string>> before;
  for (std::size_t i = 1; i < 8; i += 2)
    for (const auto& p : lines[i]["free"]) before.insert({p[0].get<std::string>(), p[1].get<std::string>()});
  std::size_t among = 0, free_before = 0;
  for (std::size_t i = 0; i < q["parts"].size(); ++i)
    for (std::size_t j = i + 1; j < q["parts"].size(); ++j) {
      ++among;
      free_before += before.count({q["parts"][i].get<std::string>(), q["parts"][j].get<std::string>()});
    }
  EXPECT_EQ(lines[9]["free"].size(), among - free_before);
  EXPECT_GE(lines[9]["free"].size(), q["open_pairs"].get<std::size_t>());
  const auto& advice = lines[10]["advice"];
  EXPECT_EQ(advice.back()["free"], lines[9]["free"]);  // one advice, undone as one
  EXPECT_NE(advice.back()["sentence"].get<std::string>().find("in any order"), std::string::npos);
}

TEST(ReplAsk, AnotherSentenceDropsTheQuestion) {
  const auto lines = json_lines(run_heed({"--json"}, ":ask\nstart with one yellow block\nyes\n").out);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(lines[1]["ok"].get<bool>());
  EXPECT_EQ(lines[1]["kind"], "advice");
  EXPECT_FALSE(lines[2].contains("answer_to")) << lines[2].dump();  // no question waits any more
}

TEST(ReplAsk, AnAnsweredPairIsKeptInTheSessionFile) {
  const auto dir = std::filesystem::temp_directory_path() / "heed-ask-db";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string db = (dir / "s.heed").string();
  const auto first = json_lines(run_heed({"--json", "--db", db}, ":ask\neither way\n").out);
  ASSERT_EQ(first.size(), 2u);
  const auto again = json_lines(run_heed({"--json", "--db", db}, ":advice\n:ask\n").out);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[0]["advice"][0]["free"], first[1]["free"]);
  EXPECT_NE(again[1]["question"]["a"].get<std::string>() + again[1]["question"]["b"].get<std::string>(),
            first[0]["question"]["a"].get<std::string>() + first[0]["question"]["b"].get<std::string>());
  const auto exported = run_heed({"export", "--db", db, "--json"});
  ASSERT_EQ(exported.status, 0) << exported.err;
  EXPECT_EQ(nlohmann::json::parse(exported.out)["advice"][0]["free"], first[1]["free"]);
  std::filesystem::remove_all(dir);
}

TEST(ReplAsk, DemonstrationsAreAskedAboutFirstAndAWrongOneIsRefused) {
  const auto lines = json_lines(run_heed({"--json"},
                                         ":show plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2 plate2\n"
                                         ":show plate2 plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2\n"
                                         "watch: the plate, the square pegs, the spacer\n"
                                         ":ask\n")
                                    .out);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_TRUE(lines[0]["ok"].get<bool>()) << lines[0].dump();
  EXPECT_EQ(lines[0]["demonstrations"], 1);
  EXPECT_FALSE(lines[1]["ok"].get<bool>());
  EXPECT_NE(lines[1]["error"].get<std::string>().find("the physics"), std::string::npos) << lines[1].dump();
  EXPECT_FALSE(lines[2]["ok"].get<bool>());
  EXPECT_NE(lines[2]["error"].get<std::string>().find("leaves out"), std::string::npos) << lines[2].dump();
  EXPECT_TRUE(lines[3]["question"]["candidate"].get<bool>()) << lines[3].dump();
}

TEST(ReplAsk, PipedAskingIsTheSameEveryRun) {
  const std::string script = ":ask\nyes\nany questions?\nno\nask me\neither way\n:ask\n:advice\n";
  const auto a = run_heed({"--seed", "5"}, script);
  const auto b = run_heed({"--seed", "5"}, script);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const auto big_a = run_heed({"--assembly", "sink-unit", "--json"}, ":ask\nyes\n:ask\n");
  const auto big_b = run_heed({"--assembly", "sink-unit", "--json"}, ":ask\nyes\n:ask\n");
  EXPECT_EQ(big_a.out, big_b.out);
}

TEST(ReplAsk, WithCostsTheQuestionSaysWhatTheOtherAnswerCosts) {
  const auto r = run_heed({"-a", "cranfield-cell"}, ":ask\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("16 pairs still open; square_peg1 first makes the fastest plan 5.5 s slower)"), std::string::npos) << r.out;
  const auto q = last_question(json_lines(run_heed({"-a", "cranfield-cell", "--json"}, ":ask\n").out));
  EXPECT_TRUE(q["changes_plan"].get<bool>());
  EXPECT_NEAR(q["slower_by"].get<double>(), 5.5, 0.05);
  const auto plain = last_question(json_lines(run_heed({"--json"}, ":ask\n").out));  // no costs
  EXPECT_FALSE(plain["changes_plan"].get<bool>());
  EXPECT_TRUE(plain["slower_by"].is_null());
}

TEST(ReplAsk, APairShownBothWaysIsFreeAndIdenticalPartsAreNotCounted) {
  // The second demonstration swaps the shaft and the spacer, and the two square pegs: the
  // shaft and the spacer may go either way, so they are not asked about; the square pegs are
  // identical and not asked about in any case.
  const auto lines = json_lines(run_heed(
      {"--json"}, ":show plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2 plate2\n:ask\n"
                  ":show plate1 square_peg2 square_peg1 shaft spacer lever round_peg1 round_peg2 plate2\n:ask\n")
                                    .out);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0]["candidate_pairs"], 16);  // 18 in the order shown, less the two pairs of identical pegs
  EXPECT_EQ(lines[1]["question"]["open_pairs"], 16);
  EXPECT_EQ(lines[2]["candidate_pairs"], 15);  // the shaft and the spacer shown both ways
  EXPECT_EQ(lines[3]["question"]["open_pairs"], 15);
  const std::set<std::string> asked{lines[3]["question"]["a"], lines[3]["question"]["b"]};
  EXPECT_NE(asked, (std::set<std::string>{"shaft", "spacer"}));
  EXPECT_TRUE(lines[3]["question"]["candidate"].get<bool>());  // no "either way" yet: the order shown first
}

}  // namespace
}  // namespace heed
