// heed --db FILE in the REPL: resuming, :save (never overwrites), :load (checks the
// assembly, replaces the session, also in the --db file), :reset.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <latch>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "support/test_support.hpp"

namespace heed {
namespace {

using nlohmann::json;
using test::run_heed;
using test::TempDir;

using test::json_lines;

std::vector<std::string> sentences(const json& advice_reply) {
  std::vector<std::string> v;
  for (const auto& a : advice_reply["advice"])
    if (!a["retracted"].get<bool>()) v.push_back(a["sentence"]);
  return v;
}

TEST(ReplDb, ResumesAdviceAndTraining) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  std::ofstream(db).close();  // an empty file is taken as a new session
  auto first = run_heed({"--db", db, "--json", "-m", "irl-pbrs", "-s", "5"},
                        "Place the square pegs before the round pegs.\nThe lever goes after the shaft.\n:status\n");
  ASSERT_EQ(first.status, 0) << first.err;
  const auto a = json_lines(first.out);
  ASSERT_EQ(a.size(), 3U);
  const auto episodes = a[2]["episodes"].get<std::uint64_t>();
  ASSERT_GT(episodes, 0U);

  auto second = run_heed({"--db", db, "--json"}, ":advice\n:status\n");  // no -m: the stored method
  ASSERT_EQ(second.status, 0) << second.err;
  const auto b = json_lines(second.out);
  ASSERT_EQ(b.size(), 2U);
  EXPECT_EQ(sentences(b[0]), (std::vector<std::string>{"Place the square pegs before the round pegs.",
                                                        "The lever goes after the shaft."}));
  EXPECT_EQ(b[1]["method"], "irl-pbrs");
  EXPECT_GE(b[1]["episodes"].get<std::uint64_t>(), episodes);
  EXPECT_EQ(b[1]["plan"], a[2]["plan"]);
}

/// A reply without what names the file or counts this run's checkpoints: the rest must be
/// the same whether the session was reopened in between or not.
json without_run_details(json j) {
  j.erase("db");
  j.erase("checkpoints_written");
  return j;
}

TEST(ReplDb, AReopenedIdleSessionIsNotTrainedFurther) {
  // Issue 12, item 2: looking at a converged session trained it 20 more episodes each time.
  TempDir dir;
  const auto db = dir.file("x.heed");
  auto first = run_heed({"--db", db, "--json"}, "shaft before lever\n:status\n");
  ASSERT_EQ(first.status, 0) << first.err;
  const auto a = json_lines(first.out);
  ASSERT_EQ(a.size(), 2U);
  ASSERT_TRUE(a[1]["converged"].get<bool>());
  const std::string stored = test::read_file(db);
  for (int look = 0; look < 2; ++look) {
    auto again = run_heed({"--db", db, "--json"}, ":status\n");
    ASSERT_EQ(again.status, 0) << again.err;
    const auto b = json_lines(again.out);
    ASSERT_EQ(b.size(), 1U);
    EXPECT_EQ(without_run_details(b[0]), without_run_details(a[1])) << "look " << look;
    EXPECT_EQ(b[0]["checkpoints_written"], 0) << "an idle session needs no new checkpoint";
  }
  EXPECT_TRUE(test::read_file(db) == stored) << "merely looking changed the file";
  // The text says the same: the episode count and the count since the last advice.
  const auto tdb = dir.file("t.heed");
  auto told = run_heed({"--db", tdb}, "shaft before lever\n:status\n");
  ASSERT_EQ(told.status, 0) << told.err;
  const std::string status_line = told.out.substr(told.out.find("method improved"), std::string::npos);
  ASSERT_NE(status_line.find(" since the last advice"), std::string::npos);
  for (int look = 0; look < 2; ++look) {
    auto again = run_heed({"--db", tdb}, ":status\n");
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(again.out.substr(0, again.out.find('\n')), status_line.substr(0, status_line.find('\n')))
        << "look " << look;
  }
}

TEST(ReplDb, ARestartInTheMiddleChangesNoAnswer) {
  // Issue 12, item 2: the same input with a restart in the middle gives the same answers at
  // the same episodes as without one (same seed), also for the statistics :status shows.
  const std::vector<std::string> part1 = {"Start with one yellow block", "The lever goes after the shaft.", ":status",
                                          ":plan"};
  const std::vector<std::string> part2 = {":status", "Place the red pegs before the spacer.", ":status", ":why lever",
                                          ":undo", ":status", ":advice"};
  auto input = [](const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
  };
  TempDir dir;
  for (const auto* method : {"improved", "irl-pbrs"}) {
    const auto once = dir.file(std::string("once-") + method + ".heed");
    const auto twice = dir.file(std::string("twice-") + method + ".heed");
    auto whole = run_heed({"--db", once, "--json", "-m", method, "-s", "3"}, input(part1) + input(part2));
    ASSERT_EQ(whole.status, 0) << whole.err;
    auto before = run_heed({"--db", twice, "--json", "-m", method, "-s", "3"}, input(part1));
    ASSERT_EQ(before.status, 0) << before.err;
    auto after = run_heed({"--db", twice, "--json"}, input(part2));
    ASSERT_EQ(after.status, 0) << after.err;
    const auto w = json_lines(whole.out);
    auto r = json_lines(before.out);
    for (auto& j : json_lines(after.out)) r.push_back(j);
    ASSERT_EQ(w.size(), part1.size() + part2.size());
    ASSERT_EQ(r.size(), w.size());
    for (std::size_t i = 0; i < w.size(); ++i)
      EXPECT_EQ(without_run_details(r[i]), without_run_details(w[i])) << method << ", line " << i + 1;
    // The text answers too, apart from the line naming the database.
    auto strip = [](std::string out) {
      std::string kept, line;
      std::istringstream in(out);
      while (std::getline(in, line))
        if (line.rfind("session database ", 0) != 0) kept += line + "\n";
      return kept;
    };
    const auto t1 = dir.file(std::string("t1-") + method + ".heed"), t2 = dir.file(std::string("t2-") + method + ".heed");
    auto text_whole = run_heed({"--db", t1, "-m", method, "-s", "3"}, input(part1) + input(part2));
    auto text_before = run_heed({"--db", t2, "-m", method, "-s", "3"}, input(part1));
    auto text_after = run_heed({"--db", t2}, input(part2));
    ASSERT_EQ(text_whole.status, 0) << text_whole.err;
    EXPECT_EQ(strip(text_before.out + text_after.out), strip(text_whole.out)) << method;
  }
}

TEST(ReplDb, LoadReportsWhatTheFileHolds) {
  // Issue 12, item 2: :load reported the episodes after training the loaded session further.
  TempDir dir;
  const auto db = dir.file("s.heed");
  auto first = run_heed({"--db", db, "--json"}, "The lever goes after the shaft.\n:status\n");
  ASSERT_EQ(first.status, 0) << first.err;
  const auto a = json_lines(first.out);
  ASSERT_EQ(a.size(), 2U);
  const auto stored = a[1]["episodes"].get<std::uint64_t>();
  EXPECT_EQ(json::parse(run_heed({"export", "--db", db, "--json"}).out)["episodes"], stored);
  auto text = run_heed({}, ":load " + db + "\n:status\n");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find(fmt::format("the fitness values after {} episodes from {}", stored, db)), std::string::npos)
      << text.out;
  auto loaded = run_heed({"--json"}, ":load " + db + "\n:status\n");
  ASSERT_EQ(loaded.status, 0) << loaded.err;
  const auto b = json_lines(loaded.out);
  ASSERT_EQ(b.size(), 2U);
  EXPECT_EQ(b[0]["episodes"], stored);
  EXPECT_EQ(without_run_details(b[1]), without_run_details(a[1]));
}

