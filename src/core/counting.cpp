#include "heed/counting.hpp"

#include <boost/multiprecision/cpp_int.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <unordered_map>

namespace heed {

std::string to_decimal(u128 v) {
  if (v == 0) return "0";
  std::string s;
  while (v != 0) {
    s.push_back(static_cast<char>('0' + static_cast<int>(v % 10)));
    v /= 10;
  }
  std::reverse(s.begin(), s.end());
  return s;
}

std::string scientific(double log10_value, int digits) {
  if (!std::isfinite(log10_value)) return log10_value < 0 ? "0" : "inf";
  double e = std::floor(log10_value);
  std::string m = fmt::format("{:.{}f}", std::pow(10.0, log10_value - e), std::max(0, digits - 1));
  if (m.starts_with("10")) {  // 9.9996 rounds up to the next power of ten
    e += 1;
    m = fmt::format("{:.{}f}", std::pow(10.0, log10_value - e), std::max(0, digits - 1));
  }
  const long long x = static_cast<long long>(e);
  return fmt::format("{}e{}{:02}", m, x < 0 ? '-' : '+', x < 0 ? -x : x);
}

std::string SequenceCount::text() const {
  switch (kind) {
    case Kind::Exact:
      // A number of more digits than anyone reads is shown rounded, and says it is exact.
      if (digits.size() <= 40) return digits;
      return fmt::format("{} (exact, {} digits)", scientific(log10), digits.size());
    case Kind::Estimate: {
      const double pct = 100.0 * rel_error;
      return fmt::format("\u2248 {}, \u00b1{}% at 95% confidence (estimated from {} random sequences)", scientific(log10, 3),
                         pct < 10 ? fmt::format("{:.1f}", pct) : fmt::format("{:.0f}", pct), samples);
    }
    case Kind::UpperBound:
      return fmt::format("at most {} and at least {} (bounds: too many partial orders to count, and no sampling allowed)",
                         scientific(log10), scientific(lower_log10));
  }
  return {};
}

namespace {

/// Thrown inside counting when CountOptions::cancel is set; count_sequences() catches it.
struct Cancelled {};

void check_cancel(const std::atomic<bool>* cancel) {
  if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) throw Cancelled{};
}

/// Upper bound: split the parts into chains of the relation (greedy longest paths); every
/// sequence keeps each chain in order, so there are at most n! / prod(|chain|!) of them.
long double chain_log_bound(const std::vector<PartSet>& pred) {
  const std::size_t n = pred.size();
  std::vector<bool> used(n, false);
  long double log_bound = std::lgamma(static_cast<long double>(n) + 1);
  std::size_t remaining = n;
  while (remaining > 0) {
    // longest chain among unused parts, by DP over a topological order
    std::vector<int> best(n, 0), from(n, -1);
    auto order = topological_sequence(pred);
    if (!order) return -INFINITY;
    int top = -1;
    for (PartIndex x : *order) {
      if (used[x]) continue;
      best[x] = 1;
      pred[x].for_each([&](std::size_t p) {
        if (!used[p] && best[p] + 1 > best[x]) {
          best[x] = best[p] + 1;
          from[x] = static_cast<int>(p);
        }
      });
      if (top < 0 || best[x] > best[static_cast<std::size_t>(top)]) top = x;
    }
    int len = 0;
    for (int v = top; v >= 0; v = from[static_cast<std::size_t>(v)]) {
      used[static_cast<std::size_t>(v)] = true;
      ++len;
      --remaining;
    }
    log_bound -= std::lgamma(static_cast<long double>(len) + 1);
  }
  return log_bound;
}

}  // namespace

std::optional<std::vector<PartIndex>> topological_sequence(const std::vector<PartSet>& pred) {
  const std::size_t n = pred.size();
  std::vector<PartIndex> seq;
  PartSet done;
  while (seq.size() < n) {
    bool progressed = false;
    for (std::size_t x = 0; x < n; ++x) {
      if (!done.contains(x) && pred[x].subset_of(done)) {
        done.insert(x);
        seq.push_back(static_cast<PartIndex>(x));
        progressed = true;
        break;
      }
    }
    if (!progressed) return std::nullopt;
  }
  return seq;
}

