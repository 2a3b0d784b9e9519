#include "heed/assembly.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "heed/reserved_words.hpp"
#include "heed/toml_limits.hpp"

#include "support/test_support.hpp"

namespace heed {
namespace {

std::string error_of(std::string_view text) {
  auto a = parse_assembly(text, "bad.toml");
  if (a) return "loaded";
  return format_as(a.error());
}

constexpr std::string_view kTwoParts = R"(
name = "two"
[[part]]
id = "a"
colour = "red"
name = "peg"
[[part]]
id = "b"
colour = "blue"
name = "box"
)";

TEST(Assembly, CranfieldHasThePaperParts) {
  const Assembly a = test::builtin("cranfield");
  ASSERT_EQ(a.size(), 9u);
  const std::vector<std::string> ids = {"plate1", "plate2", "round_peg1", "round_peg2", "square_peg1",
                                        "square_peg2", "shaft", "spacer", "lever"};
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(a.parts[i].id, ids[i]);
  EXPECT_EQ(a.parts[0].colour, "yellow");
  EXPECT_EQ(a.parts[0].name, "faceplate");
  EXPECT_EQ(a.parts[0].plural, "faceplates");
  EXPECT_EQ(a.parts[0].synonyms, (std::vector<std::string>{"side plate", "plate"}));
  EXPECT_EQ(a.parts[7].synonyms, (std::vector<std::string>{"separator"}));
  EXPECT_EQ(a.parts[8].colour, "purple");
  EXPECT_EQ(a.parts[8].synonyms, (std::vector<std::string>{"pendulum"}));
  EXPECT_EQ(a.parts[2].recipe, default_recipe());
  EXPECT_EQ(a.colours(), (std::vector<std::string>{"yellow", "red", "blue", "white", "green", "purple"}));
  // plate1 before 8 others, 8 others before plate2 (plate1-plate2 once), 3 more.
  EXPECT_EQ(a.physical.size(), 8u + 7u + 3u);
  ASSERT_EQ(a.reference.size(), 9u);
  EXPECT_EQ(a.parts[a.reference[3]].id, "spacer");
}

TEST(Assembly, BuiltinsAreTheShippedFiles) {
  for (const auto& name : builtin_assembly_names()) {
    auto file = load_assembly_file(test::source_path("assemblies/" + name + ".toml"));
    ASSERT_TRUE(file) << format_as(file.error());
    const Assembly b = test::builtin(name);
    EXPECT_EQ(to_toml(*file), to_toml(b)) << name;
  }
  EXPECT_EQ(builtin_assembly_names(),
            (std::vector<std::string>{"bookshelf", "control-board", "cranfield-cell", "cranfield", "gearbox", "pyramid",
                                      "shipping-box", "sink-unit", "wheel-hub"}));
}

TEST(Assembly, TomlRoundTrips) {
  const Assembly a = test::builtin("cranfield");
  auto again = parse_assembly(to_toml(a), "again");
  ASSERT_TRUE(again) << format_as(again.error());
  EXPECT_EQ(to_toml(*again), to_toml(a));
  EXPECT_EQ(again->physical, a.physical);
}

TEST(Assembly, GroupsNameSeveralPartsAndRoundTrip) {
  const std::string text = std::string(kTwoParts) + "[[group]]\nname = \"Kit\"\nsynonyms = [\"whole kit\"]\nparts = [\"b\", \"a\"]\n";
  auto a = parse_assembly(text, "g.toml");
  ASSERT_TRUE(a) << format_as(a.error());
  ASSERT_EQ(a->groups.size(), 1u);
  EXPECT_EQ(a->groups[0].name, "kit");
  EXPECT_EQ(a->groups[0].synonyms, std::vector<std::string>{"whole kit"});
  EXPECT_EQ(a->groups[0].parts, (std::vector<PartIndex>{1, 0}));
  auto again = parse_assembly(to_toml(*a), "again");
  ASSERT_TRUE(again) << format_as(again.error());
  EXPECT_EQ(to_toml(*again), to_toml(*a));
  EXPECT_EQ(again->groups[0].parts, a->groups[0].parts);
}

TEST(Assembly, GroupsThatCouldBeReadTwoWaysAreRefused) {
  const std::string two(kTwoParts);
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"peg\"\nparts = [\"a\"]\n"),
            "bad.toml:12:8: the name 'peg' of group 'peg' is also the name of part 'a' (bad.toml:6:8): \"the peg\" could "
            "mean either; choose another name");
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"red\"\nparts = [\"a\"]\n"),
            "bad.toml:12:8: the name 'red' of group 'red' is also the colour of part 'a' (bad.toml:5:10): \"the red\" could "
            "mean either; choose another name");
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"kit\"\nparts = [\"a\"]\n[[group]]\nname = \"set\"\nsynonyms = [\"kit\"]\nparts = [\"b\"]\n"),
            "bad.toml:16:13: the name 'kit' of group 'set' is already a group name (bad.toml:12:8); choose another name");
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"after kit\"\nparts = [\"a\"]\n"),
            "bad.toml:12:8: the name 'after kit' of group 'after kit' uses 'after', a word of the advice grammar: a "
            "sentence could not tell them apart; choose another name");
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"kit\"\nparts = [\"z\"]\n"), "bad.toml:13:10: unknown part id 'z' in group 'kit'");
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"kit\"\nparts = [\"a\", \"a\"]\n"),
            "bad.toml:13:15: part 'a' is listed twice in group 'kit'");
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"kit\"\nparts = []\n"), "bad.toml:13:9: group 'kit' lists no parts");
  EXPECT_EQ(error_of(two + "[[group]]\nname = \"kit\"\n"), "bad.toml:11:1: group 'kit' is missing the field 'parts'");
}

