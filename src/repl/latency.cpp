#include "repl/latency.hpp"

#include <chrono>

#include "session.hpp"

namespace heed::repl {

Expected<AnswerTimes> time_answers(const ReplOptions& options, const std::vector<std::string>& lines) {
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  AnswerTimes out;
  const auto t0 = Clock::now();
  auto created = Session::create(options, /*interactive=*/true);
  if (!created) return created.error();
  Session& s = **created;
  (void)s.counts_to_show();  // the banner's count, as the terminal loop asks for it
  out.startup_ms = ms_since(t0);
  for (const auto& line : lines) {
    const auto t = Clock::now();
    const Reply r = s.handle_line(line);
    out.ms.push_back(ms_since(t));
    out.ok.push_back(r.ok);
  }
  return out;
}

}  // namespace heed::repl
