#pragma once
// Fitness tables. The top level (Root's completion values per part) is dense when the state
// space allows it (one slot per finished set) and hashed beyond (open addressing); both meet
// the TopTable concept, and the learner is a template over it, so a step calls neither a
// virtual function nor an allocator (a hashed table allocates only when it grows).
#include <bit>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "heed/partset.hpp"

namespace heed::learn {

inline constexpr std::uint32_t kNoSlot = 0xffffffffU;

/// The key of a top-level state: the finished set and, when the record matters (gamma < 1),
/// the bit pattern of the violated weight (0 otherwise; docs/learning.md explains why).
struct TopKey {
  PartSet finished;
  std::uint64_t record = 0;
  bool operator==(const TopKey&) const = default;
};

/// Neutral initial values: C(root, s, t) = the return of finishing every other unfinished part
/// with no wasted action, i.e. the true completion value of the unshaped task. It carries no
/// advice; it only avoids the wildly optimistic 0 (docs/learning.md).
class NeutralInit {
 public:
  NeutralInit() = default;
  explicit NeutralInit(std::vector<double> part_return) : ret_(std::move(part_return)) {}
  /// With costs the root's value of choosing t also holds the setup before t (travel, tool
  /// change): `own[t]` is added to t's own entry (docs/learning.md, "Costs").
  NeutralInit(std::vector<double> part_return, std::vector<double> own)
      : ret_(std::move(part_return)), own_(std::move(own)) {}
  void operator()(const PartSet& finished, double* values) const {
    double rest = 0.0;
    for (std::size_t u = 0; u < ret_.size(); ++u)
      if (!finished.contains(u)) rest += ret_[u];
    for (std::size_t t = 0; t < ret_.size(); ++t)
      values[t] = finished.contains(t) ? 0.0 : rest - ret_[t] + (own_.empty() ? 0.0 : own_[t]);
  }
  std::size_t parts() const { return ret_.size(); }

 private:
  std::vector<double> ret_;
  std::vector<double> own_;
};

template <class T>
concept TopTable = requires(T t, const T ct, const TopKey& k, std::uint32_t s) {
  { t.slot(k) } -> std::same_as<std::uint32_t>;      // find or insert (initialised)
  { ct.find(k) } -> std::same_as<std::uint32_t>;     // kNoSlot when absent
  { t.values(s) } -> std::same_as<double*>;
  { ct.values(s) } -> std::same_as<const double*>;
  { t.counts(s) } -> std::same_as<std::uint32_t*>;
  { ct.size() } -> std::same_as<std::size_t>;        // slots in use
  { ct.key(s) } -> std::same_as<TopKey>;
  { ct.initial(k.finished, std::declval<double*>()) };
  t.reset_counts();
  t.clear();
};

/// One slot per finished set (2^parts slots) and, with costs, per context (the key's record,
/// below `contexts`): for small assemblies with the violation record unused.
class DenseTopTable {
 public:
  static constexpr std::size_t kMaxParts = 12;
  explicit DenseTopTable(NeutralInit init, std::size_t contexts = 1)
      : init_(std::move(init)), n_(init_.parts()), contexts_(contexts) {
    clear();
  }

  std::uint32_t slot(const TopKey& k) { return find(k); }
  std::uint32_t find(const TopKey& k) const {
    return static_cast<std::uint32_t>(k.finished.word(0) * contexts_ + k.record);
  }
  double* values(std::uint32_t s) { return &values_[std::size_t{s} * n_]; }
  const double* values(std::uint32_t s) const { return &values_[std::size_t{s} * n_]; }
  std::uint32_t* counts(std::uint32_t s) { return &counts_[std::size_t{s} * n_]; }
  const std::uint32_t* counts(std::uint32_t s) const { return &counts_[std::size_t{s} * n_]; }
  std::size_t size() const { return (std::size_t{1} << n_) * contexts_; }
  std::size_t contexts() const { return contexts_; }
  TopKey key(std::uint32_t s) const {
    TopKey k;
    const std::size_t f = s / contexts_;
    for (std::size_t i = 0; i < n_; ++i)
      if ((f >> i) & 1U) k.finished.insert(i);
    k.record = s % contexts_;
    return k;
  }
  void initial(const PartSet& f, double* out) const { init_(f, out); }
  /// Bytes held by the table's arrays.
  std::size_t memory_bytes() const { return values_.capacity() * sizeof(double) + counts_.capacity() * sizeof(std::uint32_t); }
  void reset_counts() { std::fill(counts_.begin(), counts_.end(), 0U); }
  void clear() {
    values_.assign(size() * n_, 0.0);
    counts_.assign(size() * n_, 0U);
    for (std::uint32_t s = 0; s < size(); ++s) init_(key(s).finished, values(s));
  }

 private:
  NeutralInit init_;
  std::size_t n_;
  std::size_t contexts_ = 1;
  std::vector<double> values_;
  std::vector<std::uint32_t> counts_;
};

/// Open addressing with linear probing over slot numbers; slots are dense arrays in insertion
/// order, so values of one state sit together.
class HashedTopTable {
 public:
  explicit HashedTopTable(NeutralInit init) : init_(std::move(init)), n_(init_.parts()) { clear(); }