TEST(Assembly, ControlCharactersInStringsRoundTrip) {
  // found by fuzz_assembly: a \r in a description was written back unescaped
  auto a = parse_assembly("description = \"a\\rb\\u007f \\\"q\\\" \\\\\"\n" + std::string(kTwoParts).substr(1), "cr.toml");
  ASSERT_TRUE(a) << format_as(a.error());
  EXPECT_EQ(a->description, "a\rb\x7f \"q\" \\");
  auto again = parse_assembly(to_toml(*a), "again");
  ASSERT_TRUE(again) << format_as(again.error()) << "\n" << to_toml(*a);
  EXPECT_EQ(again->description, a->description);
  EXPECT_NE(to_toml(*a).find("a\\u000Db\\u007F"), std::string::npos) << to_toml(*a);
}

TEST(Assembly, DefaultPluralsFollowEnglish) {
  auto a = parse_assembly(kTwoParts, "two.toml");
  ASSERT_TRUE(a) << format_as(a.error());
  EXPECT_EQ(a->parts[0].plural, "pegs");
  EXPECT_EQ(a->parts[1].plural, "boxes");
  EXPECT_EQ(a->name, "two");
}

TEST(Assembly, ErrorsNameFileLineAndProblem) {
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\n"),
            "bad.toml:1:1: part 'a' is missing the field 'name'");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "[physical]\nprecedence = [[\"a\", \"c\"]]\n"),
            "bad.toml:12:21: unknown part id 'c' in physical.precedence");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"x\"\n"),
            "bad.toml:12:6: duplicate part id 'a' (first declared on line 3)");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "[physical]\nprecedence = [[\"a\", \"b\"], [\"b\", \"a\"]]\n"),
            "bad.toml:12:27: physical precedence 'b' before 'a' closes a cycle: 'a' must already come before 'b'");
  EXPECT_EQ(error_of("name = \"x\"\n"), "bad.toml: the assembly has no parts (expected [[part]] tables)");
  EXPECT_EQ(error_of("name = \"x\n"), "bad.toml:1:10: Error while parsing string: unescaped control characters other than TAB (U+0009) are "
            "explicitly prohibited");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "colur = 1\n"),
            "bad.toml:11:1: unknown key 'colur' in a [[part]] (expected one of 'id', 'colour', 'color', 'name', "
            "'plural', 'synonyms', 'recipe', 'tool', 'feeder', 'failure')");
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"x\"\nrecipe = [\"grasp\", \"fly\"]\n"),
            "bad.toml:5:20: unknown action 'fly' in the recipe of part 'a' (expected grasp, transport, position, "
            "assemble or release)");
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"x\"\nrecipe = [\"transport\", \"release\"]\n"),
            "bad.toml:5:10: the recipe of part 'a' cannot be executed: transport is not possible while not holding "
            "the part");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "reference = [\"a\"]\n"),
            "bad.toml:11:1: unknown key 'reference' in a [[part]] (expected one of 'id', 'colour', 'color', "
            "'name', 'plural', 'synonyms', 'recipe', 'tool', 'feeder', 'failure')");
  EXPECT_EQ(error_of("reference = [\"a\"]\n" + std::string(kTwoParts)),
            "bad.toml:1:13: the reference sequence lists 1 of the 2 parts; it must list every part once");
  EXPECT_EQ(error_of("[[part]]\nid = \"A b\"\ncolour = \"red\"\nname = \"x\"\n"),
            "bad.toml:2:6: invalid part id 'A b': use lower-case letters, digits and '_', not starting with a digit");
}

