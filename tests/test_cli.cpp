// End-to-end runs of the heed binary: info, generate, and argument errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "support/test_support.hpp"

namespace heed {
namespace {

using test::run_heed;

TEST(Cli, InfoOnCranfieldPrints840) {
  auto r = run_heed({"info"});
  EXPECT_EQ(r.status, 0) << r.err;
  test::expect_golden("info_cranfield.txt", r.out);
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

TEST(Cli, BadArgumentsExitTwoWithAMessage) {
  auto r = run_heed({"info", "--no-such-flag"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--no-such-flag"), std::string::npos);
  auto g = run_heed({"generate", "--parts", "many"});
  EXPECT_EQ(g.status, 2);
  EXPECT_NE(g.err.find("many"), std::string::npos);
  auto k = run_heed({"generate", "--parts", "3", "--kinds", "9"});
  EXPECT_EQ(k.status, 2);
  EXPECT_EQ(k.err, "heed generate: --kinds: must be between 1 and 3 (the number of parts, at most 192), not 9\n");
}

}  // namespace
}  // namespace heed
