// End to end: `heed translate` reads sentences from standard input and prints one result each.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "support/test_support.hpp"

namespace heed {
namespace {

using test::run_heed;

using test::json_lines;

TEST(TranslateCli, Participant2Json) {
  auto r = run_heed({"translate", "--json"},
                    "Start with one yellow block\n"
                    "Place all red, blue and white objects before the green, purple and yellow block\n"
                    "End with a yellow block\n");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["sentence"], "Start with one yellow block");
  EXPECT_EQ(j[0]["ok"], true);
  EXPECT_EQ(j[0]["added"].size(), 8u);
  EXPECT_EQ(j[0]["added"][0], nlohmann::json::array({"plate1", "plate2"}));
  EXPECT_EQ(j[0]["sequences"], 40320);
  EXPECT_EQ(j[1]["left_out"], nlohmann::json::array({"plate1"}));
  EXPECT_EQ(j[1]["added"].size(), 15u);
  EXPECT_EQ(j[1]["sequences"], 720);
  EXPECT_EQ(j[2]["added"], nlohmann::json::parse(R"([["spacer","plate2"],["lever","plate2"]])"));
  EXPECT_EQ(j[2]["sequences"], 240);
  EXPECT_FALSE(j[2].contains("error"));
}

TEST(TranslateCli, Participant5Json) {
  auto r = run_heed({"translate", "--json", "--assembly", test::source_path("assemblies/cranfield.toml")},
                    "Start with yellow\nYellow after red\nBlue before yellow\nWhite before yellow\n"
                    "Green before yellow\nPurple before yellow\nGreen after blue\nPurple after white\n");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 8u);
  std::size_t pairs = 0;
  for (const auto& x : j) pairs += x["added"].size();
  EXPECT_EQ(pairs, 18u);
  EXPECT_EQ(j[1]["left_out"], nlohmann::json::array({"plate1"}));
  EXPECT_EQ(j[7]["sequences"], 840);
}

// Issue 12, item 7: the "impossible to meet" note the text shows is in the JSON's notes.
TEST(TranslateCli, ANoteOfTheTextIsInTheJsonNotes) {
  const std::string input = "the spacer before the shaft\npreferably the shaft before the spacer\n";
  const std::string note = "kept, but impossible to meet under hard advice: before(shaft, spacer) [soft, w=0.25]";
  auto text = run_heed({"translate"}, input);
  ASSERT_EQ(text.status, 0) << text.err;
  ASSERT_NE(text.out.find(note), std::string::npos) << text.out;
  auto r = run_heed({"translate", "--json"}, input);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 2U);
  EXPECT_EQ(j[1]["notes"], nlohmann::json::array({"soft advice ('preferably'): weight 0.25, never a contradiction", note}));
}

TEST(TranslateCli, FailuresAreReportedAndChangeNothing) {
  auto r = run_heed({"translate", "--json"},
                    "the shaft before the spacer\nGreen before magenta\nthe spacer before the shaft\n\n"
                    "the shaft before\n");
  EXPECT_EQ(r.status, 1) << r.err;  // as the REPL: 1 when any line failed
  auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 5u);
  EXPECT_EQ(j[0]["sequences"], 181440);
  EXPECT_EQ(j[1]["ok"], false);
  EXPECT_EQ(j[1]["column"], 14);
  EXPECT_EQ(j[1]["added"], nlohmann::json::array());
  EXPECT_EQ(j[1]["sequences"], 181440);
  EXPECT_EQ(j[1]["error"], "unknown word 'magenta' at column 14: the colours here are yellow, red, blue, white, "
                           "green and purple, and the parts are faceplate, side plate, plate, round peg, round pin, "
                           "dowel pin, dowel, square peg, square pin, shaft, spacer, separator, lever, pendulum, peg "
                           "and pin\n"
                           "  Green before magenta\n"
                           "               ^^^^^^^");
  EXPECT_EQ(j[2]["ok"], false);
  EXPECT_EQ(j[2]["column"], 1);
  EXPECT_NE(j[2]["error"].get<std::string>().find("advice 1: \"the shaft before the spacer\""), std::string::npos);
  // A blank line is a comment, as in the REPL: not a failure.
  EXPECT_EQ(j[3]["ok"], true);
  EXPECT_EQ(j[3]["kind"], "comment");
  EXPECT_FALSE(j[3].contains("error"));
  EXPECT_EQ(j[4]["ok"], false);
  EXPECT_EQ(j[4]["column"], 17);
  EXPECT_EQ(j[4]["sequences"], 181440);
}