namespace {

/// Dense dynamic programme over all subsets of a small component (parts 0..m-1).
template <class Num>
bool dense_count(const std::vector<PartSet>& pred, Num& result) {
  const std::size_t m = pred.size();
  std::vector<std::uint32_t> need(m);
  for (std::size_t x = 0; x < m; ++x) need[x] = static_cast<std::uint32_t>(pred[x].word(0));
  std::vector<Num> f(std::size_t{1} << m, Num{0});
  f[0] = 1;
  bool overflow = false;
  for (std::uint32_t s = 0; s < f.size(); ++s) {
    const Num here = f[s];
    if (here == 0) continue;
    for (std::size_t x = 0; x < m; ++x) {
      const std::uint32_t bit = std::uint32_t{1} << x;
      if ((s & bit) || (need[x] & ~s)) continue;
      if (__builtin_add_overflow(f[s | bit], here, &f[s | bit])) overflow = true;
    }
  }
  result = f.back();
  return !overflow;
}

/// Splits the relation into connected components (of its undirected graph).
std::vector<std::vector<PartIndex>> components(const std::vector<PartSet>& pred) {
  const std::size_t n = pred.size();
  std::vector<PartSet> adj(pred);
  for (std::size_t x = 0; x < n; ++x) pred[x].for_each([&](std::size_t p) { adj[p].insert(x); });
  std::vector<bool> seen(n, false);
  std::vector<std::vector<PartIndex>> out;
  for (std::size_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    out.emplace_back();
    std::vector<std::size_t> stack{s};
    seen[s] = true;
    while (!stack.empty()) {
      std::size_t x = stack.back();
      stack.pop_back();
      out.back().push_back(static_cast<PartIndex>(x));
      adj[x].for_each([&](std::size_t y) {
        if (!seen[y]) {
          seen[y] = true;
          stack.push_back(y);
        }
      });
    }
    std::sort(out.back().begin(), out.back().end());
  }
  return out;
}

}  // namespace

namespace {

// Without expression templates: an expression is a value at once, never a view of operands
// that a container may have moved.
using Big = boost::multiprecision::number<boost::multiprecision::cpp_int_backend<>, boost::multiprecision::et_off>;

/// The natural logarithm of a positive integer of any size.
long double big_log(const Big& v) {
  if (v <= 0) return -INFINITY;
  const std::size_t top = boost::multiprecision::msb(v);
  if (top < 64) return std::log(static_cast<long double>(static_cast<std::uint64_t>(v)));
  const auto head = static_cast<std::uint64_t>(v >> (top - 63));  // the top 64 bits
  return std::log(static_cast<long double>(head)) + static_cast<long double>(top - 63) * 0.693147180559945309417L;
}

/// n! for n = 0 .. up to what was asked, kept between calls of one count. A deque: a
/// reference it gave stays valid when it grows.
class Factorials {
 public:
  const Big& operator[](std::size_t n) {
    if (table_.empty()) table_.emplace_back(1);
    while (table_.size() <= n) {
      Big next = table_.back() * table_.size();
      table_.push_back(std::move(next));
    }
    return table_[n];
  }

 private:
  std::deque<Big> table_;
};

/// A count in progress: exact (in integers of any size) while every factor is, its
/// logarithm always.
struct Tally {
  bool exact = true;
  bool bounded = false;
  Big value = 1;
  long double log_value = 0;
  long double log_lower = 0;  ///< a proven lower bound, where a factor is only bounded
  double rel_var = 0;         ///< squared relative standard errors of the estimated factors
  std::size_t samples = 0;
  std::size_t states = 0;
  std::uint64_t seed = 1;     ///< for the next estimated factor
  Factorials fact;

