// End-to-end runs of the REPL through pipes: scripted dialogues, JSON answers, errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <chrono>

#include <fmt/format.h>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "heed/assembly.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

using test::run_heed;

using test::json_lines;

/// Position of each part id in a plan.
std::map<std::string, std::size_t> positions(const nlohmann::json& plan) {
  std::map<std::string, std::size_t> pos;
  for (std::size_t i = 0; i < plan.size(); ++i) pos[plan[i].get<std::string>()] = i;
  return pos;
}

const char* kParticipant2 =
    "Start with one yellow block\n"
    "Place all red, blue and white objects before the green, purple and yellow block\n"
    "End with a yellow block\n";

TEST(Repl, ParticipantTwoDialogueGivesAValidPlanAfterEverySentence) {
  auto r = run_heed({"--json", "--seed", "7"}, kParticipant2);
  ASSERT_EQ(r.status, 0) << r.err;
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 3u);
  for (const auto& j : lines) {
    EXPECT_TRUE(j["ok"].get<bool>()) << j.dump();
    EXPECT_EQ(j["plan_violations"], 0) << j.dump();
    EXPECT_EQ(j["plan"].size(), 9u) << j.dump();
  }
  EXPECT_EQ(lines[2]["sequences"], 240);
  // the final plan obeys the advice: plate1 first, plate2 last, the five before the three
  auto pos = positions(lines[2]["plan"]);
  EXPECT_EQ(pos["plate1"], 0u);
  EXPECT_EQ(pos["plate2"], 8u);
  for (auto early : {"round_peg1", "round_peg2", "square_peg1", "square_peg2", "shaft"})
    for (auto late : {"spacer", "lever"}) EXPECT_LT(pos[early], pos[late]) << early << " " << late;
  EXPECT_GT(lines[2]["episodes"].get<int>(), lines[0]["episodes"].get<int>());
}

TEST(Repl, SameSeedSameAnswers) {
  const std::string script = std::string(kParticipant2) + ":plan\n:status\n:advice\n";
  auto a = run_heed({"--json", "--seed", "3"}, script);
  auto b = run_heed({"--json", "--seed", "3"}, script);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  auto t1 = run_heed({"--seed", "3"}, script);
  auto t2 = run_heed({"--seed", "3"}, script);
  EXPECT_EQ(t1.out, t2.out);
  EXPECT_FALSE(t1.out.empty());
}

TEST(Repl, ErrorsGoToStderrWithLineAndColumnAndTheExitStatusReflectsThem) {
  auto r = run_heed({"--json"}, "Start with one yellow block\nPlace the magenta block last\n:plan\n");
  EXPECT_EQ(r.status, 1);
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 3u);  // one object per input line, also for the failed one
  EXPECT_FALSE(lines[1]["ok"].get<bool>());
  EXPECT_EQ(lines[1]["column"], 11);
  EXPECT_TRUE(lines[2]["ok"].get<bool>());
  EXPECT_EQ(r.err.rfind("<stdin>:2:11: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("purple"), std::string::npos) << r.err;
}

TEST(Repl, BailStopsAtTheFirstFailure) {
  auto r = run_heed({"--json", "--bail"}, "Start with one yellow block\n:nonsense\nEnd with a yellow block\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(json_lines(r.out).size(), 2u);
  EXPECT_EQ(r.err, "<stdin>:2:1: unknown command ':nonsense' (:help lists the commands)\n");
}

TEST(Repl, AdviceAgainstThePhysicsIsRefused) {
  auto r = run_heed({}, "Start with the shaft\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("<stdin>:1:1: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the assembly's physical precedence"), std::string::npos) << r.err;
}

// Soft advice that hard advice or the physics rule out is kept and said, but steers nothing:
// the plan is the best one (valid, converged), and a wish the answer calls impossible does not
// show up in the plan as if it had been met.
TEST(Repl, ASoftWishThatCannotBeMetDoesNotSteerThePlan) {
  for (const char* method : {"improved", "irl-pbrs"}) {
    auto r = run_heed({"--json", "--method", method, "--seed", "2"},
                      "the spacer before the red pegs\npreferably the red pegs before the spacer\n");
    ASSERT_EQ(r.status, 0) << r.err;
    auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[1]["plan_violations"], 0) << method << lines[1];
    EXPECT_TRUE(lines[1]["converged"].get<bool>()) << method << lines[1];
    EXPECT_EQ(lines[1]["unmet_wishes"].size(), 2u) << lines[1];
    EXPECT_EQ(lines[1]["plan"], lines[0]["plan"]) << method << ": the wish changed the plan";
  }
  auto none = run_heed({"--json"}, ":plan\n");
  auto wish = run_heed({"--json"}, "Preferably put the lever before the shaft\n");
  ASSERT_EQ(wish.status, 0) << wish.err;
  auto a = json_lines(none.out), b = json_lines(wish.out);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0]["plan"], a[0]["plan"]) << "a wish against the physics steers nothing";
  EXPECT_EQ(b[0]["unmet_wishes"], nlohmann::json::array({"before(lever, shaft) [soft, w=0.25]"}));
  auto text = run_heed({}, "the spacer before the red pegs\npreferably the red pegs before the spacer\n");
  EXPECT_NE(text.out.find("0 violations (2 soft wishes cannot be met, see the answer that accepted them); valid after"),
            std::string::npos)
      << text.out;
}

