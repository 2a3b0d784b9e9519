#include "heed/counting.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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
    case Kind::Exact: return to_decimal(value);
    case Kind::Approximate: return fmt::format("about {}", scientific(log10));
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

template <class Num>
struct Layered {
  // Returns false when a layer exceeds the limit.
  static bool run(const std::vector<PartSet>& pred, std::size_t limit, std::size_t budget, Num& result,
                  std::size_t& states, bool& overflow, const std::atomic<bool>* cancel) {
    const std::size_t n = pred.size();
    std::unordered_map<PartSet, Num, PartSetHash> layer{{PartSet{}, Num{1}}}, next;
    overflow = false;
    states = 1;
    std::size_t visited = 0;
    for (std::size_t k = 0; k < n; ++k) {
      next.clear();
      for (const auto& [s, count] : layer) {
        for (std::size_t x = 0; x < n; ++x) {
          if (s.contains(x) || !pred[x].subset_of(s)) continue;
          Num& slot = next[s.with(x)];
          if constexpr (std::is_same_v<Num, u128>) {
            if (__builtin_add_overflow(slot, count, &slot)) overflow = true;
          } else {
            slot += count;
          }
        }
        if (next.size() > limit || states + next.size() > budget) return false;
        if ((++visited & 1023) == 0) check_cancel(cancel);
      }
      states += next.size();
      std::swap(layer, next);
      if (layer.empty()) {  // a cycle: no sequence at all
        result = Num{0};
        return true;
      }
    }
    result = layer.empty() ? Num{0} : layer.begin()->second;
    return true;
  }
};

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

/// A count in progress: exact while it fits in 128 bits, its logarithm always.
struct Tally {
  bool exact = true;
  bool estimated = false;
  bool bounded = false;
  u128 value = 1;
  long double log_value = 0;
  long double log_lower = 0;  ///< a proven lower bound, where a factor is only bounded
  double rel_var = 0;         ///< squared relative standard errors of the estimated factors
  std::size_t samples = 0;
  std::size_t states = 0;
  std::uint64_t seed = 1;     ///< for the next estimated factor

  void times(u128 f, long double log_f) {
    log_value += log_f;
    log_lower += log_f;
    if (exact && __builtin_mul_overflow(value, f, &value)) exact = false;
  }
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
void times_binomial(Tally& t, std::size_t placed, std::size_t m) {
  const long double log_b = std::lgamma(static_cast<long double>(placed + m) + 1) -
                            std::lgamma(static_cast<long double>(placed) + 1) -
                            std::lgamma(static_cast<long double>(m) + 1);
  u128 binom = 1;
  bool ok = true;
  for (std::size_t k = 1; k <= m && ok; ++k) {
    u128 next = 0;
    if (__builtin_mul_overflow(binom, static_cast<u128>(placed + k), &next)) ok = false;
    binom = next / k;  // C(placed+k, k) = C(placed+k-1, k-1) * (placed+k) / k, integral
  }
  if (!ok) t.exact = false;
  t.times(ok ? binom : 1, log_b);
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
      times_binomial(t, placed, comp.size());
      placed += comp.size();
    }
    return;
  }
  // one connected, indecomposable piece: every subset, when the budget allows them all
  if (n <= 20 && t.states + (std::size_t{1} << n) <= opt.max_states) {
    std::uint64_t v = 0;
    dense_count(pred, v);  // at most 20! < 2^64
    t.states += std::size_t{1} << n;
    t.times(v, std::log(static_cast<long double>(v)));
    return;
  }
  u128 e = 0;
  bool overflow = false;
  std::size_t states = 0;
  const std::size_t budget = opt.max_states > t.states ? opt.max_states - t.states : 0;
  if (Layered<u128>::run(pred, opt.max_states_per_layer, budget, e, states, overflow, opt.cancel)) {
    t.states += states;
    if (!overflow) {
      t.times(e, std::log(static_cast<long double>(e)));
      return;
    }
    long double approx = 0;
    Layered<long double>::run(pred, opt.max_states_per_layer, budget, approx, states, overflow, opt.cancel);
    t.exact = false;
    t.log_value += std::log(approx);
    t.log_lower += std::log(approx);
    return;
  }
  t.states += states;
  t.exact = false;
  if (opt.max_samples == 0) {
    t.bounded = true;
    t.log_value += chain_log_bound(pred);
    t.log_lower += layered_lower_bound(pred);
    return;
  }
  const Sampled est = sample_count(pred, opt, t.seed);
  t.seed = t.seed * 0x9e3779b97f4a7c15ULL + 1;  // the next piece draws other numbers
  t.estimated = true;
  t.log_value += est.log_mean;
  t.log_lower += est.log_mean;
  t.rel_var += (est.half_width / 1.96) * (est.half_width / 1.96);
  t.samples += est.samples;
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
    c.value = t.value;
    c.approx = static_cast<double>(t.value);
    c.log10 = std::log10(c.approx);
  } else if (t.bounded) {
    c.kind = SequenceCount::Kind::UpperBound;
    c.lower_log10 = static_cast<double>(t.log_lower / kLn10);
  } else if (t.estimated) {
    c.kind = SequenceCount::Kind::Estimate;
    c.rel_error = 1.96 * std::sqrt(t.rel_var);
    c.samples = t.samples;
  } else {
    c.kind = SequenceCount::Kind::Approximate;
  }
  return c;
}

SequenceCount count_sequences(const KnowledgeBase& kb, bool with_physical, CountOptions opt) {
  return count_sequences(kb.predecessors(true, with_physical), opt);
}

}  // namespace heed
