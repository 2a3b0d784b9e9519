#pragma once
// A fixed-capacity set of part indices, used on every learning step: no allocation,
// trivially copyable, hashable.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace heed {

using PartIndex = std::uint16_t;
inline constexpr std::size_t kMaxParts = 128;

class PartSet {
 public:
  static constexpr std::size_t kWords = kMaxParts / 64;

  constexpr PartSet() = default;

  static constexpr PartSet first_n(std::size_t n) {
    PartSet s;
    for (std::size_t w = 0; w < kWords; ++w) {
      if (n >= 64 * (w + 1)) {
        s.words_[w] = ~std::uint64_t{0};
      } else if (n > 64 * w) {
        s.words_[w] = (std::uint64_t{1} << (n - 64 * w)) - 1;
      }
    }
    return s;
  }

  constexpr bool contains(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1U; }
  constexpr void insert(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  constexpr void erase(std::size_t i) { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
  constexpr PartSet with(std::size_t i) const {
    PartSet s = *this;
    s.insert(i);
    return s;
  }

  constexpr std::size_t size() const {
    std::size_t n = 0;
    for (auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  constexpr bool empty() const {
    for (auto w : words_)
      if (w != 0) return false;
    return true;
  }

  constexpr PartSet operator|(const PartSet& o) const {
    PartSet s;
    for (std::size_t w = 0; w < kWords; ++w) s.words_[w] = words_[w] | o.words_[w];
    return s;
  }
  constexpr PartSet operator&(const PartSet& o) const {
    PartSet s;
    for (std::size_t w = 0; w < kWords; ++w) s.words_[w] = words_[w] & o.words_[w];
    return s;
  }
  constexpr PartSet operator-(const PartSet& o) const {
    PartSet s;
    for (std::size_t w = 0; w < kWords; ++w) s.words_[w] = words_[w] & ~o.words_[w];
    return s;
  }
  constexpr bool intersects(const PartSet& o) const { return !(*this & o).empty(); }
  constexpr bool subset_of(const PartSet& o) const { return (*this - o).empty(); }
  constexpr bool operator==(const PartSet&) const = default;

  /// Calls f(i) for every member, in increasing order.
  template <class F>
  constexpr void for_each(F&& f) const {
    for (std::size_t w = 0; w < kWords; ++w) {
      std::uint64_t bits = words_[w];
      while (bits != 0) {
        f(64 * w + static_cast<std::size_t>(std::countr_zero(bits)));
        bits &= bits - 1;
      }
    }
  }

  constexpr std::uint64_t word(std::size_t w) const { return words_[w]; }

  std::size_t hash() const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (auto w : words_) {
      h ^= w + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdULL;
    }
    return static_cast<std::size_t>(h ^ (h >> 33));
  }

 private:
  std::array<std::uint64_t, kWords> words_{};
};

struct PartSetHash {
  std::size_t operator()(const PartSet& s) const { return s.hash(); }
};

}  // namespace heed