// Issue 26, item 1: the plan the REPL calls valid is one the cell can build. With the physics
// known (the default) plate2, physically last, is last after "Start with one yellow block";
// with --physics told (the paper's setting) the plan meets the advice only, and the plan line
// counts the physics it breaks apart instead of calling it valid.
TEST(Repl, ThePlanMeetsThePhysicsUnlessItIsTold) {
  const std::string line = "Start with one yellow block\n";
  for (const char* method : {"improved", "irl-pbrs"}) {
    auto known = run_heed({"--json", "--method", method}, line);
    ASSERT_EQ(known.status, 0) << known.err;
    const auto k = json_lines(known.out).at(0);
    EXPECT_EQ(k["physics"], "known");
    EXPECT_EQ(k["plan"].front(), "plate1") << method;
    EXPECT_EQ(k["plan"].back(), "plate2") << method;
    EXPECT_TRUE(k["plan_valid"].get<bool>()) << k;
    EXPECT_TRUE(k["physics_violated"].empty()) << k;
  }
  auto told = run_heed({"--json", "--physics", "told"}, line);
  const auto t = json_lines(told.out).at(0);
  EXPECT_EQ(t["physics"], "told");
  EXPECT_TRUE(t["converged"].get<bool>()) << "it meets the advice";
  EXPECT_FALSE(t["plan_valid"].get<bool>()) << t;
  EXPECT_FALSE(t["physics_violated"].empty()) << t;
  auto text = run_heed({"--physics", "told"}, line + ":plan\n");
  EXPECT_NE(text.out.find("physics violations: plate2 must come last; meets the advice after"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("  breaks the physics: plate2 must come last\n"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("valid after"), std::string::npos) << text.out;
  EXPECT_EQ(run_heed({"--physics", "guessed"}, "").status, 2);
}

// Issue 26, item 2: on the costed cell a soft wish that the optimum trades for time left the
// session stuck ("no valid plan after 5000 episodes", converged false, unmet_wishes empty).
TEST(Repl, ACostedSoftWishTradedForTimeConverges) {
  const std::string script = "Start with one yellow block\nI'd prefer the shaft after the spacer\n";
  auto r = run_heed({"--json", "-a", "cranfield-cell"}, script);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = json_lines(r.out).at(1);
  EXPECT_TRUE(j["converged"].get<bool>()) << j;
  EXPECT_TRUE(j["plan_valid"].get<bool>()) << j;
  EXPECT_EQ(j["unmet_wishes"], nlohmann::json::array({"before(spacer, shaft) [soft, w=0.25]"})) << j;
  ASSERT_EQ(j["traded_wishes"].size(), 1U) << j;
  EXPECT_NEAR(j["traded_wishes"][0]["extra_seconds"].get<double>(), 6.4, 0.05) << j;
  EXPECT_NEAR(j["optimality_gap"].get<double>(), 0.0, 1e-9) << j;
  auto text = run_heed({"-a", "cranfield-cell"}, script);
  EXPECT_NE(text.out.find("0 violations of the required advice; 1 soft wish not met, to save time: meeting it takes "
                          "6.4 s more; valid after"),
            std::string::npos)
      << text.out;
}

// Issue 26, item 3, end to end: after an idle prompt `heed --pace 20` ran the episodes it
// "owed" at once. A piped answer waits until the trainer settles, so the answer to advice
// given after an idle second takes at least as long as the episodes it reports need at 20 a
// second (a lower bound: a loaded machine only makes it longer).
TEST(Repl, PaceHoldsAfterAnIdlePrompt) {
  test::HeedProcess heed({"--json", "--pace", "20"});
  const int deadline = static_cast<int>(std::chrono::milliseconds(test::kChildDeadline).count());
  ASSERT_TRUE(heed.write_line("Start with one yellow block"));
  const auto first = heed.read_line(deadline);
  ASSERT_TRUE(first) << heed.err();
  const auto before = nlohmann::json::parse(*first)["episodes"].get<std::int64_t>();
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the idle prompt
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(heed.write_line("the spacer before the lever"));
  const auto line = heed.read_line(deadline);
  const auto took = std::chrono::steady_clock::now() - start;
  ASSERT_TRUE(line) << heed.err();
  const auto j = nlohmann::json::parse(*line);
  ASSERT_TRUE(j["converged"].get<bool>()) << *line;
  const auto episodes = j["episodes"].get<std::int64_t>() - before;  // trained for this advice
  ASSERT_GE(episodes, 20) << "converged means 20 stable episodes: " << *line;
  EXPECT_GE(took, std::chrono::milliseconds(50 * (episodes - 2)))
      << episodes << " episodes at 20 a second cannot take " << std::chrono::duration<double>(took).count() << " s";
  EXPECT_EQ(heed.close_and_wait(static_cast<int>(test::kChildDeadline.count())), 0) << heed.err();
}

// Issue 26, items 10 and 13: ":undo x" answered about :forget; "1 episodes per second" and
// "1 runs x 5 episodes" did not agree in number.
TEST(Repl, MessagesSayTheirOwnCommandAndAgreeInNumber) {
  auto undo = run_heed({}, "the spacer before the lever\n:undo x\n");
  EXPECT_NE(undo.err.find(":undo needs the number of an advice (see :advice), not 'x'"), std::string::npos) << undo.err;
  auto pace = run_heed({}, ":pace 1\n:pace 0\n");
  EXPECT_NE(pace.out.find("training at 1 episode per second\n"), std::string::npos) << pace.out;
  auto replay = run_heed({"replay", test::source_path("assemblies/transcripts/cranfield-participant2.txt"), "--runs", "1",
                          "--episodes", "303"});
  EXPECT_NE(replay.out.find("method improved, 1 run x 303 episodes, seed 1"), std::string::npos) << replay.out;
}

// Issue 26, item 12: the JSON says what the docs say: `already_known` lists the repeated
// pairs, counts in answer facts are numbers as `sequences` is, and a chat line's note is in
// `notes` too.
TEST(Repl, JsonFieldsAreWhatTheDocsSay) {
  auto r = run_heed({"--json"}, "the spacer before the lever\nthe spacer before the lever and the shaft\nhow many are left?\nhello\n");
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 4U) << r.out;
  EXPECT_EQ(lines[1]["already_known"], nlohmann::json::parse(R"([["spacer", "lever"]])")) << lines[1];
  EXPECT_TRUE(lines[2]["answer_facts"]["sequences"].is_number()) << lines[2];
  EXPECT_EQ(lines[2]["answer_facts"]["advice_only_sequences"], lines[2]["sequences"]) << lines[2];
  EXPECT_EQ(lines[3]["kind"], "chat");
  ASSERT_EQ(lines[3]["notes"].size(), 1U) << lines[3];
  EXPECT_EQ(lines[3]["notes"][0], lines[3]["note"]);
}

// Issue 26, item 20: :redo gives again what :undo took back, as new advice; new advice in
// between leaves nothing to redo.
TEST(Repl, RedoGivesAgainWhatUndoTookBack) {
  auto r = run_heed({"--json"}, "the spacer before the lever\nthe shaft before the spacer\n:undo\n:undo\n:redo\n:redo\n:redo\n");
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 7U) << r.out;
  EXPECT_TRUE(lines[4]["ok"].get<bool>()) << lines[4];
  EXPECT_EQ(lines[4]["redone"], "the spacer before the lever");
  EXPECT_EQ(lines[4]["advice_id"], 3);
  EXPECT_EQ(lines[5]["redone"], "the shaft before the spacer");
  EXPECT_EQ(lines[5]["sequences"], lines[1]["sequences"]) << "both are in force again";
  EXPECT_FALSE(lines[6]["ok"].get<bool>());
  EXPECT_NE(lines[6]["error"].get<std::string>().find("there is nothing to redo"), std::string::npos) << lines[6];
  auto after = run_heed({}, "the spacer before the lever\n:undo\nthe shaft before the lever\n:redo\n");
  EXPECT_NE(after.err.find("there is nothing to redo"), std::string::npos) << after.err;
}

