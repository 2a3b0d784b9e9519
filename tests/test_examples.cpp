// :help's example sentences, built from the loaded assembly's own words.
#include "repl/examples.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "heed/generate.hpp"
#include "support/test_support.hpp"

namespace heed::repl {
namespace {

/// Every word of the assembly's vocabulary (colours, names, plurals, synonyms).
std::set<std::string> vocabulary(const Assembly& a) {
  std::set<std::string> w;
  auto add = [&](const std::string& phrase) {
    std::istringstream in(phrase);
    for (std::string x; in >> x;) w.insert(x);
  };
  for (const auto& p : a.parts) {
    add(p.colour);
    add(p.name);
    add(p.plural);
    for (const auto& s : p.synonyms) add(s);
  }
  return w;
}

/// The words of the examples that are not grammar words.
std::set<std::string> content_words(const std::vector<std::string>& examples) {
  static const std::set<std::string> grammar = {"the", "a", "before", "start", "with", "last", "don't", "place",
                                                "preferably", "put"};
  std::set<std::string> w;
  for (const auto& e : examples) {
    std::istringstream in(e);
    for (std::string x; in >> x;) {
      if (x.back() == '.') x.pop_back();
      for (auto& c : x) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (!grammar.contains(x)) w.insert(x);
    }
  }
  return w;
}

/// Checks what every assembly's examples must be: 3 to 5, distinct, each accepted on an
/// empty knowledge base (understood and physically possible), in the assembly's own words.
void expect_usable(const Assembly& a, const std::vector<std::string>& examples) {
  EXPECT_GE(examples.size(), 3u) << a.name;
  EXPECT_LE(examples.size(), 5u) << a.name;
  EXPECT_EQ(std::set<std::string>(examples.begin(), examples.end()).size(), examples.size());
  const Translator t(a);
  for (const auto& e : examples) {
    KnowledgeBase kb(a);
    const AdviceOutcome o = give_advice(t, kb, e);
    EXPECT_TRUE(o.ok()) << a.name << ": " << e << "\n" << o.message();
  }
  const auto own = vocabulary(a);
  for (const auto& w : content_words(examples)) EXPECT_TRUE(own.contains(w)) << a.name << ": '" << w << "'";
}

TEST(Examples, CranfieldInItsOwnWords) {
  const Assembly a = test::builtin("cranfield");
  const auto ex = example_sentences(a, Translator(a));
  expect_usable(a, ex);
  EXPECT_EQ(ex, (std::vector<std::string>{"The red round pegs before the shaft.", "Start with a yellow faceplate.", "The faceplate last.",
                                            "Don't place the lever before the spacer.", "Preferably put the shaft before the spacer."}));
}

TEST(Examples, PyramidHasNoCranfieldWords) {
  const Assembly a = test::builtin("pyramid");
  const auto ex = example_sentences(a, Translator(a));
  expect_usable(a, ex);
  for (const char* cranfield : {"shaft", "peg", "pegs", "faceplate", "lever", "spacer", "yellow faceplate"})
    for (const auto& e : ex) EXPECT_EQ(e.find(cranfield), std::string::npos) << e;
  EXPECT_EQ(ex, (std::vector<std::string>{"The red blocks before the blue blocks.", "Start with a red block.", "The yellow block last.",
                                            "Don't place the red block before the blue block.",
                                            "Preferably put the blue block before the red block."}));
}

TEST(Examples, AGeneratedAssembly) {
  auto g = generate_assembly({.parts = 12, .kinds = 4, .seed = 3});
  ASSERT_TRUE(g) << format_as(g.error());
  const auto ex = example_sentences(*g, Translator(*g));
  expect_usable(*g, ex);
  EXPECT_EQ(ex, (std::vector<std::string>{"The red pegs before the shaft.", "Start with a red peg.", "The gear last.",
                                            "Don't place the gear before the shaft.", "Preferably put the shaft before the peg."}));
}

TEST(Examples, ALargeGeneratedAssemblyStaysQuickAndUsable) {
  auto g = generate_assembly({.parts = 128, .kinds = 40, .seed = 9});
  ASSERT_TRUE(g) << format_as(g.error());
  expect_usable(*g, example_sentences(*g, Translator(*g)));
}

TEST(Examples, HelpTextGolden) {
  for (const std::string name : {"cranfield", "pyramid"}) {
    const Assembly a = test::builtin(name);
    test::expect_golden("help_examples_" + name + ".txt", help_text(a, Translator(a)));
  }
}

}  // namespace
}  // namespace heed::repl
