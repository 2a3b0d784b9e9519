// The plain-English echo (grammar/paraphrase.cpp).
#include <gtest/gtest.h>

#include "grammar/translator.hpp"
#include "support/test_support.hpp"

namespace heed {
namespace {

TEST(Paraphrase, NamesKindsTheWayAWorkerSaysThem) {
  const Assembly a = test::builtin("cranfield");
  auto set = [](std::initializer_list<int> xs) {
    PartSet s;
    for (int x : xs) s.insert(static_cast<std::size_t>(x));
    return s;
  };
  EXPECT_EQ(name_parts(a, set({6})), "the white shaft");
  EXPECT_EQ(name_parts(a, set({4, 5})), "both blue square pegs");
  EXPECT_EQ(name_parts(a, set({0})), "one yellow faceplate (plate1)");
  EXPECT_EQ(name_parts(a, set({2, 3, 6})), "both red round pegs and the white shaft");
  EXPECT_EQ(name_parts(a, a.all()), "every part");
  const Assembly g = test::builtin("gearbox");
  EXPECT_EQ(name_parts(g, set({8, 9, 10, 11})), "all four black bolts");
  EXPECT_EQ(name_parts(g, set({8, 9})), "two black bolts (bolt1, bolt2)");
}

TEST(Paraphrase, SaysFirstAndLastForSetsThatSplitTheAssembly) {
  const Assembly a = test::builtin("cranfield");
  PartSet pegs;
  pegs.insert(4);
  pegs.insert(5);
  EXPECT_EQ(paraphrase(a, {Before{6, 8}, First{0}}), "the white shaft before the purple lever; one yellow faceplate (plate1) first");
  EXPECT_EQ(paraphrase(a, {SetBefore{pegs, a.all() - pegs}}), "both blue square pegs first");
  EXPECT_EQ(paraphrase(a, {Last{1}}, true), "preferably one yellow faceplate (plate2) last");
  EXPECT_EQ(paraphrase(a, {}), "nothing new: no order between parts");
}

}  // namespace
}  // namespace heed