// Issue 25: standard input is read a line at a time within a bound. A line longer than
// 64 KiB is refused and skipped; a "line" with no end (/dev/zero) stops the reading.
TEST(Repl, AnEndlessLineIsRefusedInBoundedMemory) {
  const std::string huge(std::size_t{70} << 10, 'a');
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--json"}, std::vector<std::string>{"translate", "--json"}}) {
    auto r = run_heed(args, "Start with one yellow block\n" + huge + "\nEnd with a yellow block\n");
    EXPECT_EQ(r.status, 1) << args[0];
    EXPECT_NE(r.err.find("<stdin>:2: this line is longer than 65536 bytes: give one sentence per line"), std::string::npos)
        << r.err;
    const auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 3U) << "one answer per line, the long one refused";
    EXPECT_FALSE(lines[1]["ok"].get<bool>());
    EXPECT_TRUE(lines[2]["ok"].get<bool>()) << lines[2];
    const std::string endless(std::size_t{17} << 20, '\0');
    auto e = run_heed(args, "Start with one yellow block\n" + endless, 120);
    EXPECT_EQ(e.status, 1);
    EXPECT_NE(e.err.find("<stdin>:2: this line is longer than 65536 bytes and has no end of line within 16 MiB"),
              std::string::npos)
        << e.err.substr(0, 300);
  }
}

