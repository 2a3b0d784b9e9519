// The test harness itself (tests/support): waiting for a child process and for a program on
// a pseudo-terminal must not depend on how busy the machine is.
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

namespace heed::test {
namespace {

pid_t spawn_shell(const char* script) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", script, static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(WaitChild, ReturnsTheExitStatusOfAChildThatTakesItsTime) {
  const pid_t pid = spawn_shell("sleep 0.5; exit 4");
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_child(pid, kChildDeadline), 4);
}

TEST(WaitChild, ReportsASignalAs128PlusItsNumber) {
  const pid_t pid = spawn_shell("kill -TERM $$; sleep 5");
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_child(pid, kChildDeadline), 128 + SIGTERM);
}

TEST(WaitChild, KillsAndReapsAChildThatOutlivesTheDeadline) {
  const pid_t pid = spawn_shell("exec sleep 60");
  ASSERT_GT(pid, 0);
  EXPECT_EQ(wait_child(pid, std::chrono::milliseconds(200)), -1);
  // Reaped: no zombie is left behind.
  EXPECT_EQ(waitpid(pid, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

// The old harness polled the terminal 2,000 times; once the child had closed its end, every
// poll returned at once, so it gave up long before a slow child (a loaded machine, a
// sanitizer build) had exited.
TEST(PtyProcess, WaitExitOutlastsAChildThatClosedItsTerminalEarly) {
  PtyProcess p({"/bin/sh", "-c", "echo bye; exec </dev/null >/dev/null 2>&1; sleep 2; exit 3"}, {});
  ASSERT_TRUE(p.running());
  ASSERT_TRUE(p.wait_for("bye")) << p.screen();
  EXPECT_EQ(p.wait_exit(), 3) << p.screen();
  EXPECT_FALSE(p.running());
}

TEST(PtyProcess, TypedKeysReachTheProgramAndItsOutputTheScreen) {
  PtyProcess p({"/bin/sh", "-c", "read line; echo \"got:$line\"; exit 0"}, {{"HEED_TEST_VAR", "x"}});
  ASSERT_TRUE(p.type("hello\r"));
  EXPECT_TRUE(p.wait_for("got:hello")) << p.screen();
  EXPECT_FALSE(p.wait_for("never printed", std::chrono::milliseconds(100)));
  EXPECT_EQ(p.wait_exit(), 0);
}

TEST(PtyProcess, EnvironmentIsPassedToTheProgram) {
  PtyProcess p({"/bin/sh", "-c", "echo \"var=$HEED_TEST_VAR.\""}, {{"HEED_TEST_VAR", "42"}});
  EXPECT_TRUE(p.wait_for("var=42.")) << p.screen();
  EXPECT_EQ(p.wait_exit(), 0);
}

TEST(RenderTerminal, ShowsWhatAPersonSees) {
  // Carriage return and erase: the second prompt replaces the first in place.
  auto s = render_terminal("heed [adapting]> red bef\r\x1b[Kheed [ready]> red bef");
  ASSERT_EQ(s.lines.size(), 1U);
  EXPECT_EQ(s.cursor_line(), "heed [ready]> red bef");
  EXPECT_EQ(s.column, std::string("heed [ready]> red bef").size());
  // Without them, one after the other: what the garbled redraw looked like.
  EXPECT_EQ(render_terminal("heed [adapting]> red befheed [ready]> red bef").cursor_line(),
            "heed [adapting]> red befheed [ready]> red bef");
  // Lines, backspace, cursor movement, deleting, modes and UTF-8.
  s = render_terminal("one\r\ntwo\x1b[?2004h\r\nab\bX\x1b[3Dq\x1b[2Cz\x1b[1P \xe2\x86\x92 x\x1b[1D\x1b[K");
  ASSERT_EQ(s.lines.size(), 3U);
  EXPECT_EQ(s.lines[0], "one");
  EXPECT_EQ(s.lines[1], "two");
  EXPECT_EQ(s.lines[2], "qX z \xe2\x86\x92");
  EXPECT_EQ(s.row, 2U);
  EXPECT_EQ(s.column, 7U);
  EXPECT_EQ(render_terminal("abcd\x1b[3D\x1b[1P").cursor_line(), "acd");
  EXPECT_EQ(render_terminal("abcd\x1b[3D\x1b[2@").cursor_line(), "a  bcd");
  // Autowrap at the last column.
  s = render_terminal("abcdef", 4);
  ASSERT_EQ(s.lines.size(), 2U);
  EXPECT_EQ(s.lines[0], "abcd");
  EXPECT_EQ(s.lines[1], "ef");
}

}  // namespace
}  // namespace heed::test
