// heed bench: the JSON figures are there and positive; no timed assertions.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace heed {
namespace {

using test::run_heed;

nlohmann::json only_json(const test::RunResult& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << r.out;  // one line
  return nlohmann::json::parse(r.out);
}

TEST(BenchCli, JsonFiguresOnCranfield) {
  const auto j = only_json(run_heed({"bench", "--json", "--seconds", "0.02", "--repetitions", "1"}));
  for (const char* key : {"episodes_per_second", "ns_per_step", "advice_latency_ms", "peak_rss_mib",
                          "trainer_episodes_per_second", "episodes_per_second_wall"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j[key].get<double>(), 0.0) << key;
  }
  EXPECT_EQ(j["assembly"], "cranfield");
  EXPECT_EQ(j["method"], "improved");
  EXPECT_EQ(j["dialogues"], nlohmann::json::array({"participant 2", "participant 5"}));
  // 3 + 8 sentences, one run each; with the improved method every one reaches a valid plan
  EXPECT_EQ(j["advice_steps"], 11);
  EXPECT_EQ(j["advice_steps_valid"], 11);
  ASSERT_TRUE(j["methods"].contains("irl-pbrs"));
  EXPECT_GT(j["methods"]["irl-pbrs"]["episodes_per_second"].get<double>(), 0.0);
  // exact: the seeded learners converge at the same episode every time
  EXPECT_EQ(j["methods"]["improved"]["converged_after_episodes"], 20);
}

TEST(BenchCli, AskRowsHaveTheirFieldsAndCranfieldIsNearTheBound) {
  const auto r = run_heed({"bench", "--ask", "--json", "--targets", "20", "--partial-targets", "2", "--ask-sizes", "10"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out);
  ASSERT_TRUE(rows.is_array());
  std::size_t asked = 0;
  for (const auto& row : rows) {
    if (row["target"] == "first_question") continue;
    ++asked;
    for (const char* key : {"assembly", "parts", "target", "targets", "questions_mean", "questions_max", "bound_bits",
                            "naive_mean"})
      EXPECT_TRUE(row.contains(key)) << key << " " << row.dump();
    EXPECT_LE(row["questions_mean"].get<double>(), row["questions_max"].get<double>()) << row.dump();
    if (row["assembly"] == "cranfield" && row["target"] == "total") {
      EXPECT_EQ(row["targets"], 20);
      EXPECT_NEAR(row["bound_bits"].get<double>(), std::log2(840.0), 1e-9);
      // A total order needs at least ceil-free log2(840) = 9.71 questions on average, and
      // the even splits need hardly more; the naive questioner more.
      EXPECT_GE(row["questions_mean"].get<double>(), 9.0);
      EXPECT_LE(row["questions_mean"].get<double>(), 1.05 * std::log2(840.0));
      EXPECT_GT(row["naive_mean"].get<double>(), row["questions_mean"].get<double>());
    }
    if (row["assembly"] == "cranfield" && row["target"] == "partial") {
      EXPECT_EQ(row["targets"], 2);  // participants 2 and 5
    }
  }
  EXPECT_EQ(asked, 12u);  // {cranfield, generated-10} x {total, partial} x {no, 1, 3 demonstrations}
  // The same seed, the same questions (the times aside).
  const auto again = nlohmann::json::parse(
      run_heed({"bench", "--ask", "--json", "--targets", "20", "--partial-targets", "2", "--ask-sizes", "10"}).out);
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].contains("questions_mean")) {
      EXPECT_EQ(rows[i]["questions_mean"], again[i]["questions_mean"]);
    }
}

TEST(BenchCli, GeneratedAssemblyUsesGeneratedAdvice) {
  test::TempDir dir;
  const std::string file = dir.file("g.toml");
  auto g = run_heed({"generate", "--parts", "12", "--kinds", "4", "--seed", "3"});
  ASSERT_EQ(g.status, 0) << g.err;
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(g.out.c_str(), f);
    std::fclose(f);
  }
  const auto j = only_json(run_heed({"bench", "--json", "--assembly", file, "--seconds", "0.02", "--repetitions", "1"}));
  EXPECT_EQ(j["dialogues"], nlohmann::json::array({"generated advice"}));
  EXPECT_EQ(j["advice_steps"], 18);  // round(1.5 x 12) constraints, one per step
  EXPECT_EQ(j["advice_steps_valid"], 18);
  EXPECT_GT(j["episodes_per_second"].get<double>(), 0.0);
}

TEST(BenchCli, ScaleJsonAndCsv) {
  const auto j = only_json(run_heed({"bench", "--scale", "--json", "--sizes", "6,14", "--runs", "2", "--cap", "20"}));
  ASSERT_EQ(j["sizes"].size(), 2u);
  EXPECT_EQ(j["sizes"][0]["parts"], 6);
  EXPECT_EQ(j["sizes"][1]["parts"], 14);
  for (const auto& s : j["sizes"]) {
    EXPECT_EQ(s["method"], "improved");
    EXPECT_EQ(s["valid_runs"], 2);
    EXPECT_GT(s["table_mib"].get<double>(), 0.0);
    EXPECT_GT(s["top_states"].get<double>(), 0.0);
    // the REPL's answers on this size: three sentences, a refused one, five commands, six
    // questions and :help, one "why"
    EXPECT_EQ(s["repl_answers"], 16);
    EXPECT_EQ(s["repl_lines"].size(), 16u);
    EXPECT_EQ(s["repl_lines"][4], ":plan");
    EXPECT_EQ(s["repl_lines"][9], "how many are left?");
    EXPECT_GT(s["repl_answer_ms"].get<double>(), 0.0);
    EXPECT_GE(s["repl_answer_ms"].get<double>(), s["repl_answer_median_ms"].get<double>());
    EXPECT_GT(s["peak_rss_mib"].get<double>(), 0.0);
    EXPECT_EQ(s["count_kind"], "exact");
    EXPECT_GE(s["count_seconds"].get<double>(), 0.0);
    EXPECT_EQ(s["advice_latency_ms"], s["ms_to_valid"]);
  }
  EXPECT_EQ(j["sizes"][0]["constraints"], 9.0);
  EXPECT_EQ(j["sizes"][1]["constraints"], 21.0);
  auto csv = run_heed({"bench", "--scale", "--sizes", "6", "--runs", "1", "--csv", "-"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
            "parts,method,run,constraints,valid,episodes_to_valid,ms_to_valid,stable,episodes_to_stable,ms_to_stable,"
            "top_states,table_mib,us_per_episode,count,count_ms,repl_startup_ms,repl_answer_ms,peak_rss_mib");
  EXPECT_EQ(csv.out.rfind("6,improved,0,9,1,", csv.out.find('\n') + 1), csv.out.find('\n') + 1) << csv.out;
}

TEST(BenchCli, BadArguments) {
  auto r = run_heed({"bench", "--scale", "--sizes", "1,x"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--sizes"), std::string::npos) << r.err;
  r = run_heed({"bench", "--scale", "--methods", "irl-fb"});
  EXPECT_EQ(r.status, 2);
  r = run_heed({"bench", "--seconds", "0"});
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace heed