TEST(Assembly, TheReasonsAreTheRightOnes) {
  // The documented field name, and first/last said as such, not as a
  // cycle through a relation the file never wrote.
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\nname = \"x\"\n"), "bad.toml:1:1: part 'a' is missing the field 'colour'");
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\ncolor = \"blue\"\nname = \"x\"\n"),
            "bad.toml:4:9: part 'a' has both 'colour' and 'color': give one of them");
  EXPECT_EQ(parse_assembly("[[part]]\nid = \"a\"\ncolor = \"Red\"\nname = \"x\"\n", "us.toml")->parts[0].colour, "red");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "[physical]\nfirst = \"a\"\nlast = [\"a\"]\n"),
            "bad.toml:13:9: part 'a' is in physical.last and in physical.first (bad.toml:12:9): a part cannot be both "
            "first and last");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "[physical]\nfirst = [\"a\", \"b\"]\n"),
            "bad.toml:12:15: physical.first lists 'b' after 'a' (bad.toml:12:10): only one part can come before every "
            "other part; use physical.precedence for the rest");
  EXPECT_EQ(error_of(std::string(kTwoParts) + "[physical]\nlast = [\"b\", \"a\"]\n"),
            "bad.toml:12:14: physical.last lists 'a' after 'b' (bad.toml:12:9): only one part can come after every "
            "other part; use physical.precedence for the rest");
  // A one-part assembly may call its part both.
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"x\"\n[physical]\nfirst = \"a\"\nlast = \"a\"\n"),
            "loaded");
}

/// kTwoParts with `extra` lines added to part b (line 12 on).
std::string two_parts_and(std::string_view extra_b) { return std::string(kTwoParts) + std::string(extra_b); }