  void times(const Big& f) {
    const long double log_f = big_log(f);
    log_value += log_f;
    log_lower += log_f;
    if (exact) value *= f;
  }
};

/// The smallest member of a set that is not empty.
std::size_t first_member(const PartSet& s) {
  std::size_t w = 0;
  while (s.word(w) == 0) ++w;
  return 64 * w + static_cast<std::size_t>(std::countr_zero(s.word(w)));
}

/// Exact counting of one piece by recursion over its subsets, the first algorithm of Kangas,
/// Hankala, Niinimäki and Koivisto (IJCAI 2016): every subproblem (a set S of parts, with the
/// order among them) is decomposed before it is split. A part comparable with all others of S
/// has one place and is set aside; independent components are counted apart and interleaved
/// (|S|! / prod |C|!); a connected rest is split by the part that comes first,
/// e(S) = sum over the minimal x of e(S - x), or by the part that comes last. Each set is
/// counted once. On sparse relations the components split off early, and the sets counted
/// are far fewer than the downsets a programme over downsets visits.
///
/// The direction is kept through a turn: choosing it afresh at each set visits convex sets,
/// many more than either direction's (48 times more on a generated assembly of 60 parts).
/// Which direction needs fewer sets depends on the relation (on six generated assemblies of
/// 60 and 128 parts with advice, either won, by up to 70 times), so the two take turns with a
/// doubling allowance of new sets, sharing what they counted (a set's count does not depend
/// on the direction), until one finishes or the budget is spent: the better one gets about
/// half the budget, whichever it is.
class SplitCounter {
 public:
  SplitCounter(const std::vector<PartSet>& below, std::size_t budget, Factorials& fact, const std::atomic<bool>* cancel)
      : below_(below), above_(below.size()), cancel_(cancel), budget_(budget), fact_(fact) {
    for (std::size_t x = 0; x < below.size(); ++x) below[x].for_each([&](std::size_t p) { above_[p].insert(x); });
    related_.resize(below.size());
    for (std::size_t x = 0; x < below.size(); ++x) related_[x] = below_[x] | above_[x];
    memo_.reserve(std::min<std::size_t>(budget, std::size_t{1} << 16));
  }
  /// The count of all parts, or nothing when it needs more than `budget` sets.
  std::optional<Big> run() {
    const PartSet all = PartSet::first_n(below_.size());
    for (std::size_t allowance = 1024;; allowance *= 2) {
      for (const bool from_first : {true, false}) {
        from_first_ = from_first;
        stop_at_ = std::min(budget_, memo_.size() + allowance);
        try {
          return Big(count(all));
        } catch (const OverBudget&) {
          if (memo_.size() >= budget_) return std::nullopt;
        }
      }
    }
  }
  std::size_t states() const { return memo_.size(); }

 private:
  struct OverBudget {};

  /// e(set): a reference into the memo (whose elements do not move), or to one_.
  const Big& count(const PartSet& set) {
    const std::size_t m = set.size();
    if (m <= 1) return one_;
    if (const auto it = memo_.find(set); it != memo_.end()) return it->second;
    PartSet rest = set;
    set.for_each([&](std::size_t x) {
      if ((related_[x] & set).size() == m - 1) rest.erase(x);
    });
    if (rest.size() != m) return count(rest);
    Big result = 0;
    std::vector<PartSet> parts = split(rest);
    if (parts.size() > 1) {
      result = fact_[m];
      for (const PartSet& c : parts) {
        result /= fact_[c.size()];  // exact: what is left of |S|! still holds |C|! for each C to come
        result *= count(c);
      }
    } else {
      const std::vector<PartSet>& before = from_first_ ? below_ : above_;
      set.for_each([&](std::size_t x) {
        if (before[x].intersects(set)) return;  // not first (not last)
        PartSet smaller = set;
        smaller.erase(x);
        result += count(smaller);
      });
    }
    if (memo_.size() >= stop_at_) throw OverBudget{};
    if ((memo_.size() & 1023) == 0) check_cancel(cancel_);
    return memo_.emplace(set, std::move(result)).first->second;
  }

  /// The connected components of `set` (parts related by the order are connected).
  std::vector<PartSet> split(const PartSet& set) const {
    std::vector<PartSet> out;
    PartSet left = set;
    while (!left.empty()) {
      PartSet comp, frontier;
      frontier.insert(first_member(left));
      while (!frontier.empty()) {
        comp = comp | frontier;
        PartSet next;
        frontier.for_each([&](std::size_t x) { next = next | related_[x]; });
        frontier = (next & set) - comp;
      }
      out.push_back(comp);
      left = left - comp;
      if (out.size() == 1 && left.empty()) break;
    }
    return out;
  }

