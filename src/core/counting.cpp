#include "heed/counting.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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

std::string SequenceCount::text() const {
  switch (kind) {
    case Kind::Exact: return to_decimal(value);
    case Kind::Approximate: return fmt::format("about {:.4g}", approx);
    case Kind::UpperBound:
      return fmt::format("at most {:.4g} (an upper bound: too many partial orders to count exactly)", approx);
  }
  return {};
}

namespace {

template <class Num>
struct Layered {
  // Returns false when a layer exceeds the limit.
  static bool run(const std::vector<PartSet>& pred, std::size_t limit, Num& result, std::size_t& states,
                  bool& overflow) {
    const std::size_t n = pred.size();
    std::unordered_map<PartSet, Num, PartSetHash> layer{{PartSet{}, Num{1}}}, next;
    overflow = false;
    states = 1;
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
        if (next.size() > limit) return false;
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
double chain_bound(const std::vector<PartSet>& pred) {
  const std::size_t n = pred.size();
  std::vector<bool> used(n, false);
  double log_bound = std::lgamma(static_cast<double>(n) + 1.0);
  std::size_t remaining = n;
  while (remaining > 0) {
    // longest chain among unused parts, by DP over a topological order
    std::vector<int> best(n, 0), from(n, -1);
    auto order = topological_sequence(pred);
    if (!order) return 0.0;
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
    log_bound -= std::lgamma(static_cast<double>(len) + 1.0);
  }
  return std::exp(log_bound);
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
  bool bounded = false;
  u128 value = 1;
  long double log_value = 0;
  std::size_t states = 0;

  void times(u128 f, long double log_f) {
    log_value += log_f;
    if (exact && __builtin_mul_overflow(value, f, &value)) exact = false;
  }
};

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
  // one connected, indecomposable piece
  if (n <= 20) {
    std::uint64_t v = 0;
    dense_count(pred, v);  // at most 20! < 2^64
    t.states += std::size_t{1} << n;
    t.times(v, std::log(static_cast<long double>(v)));
    return;
  }
  u128 e = 0;
  bool overflow = false;
  std::size_t states = 0;
  if (Layered<u128>::run(pred, opt.max_states_per_layer, e, states, overflow)) {
    t.states += states;
    if (!overflow) {
      t.times(e, std::log(static_cast<long double>(e)));
      return;
    }
    long double approx = 0;
    Layered<long double>::run(pred, opt.max_states_per_layer, approx, states, overflow);
    t.exact = false;
    t.log_value += std::log(approx);
    return;
  }
  t.states += states;
  t.exact = false;
  t.bounded = true;
  t.log_value += std::log(static_cast<long double>(chain_bound(pred)));
}

}  // namespace

SequenceCount count_sequences(const std::vector<PartSet>& pred, CountOptions opt) {
  SequenceCount c;
  if (!topological_sequence(pred)) return c;  // a cycle: 0, exactly
  Tally t;
  count_into(pred, opt, t);
  c.states = t.states;
  c.approx = static_cast<double>(std::exp(t.log_value));
  if (t.exact) {
    c.value = t.value;
    c.approx = static_cast<double>(t.value);
  } else {
    c.kind = t.bounded ? SequenceCount::Kind::UpperBound : SequenceCount::Kind::Approximate;
  }
  return c;
}

SequenceCount count_sequences(const KnowledgeBase& kb, bool with_physical, CountOptions opt) {
  return count_sequences(kb.predecessors(true, with_physical), opt);
}

}  // namespace heed
