// Transcript replay: the format, its errors, and the paper's two published dialogues.
#include "repl/replay.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <regex>
#include <map>

#include "support/test_support.hpp"

namespace heed::repl {
namespace {

std::string error_of(std::string_view text) {
  auto r = parse_transcript(text, "t.txt");
  return r ? "parsed" : format_as(r.error());
}

TEST(Transcript, FormatCommentsAndBlankLines) {
  auto r = parse_transcript("# comment\n\n0: Start with yellow\r\n  56 :  Yellow after red\n", "t.txt");
  ASSERT_TRUE(r) << format_as(r.error());
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].episode, 0u);
  EXPECT_EQ((*r)[0].sentence, "Start with yellow");
  EXPECT_EQ((*r)[1].episode, 56u);
  EXPECT_EQ((*r)[1].sentence, "Yellow after red");
  EXPECT_EQ((*r)[1].line, 4);
  EXPECT_EQ((*r)[1].column, 9);
}

TEST(Transcript, AByteOrderMarkAtTheStartIsDropped) {
  // Columns count from after the mark, as an editor shows them.
  auto r = parse_transcript("\xEF\xBB\xBF" "0: Start with yellow\n", "t.txt");
  ASSERT_TRUE(r) << format_as(r.error());
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ((*r)[0].episode, 0u);
  EXPECT_EQ((*r)[0].sentence, "Start with yellow");
  EXPECT_EQ((*r)[0].column, 4);
  EXPECT_EQ(error_of("\xEF\xBB\xBF" "12 Start\n"), "t.txt:1:4: expected ':' after the episode number");
}

TEST(Transcript, ErrorsSayWhereAndWhat) {
  EXPECT_EQ(error_of("Start with yellow\n"),
            "t.txt:1:1: expected an episode number at the start of the line, e.g. '155: Start with the shaft'");
  EXPECT_EQ(error_of("12 Start\n"), "t.txt:1:4: expected ':' after the episode number");
  EXPECT_EQ(error_of("12:\n"), "t.txt:1:4: expected a sentence after ':'");
  EXPECT_EQ(error_of("5: a\n3: b\n"),
            "t.txt:2:1: episode 3 comes before the previous line's episode 5: lines must be in episode order");
  EXPECT_EQ(error_of("# nothing\n"), "t.txt: the transcript has no sentence");
  EXPECT_EQ(error_of("99999999999999999999: x\n"), "t.txt:1:1: the episode number is too large (at most 100000000)");
}

TEST(Transcript, ASentenceThatFailsPointsIntoTheFile) {
  const Assembly a = test::builtin("cranfield");
  auto lines = parse_transcript("0: Start with yellow\n10: Place the magenta part last\n", "t.txt");
  ASSERT_TRUE(lines);
  auto p = prepare_replay(a, *lines, "t.txt");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().line, 2);
  EXPECT_EQ(p.error().column, 15);  // "10: " + "Place the " puts 'magenta' at column 15
  // One column, the file's (issue 26, item 15: "2:15: unknown word 'magenta' at column 11").
  EXPECT_NE(p.error().message.find("unknown word 'magenta' at column 15"), std::string::npos) << p.error().message;
  EXPECT_NE(p.error().message.find("purple"), std::string::npos) << p.error().message;
}

