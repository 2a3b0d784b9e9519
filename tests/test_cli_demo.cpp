// heed demo FILE: logged sequences shown as demonstrations, a wrong one refused with the
// file's line, then the first question; files read within the input limits.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "support/test_support.hpp"

namespace heed {
namespace {

using test::run_heed;

TEST(DemoCli, SequencesAreDemonstrationsAndAWrongOneIsRefusedWithItsLine) {
  const auto path = (std::filesystem::temp_directory_path() / "heed-demo-test.txt").string();
  {
    std::ofstream f(path);
    f << "# two logged runs\n"
         "plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2 plate2\n"
         "\n"
         "plate2 plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2\n"
         "plate1 square_peg2 square_peg1 shaft spacer lever round_peg2 round_peg1 plate2\n";
  }
  const auto r = run_heed({"demo", path});
  EXPECT_EQ(r.status, 1);  // one line failed
  EXPECT_NE(r.err.find(path + ":4:1: this demonstration is refused: it puts plate2 before plate1, and the physics needs plate1 first"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("2 demonstrations; 15 pairs in the same order in all of them"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("as you showed it)"), std::string::npos) << r.out;  // the first question is a demonstrated pair
  const auto j = test::json_lines(run_heed({"demo", "--json", path}).out);
  ASSERT_EQ(j.size(), 6u);  // five lines and the question
  EXPECT_TRUE(j.back()["question"]["candidate"].get<bool>());
  std::filesystem::remove(path);
}

TEST(DemoCli, DevicesAndMissingFilesAreRefused) {
  const auto zero = run_heed({"demo", "/dev/zero"});
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("not a demonstration file"), std::string::npos) << zero.err;
  const auto missing = run_heed({"demo", "/nonexistent/demos.txt"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("/nonexistent/demos.txt"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace heed