TEST(Assembly, AmbiguousVocabularyIsRefusedNamingBothUses) {
  // Such files once loaded, and "the shaft before the peg" became a part before itself.
  EXPECT_EQ(error_of(two_parts_and("synonyms = [\"crate\", \"peg\"]\n")),
            "bad.toml:11:22: the synonym 'peg' of part 'b' is also the name of part 'a' (bad.toml:6:8): \"the peg\" "
            "could mean either; choose another synonym");
  EXPECT_EQ(error_of(two_parts_and("plural = \"peg\"\n")),
            "bad.toml:11:10: the plural 'peg' of part 'b' is also the name of part 'a' (bad.toml:6:8): \"the peg\" "
            "could mean either; choose another plural");
  EXPECT_EQ(error_of(two_parts_and("[[part]]\nid = \"c\"\ncolour = \"box\"\nname = \"lid\"\n")),
            "bad.toml:13:10: the colour 'box' of part 'c' is also the name of part 'b' (bad.toml:10:8): \"the box\" "
            "could mean either; choose another colour");
  EXPECT_EQ(error_of(two_parts_and("[[part]]\nid = \"c\"\ncolour = \"green\"\nname = \"pegs\"\n")),
            "bad.toml:14:8: the name 'pegs' of part 'c' is also the plural (made from the name) of part 'a' "
            "(bad.toml:6:8): \"the pegs\" could mean either; choose another name");
  // Grammar words, in any of the four places.
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"before\"\nname = \"x\"\n"),
            "bad.toml:3:10: the colour 'before' of part 'a' uses 'before', a word of the advice grammar (as in \"the red "
            "pegs before the shaft\" or \"start with the lever\"): a sentence could not tell them apart; choose another "
            "colour");
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"last plate\"\n"),
            "bad.toml:4:8: the name 'last plate' of part 'a' uses 'last', a word of the advice grammar (as in \"the red "
            "pegs before the shaft\" or \"start with the lever\"): a sentence could not tell them apart; choose another "
            "name");
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"x\"\nsynonyms = [\"y\", \"then\"]\n"),
            "bad.toml:5:18: the synonym 'then' of part 'a' uses 'then', a word of the advice grammar (as in \"the red "
            "pegs before the shaft\" or \"start with the lever\"): a sentence could not tell them apart; choose another "
            "synonym");
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"x\"\nplural = \"xs or ys\"\n"),
            "bad.toml:5:10: the plural 'xs or ys' of part 'a' uses 'or', a word of the advice grammar (as in \"the red "
            "pegs before the shaft\" or \"start with the lever\"): a sentence could not tell them apart; choose another "
            "plural");
  for (std::string_view w : kReservedWords) {
    const std::string file = fmt::format("[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"{} peg\"\n", w);
    EXPECT_NE(error_of(file).find(fmt::format("uses '{}', a word of the advice grammar", w)), std::string::npos) << w;
  }
}

TEST(Assembly, SharedWordsThatAreNotAmbiguousStillLoad) {
  // Two kinds may share a synonym (it names both, as "peg" names round and square pegs);
  // parts of one kind share everything; a part may list its own name as a synonym.
  EXPECT_EQ(error_of(two_parts_and("synonyms = [\"thing\"]\n[[part]]\nid = \"c\"\ncolour = \"red\"\nname = \"lid\"\n"
                                   "synonyms = [\"thing\", \"lid\"]\n[[part]]\nid = \"d\"\ncolour = \"blue\"\n"
                                   "name = \"peg\"\n")),
            "loaded");
  // Words that only contain a grammar word are fine: "orange" holds "or", "another" holds "not".
  EXPECT_EQ(error_of("[[part]]\nid = \"a\"\ncolour = \"orange\"\nname = \"another bolt\"\n"), "loaded");
  for (const auto& name : builtin_assembly_names()) EXPECT_TRUE(load_assembly(name)) << name;
}

TEST(Assembly, MissingFileAndUnknownBuiltin) {
  auto a = load_assembly("/nonexistent/x.toml");
  ASSERT_FALSE(a);
  EXPECT_EQ(format_as(a.error()),
            "/nonexistent/x.toml: no such file, and not a built-in assembly (built-ins: bookshelf, control-board, "
            "cranfield-cell, cranfield, gearbox, pyramid, shipping-box, sink-unit, wheel-hub)");
  auto d = load_assembly_file("/");
  ASSERT_FALSE(d);
  EXPECT_EQ(format_as(d.error()), "/: is a directory, not an assembly file");
}

TEST(Assembly, BinaryGarbageIsAnErrorNotACrash) {
  std::string junk;
  for (int i = 0; i < 256; ++i) junk.push_back(static_cast<char>(i));
  auto a = parse_assembly(junk, "junk");
  EXPECT_FALSE(a);
}

