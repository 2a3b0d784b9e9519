// freedom_statement() (grammar/freedom.cpp): a line that only leaves an order free, read as the
// grammar's freedom of the parts it names.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "grammar/freedom.hpp"
#include "grammar/front.hpp"
#include "support/test_support.hpp"

namespace heed::grammar {
namespace {

/// What freedom_statement() makes of a sentence on a built-in assembly: its text, or "-" for
/// nothing.
std::string freedom(const std::string& assembly, const std::string& sentence) {
  const Assembly a = test::builtin(assembly);
  const Vocabulary v = make_vocabulary(a);
  auto n = normalise(sentence, v);
  if (!n) return "error: " + n.error().message;
  const auto f = freedom_statement(*n, v);
  return f ? f->text : "-";
}

TEST(Freedom, NamesThePartsLeftFree) {
  EXPECT_EQ(freedom("wheel-hub", "For the nuts I have no preference, take them how you want."), "the nuts anyorder");
  EXPECT_EQ(freedom("bookshelf", "the two identical shelf boards, order between them doesn't matter"),
            "the two shelves anyorder");
  EXPECT_EQ(freedom("bookshelf", "the dowels and the cams, doesn't matter to me"), "the dowels and the cams anyorder");
}

TEST(Freedom, BeforeOrAfterIsAFreedomOfBoth) {
  EXPECT_EQ(freedom("sink-unit", "Whether the U bend comes before the tap or after it, not important."),
            "the bend and the tap anyorder");
  EXPECT_EQ(freedom("bookshelf", "the top can go on before the shelves or after, idc"), "the top and the shelves anyorder");
  EXPECT_EQ(freedom("shipping-box", "I don't care whether the paperwork goes before or after the accessories"),
            "the paperwork and the accessories anyorder");
}

TEST(Freedom, NoPartNamedIsTheOrderLeftFree) {
  EXPECT_EQ(freedom("cranfield", "it doesn't matter, honestly"), "anyorder");
  EXPECT_EQ(freedom("wheel-hub", "Either is fine, they're identical."), "anyorder");
}

TEST(Freedom, ALineThatOrdersNegatesOrOffersAChoiceIsNone) {
  EXPECT_EQ(freedom("gearbox", "Plug doesn't matter, just not before the housing, obviously."), "-");
  EXPECT_EQ(freedom("sink-unit", "Pipe you can keep anywhere after the trap, I am not bothered."), "-");
  EXPECT_EQ(freedom("cranfield", "the shaft first, the rest in any order"), "-");
  EXPECT_EQ(freedom("cranfield", "the shaft or the lever, I don't mind"), "-");
  EXPECT_EQ(freedom("cranfield", "the shaft before the lever"), "-");  // no freedom word at all
}

}  // namespace
}  // namespace heed::grammar
