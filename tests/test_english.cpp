// The English lexicon (grammar/english.hpp): what WordNet and Hunspell say of a word, and
// WordNet's morphology, on words whose answers are known.
#include "grammar/english.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace heed::grammar::english {
namespace {

TEST(English, ListsWordNetsLemmasWithTheirPartsOfSpeech) {
  EXPECT_GT(size(), 100000u);
  EXPECT_TRUE(flags_of("spring") & kNoun);
  EXPECT_TRUE(flags_of("spring") & kVerb);
  EXPECT_TRUE(flags_of("tiny") & kAdjective);
  EXPECT_FALSE(flags_of("tiny") & kNoun);
  EXPECT_TRUE(flags_of("immediately") & kAdverb);
  EXPECT_EQ(flags_of("xqzvt"), 0);
  EXPECT_EQ(flags_of(""), 0);
}

TEST(English, KnowsColoursFromWordNetsHyponymsOfColor) {
  for (const char* c : {"magenta", "red", "grey", "gray", "navy", "turquoise", "beige"}) EXPECT_TRUE(flags_of(c) & kColour) << c;
  for (const char* w : {"spring", "brass", "oak", "washer", "lever"}) EXPECT_FALSE(flags_of(w) & kColour) << w;
}

TEST(English, TakesFunctionWordsAndSlangFromHunspell) {
  for (const char* w : {"hey", "gonna", "wanna", "sorta"}) {
    EXPECT_TRUE(classify(w) & kOther) << w;
    EXPECT_TRUE(classify(w) & kCommon) << w;
  }
}

TEST(English, UndoesInflectionsAsMorphyDoes) {
  EXPECT_EQ(bases("went", kVerb), std::vector<std::string>{"go"});         // verb.exc
  EXPECT_EQ(bases("fitted", kVerb), std::vector<std::string>{"fit"});
  EXPECT_EQ(bases("placing", kVerb), std::vector<std::string>{"place"});   // ing -> e
  EXPECT_EQ(bases("snapping", kVerb), std::vector<std::string>{"snap"});   // a doubled consonant
  EXPECT_EQ(bases("boxes", kNoun), std::vector<std::string>{"box"});
  EXPECT_EQ(bases("washers", kNoun), std::vector<std::string>{"washer"});
  EXPECT_TRUE(bases("xqzvts", kNoun).empty());
  EXPECT_TRUE(classify("tightening") & kVerb);
  EXPECT_TRUE(classify("thicker") & kAdjective);
}

TEST(English, TellsNounsThatNameThingsFromOthers) {
  EXPECT_TRUE(classify("washer") & kThing);
  EXPECT_TRUE(classify("spring") & kThing);
  EXPECT_TRUE(classify("packets") & kThing);  // through its singular
  EXPECT_FALSE(classify("customer") & kThing);  // noun.person only
  EXPECT_FALSE(classify("foreman") & kThing);
  EXPECT_TRUE(classify("leaflet") & kThing);  // printed matter may be a part
  EXPECT_TRUE(classify("customer") & kNoun);
}

TEST(English, TellsCommonWordsFromRareOnes) {
  EXPECT_TRUE(classify("spring") & kCommon);
  EXPECT_FALSE(classify("mater") & kCommon);  // rare: may still be a typo of "matter"
}

}  // namespace
}  // namespace heed::grammar::english