TEST(Actions, NamesAndPreconditions) {
  EXPECT_EQ(parse_action("Grasp"), Action::Grasp);
  EXPECT_EQ(parse_action("RELEASE"), Action::Release);
  EXPECT_FALSE(parse_action("fly"));
  EXPECT_TRUE(action_allowed(Action::Grasp, false));
  EXPECT_FALSE(action_allowed(Action::Grasp, true));
  EXPECT_FALSE(action_allowed(Action::Transport, false));
  EXPECT_FALSE(action_allowed(Action::Release, false));
  EXPECT_TRUE(action_allowed(Action::Position, false));
  EXPECT_TRUE(action_allowed(Action::Assemble, true));
}


TEST(Assembly, CranfieldCellHasCosts) {
  const Assembly a = test::builtin("cranfield-cell");
  const Assembly plain = test::builtin("cranfield");
  ASSERT_EQ(a.size(), plain.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.parts[i].id, plain.parts[i].id);
  EXPECT_EQ(a.physical, plain.physical);
  EXPECT_EQ(a.reference, plain.reference);
  ASSERT_TRUE(a.costs.present);
  EXPECT_FALSE(plain.costs.present);
  EXPECT_EQ(a.costs.duration[static_cast<std::size_t>(Action::Assemble)], 2.5);
  EXPECT_EQ(a.costs.tool_change, 6.0);
  EXPECT_EQ(a.costs.speed, 0.5);
  ASSERT_EQ(a.costs.parts.size(), 9u);
  const auto lever = *a.find("lever");
  EXPECT_EQ(a.costs.tools[a.costs.parts[lever].tool], "flat_fingers");
  EXPECT_EQ(a.costs.parts[lever].feeder, (std::array<double, 2>{-0.5, 0.0}));
  EXPECT_EQ(a.costs.parts[lever].failure, 0.1);
  EXPECT_EQ(a.costs.parts[*a.find("shaft")].failure, 0.0);
}

TEST(Assembly, CostsSurviveTheRoundTrip) {
  const Assembly a = test::builtin("cranfield-cell");
  auto b = parse_assembly(to_toml(a), "again.toml");
  ASSERT_TRUE(b) << format_as(b.error());
  EXPECT_EQ(b->costs.duration, a.costs.duration);
  EXPECT_EQ(b->costs.tool_change, a.costs.tool_change);
  EXPECT_EQ(b->costs.speed, a.costs.speed);
  EXPECT_EQ(b->costs.home, a.costs.home);
  ASSERT_EQ(b->costs.parts.size(), a.costs.parts.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b->costs.tools[b->costs.parts[i].tool], a.costs.tools[a.costs.parts[i].tool]);
    EXPECT_EQ(b->costs.parts[i].feeder, a.costs.parts[i].feeder);
    EXPECT_EQ(b->costs.parts[i].failure, a.costs.parts[i].failure);
  }
  // Without costs the text has no [costs] table.
  EXPECT_EQ(to_toml(test::builtin("cranfield")).find("[costs]"), std::string::npos);
}

TEST(Assembly, BadCostsAreRefusedWithTheirPlace) {
  const std::string parts = std::string(kTwoParts);
  EXPECT_EQ(error_of(parts + "tool = \"x\"\n"),
            "bad.toml:11:8: part 'b' has 'tool', but the assembly has no [costs] table (durations, tool_change, speed): "
            "add one to give the part costs");
  EXPECT_EQ(error_of(parts + "failure = 0.95\n[costs]\n"),
            "bad.toml:11:11: the failure probability of part 'b' must be between 0 and 0.9: 0.95");
  EXPECT_EQ(error_of(parts + "[costs]\ntool_chnage = 3\n"),
            "bad.toml:12:1: unknown key 'tool_chnage' in [costs] (expected one of 'durations', 'tool_change', 'speed', "
            "'home', 'noise')");
  EXPECT_EQ(error_of(parts + "[costs]\ndurations = { grasp = -1 }\n"),
            "bad.toml:12:23: costs.durations.grasp (seconds) must be between 0 and 3600: -1");
  EXPECT_EQ(error_of(parts + "feeder = [1]\n[costs]\n"), "bad.toml:11:10: the feeder of part 'b' must be a position [x, y] in metres");
  EXPECT_EQ(error_of(parts + "[costs]\nspeed = \"fast\"\n"), "bad.toml:12:9: costs.speed (metres per second) must be a number");
}

