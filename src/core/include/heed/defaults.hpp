#pragma once
// The defaults a user meets, defined once: the CLI's options, the REPL, the trainer, the
// experiments and the benchmark take them from here, and tests/test_defaults.cpp checks that
// the documentation states these values.
#include <cstddef>
#include <cstdint>

namespace heed::defaults {

/// The built-in assembly used when none is named (-a, --assembly).
inline constexpr const char* kAssembly = "cranfield";
/// The learning method used when none is named (-m, --method).
inline constexpr const char* kMethod = "improved";
/// The seed of every random draw (-s, --seed).
inline constexpr std::uint64_t kSeed = 1;
/// Episodes after new advice before an unconverged trainer idles (--budget; 0 = never).
inline constexpr std::size_t kBudgetEpisodes = 5000;
/// Bytes of fitness tables after which a trainer idles (docs/performance.md, "Memory").
inline constexpr std::size_t kMaxTableBytes = std::size_t{768} << 20;
/// Consecutive episodes with the same complete, violation-free greedy plan before the
/// trainer calls it converged and idles.
inline constexpr std::size_t kStableEpisodes = 20;
/// A pace (--pace, :pace; episodes per second) is 0 (full speed) or within [kMinPace,
/// kMaxPace]: from one episode in 1000 s to one per nanosecond, so that the period between
/// episodes always fits steady_clock's integer duration.
inline constexpr double kMinPace = 1e-3;
inline constexpr double kMaxPace = 1e9;
/// The physics the learner is shaped by in the REPL, heed serve and heed plan (--physics).
inline constexpr const char* kPhysics = "known";
/// Independent seeded runs of heed experiment and heed replay (--runs).
inline constexpr std::uint32_t kRuns = 30;
/// Training episodes per run of heed experiment (--episodes).
inline constexpr std::uint32_t kExperimentEpisodes = 500;

}  // namespace heed::defaults
