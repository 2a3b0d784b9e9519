// heed experiment: CSV format, determinism across thread counts, summary, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "heed/learn/experiment.hpp"
#include "support/test_support.hpp"

namespace heed::learn {
namespace {

TEST(Experiment, CsvIdenticalForOneAndTwoThreads) {
  test::TempDir dir;
  const std::string seed = "77";
  auto one = test::run_heed({"experiment", "--runs", "6", "--episodes", "40", "--seed", seed, "--threads", "1", "--csv",
                             dir.file("one.csv")});
  auto two = test::run_heed({"experiment", "--runs", "6", "--episodes", "40", "--seed", seed, "--threads", "2", "--csv",
                             dir.file("two.csv")});
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string a = test::read_file(dir.file("one.csv")), b = test::read_file(dir.file("two.csv"));
  EXPECT_EQ(a, b) << "seed " << seed;
  EXPECT_EQ(one.out, two.out);
  std::istringstream in(a);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "method,episode,violations_mean,violations_std,greedy_violations_mean,greedy_violations_std,valid_share,"
            "interactions_mean");
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 4U * 40U);
  for (const char* m : {"irl-pbrs", "irl-fb", "irl-fbws", "improved"}) EXPECT_NE(one.out.find(m), std::string::npos);
  EXPECT_NE(one.out.find("convergence"), std::string::npos);
}

TEST(Experiment, LibraryResultsAndOrdering) {
  ExperimentConfig cfg;
  cfg.runs = 30;
  cfg.episodes = 200;
  cfg.seed = 5;
  cfg.threads = 2;
  auto r = run_experiment(test::builtin("cranfield"), cfg);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->series.size(), 4U);
  const auto conv = [&](std::size_t i) { return r->series[i].convergence.value_or(1000000U); };
  // The paper's ordering: IRL-PBRS before IRL-FBWS before IRL-FB; improved within 2.
  EXPECT_LE(conv(0), 50U) << "seed " << cfg.seed;
  EXPECT_LT(conv(0), conv(2)) << "seed " << cfg.seed;
  EXPECT_LT(conv(2), conv(1)) << "seed " << cfg.seed;
  EXPECT_LE(conv(3), 2U) << "seed " << cfg.seed;
  EXPECT_EQ(r->series[0].interactions_total, 0.0);
  EXPECT_GT(r->series[1].interactions_total, 0.0);
  const std::string g = experiment_gnuplot(*r, "x.svg");
  EXPECT_NE(g.find("set terminal svg"), std::string::npos);
  EXPECT_NE(experiment_gnuplot(*r, "x.png").find("pngcairo"), std::string::npos);
}

