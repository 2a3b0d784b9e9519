// The defaults a user meets (heed/defaults.hpp) are the ones the options start from (the
// --help goldens show them) and the ones the documentation states.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

#include "heed/defaults.hpp"
#include "heed/learn/experiment.hpp"
#include "heed/learn/schedule.hpp"
#include "repl/repl.hpp"
#include "repl/trainer.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

bool says(const std::string& doc, const std::string& phrase) {
  return test::read_file(test::source_path(doc)).find(phrase) != std::string::npos;
}

TEST(Defaults, TheOptionsStartFromThem) {
  const repl::ReplOptions repl;
  EXPECT_EQ(repl.assembly, defaults::kAssembly);
  EXPECT_EQ(repl.method, defaults::kMethod);
  EXPECT_EQ(repl.seed, defaults::kSeed);
  EXPECT_EQ(repl.budget, defaults::kBudgetEpisodes);
  const repl::TrainerSettings trainer;
  EXPECT_EQ(trainer.budget_episodes, defaults::kBudgetEpisodes);
  EXPECT_EQ(trainer.stable_episodes, defaults::kStableEpisodes);
  const learn::ExperimentConfig experiment;
  EXPECT_EQ(experiment.runs, defaults::kRuns);
  EXPECT_EQ(experiment.episodes, defaults::kExperimentEpisodes);
  EXPECT_EQ(experiment.seed, defaults::kSeed);
  EXPECT_EQ(learn::ScheduleConfig{}.runs, defaults::kRuns);
  EXPECT_EQ(learn::ScheduleConfig{}.seed, defaults::kSeed);
}

TEST(Defaults, TheDocumentationStatesThem) {
  EXPECT_TRUE(says("docs/repl.md", fmt::format("`--budget`, default {} episodes", defaults::kBudgetEpisodes)));
  EXPECT_TRUE(says("docs/repl.md", fmt::format("unchanged for {} consecutive episodes", defaults::kStableEpisodes)));
  EXPECT_TRUE(says("docs/performance.md", fmt::format("stable for {} episodes", defaults::kStableEpisodes)));
  EXPECT_TRUE(says("docs/experiments.md", fmt::format("(`--method {}` is the default; `--runs {} --seed {}`.)",
                                                      defaults::kMethod, defaults::kRuns, defaults::kSeed)));
  EXPECT_TRUE(says("README.md", fmt::format("`heed replay FILE [--runs {}]", defaults::kRuns)));
  EXPECT_TRUE(says("README.md", fmt::format("[--runs {}] [--episodes {}]", defaults::kRuns, defaults::kExperimentEpisodes)));
}

}  // namespace
}  // namespace heed
