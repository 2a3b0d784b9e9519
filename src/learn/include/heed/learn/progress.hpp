#pragma once
// What the background trainer knows about its training beyond the learner's own state: how
// long ago the advice changed, whether the plan has converged, the recent violation
// statistics. It is stored with every checkpoint, so that a reopened session is the session
// that was closed: an idle session stays idle, and the counts and statistics go on where
// they were (docs/persistence.md).
#include <cstdint>
#include <optional>
#include <vector>

namespace heed::learn {

struct TrainingProgress {
  std::uint64_t episodes_since_advice = 0;
  std::optional<std::uint64_t> adapted_after;  ///< episodes after the advice until the plan was first valid
  std::uint64_t stable = 0;  ///< consecutive episodes with the same complete, violation-free plan
  bool converged = false;
  bool idle = false;  ///< converged, or the budget after the advice spent
  std::vector<bool> window;  ///< recent training episodes, oldest first: had a violation?
  std::uint64_t block = 0, block_violations = 0;  ///< the sparkline block being filled
  std::vector<double> rate_history;               ///< violation rate per finished block, oldest first
  double epsilon = 0.0, alpha = 0.0;               ///< as after the last training episode

  /// As new advice leaves it: training starts again, the statistics go on.
  void advised() {
    episodes_since_advice = 0;
    adapted_after.reset();
    stable = 0;
    converged = false;
    idle = false;
  }
  bool operator==(const TrainingProgress&) const = default;
};

}  // namespace heed::learn