// A seeded soak of random hard and soft advice: after every accepted line the trainer reaches a
// valid plan and converges, whichever soft wishes could not be met.
TEST(Repl, RandomHardAndSoftAdviceAlwaysConverges) {
  const Assembly a = test::builtin("cranfield");
  std::mt19937_64 rng(11);
  std::string script;
  for (int i = 0; i < 30; ++i) {
    const auto x = rng() % a.size(), y = rng() % a.size();
    if (x == y) continue;
    script += fmt::format("{}{} before {}\n", rng() % 2 ? "preferably " : "", a.parts[x].id, a.parts[y].id);
  }
  for (const char* method : {"improved", "irl-pbrs"}) {
    auto r = run_heed({"--json", "--method", method, "--seed", "5"}, script);
    const auto lines = json_lines(r.out);
    std::size_t accepted = 0;
    for (const auto& j : lines) {
      if (!j["ok"].get<bool>()) continue;  // refused hard advice changes nothing
      ++accepted;
      EXPECT_EQ(j["plan_violations"], 0) << method << " " << j["input"];
      EXPECT_TRUE(j["converged"].get<bool>()) << method << " " << j["input"];
    }
    // the soak means something: most lines were taken, and several wishes could not be met
    EXPECT_GE(accepted, 15u) << method;
    ASSERT_FALSE(lines.empty());
    EXPECT_GE(lines.back()["unmet_wishes"].size(), 3u) << method;
  }
}

TEST(Repl, AContradictionChangesNothing) {
  auto r = run_heed({"--json"}, "Place the shaft before the spacer\nPlace the spacer before the shaft\n:count\n");
  EXPECT_EQ(r.status, 1);
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_FALSE(lines[1]["ok"].get<bool>());
  EXPECT_EQ(lines[2]["sequences"], 181440);  // still 9!/2: shaft before spacer
  EXPECT_NE(r.err.find("advice 1: \"Place the shaft before the spacer\""), std::string::npos) << r.err;
}

TEST(Repl, UndoAndForgetRetractAndTheAgentAdapts) {
  auto r = run_heed({"--json"}, "Start with one yellow block\nEnd with a yellow block\n:undo\n:forget 1\n:forget 9\n:advice\n");
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[1]["sequences"], 5040);
  EXPECT_EQ(lines[2]["retracted"], 2);
  EXPECT_EQ(lines[2]["sequences"], 40320);
  EXPECT_EQ(lines[3]["retracted"], 1);
  EXPECT_EQ(lines[3]["sequences"], 362880);
  EXPECT_FALSE(lines[4]["ok"].get<bool>());
  EXPECT_EQ(lines[5]["advice"].size(), 2u);
  EXPECT_TRUE(lines[5]["advice"][0]["retracted"].get<bool>());
  EXPECT_EQ(r.status, 1);
}

