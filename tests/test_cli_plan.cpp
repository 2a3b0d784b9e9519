// heed plan --db FILE and heed export --db FILE --json: the Greedy Action Selector reads a
// stored session, also while a REPL trains into the same file; bad files are clear errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/test_support.hpp"

namespace heed {
namespace {

using nlohmann::json;
using test::run_heed;
using test::TempDir;

const std::vector<std::string> kSentences = {
    "Place the square pegs before the round pegs.",
    "Place the red pegs before the spacer.",
    "The lever goes after the shaft.",
    "Start with the yellow faceplate.",
};

std::string lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& l : v) s += l + "\n";
  return s;
}

json last_json_line(const std::string& out) {
  std::string last;
  std::size_t start = 0;
  while (start < out.size()) {
    const auto nl = out.find('\n', start);
    const std::string line = out.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    if (!line.empty()) last = line;
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return json::parse(last);
}

TEST(PlanCli, ReadsTheStoredPlanAndActions) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  auto repl = run_heed({"--db", db, "--json"}, lines(kSentences) + ":forget 2\n:plan\n");
  ASSERT_EQ(repl.status, 0) << repl.err;
  const json last = last_json_line(repl.out);  // the REPL's own :plan

  auto r = run_heed({"plan", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["plan"], last["plan"]);
  EXPECT_EQ(j["actions"], last["actions"]);
  EXPECT_EQ(j["violations"], last["plan_violations"]);
  EXPECT_EQ(j["plan"].size(), 9U);
  EXPECT_EQ(j["advice_in_force"], 3);
  EXPECT_TRUE(j["checkpoint_current"].get<bool>());
  EXPECT_GE(j["episodes"].get<int>(), last["episodes"].get<int>());
  // The actions follow the part order, each part's recipe in turn.
  std::vector<std::string> order;
  for (const auto& a : j["actions"])
    if (order.empty() || order.back() != a["part"]) order.push_back(a["part"]);
  EXPECT_EQ(json(order), j["plan"]);
  EXPECT_EQ(j["actions"][0]["action"], "grasp");

  auto text = run_heed({"plan", "--db", db});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("plan: " + j["plan"][0].get<std::string>()), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("grasp, transport"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("0 violations"), std::string::npos) << text.out;
}

TEST(PlanCli, ExportHasTheAdviceHistoryAndThePlan) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  ASSERT_EQ(run_heed({"--db", db, "--json"}, lines(kSentences) + ":undo\n").status, 0);
  auto r = run_heed({"export", "--db", db, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["advice"].size(), kSentences.size());
  for (std::size_t i = 0; i < kSentences.size(); ++i) {
    EXPECT_EQ(j["advice"][i]["sentence"], kSentences[i]);
    EXPECT_EQ(j["advice"][i]["retracted"], i + 1 == kSentences.size());
    EXPECT_TRUE(j["advice"][i]["episode"].is_number_integer());
  }
  EXPECT_LE(j["advice"][0]["episode"].get<int>(), j["advice"][1]["episode"].get<int>());
  EXPECT_EQ(j["plan"].size(), 9U);
  EXPECT_EQ(j["assembly"]["name"], "cranfield");
  EXPECT_EQ(j["schema_version"], 2);
  EXPECT_EQ(run_heed({"plan", "--db", db, "--json"}).out.find(j["plan"].dump()) != std::string::npos, true);

  auto no_json = run_heed({"export", "--db", db});
  EXPECT_EQ(no_json.status, 2);
  EXPECT_NE(no_json.err.find("--json"), std::string::npos);
}

/// The names of the files in `dir`, sorted.
std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::directory_iterator(dir)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

// Issue 26, item 20: a session written as a replay transcript, which heed replay reads.
TEST(PlanCli, ExportWritesATranscriptThatReplayReads) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  ASSERT_EQ(run_heed({"--db", db, "--json"}, "Start with one yellow block\nthe spacer before the lever\n:undo\nEnd with a yellow block\n").status, 0);
  auto t = run_heed({"export", "--db", db, "--transcript"});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("# Replay with: heed replay FILE --assembly cranfield\n"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("# advice 2 was retracted and is left out: the spacer before the lever\n"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find(": Start with one yellow block\n"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find(": End with a yellow block\n"), std::string::npos) << t.out;
  const auto file = dir.file("t.txt");
  std::ofstream(file) << t.out;
  auto r = run_heed({"replay", file, "--json", "--runs", "2", "--episodes", "400"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["sentences"].size(), 2U) << r.out;
  EXPECT_EQ(run_heed({"export", "--db", db}).status, 2) << "one form must be named";
  EXPECT_EQ(run_heed({"export", "--db", db, "--json", "--transcript"}).status, 2);
}

TEST(PlanCli, ReadingCommandsLeaveNoWalOrShmFiles) {
  // Reading must not leave s.heed-wal and s.heed-shm behind (they once did).
  TempDir dir;
  const auto db = dir.file("s.heed");
  ASSERT_EQ(run_heed({"--db", db, "--json"}, lines(kSentences)).status, 0);
  ASSERT_EQ(files_in(dir.path()), std::vector<std::string>{"s.heed"});
  const std::string stored = test::read_file(db);
  auto plan = run_heed({"plan", "--db", db, "--json"});
  ASSERT_EQ(plan.status, 0) << plan.err;
  EXPECT_EQ(json::parse(plan.out)["plan"].size(), 9u);
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"s.heed"});
  auto text = run_heed({"plan", "--db", db});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"s.heed"});
  auto exported = run_heed({"export", "--db", db, "--json"});
  ASSERT_EQ(exported.status, 0) << exported.err;
  EXPECT_EQ(json::parse(exported.out)["advice"].size(), kSentences.size());
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"s.heed"});
  EXPECT_EQ(test::read_file(db), stored);
}

