// The interactive REPL through a pseudo-terminal: banner, prompt, Tab completion, history.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace heed {
namespace {

/// The REPL on a pseudo-terminal, with its history under `state_dir`.
class Pty : public test::PtyProcess {
 public:
  explicit Pty(const std::string& state_dir, std::vector<std::string> extra = {})
      : PtyProcess(args(std::move(extra)), {{"XDG_STATE_HOME", state_dir}, {"TERM", "xterm"}}) {}
  static std::vector<std::string> args(std::vector<std::string> extra) {
    std::vector<std::string> a = {test::heed_binary(), "--seed", "5"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  /// Waits for the next prompt: keys typed while the REPL works on a line meet a terminal
  /// in cooked mode (as with any readline program), so a test types only at a prompt.
  /// (The prompt looked for comes after the last text waited for.)
  bool wait_prompt() { return wait_after("heed [", last_match(), test::kChildDeadline); }
};

TEST(Terminal, TypeASentenceWithTabCompletionAndSeeThePlan) {
  test::TempDir state;
  Pty t(state.path());
  ASSERT_TRUE(t.wait_for("Type advice in plain English")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type("Start with one yel\t"));
  ASSERT_TRUE(t.wait_for("yellow")) << t.screen();
  ASSERT_TRUE(t.type("faceplate\r"));  // completion already added the space
  ASSERT_TRUE(t.wait_for("sequences left: 40320")) << t.screen();
  // The answer waits at most 30 ms for the trainer (on a loaded machine it may show the plan
  // still adapting); the prompt says when it is ready, and :plan then shows the new plan.
  ASSERT_TRUE(t.wait_after("heed [ready]> ", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type(":pl\t"));
  ASSERT_TRUE(t.wait_after(":plan", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type("\r"));
  ASSERT_TRUE(t.wait_after("plan: plate1", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_for("grasp, transport, position, assemble, release")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type("\x04"));  // Ctrl-D
  EXPECT_EQ(t.wait_exit(), 0);
  // the history file keeps what was typed
  const std::string history = test::read_file(state.file("heed/history"));
  EXPECT_NE(history.find("Start with one yellow faceplate"), std::string::npos) << history;
}

TEST(Terminal, CtrlCClearsTheLine) {
  test::TempDir state;
  Pty t(state.path());
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type("half a sent"));
  ASSERT_TRUE(t.wait_for("half a sent"));
  ASSERT_TRUE(t.type("\x03"));
  ASSERT_TRUE(t.wait_for("^C")) << t.screen();
  ASSERT_TRUE(t.type(":count\r"));
  ASSERT_TRUE(t.wait_for("sequences left: 362880")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type(":quit\r"));
  EXPECT_EQ(t.wait_exit(), 0);
}

// When the trainer settled, the new prompt was written after the
// half-typed line ("heed [adapting]> red befheed [ready]> red bef"), and at start-up after
// the old prompt ("heed [adapting]> heed [ready]>"). The prompt changes in place. At 4
// episodes a second the trainer needs about 5 s to settle (21 episodes), long after the keys
// are typed; and whenever it settles, the screen must end the same way, so the test waits on
// output only.
TEST(Terminal, ThePromptChangesInPlaceKeepingTheHalfTypedLine) {
  test::TempDir state;
  // Start-up at full speed, then new advice at 4 episodes a second: the trainer settles about
  // 5 s after the advice, and "red bef" is typed as soon as the prompt after the answer shows
  // (its echo takes milliseconds), so it is on the line when the trainer settles.
  Pty t(state.path());
  ASSERT_TRUE(t.wait_for("heed [ready]> ")) << t.screen();
  ASSERT_TRUE(t.type(":pace 4\r"));
  ASSERT_TRUE(t.wait_after("training at 4 episodes per second", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type("the spacer before the lever\r"));
  ASSERT_TRUE(t.wait_after("understood:", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_after("heed [adapting]> ", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type("red bef"));
  ASSERT_TRUE(t.wait_after("red bef", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_after("heed [ready]> ", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_after("red bef", t.last_match())) << t.screen();  // the line, redrawn after the prompt
  const auto screen = test::render_terminal(t.screen());
  EXPECT_EQ(screen.cursor_line(), "heed [ready]> red bef") << t.screen();
  EXPECT_EQ(screen.column, std::string("heed [ready]> red bef").size());
  // What is typed next goes on the same line, and the whole of it is what is read.
  ASSERT_TRUE(t.type("ore the lever\r"));
  ASSERT_TRUE(t.wait_after("understood:", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type(":quit\r"));
  EXPECT_EQ(t.wait_exit(), 0);
  const auto end = test::render_terminal(t.screen());
  std::size_t typed = 0;
  for (const auto& line : end.lines) {
    EXPECT_EQ(line.find("]> heed ["), std::string::npos) << "a prompt written after a prompt: " << line;
    EXPECT_EQ(line.find("befheed"), std::string::npos) << line;
    typed += line == "heed [ready]> red before the lever" ? 1 : 0;
  }
  EXPECT_EQ(typed, 1U) << t.screen();
  const std::string history = test::read_file(state.file("heed/history"));
  EXPECT_NE(history.find("red before the lever"), std::string::npos) << history;
}

TEST(Terminal, AtStartUpThePromptChangesInPlace) {
  test::TempDir state;
  // At 4 episodes a second the trainer settles about 5 s after it starts: long after the first
  // prompt shows (0.11-0.14 s under ASan with the machine loaded, 2026-12-15).
  Pty t(state.path(), {"--pace", "4"});
  ASSERT_TRUE(t.wait_for("heed [adapting]> ")) << t.screen();
  ASSERT_TRUE(t.wait_after("heed [ready]> ", t.last_match())) << t.screen();
  const auto screen = test::render_terminal(t.screen());
  EXPECT_EQ(screen.cursor_line(), "heed [ready]>") << t.screen();  // (trailing blank trimmed)
  EXPECT_EQ(screen.column, std::string("heed [ready]> ").size());
  ASSERT_TRUE(t.type("\x04"));
  EXPECT_EQ(t.wait_exit(), 0);
}

// On a big assembly (more parts than a count made at once may have) the answer comes at once
// and says "counting…", and the count is printed above the prompt when it is ready, without a
// key pressed. Here the count is exact and takes milliseconds on the worker (0.26 s for the
// whole session under ASan), so the test is about the announcement: the estimate it counted
// before took 13 to 18 s under ASan, a large part of a wait's minute on a loaded machine.
TEST(Terminal, ACountThatTakesLongerIsPrintedWhenReady) {
  test::TempDir state;
  const std::string file = state.file("big.toml");
  auto g = test::run_heed({"generate", "--parts", "128", "--kinds", "8", "--seed", "4", "--relations", "0.5", "--output", file});
  ASSERT_EQ(g.status, 0) << g.err;
  Pty t(state.path(), {"-a", file});
  ASSERT_TRUE(t.wait_for("Type advice in plain English")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type("blue_plate1 before red_peg1\r"));
  ASSERT_TRUE(t.wait_after("sequences left: counting\u2026", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_after("sequences left: 1.928e+215 (exact, 216 digits) (1.031e+196 (exact, 197 digits) of them "
                           "physically possible)",
                           t.last_match()))
      << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type(":quit\r"));
  EXPECT_EQ(t.wait_exit(), 0);
}

// Issue 26, item 4: at 200 parts the questions each froze the terminal for 5 to 11 s while
// they counted on the REPL thread. Now an answer says what it knows at once, "counting…" for
// the rest, and the count follows above the prompt. The bound per answer is loose (the
// sanitizer builds on a loaded machine); the 100 ms target is shown by `heed bench --scale`
// (docs/performance.md).
TEST(Terminal, QuestionsOnABigAssemblyAnswerAtOnceAndTheCountFollows) {
  test::TempDir state;
  const std::string file = state.file("big.toml");
  auto g = test::run_heed({"generate", "--parts", "200", "--kinds", "8", "--seed", "4", "--relations", "0.5", "--output", file});
  ASSERT_EQ(g.status, 0) << g.err;
  Pty t(state.path(), {"-a", file});
  ASSERT_TRUE(t.wait_for("Type advice in plain English")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  for (const char* q : {"how many are left?", "is that too strict?", "what comes first?", "what is the plan?",
                        "what is still free?", ":help"}) {
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(t.type(std::string(q) + "\r"));
    ASSERT_TRUE(t.wait_after(q, t.last_match())) << t.screen();
    ASSERT_TRUE(t.wait_prompt()) << q << "\n" << t.screen();
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3)) << q;
  }
  const std::string screen = t.screen();
  EXPECT_NE(screen.find("counting\u2026 sequences meet the advice"), std::string::npos) << screen;
  // The count the first answer owed, when the worker has it.
  ASSERT_TRUE(t.wait_for("of them physically possible)")) << t.screen();
  ASSERT_TRUE(t.type(":quit\r"));
  EXPECT_EQ(t.wait_exit(), 0);
}

// Issue 26, item 7: a resumed session's banner gave the count under its advice as the
// assembly's ("420 physically valid sequences", later 40). It gives the assembly's own count,
// and says that a session with advice was resumed.
TEST(Terminal, AResumedSessionsBannerGivesTheAssemblysCountAndSaysItResumed) {
  test::TempDir state;
  const std::string db = state.file("s.heed");
  ASSERT_EQ(test::run_heed({"--db", db, "--seed", "5"}, "Start with one yellow block\nthe spacer before the shaft\n").status, 0);
  Pty t(state.path(), {"--db", db});
  ASSERT_TRUE(t.wait_for("Type advice in plain English")) << t.screen();
  ASSERT_TRUE(t.wait_for("Resumed the session in " + db + ": 2 pieces of advice in force (:advice lists them).\r\n"))
      << t.screen();
  EXPECT_NE(t.screen().find("(9 parts, 840 physically valid sequences)"), std::string::npos) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type(":quit\r"));
  EXPECT_EQ(t.wait_exit(), 0);
}

// Issue 26, item 6: Ctrl-C after editing a recalled history line emptied that entry, in
// memory and in the history file.
TEST(Terminal, CtrlCOnAnEditedHistoryLineKeepsTheEntry) {
  test::TempDir state;
  Pty t(state.path());
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type("the spacer before the lever\r"));
  ASSERT_TRUE(t.wait_after("sequences left", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type("\x1b[A"));  // Up: the line again
  ASSERT_TRUE(t.wait_after("the spacer before the lever", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type("\x7f\x7f\x7f\x7f\x7fshaft"));  // edited: "... the shaft"
  ASSERT_TRUE(t.wait_after("shaft", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type("\x03"));  // Ctrl-C
  ASSERT_TRUE(t.wait_after("^C", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type("\x1b[A"));  // Up again: the entry as it was
  ASSERT_TRUE(t.wait_after("the spacer before the lever", t.last_match())) << t.screen();
  ASSERT_TRUE(t.type("\r"));
  ASSERT_TRUE(t.wait_after("(1 already known)", t.last_match())) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type("\x04"));
  EXPECT_EQ(t.wait_exit(), 0);
  const std::string history = test::read_file(state.file("heed/history"));
  EXPECT_EQ(history, "the spacer before the lever\nthe spacer before the lever\n") << history;
}

}  // namespace
}  // namespace heed