TEST(ReplDb, ADifferentSeedOnAResumedSessionIsRefused) {
  // --seed was once silently ignored on a resumed session.
  TempDir dir;
  const auto db = dir.file("s.heed");
  ASSERT_EQ(run_heed({"--db", db, "--json", "-s", "5"}, "The lever goes after the shaft.\n").status, 0);
  const std::string before = test::read_file(db);
  auto other = run_heed({"--db", db, "--json", "--seed", "6"}, ":status\n");
  EXPECT_EQ(other.status, 2);
  EXPECT_EQ(other.err, "heed: " + db + ": the session was started with seed 5, not 6: leave out --seed, or use another file\n");
  EXPECT_TRUE(other.out.empty());
  EXPECT_EQ(test::read_file(db), before);
  // The same seed, or none, resumes it.
  auto same = run_heed({"--db", db, "--json", "-s", "5"}, ":status\n");
  ASSERT_EQ(same.status, 0) << same.err;
  auto none = run_heed({"--db", db}, ":status\n");
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_EQ(none.out.rfind("method improved, seed 5;", 0), 0u) << none.out;
}

TEST(ReplDb, AMissingDirectoryIsNotCalledReadOnly) {
  // A missing directory is reported as missing, not as a read-only file.
  TempDir dir;
  const auto db = dir.file("missing/s.heed");
  auto r = run_heed({"--db", db}, "The lever goes after the shaft.\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "heed: " + db + ": the directory " + dir.file("missing") +
                       " does not exist: heed cannot create the session there\n");
}

