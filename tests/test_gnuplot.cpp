// Text from outside inside generated gnuplot scripts (heed/gnuplot.hpp).
#include "heed/gnuplot.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/test_support.hpp"

namespace heed {
namespace {

TEST(Gnuplot, PlainNamesStayReadable) {
  EXPECT_EQ(gnuplot_string("out/fig-4_a.svg"), "\"out/fig-4_a.svg\"");
  EXPECT_EQ(gnuplot_string(""), "\"\"");
}

TEST(Gnuplot, QuotesNewlinesBackquotesAndBackslashesAreEscaped) {
  EXPECT_EQ(gnuplot_string("a'b\"c"), "\"a\\047b\\042c\"");
  EXPECT_EQ(gnuplot_string("x\ny"), "\"x\\012y\"");
  EXPECT_EQ(gnuplot_string("`id`"), "\"\\140id\\140\"");
  EXPECT_EQ(gnuplot_string("a\\b"), "\"a\\134b\"");
  // gnuplot would read "\0462" as one escape: a digit after an escape is escaped too.
  EXPECT_EQ(gnuplot_string("&2&8"), "\"\\046\\062\\0468\"");
  EXPECT_EQ(gnuplot_string("\xe2\x80\x94"), "\"\\342\\200\\224\"");  // UTF-8 bytes, one by one
  EXPECT_EQ(gnuplot_comment("a\nset output 'x'\r"), "a?set output 'x'?");
}

// The real gnuplot reads the literal back as the same text and runs nothing in it.
TEST(Gnuplot, GnuplotReadsTheLiteralBackExactly) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  test::TempDir dir;
  const std::string nasty = "it's \"odd\"\n`touch " + dir.file("pwned") + "` @x $y \\n &2 '1; system('touch " +
                            dir.file("pwned") + "')";
  const std::string script = dir.file("s.gp"), out = dir.file("out.txt");
  std::ofstream(script) << "set print " << gnuplot_string(out) << "\nprint " << gnuplot_string(nasty) << "\n";
  ASSERT_EQ(std::system(("gnuplot " + script + " 2>&1").c_str()), 0);
  EXPECT_EQ(test::read_file(out), nasty + "\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("pwned")));
}

}  // namespace
}  // namespace heed
