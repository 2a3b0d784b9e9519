#pragma once
// Graphviz DOT to SVG with the `dot` program: started without a shell (posix_spawnp, the
// DOT on its standard input), with every other descriptor closed, a deadline and a cap on
// what it may write.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "heed/diagnostic.hpp"

namespace heed::serve {

struct DotLimits {
  std::chrono::milliseconds deadline{10000};  ///< then dot is killed
  std::size_t max_output = 8u << 20;          ///< bytes of SVG (or of messages) at most
};

/// The SVG that `dot -Tsvg` makes of `dot_text`, or why there is none (dot missing,
/// failed, too slow, too much output).
Expected<std::string> render_svg(const std::string& dot_text, DotLimits limits = {});

/// The SVG of the last few DOT texts, rendered once however many ask at the same time: a
/// request for a DOT text being rendered waits for that rendering (single flight) instead of
/// starting another dot, and the result is kept (the last kKept ones). Renders run on
/// kWorkers threads of its own; at most kMaxFlights different texts are rendered or wait to
/// be at once (beyond, get() answers at once that dot is busy). Thread-safe.
class SvgCache {
 public:
  using Result = Expected<std::string>;
  /// Called once per get(): at once on the calling thread (kept, or refused), or on a
  /// render thread when the rendering it waited for is done.
  using Done = std::function<void(const Result&)>;
  static constexpr std::size_t kKept = 4;
  static constexpr std::size_t kMaxFlights = 4;
  static constexpr std::size_t kWorkers = 2;

  explicit SvgCache(DotLimits limits = {});
  /// Finishes the renderings started (their waiters are answered) and joins the threads.
  ~SvgCache();
  SvgCache(const SvgCache&) = delete;
  SvgCache& operator=(const SvgCache&) = delete;

  void get(const std::string& dot, Done done);
  /// How many dot processes were started so far.
  std::uint64_t renders() const;

 private:
  void work();
  DotLimits limits_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<std::string, std::shared_ptr<const std::string>>> kept_;
  std::map<std::string, std::vector<Done>> flights_;  ///< the DOT texts asked for, their waiters
  std::deque<std::string> queue_;                     ///< flights not yet started
  std::uint64_t renders_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace heed::serve