  const std::vector<PartSet>& below_;
  std::vector<PartSet> above_, related_;
  const std::atomic<bool>* cancel_;
  std::size_t budget_;
  std::size_t stop_at_ = 0;  ///< this turn's limit on the sets counted
  bool from_first_ = true;   ///< this turn's direction
  std::unordered_map<PartSet, Big, PartSetHash> memo_;
  Factorials& fact_;
  const Big one_ = 1;
};

/// The estimate: sequential importance sampling (Knuth's estimator on the sequences). A
/// sequence is built part by part, each next part drawn among those whose predecessors are
/// placed with probability proportional to 1 + the number of parts that must follow it. The
/// product of 1/probability over the steps is an unbiased estimate of the number of sequences.
/// On a forest the proposal is the uniform distribution's own (hook lengths), so the spread
/// comes only from parts with several direct predecessors.
struct Sampled {
  long double log_mean = 0;
  double half_width = 0;  ///< of the 95% interval, relative to the estimate
  std::size_t samples = 0;
};

Sampled sample_count(const std::vector<PartSet>& pred, const CountOptions& opt, std::uint64_t seed) {
  const std::size_t n = pred.size();
  std::vector<PartSet> below(pred);
  const auto order = topological_sequence(pred);
  for (PartIndex x : *order) pred[x].for_each([&](std::size_t p) { below[x] = below[x] | below[p]; });
  std::vector<std::uint64_t> weight(n, 1);
  for (std::size_t x = 0; x < n; ++x) below[x].for_each([&](std::size_t p) { ++weight[p]; });
  std::vector<std::vector<PartIndex>> succ(n);
  std::vector<std::size_t> indegree(n, 0);
  for (std::size_t x = 0; x < n; ++x) {
    indegree[x] = pred[x].size();
    pred[x].for_each([&](std::size_t p) { succ[p].push_back(static_cast<PartIndex>(x)); });
  }
  std::mt19937_64 rng(seed);
  std::vector<PartIndex> ready;
  std::vector<std::size_t> need(n);
  auto draw_one = [&] {  // the log of one sample's weight
    need = indegree;
    ready.clear();
    std::uint64_t total = 0;
    for (std::size_t x = 0; x < n; ++x)
      if (need[x] == 0) {
        ready.push_back(static_cast<PartIndex>(x));
        total += weight[x];
      }
    // The weight is a product of n ratios: kept as mantissa and binary exponent, so that a
    // step costs a multiplication, not two logarithms.
    double product = 1;
    long exponent = 0;
    for (std::size_t step = 0; step < n; ++step) {
      // r uniform in [0, total): the top 53 bits of a draw, scaled (total is far below 2^53)
      std::uint64_t r = static_cast<std::uint64_t>(static_cast<double>(rng() >> 11) * 0x1p-53 * static_cast<double>(total));
      std::size_t k = 0;
      while (r >= weight[ready[k]]) r -= weight[ready[k++]];
      const PartIndex x = ready[k];
      product *= static_cast<double>(total) / static_cast<double>(weight[x]);
      if (product > 0x1p500) {
        int e = 0;
        product = std::frexp(product, &e);
        exponent += e;
      }
      ready[k] = ready.back();
      ready.pop_back();
      total -= weight[x];
      for (PartIndex y : succ[x])
        if (--need[y] == 0) {
          ready.push_back(y);
          total += weight[y];
        }
    }
    return std::log(static_cast<long double>(product)) + static_cast<long double>(exponent) * 0.693147180559945309417L;
  };
  auto run = [&](std::size_t m) {
    std::vector<long double> log_w(m);
    for (std::size_t i = 0; i < m; ++i) {
      if ((i & 63) == 0) check_cancel(opt.cancel);
      log_w[i] = draw_one();
    }
    const long double top = *std::max_element(log_w.begin(), log_w.end());
    long double sum = 0, sum2 = 0;
    for (long double l : log_w) {
      const long double r = std::exp(l - top);
      sum += r;
      sum2 += r * r;
    }
    const long double mean = sum / static_cast<long double>(m);
    const long double var = m > 1 ? std::max<long double>(0, (sum2 - sum * mean) / static_cast<long double>(m - 1)) : 0;
    Sampled out;
    out.log_mean = top + std::log(mean);
    out.samples = m;
    const double normal = static_cast<double>(1.96L * std::sqrt(var / static_cast<long double>(m)) / mean);
    // The weights are products of many factors, so skewed, close to log-normal: Cox's interval
    // for a log-normal mean, mu + s^2/2 +- 1.96 sqrt(s^2/m + s^4/(2(m-1))), is wider above than
    // the normal one. The half-width is the wider of the two, relative to the estimate.
    long double mu = 0, s2 = 0;
    for (long double l : log_w) mu += l;
    mu /= static_cast<long double>(m);
    for (long double l : log_w) s2 += (l - mu) * (l - mu);
    s2 = m > 1 ? s2 / static_cast<long double>(m - 1) : 0;
    const long double centre = mu + s2 / 2;
    const long double half =
        1.96L * std::sqrt(s2 / static_cast<long double>(m) + s2 * s2 / (2.0L * static_cast<long double>(std::max<std::size_t>(m - 1, 1))));
    const double above = static_cast<double>(std::exp(centre + half - out.log_mean) - 1);
    const double under = static_cast<double>(1 - std::exp(centre - half - out.log_mean));
    out.half_width = std::max({normal, above, under});
    return out;
  };
  // A pilot run measures the spread; the estimate comes from a fresh run of the size the
  // pilot asks for. Stopping a single run once its interval looks narrow enough would favour
  // the runs that have not yet met a rare large weight, and their intervals fall short.
  const std::size_t cap = std::max<std::size_t>(std::min(opt.max_samples, opt.max_sample_steps / std::max<std::size_t>(n, 1)), 1);
  const Sampled pilot = run(std::min<std::size_t>(2000, cap));
  const double wanted = 2.0 * static_cast<double>(pilot.samples) *
                        std::pow(pilot.half_width / std::max(opt.target_rel_error, 1e-6), 2);
  const std::size_t m = static_cast<std::size_t>(std::clamp(std::ceil(wanted), static_cast<double>(pilot.samples), static_cast<double>(cap)));
  return run(m);
}

/// A proven lower bound: parts grouped by the length of the longest chain below them may be
/// placed group after group in any order within each group.
long double layered_lower_bound(const std::vector<PartSet>& pred) {
  const std::size_t n = pred.size();
  std::vector<std::size_t> level(n, 0), size(n + 1, 0);
  const auto order = topological_sequence(pred);
  for (PartIndex x : *order) {
    pred[x].for_each([&](std::size_t p) { level[x] = std::max(level[x], level[p] + 1); });
    ++size[level[x]];
  }
  long double log_b = 0;
  for (std::size_t s : size) log_b += std::lgamma(static_cast<long double>(s) + 1);
  return log_b;
}

/// Multiplies t by C(placed + m, m).
void times_binomial(Tally& t, Factorials& fact, std::size_t placed, std::size_t m) {
  t.times(fact[placed + m] / (fact[placed] * fact[m]));
}

std::vector<PartSet> induced(const std::vector<PartSet>& pred, const std::vector<std::size_t>& keep) {
  std::vector<int> index(pred.size(), -1);
  for (std::size_t i = 0; i < keep.size(); ++i) index[keep[i]] = static_cast<int>(i);
  std::vector<PartSet> sub(keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i)
    pred[keep[i]].for_each([&](std::size_t p) {
      if (index[p] >= 0) sub[i].insert(static_cast<std::size_t>(index[p]));
    });
  return sub;
}

/// Multiplies t by the number of linear extensions of the (acyclic) relation pred.
/// Decomposes first: parts before or after all others change nothing, and independent
/// components interleave freely (n! / prod n_i!). What is left is counted by dynamic
/// programming over its downsets.
void count_into(const std::vector<PartSet>& pred, const CountOptions& opt, Tally& t) {
  const std::size_t n = pred.size();
  if (n <= 1) return;
  // transitive closure: below[x] = everything that must precede x
  std::vector<PartSet> below(pred);
  const auto order = topological_sequence(pred);
  for (PartIndex x : *order) pred[x].for_each([&](std::size_t p) { below[x] = below[x] | below[p]; });
  std::vector<std::size_t> above_count(n, 0);
  for (std::size_t x = 0; x < n; ++x) below[x].for_each([&](std::size_t p) { ++above_count[p]; });
  std::vector<std::size_t> keep;
  for (std::size_t x = 0; x < n; ++x)
    if (below[x].size() != n - 1 && above_count[x] != n - 1) keep.push_back(x);
  if (keep.size() != n) {
    count_into(induced(pred, keep), opt, t);
    return;
  }
  const auto comps = components(pred);
  if (comps.size() > 1) {
    std::size_t placed = 0;
    for (const auto& comp : comps) {
      std::vector<std::size_t> idx(comp.begin(), comp.end());
      count_into(induced(pred, idx), opt, t);
      times_binomial(t, t.fact, placed, comp.size());
      placed += comp.size();
    }
    return;
  }
  // one connected, indecomposable piece: every subset, when the budget allows them all
  if (n <= 20 && t.states + (std::size_t{1} << n) <= opt.max_states) {
    std::uint64_t v = 0;
    dense_count(pred, v);  // at most 20! < 2^64
    t.states += std::size_t{1} << n;
    t.times(Big{v});
    return;
  }
  const std::size_t budget = opt.max_states > t.states ? opt.max_states - t.states : 0;
  SplitCounter split(below, budget, t.fact, opt.cancel);
  const auto e = split.run();
  t.states += split.states();
  if (e) {
    t.times(*e);
    return;
  }
  t.exact = false;
  if (opt.max_samples == 0) {
    t.bounded = true;
    t.log_value += chain_log_bound(pred);
    t.log_lower += layered_lower_bound(pred);
    return;
  }
  const Sampled est = sample_count(pred, opt, t.seed);
  t.seed = t.seed * 0x9e3779b97f4a7c15ULL + 1;  // the next piece draws other numbers
  t.log_value += est.log_mean;
  t.log_lower += est.log_mean;
  t.rel_var += (est.half_width / 1.96) * (est.half_width / 1.96);
  t.samples += est.samples;
}

}  // namespace