TEST(Repl, CommandsAnswerInJson) {
  test::TempDir dir;
  const std::string dot = dir.file("g.dot");
  auto r = run_heed({"--json"}, "Start with one yellow block\n:why plate1\n:graph " + dot + "\n:count\n:graph\n:help\n:pace 0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[1]["command"], "why");
  std::size_t from_advice = 0;
  for (const auto& reason : lines[1]["reasons"]) from_advice += reason["physical"].get<bool>() ? 0 : 1;
  EXPECT_EQ(from_advice, 8u);
  EXPECT_EQ(lines[1]["reasons"].size(), 8u + lines[1]["physical"].size());
  EXPECT_NE(test::read_file(dot).find("\"plate1\" -> \"round_peg1\""), std::string::npos);
  EXPECT_EQ(lines[3]["physical_sequences"], 840);
  EXPECT_NE(lines[4]["graph"].get<std::string>().find("plate1"), std::string::npos);
  EXPECT_NE(lines[5]["help"].get<std::string>().find(":forget N"), std::string::npos);
}

// Issue 12, item 7: the JSON of a line carries everything its text says.
TEST(Repl, JsonCarriesWhatTheTextSays) {
  const std::string input =
      "# a comment\n\nthe spacer before the shaft\npreferably the shaft before the spacer\n:why lever\n"
      ":why spacer\nGreen before magenta\n:advice\n:nonsense\n";
  auto r = run_heed({"--json"}, input);
  EXPECT_EQ(r.status, 1) << r.err;
  const auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 9U);
  // Every line, whatever it is, has the plan and the episode count.
  for (const auto& x : j) {
    EXPECT_TRUE(x.contains("plan")) << x;
    EXPECT_TRUE(x.contains("plan_violations")) << x;
    EXPECT_TRUE(x.contains("episodes")) << x;
    EXPECT_TRUE(x.contains("sequences")) << x;
    EXPECT_TRUE(x.contains("input")) << x;
  }
  EXPECT_EQ(j[0]["kind"], "comment");
  EXPECT_EQ(j[1]["kind"], "comment");
  // The soft advice that hard advice rules out: the note the text shows is in notes.
  auto text = run_heed({}, "the spacer before the shaft\npreferably the shaft before the spacer\n");
  ASSERT_EQ(text.status, 0) << text.err;
  const std::string note = "kept, but impossible to meet under hard advice: before(shaft, spacer) [soft, w=0.25]";
  ASSERT_NE(text.out.find(note), std::string::npos) << text.out;
  EXPECT_NE(std::find(j[3]["notes"].begin(), j[3]["notes"].end(), note), j[3]["notes"].end()) << j[3];
  EXPECT_TRUE(j[3].contains("physical_sequences")) << j[3];
  // :why: the physical precedence and the position in the plan, as the text says them.
  const auto& why = j[4];
  ASSERT_TRUE(why.contains("position")) << why;
  const auto plan = why["plan"];
  ASSERT_TRUE(why["position"].is_number()) << why;
  EXPECT_EQ(plan[why["position"].get<std::size_t>() - 1], "lever");
  EXPECT_EQ(why["physical"], nlohmann::json::parse(R"([["plate1","lever"],["lever","plate2"],["shaft","lever"]])"));
  std::size_t physical = 0;
  for (const auto& reason : why["reasons"]) physical += reason["physical"].get<bool>() ? 1 : 0;
  EXPECT_EQ(physical, 3U);
  auto why_text = run_heed({}, "the spacer before the shaft\npreferably the shaft before the spacer\n:why lever\n");
  EXPECT_NE(why_text.out.find(fmt::format("lever is number {} in the current plan", why["position"].get<int>())),
            std::string::npos)
      << why_text.out;
  EXPECT_NE(why_text.out.find("before(shaft, lever)  (physical precedence)"), std::string::npos) << why_text.out;
  // :why spacer: its advice and where it came from.
  bool from_advice = false;
  for (const auto& reason : j[5]["reasons"])
    if (!reason["physical"].get<bool>() && reason["advice"] == 1) from_advice = true;
  EXPECT_TRUE(from_advice) << j[5];
  // A failed line and an unknown command: the error and the state.
  EXPECT_FALSE(j[6]["ok"].get<bool>());
  EXPECT_EQ(j[6]["column"], 14);
  EXPECT_FALSE(j[8]["ok"].get<bool>());
  // :advice: the counts its text gives.
  EXPECT_EQ(j[7]["advice"][0]["in_force"], 1);
  EXPECT_TRUE(j[7].contains("part_constraints")) << j[7];
}

TEST(Repl, HelpSpeaksTheLoadedAssemblysWords) {
  // Not Cranfield's sentences on every assembly.
  auto r = run_heed({"--json", "--assembly", "pyramid"}, ":help\n");
  ASSERT_EQ(r.status, 0) << r.err;
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 1u);
  const std::string help = lines[0]["help"].get<std::string>();
  test::expect_golden("help_examples_pyramid.txt", help);
  for (const char* cranfield : {"shaft", "peg", "faceplate", "lever", "spacer", "purple"})
    EXPECT_EQ(help.find(cranfield), std::string::npos) << cranfield;
  auto c = run_heed({}, ":help\n");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(c.out, test::read_file(test::source_path("tests/golden/help_examples_cranfield.txt")) + "\n");
}

