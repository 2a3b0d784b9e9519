#pragma once
// A fixed-capacity set of part indices, used on every learning step: no allocation,
// trivially copyable, hashable. Up to kMaxParts = 1,024 parts in 16 words; the word loops
// are short and branch-free, so the compiler vectorises them (docs/performance.md measures
// Cranfield before and after the widening from 128 parts).
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace heed {

using PartIndex = std::uint16_t;
inline constexpr std::size_t kMaxParts = 1024;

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
    s.used_ = static_cast<std::uint8_t>((n + 63) / 64);
    return s;
  }

  constexpr bool contains(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1U; }
  constexpr void insert(std::size_t i) {
    words_[i >> 6] |= std::uint64_t{1} << (i & 63);
    if ((i >> 6) >= used_) used_ = static_cast<std::uint8_t>((i >> 6) + 1);
  }
  constexpr void erase(std::size_t i) { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
  constexpr PartSet with(std::size_t i) const {
    PartSet s = *this;
    s.insert(i);
    return s;
  }

  constexpr std::size_t size() const {
    std::size_t n = 0;
    for (std::size_t w = 0; w < used_; ++w) n += static_cast<std::size_t>(std::popcount(words_[w]));
    return n;
  }
  constexpr bool empty() const {
    for (std::size_t w = 0; w < used_; ++w)
      if (words_[w] != 0) return false;
    return true;
  }

  // The binary operations start from a copy (moves, where zeroing a fresh set would be a
  // string instruction with a long start-up) and change only the words in use.
  constexpr PartSet operator|(const PartSet& o) const {
    const bool mine = used_ >= o.used_;
    PartSet s = mine ? *this : o;
    const PartSet& other = mine ? o : *this;
    for (std::size_t w = 0; w < other.used_; ++w) s.words_[w] |= other.words_[w];
    return s;
  }
  constexpr PartSet operator&(const PartSet& o) const {
    const bool mine = used_ <= o.used_;
    PartSet s = mine ? *this : o;
    const PartSet& other = mine ? o : *this;
    for (std::size_t w = 0; w < s.used_; ++w) s.words_[w] &= other.words_[w];
    return s;
  }
  constexpr PartSet operator-(const PartSet& o) const {
    PartSet s = *this;
    const std::size_t n = std::min(used_, o.used_);
    for (std::size_t w = 0; w < n; ++w) s.words_[w] &= ~o.words_[w];
    return s;
  }
  constexpr bool intersects(const PartSet& o) const {
    const std::size_t n = std::min(used_, o.used_);
    for (std::size_t w = 0; w < n; ++w)
      if ((words_[w] & o.words_[w]) != 0) return true;
    return false;
  }
  constexpr bool subset_of(const PartSet& o) const {
    for (std::size_t w = 0; w < used_; ++w)
      if ((words_[w] & ~o.words_[w]) != 0) return false;
    return true;
  }
  constexpr bool operator==(const PartSet& o) const {
    const std::size_t n = std::max(used_, o.used_);
    for (std::size_t w = 0; w < n; ++w)
      if (words_[w] != o.words_[w]) return false;
    return true;
  }

  /// Calls f(i) for every member, in increasing order.
  template <class F>
  constexpr void for_each(F&& f) const {
    for (std::size_t w = 0; w < used_; ++w) {
      std::uint64_t bits = words_[w];
      while (bits != 0) {
        f(64 * w + static_cast<std::size_t>(std::countr_zero(bits)));
        bits &= bits - 1;
      }
    }
  }

  constexpr std::uint64_t word(std::size_t w) const { return words_[w]; }
  /// Words that may hold members: every word from this one on is zero.
  constexpr std::size_t words_in_use() const { return used_; }

  std::size_t hash() const {
    std::size_t n = used_;
    while (n > 0 && words_[n - 1] == 0) --n;  // equal sets hash alike, whatever they once held
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (std::size_t w = 0; w < n; ++w) {
      h ^= words_[w] + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdULL;
    }
    return static_cast<std::size_t>(h ^ (h >> 33));
  }

 private:
  // Every word from used_ on is zero, so the loops stop there: a set of Cranfield's parts
  // costs one word whatever the capacity.
  std::array<std::uint64_t, kWords> words_{};
  std::uint8_t used_ = 0;
};

struct PartSetHash {
  std::size_t operator()(const PartSet& s) const { return s.hash(); }
};

}  // namespace heed