  std::uint32_t find(const TopKey& k) const {
    std::size_t i = hash(k) & mask_;
    while (true) {
      const std::uint32_t s = index_[i];
      if (s == kNoSlot) return kNoSlot;
      if (keys_[s] == k) return s;
      i = (i + 1) & mask_;
    }
  }
  std::uint32_t slot(const TopKey& k) {
    std::size_t i = hash(k) & mask_;
    while (true) {
      const std::uint32_t s = index_[i];
      if (s == kNoSlot) break;
      if (keys_[s] == k) return s;
      i = (i + 1) & mask_;
    }
    const auto s = static_cast<std::uint32_t>(keys_.size());
    keys_.push_back(k);
    values_.resize(values_.size() + n_);
    counts_.resize(counts_.size() + n_, 0U);
    init_(k.finished, values(s));
    index_[i] = s;
    if (2 * keys_.size() > index_.size()) rehash(index_.size() * 2);
    return s;
  }
  double* values(std::uint32_t s) { return &values_[std::size_t{s} * n_]; }
  const double* values(std::uint32_t s) const { return &values_[std::size_t{s} * n_]; }
  std::uint32_t* counts(std::uint32_t s) { return &counts_[std::size_t{s} * n_]; }
  const std::uint32_t* counts(std::uint32_t s) const { return &counts_[std::size_t{s} * n_]; }
  std::size_t size() const { return keys_.size(); }
  TopKey key(std::uint32_t s) const { return keys_[s]; }
  void initial(const PartSet& f, double* out) const { init_(f, out); }
  /// Bytes held by the table's arrays (keys, values, counts, index).
  std::size_t memory_bytes() const {
    return keys_.capacity() * sizeof(TopKey) + values_.capacity() * sizeof(double) +
           counts_.capacity() * sizeof(std::uint32_t) + index_.capacity() * sizeof(std::uint32_t);
  }
  void reset_counts() { std::fill(counts_.begin(), counts_.end(), 0U); }
  void clear() {
    keys_.clear();
    values_.clear();
    counts_.clear();
    index_.assign(1024, kNoSlot);
    mask_ = index_.size() - 1;
  }
  void reserve(std::size_t slots) {
    keys_.reserve(slots);
    values_.reserve(slots * n_);
    counts_.reserve(slots * n_);
  }

 private:
  static std::size_t hash(const TopKey& k) {
    std::uint64_t h = k.finished.hash() ^ (k.record * 0x9e3779b97f4a7c15ULL);
    h ^= h >> 29;
    h *= 0xbf58476d1ce4e5b9ULL;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
  void rehash(std::size_t cap) {
    index_.assign(cap, kNoSlot);
    mask_ = cap - 1;
    for (std::uint32_t s = 0; s < keys_.size(); ++s) {
      std::size_t i = hash(keys_[s]) & mask_;
      while (index_[i] != kNoSlot) i = (i + 1) & mask_;
      index_[i] = s;
    }
  }

  NeutralInit init_;
  std::size_t n_;
  std::vector<TopKey> keys_;
  std::vector<double> values_;
  std::vector<std::uint32_t> counts_;
  std::vector<std::uint32_t> index_;
  std::size_t mask_ = 0;
};

static_assert(TopTable<DenseTopTable>);
static_assert(TopTable<HashedTopTable>);

/// Manipulate(t)'s values Q(s, a) = V(a, s) + C(Manipulate, s, a), one row of kActionCount
/// per (context, class, low state). Context 0 only, unless the rewards depend on the top-level
/// state (the feedback baselines: one context per top-level slot).
class LowTable {
 public:
  static constexpr std::size_t kRow = 5;  // kActionCount
  LowTable() = default;
  LowTable(std::size_t classes, std::size_t low_states) : classes_(classes), low_(low_states) {}

  std::size_t row(std::size_t ctx, std::size_t cls, std::size_t low) const {
    return ((ctx * classes_ + cls) * low_ + low) * kRow;
  }
  double* values(std::size_t r) { return &values_[r]; }
  const double* values(std::size_t r) const { return &values_[r]; }
  std::uint32_t* counts(std::size_t r) { return &counts_[r]; }
  std::size_t contexts() const { return contexts_; }
  std::size_t classes() const { return classes_; }
  std::size_t memory_bytes() const { return values_.capacity() * sizeof(double) + counts_.capacity() * sizeof(std::uint32_t); }
  /// Makes contexts [0, n) exist; new ones start from `fresh` (a one-context template).
  void ensure_contexts(std::size_t n, const std::vector<double>& fresh) {
    if (n <= contexts_) return;
    std::size_t cap = contexts_ == 0 ? n : contexts_;
    while (cap < n) cap *= 2;
    values_.reserve(cap * classes_ * low_ * kRow);
    for (std::size_t c = contexts_; c < n; ++c) values_.insert(values_.end(), fresh.begin(), fresh.end());
    counts_.resize(values_.size(), 0U);
    contexts_ = n;
  }
  void reset_counts() { std::fill(counts_.begin(), counts_.end(), 0U); }
  void clear() {
    values_.clear();
    counts_.clear();
    contexts_ = 0;
  }
  std::vector<double>& raw_values() { return values_; }
  std::vector<std::uint32_t>& raw_counts() { return counts_; }
  const std::vector<double>& raw_values() const { return values_; }
  const std::vector<std::uint32_t>& raw_counts() const { return counts_; }
  void set_shape(std::size_t contexts, std::size_t classes) {
    contexts_ = contexts;
    classes_ = classes;
  }

 private:
  std::size_t classes_ = 0, low_ = 0, contexts_ = 0;
  std::vector<double> values_;
  std::vector<std::uint32_t> counts_;
};

}  // namespace heed::learn