/// `n` dotted components: "a.a.a...".
std::string dotted_key(std::size_t n) {
  std::string k = "a";
  for (std::size_t i = 1; i < n; ++i) k += ".a";
  return k;
}

TEST(Assembly, TwoHundredThousandSynonymsLoadAndTheirClashesAreFound) {
  // Issue 25, item 11: the vocabulary check compared every use with every earlier one (44 s for
  // 200,000 synonyms); now linear (VocabularyIndex.*). What loads is all there, and a clash
  // after them still names the first use it clashes with.
  std::string syns;
  for (int i = 0; i < 200'000; ++i) syns += fmt::format("{}\"w{}{}\"", i == 0 ? "" : ", ", static_cast<char>('a' + i % 26), i);
  std::string text = "[[part]]\nid = \"a\"\ncolour = \"red\"\nname = \"peg\"\nsynonyms = [" + syns + "]\n";
  text += "[[part]]\nid = \"b\"\ncolour = \"blue\"\nname = \"bolt\"\nsynonyms = [" + syns + "]\n";
  auto a = parse_assembly(text, "many.toml");
  ASSERT_TRUE(a) << format_as(a.error());
  ASSERT_EQ(a->parts[1].synonyms.size(), 200'000U);
  EXPECT_EQ(a->parts[1].synonyms.back(), "wh199999");
  auto clash = parse_assembly(text + "[[part]]\nid = \"c\"\ncolour = \"wb1\"\nname = \"nut\"\n", "many.toml");
  ASSERT_FALSE(clash);
  const std::string want = "many.toml:13:10: the colour 'wb1' of part 'c' is also the synonym of part 'a' (many.toml:5:20)";
  EXPECT_EQ(format_as(clash.error()).substr(0, want.size()), want);
}

TEST(TomlLimits, AKeyOfManyDottedComponentsIsRefusedBeforeTomlReadsIt) {
  // 40,000 components made toml++ recurse about 30,000 frames deep: a crash (issue 25, item 3).
  const std::string deep = "name = \"x\"\n  " + dotted_key(40'000) + " = 1\n";
  EXPECT_EQ(error_of(deep), fmt::format("bad.toml:2:3: a dotted key of more than {} components (an assembly file needs at "
                                        "most 2, as in costs.durations): heed does not read it",
                                        kMaxTomlKeyComponents));
  // The same in a table header, an array of tables and an inline table, and spaced out.
  EXPECT_EQ(error_of("[" + dotted_key(40'000) + "]\n").substr(0, 13), "bad.toml:1:2:");
  EXPECT_EQ(error_of("[[" + dotted_key(40'000) + "]]\n").substr(0, 13), "bad.toml:1:3:");
  EXPECT_EQ(error_of("x = { y = 1, " + dotted_key(40'000) + " = 2 }\n").substr(0, 14), "bad.toml:1:14:");
  std::string spaced = "a";
  for (int i = 0; i < 100; ++i) spaced += " . \"q.q\"";
  EXPECT_EQ(error_of(spaced + " = 1\n").substr(0, 13), "bad.toml:1:1:");
  // At the limit the key reaches toml++ and the loader, which says what is wrong with it.
  EXPECT_EQ(error_of(dotted_key(kMaxTomlKeyComponents) + " = 1\n").substr(0, 35), "bad.toml:1:1: unknown key 'a' in th");
  EXPECT_NE(error_of(dotted_key(kMaxTomlKeyComponents + 1) + " = 1\n").find("dotted key of more than"), std::string::npos);
}

TEST(TomlLimits, NestingDeeperThanTheLimitIsRefused) {
  const std::size_t n = kMaxTomlNesting + 1;
  const std::string arrays = "x = " + std::string(n, '[') + std::string(n, ']') + "\n";
  EXPECT_EQ(error_of(arrays), fmt::format("bad.toml:1:{}: arrays and inline tables nested more than {} deep (an assembly "
                                          "file needs at most 2, as in physical.precedence): heed does not read them",
                                          4 + n, kMaxTomlNesting));
  std::string tables = "x = ";
  for (std::size_t i = 0; i < n; ++i) tables += "{ y = ";
  tables += "1";
  for (std::size_t i = 0; i < n; ++i) tables += " }";
  EXPECT_NE(error_of(tables + "\n").find("nested more than"), std::string::npos);
  // A deep nesting spread over lines (arrays may span lines) is one nesting.
  std::string lines = "x = ";
  for (std::size_t i = 0; i < n; ++i) lines += "[\n";
  EXPECT_EQ(error_of(lines).substr(0, 14), fmt::format("bad.toml:{}:1:", n));
  // At the limit, toml++ reads it and the loader says what is wrong.
  const std::size_t m = kMaxTomlNesting;
  EXPECT_EQ(error_of("x = " + std::string(m, '[') + std::string(m, ']') + "\n").substr(0, 29), "bad.toml:1:1: unknown key 'x'");
}

TEST(TomlLimits, TheDeepestTablesTheLimitsAllowAreReadWithoutACrash) {
  // A header of the most components, then inline tables nested as deep as allowed, each under
  // a key of the most components: about 1,100 levels of tables, which toml++ builds and frees.
  const std::string key = dotted_key(kMaxTomlKeyComponents);
  std::string text = "[" + key + "]\n" + key + " = ";
  for (std::size_t i = 0; i < kMaxTomlNesting; ++i) text += "{ " + key + " = ";
  text += "1";
  for (std::size_t i = 0; i < kMaxTomlNesting; ++i) text += " }";
  EXPECT_FALSE(check_toml_limits(text, "deep.toml"));
  EXPECT_EQ(error_of(text + "\n").substr(0, 29), "bad.toml:1:2: unknown key 'a'");
}

TEST(TomlLimits, StringsAndCommentsAreNotKeysOrNesting) {
  // Dots and brackets inside strings (multi-line ones closed by four or five quotes too) and
  // comments are text.
  const std::string dots = dotted_key(200), brackets(200, '[');
  std::string text = "name = \"\"\"\n" + dots + brackets + "\\\"\"\"\"\"  # " + dots + brackets + "\n";
  text += "description = '''" + dots + brackets + "'''''\n";
  text += "# " + brackets + "\n";
  text += std::string(kTwoParts.substr(kTwoParts.find("[[part]]")));
  text += "synonyms = ['stud', \"bolt\"]  # " + dots + "\n";
  auto a = parse_assembly(text, "ok.toml");
  ASSERT_TRUE(a) << format_as(a.error());
  EXPECT_EQ(a->name, dots + brackets + "\"\"");
  EXPECT_EQ(a->description, dots + brackets + "''");
  // A multi-line string closed by five quotes ends there: what follows is read again.
  EXPECT_NE(error_of("x = [\"\"\"q\"\"\"\"\", { " + dotted_key(100) + " = 1 }]\n").find("dotted key of more than"),
            std::string::npos);
  // An escaped quote does not end a basic string; a line break ends a broken one.
  EXPECT_NE(error_of("x = \"\\\" " + dotted_key(100) + "\"\n" + dotted_key(100) + " = 1\n").find("bad.toml:2:1: a dotted"),
            std::string::npos);
  EXPECT_NE(error_of("x = \"open\n" + dotted_key(100) + " = 1\n").find("bad.toml:2:1: a dotted"), std::string::npos);
}

TEST(TomlLimits, TheScannerReportsColumnsInCharacters) {
  // Columns count characters (as toml++'s do), not bytes: "é" is one column.
  auto d = check_toml_limits("x = 1\ny = [\"é\", " + std::string(kMaxTomlNesting + 1, '['), "f.toml");
  ASSERT_TRUE(d);
  EXPECT_EQ(format_as(*d).substr(0, 12), fmt::format("f.toml:2:{}:", 10 + kMaxTomlNesting));
  EXPECT_FALSE(check_toml_limits("x = \"é\" \ny = [[]]", "f.toml"));
}

}  // namespace
}  // namespace heed