TEST(TranslateCli, AByteOrderMarkAtTheStartIsDropped) {
  // A file saved by an editor that writes a BOM.
  auto r = run_heed({"translate", "--json"}, "\xEF\xBB\xBFStart with one yellow block\n");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["ok"], true) << j[0].dump();
  EXPECT_EQ(j[0]["sentence"], "Start with one yellow block");
  EXPECT_EQ(j[0]["added"].size(), 8u);
}

TEST(TranslateCli, TextModeGolden) {
  auto r = run_heed({"translate"},
                    "Start with yellow\nYellow after red\nthe shaft before the lever and the spacer before the lever\n"
                    "preferably the lever before the shaft\nthe red pegs and the shaft in any order\n"
                    "position the part before assembling it\nthe spacer before the shaft\n");
  ASSERT_EQ(r.status, 0) << r.err;
  test::expect_golden("translate_text.txt", r.out);
}

TEST(TranslateCli, ErrorMessagesGolden) {
  auto r = run_heed({"translate"},
                    "Green before purpel\n"
                    "Green before magenta\n"
                    "the bleu pegs before the shaft\n"
                    "Green before mater\n"
                    "the shaft before\n"
                    "start with\n"
                    "the shaft before the lever the spacer\n"
                    "before\n"
                    "the three red pegs before the lever\n"
                    "the red faceplate before the lever\n"
                    "the other red peg before the lever\n"
                    "red \x01 before blue\n"
                    "red \xff before blue\n"
                    "\n"
                    "the shaft (first)\n"
                    "xyzzy before the lever\n"
                    "the order of the shaft and the lever\n"
                    "the shaft ahed of the lever\n");
  EXPECT_EQ(r.status, 1);
  test::expect_golden("translate_errors.txt", r.out);
}

TEST(TranslateCli, HugeLineGivesAClearMessage) {
  auto r = run_heed({"translate", "--json"}, std::string(60000, 'x') + "\n", 60);  // under the 64 KiB line limit
  EXPECT_EQ(r.status, 1) << r.err;
  auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["ok"], false);
  EXPECT_EQ(j[0]["error"], "the sentence is too long (60000 bytes; at most 1000): give one piece of advice at a time");
}

// Counts in JSON used to drop their kind (an approximation became a bare number) and turn
// exact counts above 2^64 into doubles. Now each count has its kind next to it, and an exact
// count above 2^53 is a string of its digits (with its log10), however many there are.
TEST(TranslateCli, CountsCarryTheirKindAndBigExactCountsAllTheirDigits) {
  test::TempDir dir;
  for (const auto& [parts, expected, kind] :
       {std::tuple<std::string, std::string, std::string>{"25", "15511210043330985984000000", "exact"},
        {"40", "815915283247897734345611269596115894272000000000", "exact"}}) {
    const auto file = dir.file("a" + parts + ".toml");
    ASSERT_EQ(run_heed({"generate", "--parts", parts, "--kinds", "4", "--seed", "3", "-o", file}).status, 0);
    auto r = run_heed({"translate", "--json", "--assembly", file}, "hello\n");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = json_lines(r.out);
    ASSERT_EQ(j.size(), 1u);
    EXPECT_EQ(j[0]["sequences_kind"], kind) << j[0];
    EXPECT_EQ(j[0]["sequences"], expected) << j[0];  // 25! and 40! (beyond 128 bits): exactly, as digits
    EXPECT_NEAR(j[0]["sequences_log10"].get<double>(), std::log10(std::stod(expected)), 1e-9) << j[0];
  }
  auto small = json_lines(run_heed({"translate", "--json"}, "Start with the yellow faceplate.\n").out);
  ASSERT_EQ(small.size(), 1u);
  EXPECT_EQ(small[0]["sequences"], 40320);  // up to 2^53 a JSON integer
  EXPECT_EQ(small[0]["sequences_kind"], "exact");
}