TEST(Repl, BadOptionsAreUnusable) {
  EXPECT_EQ(run_heed({"--method", "sarsa"}, "").status, 2);
  EXPECT_EQ(run_heed({"--assembly", "/nonexistent.toml"}, "").status, 2);
  auto r = run_heed({"--pace", "-3"}, "");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--pace"), std::string::npos);
}

TEST(Repl, AByteOrderMarkBeforeTheFirstLineIsDropped) {
  // A file saved by an editor that writes a BOM.
  auto r = run_heed({"--json"}, "\xEF\xBB\xBFStart with one yellow block\nthe spacer before the shaft\n");
  EXPECT_EQ(r.status, 0) << r.err;
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(lines[0]["ok"].get<bool>()) << lines[0].dump();
  EXPECT_EQ(lines[0]["added"].size(), 8u);
  // Only where the input starts: later the same bytes are an unknown word, at column 1.
  auto later = run_heed({}, "Start with one yellow block\n\xEF\xBB\xBFthe spacer before the shaft\n");
  EXPECT_EQ(later.status, 1);
  EXPECT_EQ(later.err.rfind("<stdin>:2:1: ", 0), 0u) << later.err;
}

// A tiny positive pace used to overflow the period's conversion to steady_clock's duration
// in the trainer (undefined behaviour); it is refused with the range, as is a huge one. The
// range is the one --help states (issue 26, item 11: --help said 0 to 1e9, and 0.0001 was
// refused).
TEST(Repl, PaceOutsideItsRangeIsRefusedWithTheRange) {
  const std::string range = "0, or between 0.001 and 1000000000";
  EXPECT_NE(run_heed({"--help"}, "").out.find("0 = full speed (" + range + ")"), std::string::npos);
  for (const char* bad : {"1e-300", "0.0001", "2e9", "-1", "fast"}) {
    auto r = run_heed({"--pace", bad}, ":status\n");
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--pace must be " + range + ", not " + bad), std::string::npos) << bad << ": " << r.err;
  }
  EXPECT_EQ(run_heed({"--pace", "0.001"}, "").status, 0);  // accepted (no line: nothing to wait for)
  auto r = run_heed({"--json"}, ":pace 1e-300\n:pace 0.0001\n:pace 0.001\n:pace 0\n");
  const auto lines = test::json_lines(r.out);
  ASSERT_EQ(lines.size(), 4U) << r.out;
  for (int i : {0, 1}) {
    EXPECT_FALSE(lines[i]["ok"].get<bool>()) << lines[i];
    EXPECT_NE(lines[i]["error"].get<std::string>().find("or between 0.001 and 1000000000"), std::string::npos) << lines[i];
  }
  EXPECT_TRUE(lines[2]["ok"].get<bool>()) << lines[2];
  EXPECT_DOUBLE_EQ(lines[2]["pace"].get<double>(), 0.001);
  EXPECT_TRUE(lines[3]["ok"].get<bool>()) << lines[3];
  EXPECT_EQ(r.status, 1);  // two lines failed
}

// Piped answers wait for the trainer to settle (converged or budget spent), however slow
// the pace: the same input and seed give the same answers at any speed.
TEST(Repl, PipedAnswersDoNotDependOnThePace) {
  const std::string script = "Start with the yellow faceplate.\nPlace the red pegs before the spacer.\n:plan\n:status\n";
  auto fast = run_heed({"--json", "--seed", "3"}, script);
  auto slow = run_heed({"--json", "--seed", "3", "--pace", "400"}, script);
  ASSERT_EQ(fast.status, 0) << fast.err;
  ASSERT_EQ(slow.status, 0) << slow.err;
  auto a = test::json_lines(fast.out), b = test::json_lines(slow.out);
  ASSERT_EQ(a.size(), 4U);
  ASSERT_EQ(b.size(), 4U);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["plan"], b[i]["plan"]) << i;
    EXPECT_EQ(a[i]["episodes"], b[i]["episodes"]) << i;
    EXPECT_EQ(a[i]["converged"], b[i]["converged"]) << i;
  }
  EXPECT_EQ(a[3]["violation_rate"], b[3]["violation_rate"]);
}