TEST(ReplDb, SaveNeverOverwritesAndLoadReplaces) {
  TempDir dir;
  const auto a = dir.file("a.heed"), b = dir.file("b.heed"), copy = dir.file("copy.heed");
  ASSERT_EQ(run_heed({"--db", b, "--json"}, "Start with the yellow faceplate.\n").status, 0);
  auto r = run_heed({"--db", a, "--json"},
                    "Place the red pegs before the spacer.\n:save " + copy + "\n:save " + copy + "\n:load " + b +
                        "\n:advice\n");
  EXPECT_EQ(r.status, 1);  // the second :save fails
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 5U);
  EXPECT_TRUE(lines[1]["ok"].get<bool>());
  EXPECT_FALSE(lines[2]["ok"].get<bool>());
  EXPECT_NE(lines[2]["error"].get<std::string>().find(copy + ": the file already exists"), std::string::npos);
  EXPECT_TRUE(lines[3]["ok"].get<bool>()) << lines[3].dump();
  EXPECT_EQ(sentences(lines[4]), std::vector<std::string>{"Start with the yellow faceplate."});

  // The copy holds the session as it was saved; a.heed now holds what was loaded.
  const json saved = json::parse(run_heed({"export", "--db", copy, "--json"}).out);
  ASSERT_EQ(saved["advice"].size(), 1U);
  EXPECT_EQ(saved["advice"][0]["sentence"], "Place the red pegs before the spacer.");
  EXPECT_TRUE(saved["checkpoint"].get<bool>());
  const json now = json::parse(run_heed({"export", "--db", a, "--json"}).out);
  ASSERT_EQ(now["advice"].size(), 1U);
  EXPECT_EQ(now["advice"][0]["sentence"], "Start with the yellow faceplate.");
}

TEST(ReplDb, LoadChecksTheAssemblyAndTheFile) {
  TempDir dir;
  const auto pyr = dir.file("pyramid.heed");
  ASSERT_EQ(run_heed({"--db", pyr, "-a", "pyramid", "--json"}, ":status\n").status, 0);
  const auto junk = dir.file("junk.heed");
  std::ofstream(junk) << "not a session";
  auto r = run_heed({"--json"}, ":load " + pyr + "\n:load " + junk + "\n:load " + dir.file("none.heed") + "\n:advice\n");
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_NE(lines[0]["error"].get<std::string>().find(pyr + ": the database was made for another assembly"),
            std::string::npos)
      << lines[0].dump();
  EXPECT_NE(lines[1]["error"].get<std::string>().find(junk + ": not a heed database"), std::string::npos);
  EXPECT_NE(lines[2]["error"].get<std::string>().find("none.heed: no such file"), std::string::npos);
  EXPECT_TRUE(lines[3]["advice"].empty());
  EXPECT_EQ(test::read_file(junk), "not a session");
}

