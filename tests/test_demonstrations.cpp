// The demonstration file reader (repl/demonstrations.hpp, heed demo FILE): each line a
// sequence or a diagnostic with the file's line and what is wrong; the REPL script keeps the
// line numbers; bytes that are no text give a message, never a crash.
#include <gtest/gtest.h>

#include <string>

#include "repl/demonstrations.hpp"
#include "support/test_support.hpp"

namespace heed::repl {
namespace {

TEST(DemonstrationFile, EachLineIsASequenceOrADiagnosticWithItsLine) {
  const Assembly a = test::builtin("cranfield");
  const std::string text =
      "# logged\n"
      "plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2 plate2\r\n"
      "\n"
      "plate2 plate1 square_peg1 square_peg2 spacer shaft lever round_peg1 round_peg2\n"
      "  the plate, the square pegs, the spacer, the shaft, the lever, the round pegs, the plate\n"
      "plate1 bolt\n"
      "plate1 plate1\n"
      "plate1 shaft";
  const auto f = read_demonstration_file(a, text, "cell.log");
  ASSERT_EQ(f.sequences.size(), 2u);
  EXPECT_EQ(f.sequences[0].line, 2);
  EXPECT_EQ(f.sequences[1].line, 5);
  EXPECT_EQ(f.sequences[0].sequence, f.sequences[1].sequence);
  ASSERT_EQ(f.errors.size(), 4u);
  EXPECT_EQ(format_as(f.errors[0]),
            "cell.log:4:1: this demonstration is refused: it puts plate2 before plate1, and the physics needs plate1 first");
  EXPECT_EQ(format_as(f.errors[1]),
            "cell.log:6:1: not a demonstration: 'bolt' names no part of cranfield (give part ids or names, in order)");
  EXPECT_EQ(format_as(f.errors[2]),
            "cell.log:7:1: not a demonstration: 'plate1' is placed already: a demonstration places every part once");
  EXPECT_EQ(format_as(f.errors[3]),
            "cell.log:8:1: not a demonstration: the demonstration leaves out plate2, round_peg1, round_peg2, square_peg1, "
            "square_peg2, spacer, lever: it must place every part once");
}

TEST(DemonstrationFile, TheScriptKeepsTheFilesLineNumbers) {
  EXPECT_EQ(demonstration_script("# a\n\nplate1 shaft\r\n  lever"), "# a\n\n:show plate1 shaft\n:show lever\n:ask\n");
  EXPECT_EQ(demonstration_script(""), ":ask\n");
}

TEST(DemonstrationFile, BytesThatAreNoTextAreADiagnostic) {
  const Assembly a = test::builtin("cranfield");
  const std::string bytes("\x00\xff\xfe plate1\n\x01,,;;\n", 17);
  const auto f = read_demonstration_file(a, bytes, "bin");
  EXPECT_TRUE(f.sequences.empty());
  ASSERT_EQ(f.errors.size(), 2u);
  EXPECT_EQ(f.errors[0].line, 1);
  EXPECT_EQ(f.errors[1].line, 2);
  for (const auto& e : f.errors) EXPECT_NE(e.message.find("not a demonstration: "), std::string::npos) << e.message;
}

}  // namespace
}  // namespace heed::repl
