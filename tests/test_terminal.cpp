// The interactive REPL through a pseudo-terminal: banner, prompt, Tab completion, history.
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "support/test_support.hpp"

namespace heed {
namespace {

class Pty {
 public:
  explicit Pty(const std::string& state_dir) {
    winsize ws{};
    ws.ws_row = 40;
    ws.ws_col = 160;
    pid_ = forkpty(&fd_, nullptr, nullptr, &ws);
    if (pid_ == 0) {
      setenv("XDG_STATE_HOME", state_dir.c_str(), 1);
      setenv("TERM", "xterm", 1);
      const std::string bin = test::heed_binary();
      execl(bin.c_str(), bin.c_str(), "--seed", "5", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Pty() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }
  void type(const std::string& keys) { ASSERT_EQ(write(fd_, keys.data(), keys.size()), static_cast<ssize_t>(keys.size())); }
  /// Reads until `needle` has appeared in everything read so far, or the timeout.
  /// Reads until `needle` appears after position `from` of everything read so far.
  bool wait_for(const std::string& needle, int timeout_ms = 20000) { return wait_after(needle, 0, timeout_ms); }
  /// Waits for the next prompt: keys typed while the REPL works on a line meet a terminal
  /// in cooked mode (as with any readline program), so a test types only at a prompt.
  /// (The prompt looked for comes after the last text waited for.)
  bool wait_prompt() { return wait_after("heed [", last_match_, 20000); }
  bool wait_after(const std::string& needle, std::size_t from, int timeout_ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (screen_.find(needle, from) == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) break;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char buf[4096];
      const ssize_t n = read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      screen_.append(buf, static_cast<std::size_t>(n));
    }
    const std::size_t at = screen_.find(needle, from);
    if (at == std::string::npos) return false;
    last_match_ = at + needle.size();
    return true;
  }
  int wait_exit() {
    int status = 0;
    for (int i = 0; i < 2000; ++i) {
      char buf[4096];
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 5) > 0 && read(fd_, buf, sizeof buf) > 0) continue;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
    }
    return -1;
  }
  const std::string& screen() const { return screen_; }

 private:
  int fd_ = -1;
  pid_t pid_ = -1;
  std::string screen_;
  std::size_t last_match_ = 0;
};

TEST(Terminal, TypeASentenceWithTabCompletionAndSeeThePlan) {
  test::TempDir state;
  Pty t(state.path());
  ASSERT_TRUE(t.wait_for("Type advice in plain English")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  t.type("Start with one yel\t");
  ASSERT_TRUE(t.wait_for("yellow")) << t.screen();
  t.type("faceplate\r");  // completion already added the space
  ASSERT_TRUE(t.wait_for("plan: plate1")) << t.screen();
  ASSERT_TRUE(t.wait_for("sequences left: 40320")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  t.type(":pl\t");
  ASSERT_TRUE(t.wait_for(":plan")) << t.screen();
  t.type("\r");
  ASSERT_TRUE(t.wait_for("grasp, transport, position, assemble, release")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  t.type("\x04");  // Ctrl-D
  EXPECT_EQ(t.wait_exit(), 0);
  // the history file keeps what was typed
  const std::string history = test::read_file(state.file("heed/history"));
  EXPECT_NE(history.find("Start with one yellow faceplate"), std::string::npos) << history;
}

TEST(Terminal, CtrlCClearsTheLine) {
  test::TempDir state;
  Pty t(state.path());
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  t.type("half a sent");
  ASSERT_TRUE(t.wait_for("half a sent"));
  t.type("\x03");
  ASSERT_TRUE(t.wait_for("^C")) << t.screen();
  t.type(":count\r");
  ASSERT_TRUE(t.wait_for("sequences left: 362880")) << t.screen();
  ASSERT_TRUE(t.wait_prompt()) << t.screen();
  t.type(":quit\r");
  EXPECT_EQ(t.wait_exit(), 0);
}

}  // namespace
}  // namespace heed
