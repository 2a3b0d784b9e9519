#pragma once
// The learning methods and their hyperparameters, with validation (docs/learning.md).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "heed/diagnostic.hpp"

namespace heed::learn {

/// irl-pbrs: the paper's method. irl-fb / irl-fbws: the feedback baselines of Section 5.1.
/// improved: the default for the REPL (look-ahead advice and model-based initial values).
enum class Method : std::uint8_t { IrlPbrs, IrlFb, IrlFbws, Improved };
inline constexpr Method kAllMethods[] = {Method::IrlPbrs, Method::IrlFb, Method::IrlFbws, Method::Improved};

std::string_view to_string(Method m);
inline std::string_view format_as(Method m) { return to_string(m); }
/// "irl-pbrs", "irl-fb", "irl-fbws", "improved" (case-insensitive).
std::optional<Method> parse_method(std::string_view name);
/// A comma-separated list, e.g. "irl-pbrs,improved"; a Diagnostic names the bad entry.
Expected<std::vector<Method>> parse_methods(std::string_view list);
constexpr bool uses_feedback(Method m) { return m == Method::IrlFb || m == Method::IrlFbws; }

struct Hyperparameters {
  double omega = 0.5;      ///< learning rate alpha = 1 / n(s,a)^omega, omega in [0.5, 1]
  double gamma = 1.0;      ///< discount, in (0, 1]; 1: the task is episodic and always ends
  double epsilon = 0.01;   ///< exploration probability of epsilon-greedy training, in [0, 1]
  double weight = 10.0;    ///< w: a violated constraint of weight 1 lowers the potential by w, > 0
  double feedback = 10.0;  ///< the feedback baselines' penalty for an invalid action, > 0
  std::uint32_t step_cap = 0;  ///< primitive steps per episode; 0: 20 x the sum of recipe lengths
  /// true: a violated precedence stays violated once the later part is finished (the state
  /// carries the record; docs/learning.md). false: the paper-literal potential over the
  /// finished set only, which telescopes away (kept to measure policy invariance).
  bool sticky_violations = true;
  /// true: the learner is shaped by the assembly's physics as by hard advice, so that its
  /// plan is one the cell can build (the REPL's, heed serve's and heed plan's default:
  /// docs/learning.md, "Physics known or told"). false: the paper's setting, where the worker
  /// must tell the physics too (heed experiment, heed replay, `--physics told`). With costs
  /// the physics is always known (a time-optimal order must stay buildable).
  bool physics_known = false;
};

/// The --physics option: "known" or "told" (case-insensitive); nullopt otherwise.
std::optional<bool> parse_physics(std::string_view name);
inline std::string_view physics_name(bool known) { return known ? "known" : "told"; }

/// nullopt when every value is usable, else a Diagnostic naming the value and its range.
std::optional<Diagnostic> validate(const Hyperparameters& h);

}  // namespace heed::learn
