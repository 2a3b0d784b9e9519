#include "repl/repl.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <atomic>
#include <iostream>
#include <istream>
#include <ostream>

#include "heed/bom.hpp"
#include "heed/counting.hpp"
#include "repl/line_editor.hpp"
#include "repl/session.hpp"

namespace heed::repl {

namespace {

constexpr const char* kKeywords[] = {
    "before",   "after",     "start",     "begin",     "end",        "finish",     "with",     "first",
    "last",     "then",      "finally",   "place",     "put",        "assemble",   "mount",    "install",
    "insert",   "all",       "both",      "every",     "each",       "the",        "one",      "other",
    "remaining", "and",      "prior",     "ahead",     "following",  "precedes",   "follows",  "comes",
    "goes",     "must",      "should",    "only",      "order",      "any",        "never",    "don't",
    "preferably", "ideally", "possible",  "position",  "grasp",      "transport",  "release",  "assembling",
    "positioning", "grasping", "transporting", "releasing", "always", "parts",     "objects",  "blocks",
    "pieces",   "components"};
constexpr const char* kCommands[] = {":help", ":plan",  ":status", ":advice", ":undo",  ":forget",
                                     ":why",  ":graph", ":count",  ":reset",  ":quit",  ":pace",
                                     ":save", ":load"};

std::vector<std::string> completion_words(const Assembly& a) {
  std::vector<std::string> w(std::begin(kKeywords), std::end(kKeywords));
  w.insert(w.end(), std::begin(kCommands), std::end(kCommands));
  auto add_words = [&](const std::string& phrase) {
    std::size_t start = 0;
    while (start <= phrase.size()) {
      const auto sp = phrase.find(' ', start);
      const auto word = phrase.substr(start, sp == std::string::npos ? std::string::npos : sp - start);
      if (!word.empty()) w.push_back(word);
      if (sp == std::string::npos) break;
      start = sp + 1;
    }
  };
  for (const auto& p : a.parts) {
    w.push_back(p.id);
    add_words(p.colour);
    add_words(p.name);
    add_words(p.plural);
    for (const auto& s : p.synonyms) add_words(s);
  }
  return w;
}

void report_failure(const Session& s, const Reply& r, std::size_t line_no, Streams& io) {
  const Diagnostic& d = *r.error;
  const int col = d.column > 0 ? d.column : 1;
  fmt::print(io.err, "{}:{}:{}: {}\n", s.options.source, line_no, col, d.message);
}

int run_batch(Session& s, Streams& io) {
  std::string line;
  std::size_t line_no = 0;
  int failures = 0;
  while (std::getline(io.in, line)) {
    ++line_no;
    if (line_no == 1) strip_bom_in_place(line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // Every answer starts from a settled trainer, so that the output depends on the seed only.
    s.settle();
    Reply r = s.handle_line(line);
    if (s.options.json) {
      io.out << r.json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    } else if (!r.text.empty() && r.ok) {
      io.out << r.text << '\n';
    }
    io.out.flush();
    if (!r.ok) {
      ++failures;
      report_failure(s, r, line_no, io);
      if (s.options.bail) break;
    }
    if (r.quit) break;
  }
  return failures == 0 ? 0 : 1;
}

int run_terminal(const ReplOptions& options, Streams& io) {
  int wake[2];
  if (pipe(wake) != 0) {
    fmt::print(io.err, "heed: cannot create a pipe\n");
    return 1;
  }
  std::atomic<bool> pending{false};
  auto notify = [&, fd = wake[1]] {
    if (!pending.exchange(true)) {
      const char c = 'w';
      [[maybe_unused]] auto n = write(fd, &c, 1);
    }
  };
  auto created = Session::create(options, /*interactive=*/true, notify);
  if (!created) {
    fmt::print(io.err, "heed: {}\n", format_as(created.error()));
    close(wake[0]);
    close(wake[1]);
    return 2;
  }
  Session& s = **created;
  {
    const auto count = count_sequences(*s.kb, true);
    fmt::print(io.out,
               "Heed — teach the cobot the {} assembly ({} parts, {} physically valid sequences).\n"
               "Type advice in plain English, or :help. Method {}, seed {}. Ctrl-D quits.\n",
               s.assembly.name, s.assembly.size(), count.text(), learn::to_string(s.method), s.options.seed);
    io.out.flush();
  }
  {
    LineEditor editor(LineEditor::default_history_file(), completion_words(s.assembly));
    for (bool first = true;; first = false) {
      auto line = editor.read_line([&] { return s.prompt(); }, wake[0], [&] { pending.store(false); });
      if (!line) {
        io.out << '\n';
        break;
      }
      if (first) strip_bom_in_place(*line);  // a pasted file's byte-order mark
      Reply r = s.handle_line(*line);
      if (!r.ok) {
        fmt::print(io.out, "error: {}\n", r.error ? r.error->message : r.text);
      } else if (!r.text.empty()) {
        io.out << r.text << '\n';
      }
      io.out.flush();
      if (r.quit) break;
    }
  }
  created->reset();  // stop the trainer before closing its wake pipe
  close(wake[0]);
  close(wake[1]);
  return 0;  // on a terminal a mistyped line is not a failure of the session
}

}  // namespace

int run_repl(const ReplOptions& options, Streams io) {
  const bool terminal = io.in_fd >= 0 && io.out_fd >= 0 && isatty(io.in_fd) && isatty(io.out_fd);
  if (terminal && !options.json) return run_terminal(options, io);
  auto created = Session::create(options, /*interactive=*/false);
  if (!created) {
    fmt::print(io.err, "heed: {}\n", format_as(created.error()));
    return 2;
  }
  return run_batch(**created, io);
}

}  // namespace heed::repl
