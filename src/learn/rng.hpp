#pragma once
// The one random engine of a learning run: xoshiro256** (Blackman and Vigna), seeded with
// splitmix64. The draws below are our own (no std::uniform_*_distribution), so a seed gives
// the same numbers with every standard library and compiler.
#include <array>
#include <bit>
#include <cstdint>

namespace heed::learn {

__extension__ using Uint128 = unsigned __int128;

constexpr std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The seed of run `index` of an experiment seeded with `seed`: independent of thread count.
constexpr std::uint64_t run_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t x = seed;
  const std::uint64_t a = splitmix64(x);
  std::uint64_t y = index ^ 0x6a09e667f3bcc909ULL;
  return a ^ splitmix64(y);
}

class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;
  explicit constexpr Rng(std::uint64_t seed = 0) { reseed(seed); }

  constexpr void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& w : s_) w = splitmix64(x);
  }
  constexpr std::uint64_t next() {
    const std::uint64_t result = std::rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = std::rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, n), n >= 1 (Lemire's multiply-shift; the bias is below 2^-58 for n < 64).
  constexpr std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>((static_cast<Uint128>(next()) * n) >> 64);
  }
  /// True with probability threshold / 2^64 (see probability_threshold()).
  constexpr bool chance(std::uint64_t threshold) { return next() < threshold; }

  const State& state() const { return s_; }
  void set_state(const State& s) { s_ = s; }

 private:
  State s_{};
};

/// The integer threshold for Rng::chance() equivalent to probability p in [0, 1].
constexpr std::uint64_t probability_threshold(double p) {
  if (p <= 0.0) return 0;
  if (p >= 1.0) return ~std::uint64_t{0};
  return static_cast<std::uint64_t>(p * 18446744073709551616.0);
}

}  // namespace heed::learn