nlohmann::json replay_json(const std::string& transcript, const std::string& method, const std::string& threads = "2") {
  auto r = test::run_heed({"replay", test::source_path("assemblies/transcripts/" + transcript), "--json", "--method",
                           method, "--threads", threads});
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

void expect_reproduces(const nlohmann::json& j, std::uint32_t paper_max) {
  for (const auto& s : j["sentences"]) {
    ASSERT_FALSE(s["converged_after"].is_null()) << s.dump();
    if (!s["episodes_until_next"].is_null()) {
      EXPECT_LT(s["converged_after"].get<int>(), s["episodes_until_next"].get<int>()) << s.dump();
    }
  }
  EXPECT_LE(j["max_converged_after"].get<std::uint32_t>(), paper_max);
}

TEST(Replay, ParticipantTwoConvergesBeforeEveryNextSentence) {
  for (const char* m : {"improved", "irl-pbrs"}) {
    auto j = replay_json("cranfield-participant2.txt", m);
    ASSERT_EQ(j["sentences"].size(), 3u);
    EXPECT_EQ(j["sentences"][2]["sequences"], 240);
    expect_reproduces(j, 16);  // Table 1, participant 2
  }
}

TEST(Replay, ParticipantFiveConvergesBeforeEveryNextSentence) {
  for (const char* m : {"improved", "irl-pbrs"}) {
    auto j = replay_json("cranfield-participant5.txt", m);
    ASSERT_EQ(j["sentences"].size(), 8u);
    EXPECT_EQ(j["sentences"][7]["sequences"], 840);
    EXPECT_EQ(j["min_episodes_between"], 21);
    expect_reproduces(j, 11);  // Table 1, participant 5
  }
}

TEST(Replay, TheImprovedMethodIsValidAfterOneEpisode) {
  auto j = replay_json("cranfield-participant5.txt", "improved");
  EXPECT_EQ(j["max_converged_after"], 1);
}

// Issue 26, item 14: two sentences at the same episode made the first "converged after
// never" and the summary "never"; the learner takes them as one change, and says so.
TEST(Replay, TwoSentencesAtTheSameEpisodeAreTakenAsOne) {
  test::TempDir dir;
  const std::string t = dir.file("t.txt");
  std::ofstream(t) << "0: Start with one yellow block\n0: End with a yellow block\n30: the spacer before the lever\n";
  auto r = test::run_heed({"replay", t, "--json", "--runs", "3", "--episodes", "60"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["sentences"][0]["with_next"].get<bool>());
  EXPECT_TRUE(j["sentences"][0]["converged_after"].is_null());
  EXPECT_FALSE(j["sentences"][1]["with_next"].get<bool>());
  EXPECT_FALSE(j["sentences"][1]["converged_after"].is_null());
  EXPECT_FALSE(j["max_converged_after"].is_null()) << j;
  auto text = test::run_heed({"replay", t, "--runs", "3", "--episodes", "60"});
  EXPECT_NE(text.out.find("with the next"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("never"), std::string::npos) << text.out;
}

// Issue 26, item 17: the two panels' x axes did not line up, and the axis of a 303-episode
// replay ran to 350. Both now span the replay's episodes, with the same ticks at the same place.
TEST(Replay, ThePlotsPanelsShareTheirEpisodeAxis) {
  test::TempDir dir;
  const std::string svg = dir.file("r.svg");
  auto r = test::run_heed({"replay", test::source_path("assemblies/transcripts/cranfield-participant2.txt"), "--runs",
                           "2", "--episodes", "303", "--plot", svg});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = test::read_file(svg);
  const std::regex tick(R"re(translate\(([\d.]+),([\d.]+)\)"[^>]*text-anchor="middle">\s*<text><tspan[^>]*>\s*(\d+)</tspan>)re");
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> panels;  // y -> (label, x)
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tick); it != std::sregex_iterator(); ++it)
    panels[(*it)[2]].emplace_back((*it)[3], (*it)[1]);
  ASSERT_EQ(panels.size(), 2U) << "two panels with an episode axis each";
  EXPECT_EQ(panels.begin()->second, panels.rbegin()->second) << "the same ticks at the same x";
  for (const auto& [label, x] : panels.begin()->second) EXPECT_LE(std::stoi(label), 302) << "past the last episode";
}

TEST(Replay, ResultsDoNotDependOnTheThreadCount) {
  EXPECT_EQ(replay_json("cranfield-participant2.txt", "irl-pbrs", "1"), replay_json("cranfield-participant2.txt", "irl-pbrs", "2"));
}

TEST(Replay, CsvAndBadArguments) {
  test::TempDir dir;
  const std::string csv = dir.file("r.csv");
  auto r = test::run_heed({"replay", test::source_path("assemblies/transcripts/cranfield-participant2.txt"), "--csv", csv,
                           "--runs", "3", "--episodes", "250"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = test::read_file(csv);
  EXPECT_EQ(text.rfind("episode,violations_mean,violations_std,valid_share,clean_share\n0,", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 251);
  auto past = test::run_heed({"replay", test::source_path("assemblies/transcripts/cranfield-participant2.txt"), "--episodes", "100"});
  EXPECT_EQ(past.status, 2);
  EXPECT_EQ(past.err, "heed replay: advice at episode 155 is past the last episode (99)\n");
  // Outputs are checked before the runs, not after them.
  const std::string nodir = dir.file("missing");
  auto unusable = test::run_heed({"replay", test::source_path("assemblies/transcripts/cranfield-participant2.txt"),
                                  "--csv", nodir + "/r.csv"});
  EXPECT_EQ(unusable.status, 2);
  EXPECT_EQ(unusable.err, "heed: --csv " + nodir + "/r.csv: the directory " + nodir + " does not exist\n");
  EXPECT_TRUE(unusable.out.empty()) << unusable.out;
  // A folder is named as such, not as "the transcript has no sentence".
  auto folder = test::run_heed({"replay", dir.path()});
  EXPECT_EQ(folder.status, 2);
  EXPECT_EQ(folder.err, "heed replay: " + dir.path() + ": is a directory, not a transcript\n");
  auto missing = test::run_heed({"replay", "/nonexistent"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "heed replay: /nonexistent: cannot open the transcript: No such file or directory\n");
}

TEST(Replay, EndlessAndOversizedTranscriptsAreRefusedInBoundedMemory) {
  // Issue 25, item 5: heed replay /dev/zero read until memory ran out.
  for (const char* dev : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
    auto r = test::run_heed({"replay", dev}, "", 60);
    EXPECT_EQ(r.status, 2) << dev;
    EXPECT_EQ(r.err, "heed replay: " + std::string(dev) +
                         ": is a character device (a terminal, or a device such as /dev/zero), not a transcript: give a "
                         "file, or pipe it in\n");
  }
  test::TempDir dir;
  const std::string big = dir.file("big.txt");
  std::ofstream(big) << "#" << std::string(16 << 20, 'x') << "\n";
  auto r = test::run_heed({"replay", big});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "heed replay: " + big + ": larger than the 16 MiB limit for transcripts\n");
  auto bench = test::run_heed({"bench", "--transcript", big});
  EXPECT_EQ(bench.status, 2);
  EXPECT_EQ(bench.err, "heed: " + big + ": larger than the 16 MiB limit for transcripts\n");
  // A transcript on a pipe is read.
  auto piped = test::run_heed({"replay", "/dev/stdin", "--runs", "1", "--episodes", "60"}, "50: Put the lever after the shaft.\n");
  EXPECT_EQ(piped.status, 0) << piped.err;
}

// With deterministic costs (cranfield-cell) both methods reach a plan within 1% of the exact
// optimum under the advice before the next sentence of either dialogue; the improved method
// within 2 episodes of every sentence.
TEST(Replay, WithCostsBothMethodsAreOptimalBeforeTheNextSentence) {
  for (const char* transcript : {"cranfield-participant2.txt", "cranfield-participant5.txt"})
    for (const char* method : {"irl-pbrs", "improved"}) {
      auto r = test::run_heed({"replay", test::source_path("assemblies/transcripts/") + transcript, "--json", "--method",
                               method, "--threads", "2", "--assembly", "cranfield-cell"});
      ASSERT_EQ(r.status, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      for (const auto& sentence : j["sentences"]) {
        ASSERT_TRUE(sentence["optimal_after"].is_number()) << transcript << " " << method << " " << sentence.dump();
        ASSERT_TRUE(sentence["optimum_seconds"].is_number()) << sentence.dump();
        if (!sentence["episodes_until_next"].is_null()) {
          EXPECT_LT(sentence["optimal_after"].get<int>(), sentence["episodes_until_next"].get<int>()) << sentence.dump();
        }
        if (std::string(method) == "improved") {
          EXPECT_LE(sentence["optimal_after"].get<int>(), 2) << sentence.dump();
        }
      }
    }
}

}  // namespace
}  // namespace heed::repl