TEST(ReplDb, LoadLeavesNoWalOrShmFilesBehind) {
  // :load reads the file; reading creates nothing next to it.
  TempDir dir;
  const auto db = dir.file("s.heed");
  ASSERT_EQ(run_heed({"--db", db, "--json"}, "The lever goes after the shaft.\n").status, 0);
  ASSERT_FALSE(std::filesystem::exists(db + "-wal"));
  auto r = run_heed({"--json"}, ":load " + db + "\n:advice\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = json_lines(r.out);
  ASSERT_EQ(lines.size(), 2U);
  EXPECT_EQ(sentences(lines[1]), std::vector<std::string>{"The lever goes after the shaft."});
  EXPECT_FALSE(std::filesystem::exists(db + "-wal"));
  EXPECT_FALSE(std::filesystem::exists(db + "-shm"));
}

TEST(ReplDb, ResetEmptiesTheStoredSession) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  ASSERT_EQ(run_heed({"--db", db, "--json"}, "Start with the yellow faceplate.\n:reset\nBlue before green.\n").status, 0);
  const json j = json::parse(run_heed({"export", "--db", db, "--json"}).out);
  ASSERT_EQ(j["advice"].size(), 1U);
  EXPECT_EQ(j["advice"][0]["sentence"], "Blue before green.");
  EXPECT_EQ(j["advice"][0]["id"], 1);
}

// Two REPLs on one file used to overwrite each other's checkpoints. The second is refused
// with a message naming the file; heed plan and heed export read it meanwhile.
TEST(ReplDb, ASecondReplOnTheSameFileIsRefused) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  for (const bool resumed : {false, true}) {
    test::HeedProcess first({"--db", db, "--json"});
    ASSERT_TRUE(first.write_line(resumed ? "Place the red pegs before the spacer." : "Start with the yellow faceplate."));
    ASSERT_TRUE(first.read_line(static_cast<int>(std::chrono::milliseconds(test::kChildDeadline).count()))) << first.err();
    auto second = run_heed({"--db", db, "--json"}, "Blue before green.\n");
    EXPECT_EQ(second.status, 2) << "resumed " << resumed << ": " << second.out;
    EXPECT_NE(second.err.find(db + ": another heed is already writing this session"), std::string::npos) << second.err;
    // Issue 26, item 18: what holds it is named (it used to say "a REPL", also for heed serve).
    EXPECT_NE(second.err.find("(it is heed --db " + db + " --json (process "), std::string::npos) << second.err;
    EXPECT_EQ(run_heed({"plan", "--db", db, "--json"}).status, 0);
    EXPECT_EQ(run_heed({"export", "--db", db, "--json"}).status, 0);
    EXPECT_EQ(first.close_and_wait(static_cast<int>(test::kChildDeadline.count())), 0) << first.err();
  }
  // Once the writer has gone, the file opens again, and holds only the first REPL's advice.
  auto after = run_heed({"--db", db, "--json"}, ":advice\n");
  ASSERT_EQ(after.status, 0) << after.err;
  const auto lines = json_lines(after.out);
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(sentences(lines[0]), (std::vector<std::string>{"Start with the yellow faceplate.", "Place the red pegs before the spacer."}))
      << lines[0];
}

// Issue 25, item 10: a blank SQLite file (a creation that failed before its first commit, on
// a full disk for instance) was refused for ever, though this is a file heed initialises.
TEST(ReplDb, ABlankSqliteFileIsInitialised) {
  TempDir dir;
  for (const char* assembly : {"", "pyramid"}) {
    const auto db = dir.file(std::string("blank") + assembly + ".heed");
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "PRAGMA journal_mode = WAL", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
    ASSERT_GT(std::filesystem::file_size(db), 0U);
    std::vector<std::string> args{"--db", db, "--json"};
    if (*assembly != 0) args.insert(args.end(), {"-a", assembly});
    auto r = run_heed(args, ":status\n");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(json_lines(r.out).at(0)["plan"].size(), *assembly != 0 ? 6U : 9U) << r.out;
    auto plan = run_heed({"plan", "--db", db, "--json"});
    EXPECT_EQ(plan.status, 0) << plan.err;
    EXPECT_EQ(nlohmann::json::parse(plan.out)["plan"].size(), *assembly != 0 ? 6U : 9U) << plan.out;
  }
}

