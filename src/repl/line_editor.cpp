#include "line_editor.hpp"
#include "commands.hpp"

#include <poll.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace heed::repl {

namespace {

constexpr int kHistoryCap = 1000;

// readline's callbacks are C functions without a user pointer: one editor at a time.
std::vector<std::string>* g_words = nullptr;
std::vector<std::string>* g_parts = nullptr;  // what :why completes
std::string g_before;                          // the line before the word being completed
std::optional<std::string>* g_result = nullptr;
bool* g_done = nullptr;
int g_sigint_pipe[2] = {-1, -1};

void on_line(char* line) {
  if (line == nullptr) {
    g_result->reset();
  } else {
    *g_result = std::string(line);
    std::free(line);
  }
  *g_done = true;
  rl_callback_handler_remove();
}

char* complete_word(const char* text, int state) {
  static std::vector<std::string> matches;
  static std::size_t index = 0;
  if (state == 0) {
    matches = g_words != nullptr && g_parts != nullptr ? repl::complete_in_line(*g_words, *g_parts, g_before, text)
                                                       : std::vector<std::string>{};
    index = 0;
  }
  if (index < matches.size()) return strdup(matches[index++].c_str());
  return nullptr;
}

char** complete_line(const char* text, int start, int /*end*/) {
  rl_attempted_completion_over = 1;  // no file-name completion
  g_before.assign(rl_line_buffer, static_cast<std::size_t>(std::max(start, 0)));
  return rl_completion_matches(text, complete_word);
}

void on_sigint(int) {
  const char c = 'i';
  [[maybe_unused]] auto n = write(g_sigint_pipe[1], &c, 1);
}

}  // namespace

std::string LineEditor::default_history_file() {
  std::filesystem::path dir;
  if (const char* x = std::getenv("XDG_STATE_HOME"); x != nullptr && *x == '/') dir = x;
  else if (const char* h = std::getenv("HOME"); h != nullptr && *h != 0) dir = std::filesystem::path(h) / ".local/state";
  else return {};
  return (dir / "heed" / "history").string();
}

LineEditor::LineEditor(std::string history_file, std::vector<std::string> words, std::vector<std::string> parts)
    : history_file_(std::move(history_file)) {
  static std::vector<std::string> word_store, part_store;
  word_store = std::move(words);
  std::sort(word_store.begin(), word_store.end());
  word_store.erase(std::unique(word_store.begin(), word_store.end()), word_store.end());
  g_words = &word_store;
  part_store = std::move(parts);
  std::sort(part_store.begin(), part_store.end());
  g_parts = &part_store;
  rl_readline_name = "heed";
  rl_catch_signals = 0;
  rl_catch_sigwinch = 1;
  rl_attempted_completion_function = complete_line;
  using_history();
  stifle_history(kHistoryCap);
  if (!history_file_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(history_file_).parent_path(), ec);
    read_history(history_file_.c_str());
  }
  if (g_sigint_pipe[0] < 0 && pipe(g_sigint_pipe) == 0) {
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
  }
}

LineEditor::~LineEditor() {
  if (!history_file_.empty()) {
    write_history(history_file_.c_str());
    history_truncate_file(history_file_.c_str(), kHistoryCap);
  }
  g_words = nullptr;
}

std::optional<std::string> LineEditor::read_line(const std::function<std::string()>& prompt, int wake_fd,
                                                 const std::function<std::string()>& on_wake) {
  std::optional<std::string> result;
  bool done = false;
  g_result = &result;
  g_done = &done;
  std::string shown = prompt();
  rl_callback_handler_install(shown.c_str(), on_line);
  while (!done) {
    pollfd fds[3] = {{STDIN_FILENO, POLLIN, 0}, {wake_fd, POLLIN, 0}, {g_sigint_pipe[0], POLLIN, 0}};
    const int n = poll(fds, 3, -1);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (fds[2].revents & POLLIN) {  // Ctrl-C: clear the line
      char buf[64];
      [[maybe_unused]] auto r = read(g_sigint_pipe[0], buf, sizeof buf);
      // A recalled history line that was edited gets its own text back (readline edits the
      // entry in place), then the line is a new, empty one at the end of the history.
      rl_revert_line(1, 0);
      rl_free_line_state();
      history_set_pos(history_length);
      rl_replace_line("", 1);
      rl_point = rl_end = 0;
      std::fputs("^C\n", rl_outstream ? rl_outstream : stdout);
      rl_on_new_line();
      rl_redisplay();
    }
    if (fds[1].revents & POLLIN) {
      char buf[256];
      [[maybe_unused]] auto r = read(wake_fd, buf, sizeof buf);
      const std::string above = on_wake ? on_wake() : std::string();
      const std::string now = prompt();
      if (!above.empty()) {
        // A message arrives: the line as shown is erased, the message takes its place, and
        // readline draws the prompt and the half-typed text again below it.
        shown = now;
        rl_set_prompt(shown.c_str());
        rl_clear_visible_line();
        std::FILE* out = rl_outstream ? rl_outstream : stdout;
        std::fputs(above.c_str(), out);
        if (above.back() != '\n') std::fputc('\n', out);
        std::fflush(out);
        rl_on_new_line();
        rl_forced_update_display();
      } else if (now != shown) {
        // The prompt changes in place: the line as it is shown (prompt and half-typed text)
        // is erased from its first column, and readline draws it anew with the new prompt;
        // the text, the cursor and the undo list are readline's and stay as they were.
        shown = now;
        rl_set_prompt(shown.c_str());
        rl_clear_visible_line();
        rl_forced_update_display();
      }
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) rl_callback_read_char();
  }
  if (!done) rl_callback_handler_remove();
  if (result && !result->empty()) {
    add_history(result->c_str());
    if (!history_file_.empty()) {
      append_history(1, history_file_.c_str());
    }
  }
  return result;
}

}  // namespace heed::repl