TEST(PlanCli, BadFilesAreClearErrors) {
  TempDir dir;
  auto missing = run_heed({"plan", "--db", dir.file("none.heed")});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("none.heed: no such file"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("none.heed")));

  const auto notes = dir.file("notes.txt");
  std::ofstream(notes) << "milk, eggs, bread\n";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"plan", "--db", notes}, {"export", "--db", notes, "--json"}, {"--db", notes, "--json"}}) {
    auto r = run_heed(args, "Start with the yellow faceplate.\n");
    EXPECT_EQ(r.status, 2) << args[0];
    EXPECT_NE(r.err.find(notes + ": not a heed database"), std::string::npos) << r.err;
    EXPECT_EQ(test::read_file(notes), "milk, eggs, bread\n") << "the file was changed";
  }

  const auto db = dir.file("s.heed");
  ASSERT_EQ(run_heed({"--db", db, "--json"}, "Start with the yellow faceplate.\n").status, 0);
  auto other = run_heed({"--db", db, "-a", "pyramid", "--json"}, "Start with the yellow block.\n");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find(db + ": the database was made for another assembly: 'cranfield'"), std::string::npos)
      << other.err;
  auto method = run_heed({"--db", db, "-m", "irl-pbrs", "--json"}, "");
  EXPECT_EQ(method.status, 2);
  EXPECT_NE(method.err.find("trained with method improved"), std::string::npos) << method.err;
}

// Issue 26, item 1: what the robot would execute is an order the cell can build. A session
// trained with the physics known (the default) stores such a plan; one trained with
// --physics told keeps that setting, and heed plan says what its plan breaks.
TEST(PlanCli, ThePlanSaysWhatItBreaksOfThePhysics) {
  TempDir dir;
  const auto known = dir.file("known.heed"), told = dir.file("told.heed");
  ASSERT_EQ(run_heed({"--db", known, "--json"}, "Start with one yellow block\n").status, 0);
  ASSERT_EQ(run_heed({"--db", told, "--json", "--physics", "told"}, "Start with one yellow block\n").status, 0);
  const auto k = nlohmann::json::parse(run_heed({"plan", "--db", known, "--json"}).out);
  EXPECT_TRUE(k["valid"].get<bool>()) << k;
  EXPECT_EQ(k["plan"].back(), "plate2") << k;
  const auto t = nlohmann::json::parse(run_heed({"plan", "--db", told, "--json"}).out);
  EXPECT_FALSE(t["valid"].get<bool>()) << t;
  EXPECT_FALSE(t["physics_violated"].empty()) << t;
  const auto text = run_heed({"plan", "--db", told}).out;
  EXPECT_NE(text.find("  breaks the physics: plate2 must come last\nnot valid: the cell cannot build this order (the "
                      "session was trained with --physics told)\n"),
            std::string::npos)
      << text;
  // The stored setting is the session's: resuming with the other one is refused.
  auto other = run_heed({"--db", told, "--physics", "known", "--json"}, "");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("the session was trained with the physics told, not known"), std::string::npos) << other.err;
}