// Issue 12, item 8: one set of rules in heed and heed translate: the same JSON keys for the
// same things (the old translate keys kept as aliases for one release), errors on standard
// error as <stdin>:LINE:COL:, exit status 1 when any line failed.
TEST(TranslateCli, TheSameKeysErrorsAndExitStatusAsTheRepl) {
  const std::string input =
      "Start with one yellow block\n"
      "# a comment\n"
      "Green before magenta\n"
      "preferably the lever before the shaft\n"
      "always position before assembling\n"
      "the spacer before the shaft\n"
      "the shaft before the spacer\n"
      "the red pegs and the shaft in any order\n"
      "\n"
      "the shaft before\n"
      "cancel that\n";
  auto t = run_heed({"translate", "--json"}, input);
  auto r = run_heed({"--json"}, input);
  EXPECT_EQ(t.status, 1);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(t.err, r.err);
  EXPECT_NE(t.err.find("<stdin>:3:14: unknown word 'magenta'"), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("<stdin>:10:17: expected a part"), std::string::npos) << t.err;
  const auto tj = json_lines(t.out), rj = json_lines(r.out);
  ASSERT_EQ(tj.size(), 11U);
  ASSERT_EQ(rj.size(), 11U);
  const char* shared[] = {"input", "ok", "kind", "added", "added_actions", "already_known", "left_out",
                          "predicates", "notes", "soft", "weight", "advice_id", "retracted", "understood",
                          "ignored", "readings", "resolved", "ambiguous", "error", "column", "conflict",
                          "sequences", "sequences_kind"};
  for (std::size_t i = 0; i < tj.size(); ++i) {
    for (const char* key : shared) {
      EXPECT_EQ(tj[i].contains(key), rj[i].contains(key)) << "line " << i + 1 << ", " << key << "\n" << tj[i] << "\n" << rj[i];
      if (tj[i].contains(key) && rj[i].contains(key)) {
        EXPECT_EQ(tj[i][key], rj[i][key]) << "line " << i + 1 << ", " << key;
      }
    }
    // The keys of earlier releases, as aliases.
    EXPECT_EQ(tj[i]["sentence"], tj[i]["input"]);
    EXPECT_EQ(tj[i]["intent"], tj[i]["kind"]);
    if (tj[i].contains("advice_id")) {
      EXPECT_EQ(tj[i]["advice"], tj[i]["advice_id"]);
    }
  }
  EXPECT_EQ(tj[0]["advice_id"], 1);
  EXPECT_EQ(tj[1]["kind"], "comment");
  EXPECT_EQ(tj[8]["kind"], "comment");
  EXPECT_EQ(tj[4]["added_actions"].size(), 9U);
  EXPECT_EQ(tj[10]["kind"], "correction");
  EXPECT_TRUE(tj[6].contains("conflict")) << tj[6];
  // The text output fails the same way.
  auto text = run_heed({"translate"}, input);
  EXPECT_EQ(text.status, 1);
  EXPECT_EQ(text.err, t.err);
}

TEST(TranslateCli, UnusableArgumentsExit2) {
  EXPECT_EQ(run_heed({"translate", "--assembly", "/nonexistent/x.toml"}, "").status, 2);
  EXPECT_EQ(run_heed({"translate", "--bogus"}, "").status, 2);
}

}  // namespace
}  // namespace heed
