// The REPL's command table (repl/commands.hpp): it drives dispatch, :help and Tab completion.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <string>
#include <vector>

#include "grammar/translator.hpp"
#include "repl/commands.hpp"
#include "repl/session.hpp"

namespace heed::repl {
namespace {

TEST(Commands, HelpListsEveryCommandOfTheTableWithItsHelpLine) {
  const std::string help = commands_help();
  ASSERT_EQ(commands().size(), 17u);
  for (const Command& c : commands()) {
    EXPECT_NE(help.find(std::string(c.usage)), std::string::npos) << c.name;
    EXPECT_NE(help.find(std::string(c.help)), std::string::npos) << c.name;
  }
  // Two to a line where they fit, one otherwise: the layout of the manual.
  EXPECT_NE(help.find("  :help             this text               :plan          the greedy plan, with its actions\n"),
            std::string::npos)
      << help;
  EXPECT_NE(help.find("\n  :save FILE        copy the session (advice and learned values) into a new file\n"),
            std::string::npos)
      << help;
}

TEST(Commands, NamesAndAliasesFindTheirCommand) {
  ASSERT_NE(find_command("help"), nullptr);
  EXPECT_EQ(find_command("?"), find_command("help"));
  EXPECT_EQ(find_command("h"), find_command("help"));
  EXPECT_EQ(find_command("exit"), find_command("quit"));
  EXPECT_EQ(find_command("q")->name, "quit");
  EXPECT_EQ(find_command("forget")->takes, Takes::Required);
  EXPECT_EQ(find_command("reset")->takes, Takes::Nothing);
  EXPECT_EQ(find_command(""), nullptr);
  EXPECT_EQ(find_command("plans"), nullptr);
}

TEST(Commands, AnUnknownCommandIsRefusedWithTheClosestName) {
  EXPECT_EQ(unknown_command("plna"), "unknown command ':plna' (did you mean ':plan'? :help lists the commands)");
  EXPECT_EQ(unknown_command("stauts"), "unknown command ':stauts' (did you mean ':status'? :help lists the commands)");
  EXPECT_EQ(unknown_command("nonsense"), "unknown command ':nonsense' (:help lists the commands)");
}

TEST(Commands, TabCompletesCommandNamesAndTheGrammarsAndAssemblysWords) {
  const Assembly a = *load_assembly("cranfield");
  const Translator t(a);
  const auto words = completion_words(a, t);
  EXPECT_TRUE(std::is_sorted(words.begin(), words.end()));
  EXPECT_EQ(complete(words, ":pl"), std::vector<std::string>{":plan"});
  EXPECT_EQ(complete(words, ":fo"), std::vector<std::string>{":forget"});
  EXPECT_EQ(complete(words, ":e"), std::vector<std::string>{":exit"});
  EXPECT_EQ(complete(words, "yel"), std::vector<std::string>{"yellow"});       // a colour of the assembly
  EXPECT_EQ(complete(words, "facep"), (std::vector<std::string>{"faceplate", "faceplates"}));  // a part name
  EXPECT_EQ(complete(words, "round_p"), (std::vector<std::string>{"round_peg1", "round_peg2"}));  // ids, for :why
  EXPECT_EQ(complete(words, "prefera"), std::vector<std::string>{"preferably"});  // the grammar's lexicon
  EXPECT_EQ(complete(words, "zzz"), std::vector<std::string>{});
  // Every command name and alias completes.
  for (const Command& c : commands()) {
    EXPECT_EQ(complete(words, fmt::format(":{}", c.name)).front(), fmt::format(":{}", c.name));
    for (std::string_view alias : c.aliases) {
      if (alias.empty()) continue;
      EXPECT_EQ(complete(words, fmt::format(":{}", alias)).front(), fmt::format(":{}", alias));
    }
  }
  // And every word the grammar reads, from its own list rather than a copy.
  for (const auto& w : t.known_words()) EXPECT_EQ(complete(words, w).front(), w);
}

// Issue 26, item 9: after ":why " Tab offered every word of the grammar (996); it offers the
// parts: their ids, and the names only one part has. :why takes those in any case.
TEST(Commands, WhyCompletesPartsOnly) {
  const Assembly a = *load_assembly("cranfield");
  const Translator t(a);
  const auto words = completion_words(a, t);
  const auto parts = part_words(a);
  EXPECT_EQ(complete_in_line(words, parts, ":why ", "le"), std::vector<std::string>{"lever"});
  EXPECT_EQ(complete_in_line(words, parts, ":why ", "s"),
            (std::vector<std::string>{"separator", "shaft", "spacer", "square_peg1", "square_peg2"}));  // a synonym too
  EXPECT_EQ(complete_in_line(words, parts, ":why ", "pe"), std::vector<std::string>{"pendulum"})
      << "the lever's synonym; 'peg' names four parts";
  EXPECT_EQ(complete_in_line(words, parts, ":why ", "").size(), parts.size());
  EXPECT_EQ(complete_in_line(words, parts, "", "prefera"), std::vector<std::string>{"preferably"});
  EXPECT_EQ(complete_in_line(words, parts, "the ", "le"), complete(words, "le"));
  EXPECT_EQ(part_named(a, "lever"), a.find("lever"));
  EXPECT_EQ(part_named(a, "the Lever"), a.find("lever"));
  EXPECT_EQ(part_named(a, "ROUND_PEG1"), a.find("round_peg1"));
  EXPECT_EQ(part_named(a, "the purple lever"), a.find("lever"));
  EXPECT_EQ(part_named(a, "peg"), std::nullopt) << "four parts are pegs";
}

TEST(Commands, SessionDispatchesThroughTheTable) {
  ReplOptions o;
  auto s = Session::create(o, /*interactive=*/false);
  ASSERT_TRUE(s.has_value()) << format_as(s.error());
  Reply r = (*s)->handle_line(":plna");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error->message, "unknown command ':plna' (did you mean ':plan'? :help lists the commands)");
  r = (*s)->handle_line(":count now");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error->message, ":count takes no argument, not 'now'");
  r = (*s)->handle_line(":?");
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.json["command"], "?");
  EXPECT_NE(r.text.find(commands_help()), std::string::npos);
  r = (*s)->handle_line(":count");
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.text, "sequences left: 362880 (840 of them physically possible)");
  r = (*s)->handle_line(":exit");
  EXPECT_TRUE(r.quit);
}

}  // namespace
}  // namespace heed::repl