TEST(PlanCli, ReadsWhileARunningReplWritesTheSameFile) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  test::HeedProcess repl({"--db", db, "--json", "--pace", "400"});
  ASSERT_TRUE(repl.running());
  ASSERT_TRUE(repl.write_line(kSentences[0]));
  auto first = repl.read_line(test::kChildDeadlineMs);
  ASSERT_TRUE(first) << repl.err();

  std::atomic<bool> writing{true};
  std::atomic<int> acks{0};
  std::thread teacher([&] {
    // Keep the REPL training and checkpointing: advice, undo, advice again.
    for (int round = 0; round < 3; ++round)
      for (const auto& line : {kSentences[1], std::string(":undo"), kSentences[2], std::string(":undo")}) {
        if (!repl.write_line(line)) break;
        if (repl.read_line(test::kChildDeadlineMs)) ++acks;
      }
    writing = false;
  });
  int reads = 0;
  while (writing || reads < 3) {
    auto r = run_heed({"plan", "--db", db, "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["plan"].size(), 9U);
    EXPECT_TRUE(j["violations"].is_number_integer());
    ++reads;
  }
  teacher.join();
  EXPECT_EQ(acks.load(), 12);
  EXPECT_GE(reads, 3);
  EXPECT_EQ(repl.close_and_wait(static_cast<int>(test::kChildDeadline.count())), 0) << repl.err();
  // After the REPL's last checkpoint the reader sees the final state.
  const json j = json::parse(run_heed({"export", "--db", db, "--json"}).out);
  ASSERT_EQ(j["advice"].size(), 7U);  // one kept, six given and undone
  int retracted = 0;
  for (const auto& a : j["advice"]) retracted += a["retracted"].get<bool>() ? 1 : 0;
  EXPECT_EQ(retracted, 6);
  EXPECT_TRUE(j["checkpoint_current"].get<bool>());
}

TEST(PlanCli, WithCostsTheExpectedTimeAndTheOptimum) {
  TempDir dir;
  const auto db = dir.file("cell.heed");
  auto r = run_heed({"--assembly", "cranfield-cell", "--db", db}, lines(kSentences));
  ASSERT_EQ(r.status, 0) << r.err;
  auto p = run_heed({"plan", "--db", db, "--json"});
  ASSERT_EQ(p.status, 0) << p.err;
  const json j = last_json_line(p.out);
  ASSERT_TRUE(j["expected_seconds"].is_number()) << j.dump();
  ASSERT_TRUE(j["optimum_seconds"].is_number()) << j.dump();
  EXPECT_NEAR(j["expected_seconds"].get<double>(), j["optimum_seconds"].get<double>(), 1e-9);  // improved: optimal
  EXPECT_EQ(j["optimality_gap"].get<double>(), 0.0);
  EXPECT_EQ(j["optimum_plan"].size(), 9u);
  auto t = run_heed({"plan", "--db", db});
  EXPECT_NE(t.out.find("expected time: "), std::string::npos) << t.out;
  // Without costs the keys are not there.
  const auto plain = dir.file("plain.heed");
  ASSERT_EQ(run_heed({"--db", plain}, lines(kSentences)).status, 0);
  EXPECT_FALSE(last_json_line(run_heed({"plan", "--db", plain, "--json"}).out).contains("expected_seconds"));
}

}  // namespace
}  // namespace heed