TEST(Experiment, Errors) {
  auto bad = test::run_heed({"experiment", "--methods", "irl-pbrs,sarsa"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("unknown method 'sarsa'"), std::string::npos) << bad.err;
  auto omega = test::run_heed({"experiment", "--omega", "0.2", "--runs", "1", "--episodes", "1"});
  EXPECT_EQ(omega.status, 2);
  EXPECT_NE(omega.err.find("omega"), std::string::npos) << omega.err;
  auto plot = test::run_heed({"experiment", "--plot", "figure.pdf"});
  EXPECT_EQ(plot.status, 2);
  EXPECT_NE(plot.err.find(".svg or .png"), std::string::npos) << plot.err;
  Assembly no_ref = test::builtin("cranfield");
  no_ref.reference.clear();
  auto r = run_experiment(no_ref, ExperimentConfig{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("reference sequence"), std::string::npos);
}

TEST(Experiment, OutputsAreCheckedBeforeTheRun) {
  // Not the whole experiment run first and then exit 1 on an unusable output.
  test::TempDir dir;
  const std::vector<std::string> base = {"experiment", "--runs", "2", "--episodes", "5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_heed(args);
  };
  const std::string missing = dir.file("missing");
  auto plot = with({"--plot", missing + "/f.svg"});
  EXPECT_EQ(plot.status, 2);
  EXPECT_EQ(plot.err, "heed: --plot " + missing + "/f.svg: the directory " + missing + " does not exist\n");
  EXPECT_TRUE(plot.out.empty()) << plot.out;
  auto csv = with({"--csv", missing + "/r.csv"});
  EXPECT_EQ(csv.status, 2);
  EXPECT_EQ(csv.err, "heed: --csv " + missing + "/r.csv: the directory " + missing + " does not exist\n");
  EXPECT_TRUE(csv.out.empty()) << csv.out;
  auto folder = with({"--csv", dir.path()});
  EXPECT_EQ(folder.status, 2);
  EXPECT_EQ(folder.err, "heed: --csv " + dir.path() + ": is a directory, not a file\n");
  const std::string locked = dir.file("locked.csv");
  std::ofstream(locked) << "keep\n";
  std::filesystem::permissions(locked, std::filesystem::perms::owner_read);
  auto ro = with({"--csv", locked});
  EXPECT_EQ(ro.status, 2);
  EXPECT_EQ(ro.err, "heed: --csv " + locked + ": the file is read-only\n");
  EXPECT_EQ(test::read_file(locked), "keep\n");
}

TEST(Experiment, PlotWithGnuplot) {
  test::TempDir dir;
  auto r = test::run_heed({"experiment", "--runs", "2", "--episodes", "20", "--methods", "irl-pbrs,improved", "--plot",
                           dir.file("fig.svg")});
  if (r.status == 2 && r.err.find("gnuplot") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = test::read_file(dir.file("fig.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("Figure 4"), std::string::npos);
}

// A file name with a quote used to end gnuplot's string and run what followed (gnuplot has a
// `system` command); now the plot goes to exactly that name and nothing else runs.
TEST(Experiment, PlotFileNameWithQuotesRunsNothing) {
  test::TempDir dir;
  const std::string name = dir.file("a'; system('echo PW$((0))NED >&2'); x='.svg");  // the shell would print PW0NED
  auto r = test::run_heed({"experiment", "--runs", "1", "--episodes", "5", "--methods", "improved", "--plot", name});
  if (r.status == 2 && r.err.find("gnuplot") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ((r.out + r.err).find("PW0NED"), std::string::npos) << r.out << r.err;
  EXPECT_NE(test::read_file(name).find("<svg"), std::string::npos);
}

TEST(Experiment, WithCostsValidAndOptimal) {
  ExperimentConfig cfg;
  cfg.methods = {Method::IrlPbrs, Method::Improved};
  cfg.runs = 4;
  cfg.episodes = 120;
  cfg.no_advice = true;
  auto r = run_experiment(test::builtin("cranfield-cell"), cfg);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->costed);
  ASSERT_TRUE(r->optimum_seconds);
  EXPECT_EQ(r->constraints, 0u);
  const MethodSeries& improved = r->series[1];
  EXPECT_EQ(improved.optimal_convergence, 1u);
  EXPECT_EQ(improved.gap_mean.back(), 0.0);
  const MethodSeries& pbrs = r->series[0];
  ASSERT_TRUE(pbrs.optimal_convergence);
  EXPECT_GE(*pbrs.optimal_convergence, *pbrs.convergence);  // optimal implies valid
  EXPECT_EQ(pbrs.gap_mean.front(), 1.0);                      // not valid after one episode: 100%
  const std::string csv = experiment_csv(*r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "method,episode,violations_mean,violations_std,greedy_violations_mean,greedy_violations_std,valid_share,"
            "interactions_mean,optimal_share,gap_mean");
  EXPECT_NE(experiment_summary(*r).find("optimal (1%)"), std::string::npos);
  // Without costs none of it.
  cfg.no_advice = false;
  auto plain = run_experiment(test::builtin("cranfield"), cfg);
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->costed);
  EXPECT_TRUE(plain->series[0].gap_mean.empty());
}

}  // namespace
}  // namespace heed::learn