/// Runs heed with a limit on the size of the files it writes (RLIMIT_FSIZE): the disk is "full"
/// past `bytes`. Returns the exit status; standard error goes to `err`.
int run_heed_with_full_disk(const std::vector<std::string>& args, rlim_t bytes, const std::string& err,
                            const std::string& input = "/dev/null") {
  const pid_t pid = fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead of killing
    const rlimit lim{bytes, bytes};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    if (std::freopen(input.c_str(), "r", stdin) == nullptr) _exit(126);
    if (std::freopen(err.c_str(), "w", stderr) == nullptr || std::freopen("/dev/null", "w", stdout) == nullptr) _exit(126);
    std::vector<const char*> argv{"heed"};
    for (const auto& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    const std::string bin = test::heed_binary();
    ::execv(bin.c_str(), const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  return test::wait_child(pid, test::kChildDeadline);
}

TEST(ReplDb, AFailedCreationLeavesNothingBehind) {
  TempDir dir;
  const auto db = dir.file("s.heed");
  const auto err = dir.file("err");
  const int status = run_heed_with_full_disk({"--db", db, "--json"}, 8192, err);
  EXPECT_EQ(status, 2) << test::read_file(err);
  EXPECT_NE(test::read_file(err).find(db + ": "), std::string::npos) << test::read_file(err);
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    EXPECT_FALSE(std::filesystem::exists(db + suffix)) << suffix << " was left behind";
  // Once there is room again, the session starts.
  auto r = run_heed({"--db", db, "--json"}, ":status\n");
  EXPECT_EQ(r.status, 0) << r.err;
  // :save onto a full disk leaves no file either.
  const auto copy = dir.file("copy.heed");
  const auto input = dir.file("input");
  std::ofstream(input) << ":save " << copy << "\n";
  EXPECT_EQ(run_heed_with_full_disk({"--json"}, 8192, err, input), 1) << test::read_file(err);
  EXPECT_NE(test::read_file(err).find(copy + ": "), std::string::npos) << test::read_file(err);
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    EXPECT_FALSE(std::filesystem::exists(copy + suffix)) << suffix << " was left behind by :save";
}

// Three REPLs started at once on a missing file: one writes the session, each other one either
// finds it free (the first has finished) or says exactly what docs/persistence.md says; no
// "cannot migrate the schema", no "empty SQLite database".
TEST(ReplDb, ThreeReplsStartedAtOnceGetASessionOrTheDocumentedMessage) {
  TempDir dir;
  const std::string busy = ": another heed is already writing this session (";
  const std::string rest = "): close it first, or use another file; heed plan and heed export can read it meanwhile\n";
  int refused = 0;
  for (int round = 0; round < 20; ++round) {
    const auto db = dir.file(fmt::format("s{}.heed", round));
    std::vector<test::RunResult> results(3);
    std::latch start(3);
    std::vector<std::thread> threads;
    for (int k = 0; k < 3; ++k)
      threads.emplace_back([&, k] {
        start.arrive_and_wait();
        results[k] = run_heed({"--db", db, "--json"}, ":status\n", 60);
      });
    for (auto& t : threads) t.join();
    int working = 0;
    for (const auto& r : results) {
      if (r.status == 0) {
        ++working;
        EXPECT_EQ(json_lines(r.out).at(0)["episodes"].is_number(), true) << r.out;
      } else {
        ++refused;
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(r.err.rfind("heed: " + db + busy, 0), 0U) << "round " << round << ": " << r.err;
        EXPECT_TRUE(r.err.ends_with(rest)) << "round " << round << ": " << r.err;
      }
    }
    EXPECT_GE(working, 1) << "round " << round;
    EXPECT_EQ(run_heed({"plan", "--db", db, "--json"}).status, 0) << "round " << round;
  }
  std::printf("%d of 60 starts were refused as busy\n", refused);
}

}  // namespace
}  // namespace heed
