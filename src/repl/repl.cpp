#include "repl/repl.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <atomic>
#include <iostream>
#include <istream>
#include <ostream>

#include "heed/bom.hpp"
#include "commands.hpp"
#include "line_editor.hpp"
#include "heed/input_file.hpp"
#include "session.hpp"

namespace heed::repl {

namespace {

void report_failure(const Session& s, const Reply& r, std::size_t line_no, Streams& io) {
  const Diagnostic& d = *r.error;
  const int col = d.column > 0 ? d.column : 1;
  fmt::print(io.err, "{}:{}:{}: {}\n", s.options.source, line_no, col, d.message);
}

int run_batch(Session& s, Streams& io) {
  std::string line;
  std::size_t line_no = 0;
  int failures = 0;
  for (LineRead got; (got = read_line(io.in, line)) != LineRead::End;) {
    ++line_no;
    if (got == LineRead::TooLong || got == LineRead::Endless) {  // bounded memory and time
      const std::string why = line_too_long(got == LineRead::Endless);
      if (s.options.json) io.out << nlohmann::json{{"input", nullptr}, {"ok", false}, {"error", why}}.dump() << '\n';
      fmt::print(io.err, "{}:{}: {}\n", s.options.source, line_no, why);
      ++failures;
      if (got == LineRead::Endless || s.options.bail) break;
      continue;
    }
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
    // The assembly's own count (on a big assembly it follows when ready), whatever advice a
    // resumed session holds: that is said on a line of its own.
    const auto physical = s.physical_count();
    if (!physical) (void)s.counts_to_show();  // owed: announced when ready
    fmt::print(io.out,
               "Heed — teach the cobot the {} assembly ({} parts, {}).\n"
               "Type advice in plain English, or :help. Method {}, seed {}. Ctrl-D quits.\n",
               s.assembly.name, s.assembly.size(),
               physical ? fmt::format("{} physically valid sequences", physical->text()) : std::string("counting the sequences…"),
               learn::to_string(s.method), s.options.seed);
    if (s.resumed) {
      const std::size_t n = s.kb->active().size();
      fmt::print(io.out, "Resumed the session in {}: {} piece{} of advice in force (:advice lists {}).\n", s.options.db, n,
                 n == 1 ? "" : "s", n == 1 ? "it" : "them");
    }
    io.out.flush();
  }
  {
    LineEditor editor(LineEditor::default_history_file(), completion_words(s.assembly, *s.translator),
                      part_words(s.assembly));
    for (bool first = true;; first = false) {
      auto line = editor.read_line([&] { return s.prompt(); }, wake[0], [&] {
        pending.store(false);
        return s.take_count_announcement().value_or(std::string());
      });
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