namespace {
/// An exact count of `v` sequences, with every field as count_sequences() sets it.
SequenceCount exact_count(const Big& v) {
  SequenceCount c;
  c.digits = v.str();
  c.big = v > 0 && boost::multiprecision::msb(v) >= 128;
  if (!c.big) {
    const auto low = static_cast<std::uint64_t>(v & UINT64_MAX);
    const auto high = static_cast<std::uint64_t>(v >> 64);
    c.value = u128{high} << 64 | low;
    c.approx = static_cast<double>(c.value);
    c.log10 = std::log10(c.approx);
  } else {
    constexpr long double kLn10 = 2.302585092994045684L;
    c.log10 = static_cast<double>(big_log(v) / kLn10);
    c.approx = c.log10 < 308 ? std::pow(10.0, c.log10) : INFINITY;
  }
  return c;
}
}  // namespace

SequenceCount count_sequences(const std::vector<PartSet>& pred, CountOptions opt) {
  SequenceCount c;
  if (!topological_sequence(pred)) return c;  // a cycle: 0, exactly
  Tally t;
  t.seed = opt.seed;
  try {
    count_into(pred, opt, t);
  } catch (const Cancelled&) {
    c.cancelled = true;
    return c;
  }
  c.states = t.states;
  constexpr long double kLn10 = 2.302585092994045684L;
  c.log10 = static_cast<double>(t.log_value / kLn10);
  c.approx = static_cast<double>(std::exp(t.log_value));  // inf beyond a double: log10 has it
  if (t.exact) {
    SequenceCount e = exact_count(t.value);
    e.states = c.states;
    return e;
  } else if (t.bounded) {
    c.kind = SequenceCount::Kind::UpperBound;
    c.lower_log10 = static_cast<double>(t.log_lower / kLn10);
  } else {
    c.kind = SequenceCount::Kind::Estimate;
    c.rel_error = 1.96 * std::sqrt(t.rel_var);
    c.samples = t.samples;
  }
  return c;
}


std::optional<SequenceCount> exact_difference(const SequenceCount& a, const SequenceCount& b) {
  if (!a.exact() || !b.exact()) return std::nullopt;
  const Big d = Big(a.digits) - Big(b.digits);
  if (d < 0) return std::nullopt;
  return exact_count(d);
}

SequenceCount count_sequences(const KnowledgeBase& kb, bool with_physical, CountOptions opt) {
  return count_sequences(kb.predecessors(true, with_physical), opt);
}

}  // namespace heed
