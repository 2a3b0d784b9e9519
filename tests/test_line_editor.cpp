// The interactive REPL through a pseudo-terminal: banner, prompt, Tab completion, history.
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.hpp"

namespace heed {
namespace {

/// The REPL on a pseudo-terminal, with its history under `state_dir`.
class Pty : public test::PtyProcess {
 public:
  explicit Pty(const std::string& state_dir)
      : PtyProcess({test::heed_binary(), "--seed", "5"}, {{"XDG_STATE_HOME", state_dir}, {"TERM", "xterm"}}) {}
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
  ASSERT_TRUE(t.wait_for("plan: plate1")) << t.screen();
  ASSERT_TRUE(t.wait_for("sequences left: 40320")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  ASSERT_TRUE(t.type(":pl\t"));
  ASSERT_TRUE(t.wait_for(":plan")) << t.screen();
  ASSERT_TRUE(t.type("\r"));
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

}  // namespace
}  // namespace heed
