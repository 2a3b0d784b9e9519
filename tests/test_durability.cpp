// Durability: advice is committed before the REPL acknowledges it. `heed --db F`
// is killed with SIGKILL at seeded random moments (often while it trains); each time the
// database must open, resume, and hold every acknowledged sentence, and the resumed agent
// must have at least the training it had when the last answer was given.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <random>
#include <set>
#include <thread>

#include "support/test_support.hpp"

namespace heed {
namespace {

using nlohmann::json;

const std::vector<std::string> kPool = {
    "Place the square pegs before the round pegs.",
    "Place the red pegs before the spacer.",
    "The lever goes after the shaft.",
    "Blue before green.",
    "Preferably put the spacer before the lever.",
    "Place the shaft before the red pegs.",
    "Start with the yellow faceplate.",
    "Put the white shaft after the blue pegs.",
};

std::set<std::string> stored_sentences(const std::string& db, std::string& why) {
  auto r = test::run_heed({"export", "--db", db, "--json"});
  std::set<std::string> out;
  if (r.status != 0) {
    why = r.err;
    return out;
  }
  const json j = json::parse(r.out);
  for (const auto& a : j["advice"])
    if (!a["retracted"].get<bool>()) out.insert(a["sentence"].get<std::string>());
  return out;
}

TEST(Durability, SigkillAtRandomMomentsLosesNoAcknowledgedAdvice) {
  test::TempDir dir;
  const auto db = dir.file("session.heed");
  std::mt19937 rng(20260613);
  std::set<std::string> acknowledged;
  std::uint64_t acked_episodes = 0;  // "episodes" of the last answer given before a kill
  std::size_t next = 0;
  int kills_while_training = 0;

  for (int round = 0; round < 10; ++round) {
    test::HeedProcess repl({"--db", db, "--json", "--pace", "300"});
    ASSERT_TRUE(repl.running());
    // Resumed: the advice and the training are there.
    ASSERT_TRUE(repl.write_line(":status"));
    auto status_line = repl.read_line(test::kChildDeadlineMs);
    ASSERT_TRUE(status_line) << "round " << round << ": no answer; stderr: " << repl.err();
    const json status = json::parse(*status_line);
    EXPECT_GE(status["episodes"].get<std::uint64_t>(), acked_episodes) << "round " << round << ": training was lost";
    ASSERT_TRUE(repl.write_line(":advice"));
    auto advice_line = repl.read_line(test::kChildDeadlineMs);
    ASSERT_TRUE(advice_line);
    std::set<std::string> resumed;
    const json listed = json::parse(*advice_line);
    for (const auto& a : listed["advice"])
      if (!a["retracted"].get<bool>()) resumed.insert(a["sentence"].get<std::string>());
    for (const auto& s : acknowledged) EXPECT_TRUE(resumed.contains(s)) << "round " << round << ": lost '" << s << "'";

    // Teach one or two sentences, reading each answer, then kill: either right after an
    // answer (idle, or checkpointing) or a random few milliseconds into the training of
    // the next sentence, before its answer.
    const int sentences = 1 + static_cast<int>(rng() % 2);
    for (int k = 0; k < sentences; ++k) {
      const std::string s = kPool[next++ % kPool.size()];
      ASSERT_TRUE(repl.write_line(s));
      auto ack = repl.read_line(test::kChildDeadlineMs);
      ASSERT_TRUE(ack) << repl.err();
      const json j = json::parse(*ack);
      if (j["ok"].get<bool>()) acknowledged.insert(s);
      acked_episodes = j.value("episodes", acked_episodes);
    }
    const std::string pending = kPool[next++ % kPool.size()];
    ASSERT_TRUE(repl.write_line(pending));
    std::this_thread::sleep_for(std::chrono::milliseconds(rng() % 120));
    EXPECT_EQ(repl.kill_and_wait(SIGKILL), 128 + SIGKILL);
    // Answers written before the kill still count as acknowledged.
    if (auto late = repl.read_line(200)) {
      const json j = json::parse(*late);
      if (j["ok"].get<bool>()) acknowledged.insert(pending);
      acked_episodes = j.value("episodes", acked_episodes);
    } else {
      ++kills_while_training;
    }

    // The killed session's file opens (read-only, as the robot side would) and holds all.
    std::string why;
    const auto stored = stored_sentences(db, why);
    ASSERT_TRUE(why.empty()) << "round " << round << ": " << why;
    for (const auto& s : acknowledged) EXPECT_TRUE(stored.contains(s)) << "round " << round << ": lost '" << s << "'";
    auto plan = test::run_heed({"plan", "--db", db, "--json"});
    ASSERT_EQ(plan.status, 0) << plan.err;
  }
  EXPECT_GE(kills_while_training, 1) << "no kill landed during training: the test did not test it";
  EXPECT_GE(acknowledged.size(), 4U);
}

}  // namespace
}  // namespace heed