// The wall-clock guard used to fire silently (after 120 s) and the answer came from
// whatever snapshot there was. Now the answer says so, and the exit status is 1.
TEST(Repl, APipedAnswerThatTheGuardCutShortSaysSoAndFails) {
  setenv("HEED_SETTLE_GUARD_SECONDS", "0.2", 1);
  // At 20 episodes per second, settling takes at least a second (20 stable episodes).
  auto r = run_heed({"--json", "--pace", "20"}, "Start with the yellow faceplate.\n# a comment\n:count\n");
  unsetenv("HEED_SETTLE_GUARD_SECONDS");
  EXPECT_EQ(r.status, 1);
  const auto lines = test::json_lines(r.out);
  ASSERT_EQ(lines.size(), 3U) << r.out;
  EXPECT_FALSE(lines[0]["ok"].get<bool>()) << lines[0];
  EXPECT_NE(lines[0]["error"].get<std::string>().find("did not settle within the 0.2 s wall-clock guard"), std::string::npos)
      << lines[0];
  EXPECT_TRUE(lines[1]["ok"].get<bool>());  // a comment waits for nothing
  EXPECT_NE(r.err.find("<stdin>:1:1: the trainer did not settle"), std::string::npos) << r.err;
}

// Every count in the REPL's JSON has its kind next to it (the rules are in heed/count_json.hpp).
TEST(Repl, CountsInJsonCarryTheirKind) {
  auto r = run_heed({"--json"}, ":count\nStart with the shaft.\nxyzzy\n");
  const auto lines = test::json_lines(r.out);
  ASSERT_EQ(lines.size(), 3U) << r.out;
  EXPECT_EQ(lines[0]["sequences"], 362880);
  EXPECT_EQ(lines[0]["sequences_kind"], "exact");
  EXPECT_EQ(lines[0]["physical_sequences"], 840);
  EXPECT_EQ(lines[0]["physical_sequences_kind"], "exact");
  EXPECT_EQ(lines[1]["sequences_kind"], "exact") << lines[1];
  EXPECT_EQ(lines[2]["sequences_kind"], "exact") << lines[2];  // a failed line reports the count too
}

TEST(Repl, BinaryGarbageIsAnErrorLineNotACrash) {
  std::string junk = "\xff\xfe\x01\x02 before \x80\n";
  junk += std::string(100000, 'a') + "\n";
  junk += "\n# a comment\n:status\n";
  auto r = run_heed({"--json"}, junk);
  EXPECT_EQ(r.status, 1);
  auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_FALSE(lines[0]["ok"].get<bool>());
  EXPECT_FALSE(lines[1]["ok"].get<bool>());
  EXPECT_TRUE(lines[4]["ok"].get<bool>());
}

}  // namespace
}  // namespace heed

namespace heed {
namespace {

TEST(ReplDialogue, QuestionsCorrectionsAndTalkInPipedJson) {
  auto r = test::run_heed({"--json"},
                          "hello there\n"
                          "Would you mind putting the shaft in before the spacer?\n"
                          "how many sequences are left?\n"
                          "the same goes for the red pegs\n"
                          "no, I meant the blue pegs\n"
                          "why is the shaft before the lever?\n"
                          "cancel that\n"
                          "it goes before the lever\n");
  EXPECT_EQ(r.status, 1) << "the last line refers back past advice that was taken back: refused";
  auto lines = test::json_lines(r.out);
  ASSERT_EQ(lines.size(), 8u) << r.out;
  EXPECT_EQ(lines[0]["kind"], "chat");
  EXPECT_TRUE(lines[0]["ok"].get<bool>());
  EXPECT_EQ(lines[1]["understood"], "the white shaft before the green spacer");
  EXPECT_EQ(lines[1]["ignored"], (nlohmann::json{"Would you mind"}));
  EXPECT_EQ(lines[2]["kind"], "question");
  EXPECT_EQ(lines[2]["answer"], "756 sequences meet the advice and the physical precedence (840 physically possible "
                                "without advice)");
  EXPECT_EQ(lines[3]["understood"], "both red round pegs before the green spacer");
  EXPECT_EQ(lines[4]["kind"], "correction");
  EXPECT_EQ(lines[4]["retracted"], (nlohmann::json{2}));
  EXPECT_EQ(lines[4]["understood"], "both blue square pegs before the green spacer");
  EXPECT_EQ(lines[5]["kind"], "question");
  EXPECT_NE(lines[5]["answer"].get<std::string>().find("the physical precedence"), std::string::npos);
  EXPECT_EQ(lines[6]["retracted"], (nlohmann::json{3}));
  EXPECT_FALSE(lines[7]["ok"].get<bool>()) << lines[7].dump();
  EXPECT_NE(lines[7]["error"].get<std::string>().find("'it': nothing single was mentioned just before"), std::string::npos);
}

}  // namespace
}  // namespace heed

