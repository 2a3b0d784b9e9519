// End-to-end runs of the heed binary: info, generate, and argument errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <utility>

#include "support/test_support.hpp"

namespace heed {
namespace {

using test::run_heed;

TEST(Cli, InfoOnCranfieldPrints840) {
  auto r = run_heed({"info"});
  EXPECT_EQ(r.status, 0) << r.err;
  test::expect_golden("info_cranfield.txt", r.out);
}

TEST(Cli, InfoShowsTheCollectiveNames) {
  auto r = run_heed({"info", "--assembly", "wheel-hub"});
  ASSERT_EQ(r.status, 0) << r.err;
  test::expect_golden("info_wheel_hub.txt", r.out);
  auto j = nlohmann::json::parse(run_heed({"info", "--json", "--assembly", "wheel-hub"}).out);
  ASSERT_EQ(j["groups"].size(), 2u);
  EXPECT_EQ(j["groups"][0]["name"], "brakes");
  EXPECT_EQ(j["groups"][0]["parts"], (nlohmann::json{"disc", "pad1", "pad2", "caliper"}));
  EXPECT_TRUE(nlohmann::json::parse(run_heed({"info", "--json"}).out)["groups"].empty());
}

// Issue 26, item 20: heed info shows the cost model (tools, feeders, failure rates) and the
// fastest valid sequence; none of it without costs.
TEST(Cli, InfoShowsTheCostModel) {
  auto r = test::run_heed({"info", "--assembly", "cranfield-cell"});
  ASSERT_EQ(r.status, 0) << r.err;
  test::expect_golden("info_cranfield_cell.txt", r.out);
  auto j = nlohmann::json::parse(test::run_heed({"info", "--assembly", "cranfield-cell", "--json"}).out);
  EXPECT_NEAR(j["costs"]["optimum_seconds"].get<double>(), 98.5, 0.05) << j["costs"];
  EXPECT_EQ(j["costs"]["parts"].size(), 9U);
  EXPECT_EQ(j["costs"]["parts"][0]["tool"], "vacuum");
  EXPECT_DOUBLE_EQ(j["costs"]["parts"][2]["failure"].get<double>(), 0.1);
  EXPECT_FALSE(nlohmann::json::parse(test::run_heed({"info", "--json"}).out).contains("costs"));
  EXPECT_EQ(test::run_heed({"info"}).out.find("Costs:"), std::string::npos);
}

TEST(Cli, InfoJson) {
  auto r = run_heed({"info", "--json", "--assembly", "pyramid"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["sequences"], 16);
  EXPECT_EQ(j["parts"].size(), 6u);
  EXPECT_EQ(j["parts"][0], "left_block");
  auto c = nlohmann::json::parse(run_heed({"info", "--json"}).out);
  EXPECT_EQ(c["sequences"], 840);
  EXPECT_EQ(c["sequences_kind"], "exact");
}

TEST(Cli, InfoOnAFile) {
  auto r = run_heed({"info", "--json", "--assembly", test::source_path("assemblies/cranfield.toml")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["sequences"], 840);
}

TEST(Cli, BadAssemblyFileSaysWhereAndWhat) {
  test::TempDir dir;
  const std::string path = dir.file("bad.toml");
  std::ofstream(path) << "[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"peg\"\n[physical]\nprecedence = [[\"a\", \"zz\"]]\n";
  auto r = run_heed({"info", "--assembly", path});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "heed: " + path + ":6:21: unknown part id 'zz' in physical.precedence\n");
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, AKeyOfFortyThousandComponentsIsRefusedNotACrash) {
  test::TempDir dir;
  const std::string path = dir.file("deep.toml");
  std::string key = "a";
  for (int i = 1; i < 40'000; ++i) key += ".a";
  std::ofstream(path) << "name = \"deep\"\n" << key << " = 1\n";
  auto r = run_heed({"info", "--assembly", path});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "heed: " + path + ":2:1: a dotted key of more than 32 components (an assembly file needs at most 2, "
                   "as in costs.durations): heed does not read it\n");
}

TEST(Cli, EndlessAndOversizedAssemblyFilesAreRefusedInBoundedMemory) {
  // Issue 25, item 5: /dev/zero was read until memory ran out. Character devices are refused
  // as --db refuses them; a pipe is read, up to the limit.
  const std::string device = ": is a character device (a terminal, or a device such as /dev/zero), not an assembly "
                             "file: give a file, or pipe it in\n";
  for (const char* dev : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
    auto r = run_heed({"info", "--assembly", dev}, "", 60);
    EXPECT_EQ(r.status, 2) << dev;
    EXPECT_EQ(r.err, "heed: " + std::string(dev) + device);
  }
  test::TempDir dir;
  const std::string big = dir.file("big.toml");
  std::ofstream(big) << "#" << std::string(16 << 20, 'x') << "\n";
  auto r = run_heed({"info", "--assembly", big});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "heed: " + big + ": larger than the 16 MiB limit for assembly files\n");
  // /dev/stdin on a pipe is read, within the same limit.
  auto piped = run_heed({"info", "--json", "--assembly", "/dev/stdin"}, test::read_file(test::source_path("assemblies/pyramid.toml")));
  ASSERT_EQ(piped.status, 0) << piped.err;
  EXPECT_EQ(nlohmann::json::parse(piped.out)["sequences"], 16);
  auto flood = run_heed({"info", "--assembly", "/dev/stdin"}, "#" + std::string(16 << 20, 'x') + "\n");
  EXPECT_EQ(flood.status, 2);
  EXPECT_EQ(flood.err, "heed: /dev/stdin: larger than the 16 MiB limit for assembly files\n");
}

TEST(Cli, AnAssemblyOnATerminalIsRefusedNotAwaited) {
  // /dev/stdin on a terminal is a character device: refused like the others, at once (a file
  // or a pipe is what heed reads; nobody types an assembly).
  test::PtyProcess p({test::heed_binary(), "info", "--assembly", "/dev/stdin"}, {});
  const int status = p.wait_exit();
  EXPECT_EQ(status, 2);
  EXPECT_NE(p.screen().find("/dev/stdin: is a character device"), std::string::npos) << p.screen();
}

TEST(Cli, GenerateWritesWhatInfoReads) {
  test::TempDir dir;
  const std::string path = dir.file("g.toml");
  auto g = run_heed({"generate", "--parts", "12", "--kinds", "4", "--seed", "3", "-o", path});
  ASSERT_EQ(g.status, 0) << g.err;
  auto r = run_heed({"info", "--json", "--assembly", path});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["parts"].size(), 12u);
  // same seed, same file; no silent overwrite
  auto again = run_heed({"generate", "--parts", "12", "--kinds", "4", "--seed", "3"});
  EXPECT_EQ(again.out, test::read_file(path));
  auto clash = run_heed({"generate", "--parts", "12", "--kinds", "4", "-o", path});
  EXPECT_EQ(clash.status, 2);
  EXPECT_NE(clash.err.find("already exists"), std::string::npos);
}

TEST(Cli, GenerateChecksTheOutputFirst) {
  // An unusable output file is refused before anything is generated.
  test::TempDir dir;
  const std::string missing = dir.file("missing");
  auto r = run_heed({"generate", "--parts", "12", "--kinds", "4", "-o", missing + "/g.toml"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "heed: --output " + missing + "/g.toml: the directory " + missing + " does not exist\n");
  auto folder = run_heed({"generate", "--parts", "12", "--kinds", "4", "--force", "-o", dir.path()});
  EXPECT_EQ(folder.status, 2);
  EXPECT_EQ(folder.err, "heed: --output " + dir.path() + ": is a directory, not a file\n");
}

TEST(Cli, BadArgumentsExitTwoWithAMessage) {
  auto r = run_heed({"info", "--no-such-flag"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--no-such-flag"), std::string::npos);
  auto g = run_heed({"generate", "--parts", "many"});
  EXPECT_EQ(g.status, 2);
  EXPECT_EQ(g.err, "heed: --parts must be a whole number between 1 and 1024, not 'many'\n"
                   "Run 'heed generate --help' for the usage.\n");
  auto k = run_heed({"generate", "--parts", "3", "--kinds", "9"});
  EXPECT_EQ(k.status, 2);
  // The limit is the number of parts (never the 192 kinds the generator could name).
  EXPECT_EQ(k.err, "heed generate: --kinds must be between 1 and 3 (no more kinds than the 3 parts), not 9\n");
  auto many = run_heed({"generate", "--parts", "10", "--kinds", "30"});
  EXPECT_EQ(many.status, 2);
  EXPECT_EQ(many.err, "heed generate: --kinds must be between 1 and 10 (no more kinds than the 10 parts), not 30\n");
}

/// The first line of standard error of `heed ARGS` (the refusal), with its exit status.
std::pair<int, std::string> refusal(const std::vector<std::string>& args) {
  auto r = run_heed(args, "");
  return {r.status, r.err.substr(0, r.err.find('\n'))};
}

TEST(Cli, NumericOptionsStateTheirRangeInWords) {
  // Not CLI11's "Value 0 not in range 0.000000 to 1797693134862315708145...".
  using R = std::pair<int, std::string>;
  EXPECT_EQ(refusal({"experiment", "--runs", "0"}), R(2, "heed: --runs must be between 1 and 100000, not 0"));
  EXPECT_EQ(refusal({"experiment", "--episodes", "0"}), R(2, "heed: --episodes must be between 1 and 100000000, not 0"));
  EXPECT_EQ(refusal({"experiment", "--epsilon", "2"}), R(2, "heed: --epsilon must be between 0 and 1, not 2"));
  EXPECT_EQ(refusal({"experiment", "--omega", "0.4"}), R(2, "heed: --omega must be between 0.5 and 1, not 0.4"));
  EXPECT_EQ(refusal({"experiment", "--omega", "half"}), R(2, "heed: --omega must be a number between 0.5 and 1, not 'half'"));
  EXPECT_EQ(refusal({"experiment", "--weight", "inf"}),
            R(2, "heed: --weight must be a number between 0.001 and 1000000, not 'inf'"));
  EXPECT_EQ(refusal({"replay", "t.txt", "--runs", "100001"}), R(2, "heed: --runs must be between 1 and 100000, not 100001"));
  EXPECT_EQ(refusal({"replay", "t.txt", "--threads", "2000"}), R(2, "heed: --threads must be between 0 and 1024, not 2000"));
  EXPECT_EQ(refusal({"generate", "--relations", "17"}), R(2, "heed: --relations must be between 0 and 16, not 17"));
  EXPECT_EQ(refusal({"bench", "--repetitions", "0"}), R(2, "heed: --repetitions must be between 1 and 1000, not 0"));
  EXPECT_EQ(refusal({"bench", "--advice", "65"}), R(2, "heed: --advice must be between 0 and 64, not 65"));
  EXPECT_EQ(refusal({"--pace", "1e10"}), R(2, "heed: --pace must be 0, or between 0.001 and 1000000000, not 1e10"));
  EXPECT_EQ(refusal({"--seed", "18446744073709551616"}),
            R(2, "heed: --seed must be between 0 and 18446744073709551615, not 18446744073709551616"));
  // The largest seed is a seed.
  EXPECT_EQ(run_heed({"--seed", "18446744073709551615", "--json"}, ":status\n").status, 0);
}

TEST(Cli, NegativeNumbersAreRefusedNotWrappedAround) {
  // -1 once became 18446744073709551615.
  using R = std::pair<int, std::string>;
  EXPECT_EQ(refusal({"--seed", "-1"}), R(2, "heed: --seed must be between 0 and 18446744073709551615, not -1"));
  EXPECT_EQ(refusal({"--budget", "-1"}), R(2, "heed: --budget must be between 0 and 1000000000, not -1"));
  EXPECT_EQ(refusal({"generate", "--parts", "-1"}), R(2, "heed: --parts must be between 1 and 1024, not -1"));
  EXPECT_EQ(refusal({"generate", "--seed", "-3"}), R(2, "heed: --seed must be between 0 and 18446744073709551615, not -3"));
  EXPECT_EQ(refusal({"experiment", "--threads", "-2"}), R(2, "heed: --threads must be between 0 and 1024, not -2"));
  EXPECT_EQ(refusal({"replay", "t.txt", "--episodes", "-5"}),
            R(2, "heed: --episodes must be between 1 and 100000000, not -5"));
  EXPECT_EQ(refusal({"bench", "--seconds", "-1"}), R(2, "heed: --seconds must be between 0.01 and 3600, not -1"));
  EXPECT_EQ(refusal({"--pace", "-3"}), R(2, "heed: --pace must be 0, or between 0.001 and 1000000000, not -3"));
  EXPECT_EQ(refusal({"serve", "--port", "70000"}), R(2, "heed: --port must be between 0 and 65535, not 70000"));
  EXPECT_EQ(refusal({"serve", "--rate", "0"}), R(2, "heed: --rate must be between 0.01 and 1000000, not 0"));
}

TEST(Cli, HelpStatesTheRangeOfEveryNumericOption) {
  // Every option that takes a number says which numbers, in words.
  for (const std::string cmd : {"", "generate", "replay", "experiment", "bench", "serve"}) {
    std::vector<std::string> args;
    if (!cmd.empty()) args.push_back(cmd);
    args.emplace_back("--help");
    auto r = run_heed(args);
    ASSERT_EQ(r.status, 0) << r.err;
    test::expect_golden("help_" + (cmd.empty() ? std::string("heed") : cmd) + ".txt", r.out);
    // Each option line whose value is a number (UINT, FLOAT) names its range; a long help
    // text wraps onto the next line, so look at the option line and the one after it.
    std::istringstream lines(r.out);
    std::vector<std::string> all;
    for (std::string l; std::getline(lines, l);) all.push_back(l);
    std::size_t numeric = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (all[i].find(" UINT") == std::string::npos && all[i].find(" FLOAT") == std::string::npos) continue;
      ++numeric;
      const std::string text = all[i] + (i + 1 < all.size() ? all[i + 1] : "");
      EXPECT_NE(text.find("(between "), std::string::npos) << "heed " << cmd << " --help: " << all[i];
    }
    EXPECT_GE(numeric, 3u) << cmd;
  }
}

}  // namespace
}  // namespace heed