namespace heed {
namespace {

// ":undo 1" once retracted the last advice, and ":reset now" reset.
TEST(ReplCommands, ExtraArgumentsAreRefusedAndUndoNMeansN) {
  auto r = test::run_heed({"--json"},
                          "the shaft before the lever\nthe spacer before the lever\n:undo 1\n:reset now\n:count x\n"
                          ":advice\n");
  EXPECT_EQ(r.status, 1);
  auto lines = test::json_lines(r.out);
  ASSERT_EQ(lines.size(), 6u) << r.out;
  EXPECT_EQ(lines[2]["retracted"], 1) << lines[2].dump();
  EXPECT_FALSE(lines[3]["ok"].get<bool>());
  EXPECT_EQ(lines[3]["error"], ":reset takes no argument, not 'now'");
  EXPECT_FALSE(lines[4]["ok"].get<bool>());
  const auto& advice = lines[5]["advice"];
  ASSERT_EQ(advice.size(), 2u) << "the refused :reset changed nothing";
  EXPECT_TRUE(advice[0]["retracted"].get<bool>());
  EXPECT_FALSE(advice[1]["retracted"].get<bool>());
}


// ---- costs: the expected time, the optimum, the gap and :why for time ----

TEST(Repl, CostsShowTheExpectedTimeAndTheOptimum) {
  for (const char* method : {"improved", "irl-pbrs"}) {
    auto r = run_heed({"--json", "--assembly", "cranfield-cell", "--method", method, "--seed", "3"},
                      std::string(kParticipant2) + ":why shaft\n");
    ASSERT_EQ(r.status, 0) << r.err;
    auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 4u);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& j = lines[i];
      ASSERT_TRUE(j.contains("expected_seconds")) << j.dump();
      ASSERT_TRUE(j["optimum_seconds"].is_number()) << j.dump();
      EXPECT_EQ(j["plan_violations"], 0) << j.dump();
      EXPECT_EQ(j["optimum_plan"].size(), 9u);
      if (std::string(method) == "improved") {  // it plans with the file's figures: optimal at once
        EXPECT_NEAR(j["expected_seconds"].get<double>(), j["optimum_seconds"].get<double>(), 1e-9) << j.dump();
        EXPECT_EQ(j["optimality_gap"].get<double>(), 0.0);
      }
    }
    EXPECT_TRUE(lines[3]["time"].is_object()) << lines[3].dump();
  }
  // Without costs: none of the keys.
  auto plain = run_heed({"--json"}, "Start with one yellow block\n");
  ASSERT_EQ(plain.status, 0);
  EXPECT_FALSE(json_lines(plain.out)[0].contains("expected_seconds"));
}

TEST(Repl, CostsInTheTextAnswers) {
  auto r = run_heed({"--assembly", "cranfield-cell"}, "Start with one yellow block\n:why lever\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("expected time: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", optimal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("for time: "), std::string::npos) << r.out;
  auto plain = run_heed({}, "Start with one yellow block\n");
  EXPECT_EQ(plain.out.find("expected time"), std::string::npos);
}

}  // namespace
}  // namespace heed

namespace heed {
namespace {

// A 96-part assembly's counts are estimates (its pieces are beyond the exact programme's
// budget): piped, every answer waits for its estimate, which depends on the advice and the
// seed only, so two runs print the same, and the estimate says it is one.
TEST(Repl, PipedAnswersWithEstimatedCountsAreTheSameEveryRun) {
  test::TempDir dir;
  const std::string file = dir.file("big.toml");
  auto g = run_heed({"generate", "--parts", "96", "--kinds", "8", "--seed", "4", "--output", file});
  ASSERT_EQ(g.status, 0) << g.err;
  const std::string script = "blue_plate1 before red_peg1\n:count\n:undo\n:count\n";
  auto a = run_heed({"-a", file}, script);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("physically possible"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("(\u2248 "), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("% at 95% confidence"), std::string::npos) << a.out;
  EXPECT_EQ(a.out.find("counting\u2026"), std::string::npos) << a.out;
  auto j1 = run_heed({"-a", file, "--json"}, script);
  auto j2 = run_heed({"-a", file, "--json"}, script);
  ASSERT_EQ(j1.status, 0) << j1.err;
  EXPECT_EQ(j1.out, j2.out);
  const auto lines = test::json_lines(j1.out);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1]["physical_sequences_kind"], "estimate");
  EXPECT_TRUE(lines[1]["physical_sequences_interval"].is_array());
  EXPECT_EQ(lines[3]["physical_sequences_kind"], "estimate");
}

}  // namespace
}  // namespace heed
