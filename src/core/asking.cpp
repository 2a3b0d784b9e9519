#include "heed/asking.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "heed/assembly.hpp"
#include "heed/costs.hpp"

namespace heed {

namespace {

/// The parts that can come next after the downset `done`.
PartSet addable(const std::vector<PartSet>& closure, const PartSet& done) {
  PartSet out;
  for (std::size_t x = 0; x < closure.size(); ++x)
    if (!done.contains(x) && closure[x].subset_of(done)) out.insert(x);
  return out;
}

/// Every downset, smallest first, or nothing when there are more than `limit`.
std::optional<std::vector<PartSet>> downsets(const std::vector<PartSet>& closure, std::size_t limit) {
  std::vector<PartSet> all{PartSet{}};
  std::unordered_map<PartSet, std::size_t, PartSetHash> seen{{PartSet{}, 0}};
  for (std::size_t i = 0; i < all.size(); ++i) {
    const PartSet here = all[i];
    bool over = false;
    addable(closure, here).for_each([&](std::size_t x) {
      const PartSet next = here.with(x);
      if (over || seen.count(next) != 0) return;
      if (all.size() >= limit) {
        over = true;
        return;
      }
      seen.emplace(next, all.size());
      all.push_back(next);
    });
    if (over) return std::nullopt;
  }
  return all;  // breadth first: by size
}

/// Exact shares: with f(I) the sequences of the downset I and g(I) those of the rest after
/// it, the sequences that place b right after I are f(I) g(I + b), and they put every part
/// of I before b.
PairShares exact_shares(const std::vector<PartSet>& closure, const std::vector<PartSet>& sets) {
  const std::size_t n = closure.size();
  std::unordered_map<PartSet, std::size_t, PartSetHash> index;
  index.reserve(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) index.emplace(sets[i], i);
  std::vector<long double> f(sets.size(), 0), g(sets.size(), 0);
  f[0] = 1;
  for (std::size_t i = 0; i < sets.size(); ++i)
    addable(closure, sets[i]).for_each([&](std::size_t x) { f[index.at(sets[i].with(x))] += f[i]; });
  for (std::size_t i = sets.size(); i-- > 0;) {
    const PartSet next = addable(closure, sets[i]);
    if (next.empty()) g[i] = 1;
    next.for_each([&](std::size_t x) { g[i] += g[index.at(sets[i].with(x))]; });
  }
  std::vector<long double> count(n * n, 0);
  for (std::size_t i = 0; i < sets.size(); ++i)
    addable(closure, sets[i]).for_each([&](std::size_t b) {
      const long double w = f[i] * g[index.at(sets[i].with(b))];
      sets[i].for_each([&](std::size_t a) { count[a * n + b] += w; });
    });
  PairShares s;
  s.parts = n;
  s.exact = true;
  s.downsets = sets.size();
  s.before.assign(n * n, 0.0);
  const long double total = g[0];
  for (std::size_t k = 0; k < n * n; ++k) s.before[k] = static_cast<double>(count[k] / total);
  return s;
}

/// One sequence that meets the closure (smallest index first).
std::vector<PartIndex> first_sequence(const std::vector<PartSet>& closure) {
  std::vector<PartIndex> seq;
  PartSet done;
  while (seq.size() < closure.size()) {
    const PartSet next = addable(closure, done);
    std::size_t x = closure.size();
    next.for_each([&](std::size_t i) { x = std::min(x, i); });
    if (x == closure.size()) break;  // a cycle: never for a relation the knowledge base accepted
    seq.push_back(static_cast<PartIndex>(x));
    done.insert(x);
  }
  return seq;
}

/// Estimated shares: the lazy chain of adjacent swaps (Karzanov and Khachiyan), whose
/// stationary distribution is uniform on the sequences, sampled every n steps.
PairShares sampled_shares(const std::vector<PartSet>& closure, const AskOptions& o) {
  const std::size_t n = closure.size();
  PairShares s;
  s.parts = n;
  std::vector<PartIndex> seq = first_sequence(closure);
  std::vector<std::uint64_t> count(n * n, 0);
  std::mt19937_64 rng(o.seed);
  const std::size_t burn = o.chain_steps / 10;
  for (std::size_t step = 0; step < o.chain_steps; ++step) {
    const std::uint64_t r = rng();
    const std::size_t i = static_cast<std::size_t>((r >> 1) % (n - 1));
    if ((r & 1U) != 0 && !closure[seq[i + 1]].contains(seq[i])) std::swap(seq[i], seq[i + 1]);
    if (step < burn || step % (2 * n) != 0) continue;
    ++s.samples;
    for (std::size_t x = 0; x < n; ++x)
      for (std::size_t y = x + 1; y < n; ++y) ++count[std::size_t{seq[x]} * n + seq[y]];
  }
  s.before.assign(n * n, 0.0);
  for (std::size_t k = 0; k < n * n; ++k)
    s.before[k] = s.samples == 0 ? 0.5 : static_cast<double>(count[k]) / static_cast<double>(s.samples);
  return s;
}

bool settled(const AskState& s, std::size_t a, std::size_t b) {
  return s.closure[b].contains(a) || s.closure[a].contains(b) || (a < s.free.size() && s.free[a].contains(b)) ||
         interchangeable(s, a, b);
}

}  // namespace

bool interchangeable(const AskState& s, std::size_t a, std::size_t b) {
  const bool same = std::any_of(s.identical.begin(), s.identical.end(),
                                [&](const PartSet& c) { return c.contains(a) && c.contains(b); });
  if (!same || a == b) return same;
  const PartSet both = PartSet{}.with(a).with(b);
  if ((s.closure[a] - both) != (s.closure[b] - both)) return false;
  for (std::size_t x = 0; x < s.closure.size(); ++x)
    if (s.closure[x].contains(a) != s.closure[x].contains(b)) return false;
  return true;
}

void describe_parts(AskState& state, const Assembly& assembly) {
  state.identical.clear();
  state.groups.clear();
  std::vector<bool> placed(assembly.size(), false);
  for (std::size_t i = 0; i < assembly.size(); ++i) {
    if (placed[i]) continue;
    PartSet same;
    const Part& p = assembly.parts[i];
    for (std::size_t j = i; j < assembly.size(); ++j) {
      const Part& q = assembly.parts[j];
      if (!placed[j] && q.name == p.name && q.colour == p.colour && q.recipe == p.recipe) same.insert(j), placed[j] = true;
    }
    if (same.size() >= 2) state.identical.push_back(same);
  }
  for (std::size_t i = 0; i < assembly.size(); ++i) {  // the kinds, by name: "the pegs" may be of two colours
    PartSet kind;
    for (std::size_t j = 0; j < assembly.size(); ++j)
      if (assembly.parts[j].name == assembly.parts[i].name) kind.insert(j);
    if (kind.size() >= 2 && std::find(state.groups.begin(), state.groups.end(), kind) == state.groups.end())
      state.groups.push_back(kind);
  }
  for (const auto& g : assembly.groups) {
    PartSet set;
    for (PartIndex x : g.parts) set.insert(x);
    if (set.size() >= 2) state.groups.push_back(set);
  }
}

double free_rate_of(std::size_t free_answers, std::size_t pair_answers) {
  if (free_answers == 0) return 0;
  return static_cast<double>(free_answers + 1) / static_cast<double>(pair_answers + 2);
}

std::vector<PartSet> demonstrated_free(std::size_t parts, const std::vector<std::vector<PartIndex>>& demos) {
  std::vector<PartSet> before(parts);  // before[b]: the parts a before b in some demonstration
  for (const auto& demo : demos) {
    PartSet seen;
    for (PartIndex x : demo) {
      if (x >= parts) continue;
      before[x] = before[x] | seen;
      seen.insert(x);
    }
  }
  std::vector<PartSet> out(parts);
  for (std::size_t b = 0; b < parts; ++b)
    before[b].for_each([&](std::size_t a) {
      if (before[a].contains(b)) out[b].insert(a);
    });
  return out;
}

std::vector<std::pair<PartIndex, PartIndex>> demonstrated_pairs(const AskState& s) {
  std::vector<std::pair<PartIndex, PartIndex>> out;
  for (std::size_t b = 0; b < s.candidates.size(); ++b)
    s.candidates[b].for_each([&](std::size_t a) {
      bool between = false;
      s.candidates[b].for_each([&](std::size_t c) { between = between || s.candidates[c].contains(a); });
      if (!between && !settled(s, a, b)) out.emplace_back(static_cast<PartIndex>(a), static_cast<PartIndex>(b));
    });
  return out;
}

std::vector<PartSet> transitive_closure(const std::vector<PartSet>& pred) {
  std::vector<PartSet> out(pred.size());
  for (std::size_t i = 0; i < pred.size(); ++i) {
    PartSet seen = pred[i], frontier = pred[i];
    while (!frontier.empty()) {
      PartSet next;
      frontier.for_each([&](std::size_t p) { next = next | pred[p]; });
      frontier = next - seen;
      seen = seen | next;
    }
    out[i] = seen;
  }
  return out;
}

PairShares pair_shares(const std::vector<PartSet>& closure, const AskOptions& options) {
  if (closure.size() < 2) {
    PairShares s;
    s.parts = closure.size();
    s.exact = true;
    s.before.assign(closure.size() * closure.size(), 0.0);
    return s;
  }
  if (auto sets = downsets(closure, options.max_downsets)) return exact_shares(closure, *sets);
  return sampled_shares(closure, options);
}

std::vector<std::pair<PartIndex, PartIndex>> open_pairs(const AskState& state) {
  std::vector<std::pair<PartIndex, PartIndex>> out;
  const std::size_t n = state.closure.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      if (!settled(state, a, b)) out.emplace_back(static_cast<PartIndex>(a), static_cast<PartIndex>(b));
  return out;
}

std::optional<PairQuestion> choose_question(const AskState& state, const AskOptions& options) {
  if (open_pairs(state).empty()) return std::nullopt;
  if (const auto shown = demonstrated_pairs(state); !shown.empty() && state.closure.size() >= 2 && state.free_rate <= 0) {
    if (auto sets = downsets(state.closure, options.max_downsets)) return choose_question(state, exact_shares(state.closure, *sets));
    PairQuestion q{shown.front().first, shown.front().second, 0.5, false, true, open_pairs(state).size()};
    q.share_known = false;
    return q;
  }
  return choose_question(state, pair_shares(state.closure, options));
}

namespace {

/// With costs: the most even of the near-equal pairs whose other answer slows the optimum, in
/// place of `best` (kept when none does, or the optimum is not known).
void prefer_plan_changing(const AskState& state, const PairShares& shares,
                          const std::vector<std::pair<PartIndex, PartIndex>>& pool, double best_gap, PairQuestion& best) {
  const AskCosts& c = *state.costs;
  const Optimum now = optimal_sequence(*c.model, state.closure, c.soft, c.optimum);
  if (!now.exact()) return;
  std::vector<std::size_t> at(state.closure.size(), 0);
  for (std::size_t i = 0; i < now.sequence.size(); ++i) at[now.sequence[i]] = i;
  std::vector<std::pair<double, std::size_t>> near;  // (gap, index in pool): the most even first
  for (std::size_t i = 0; i < pool.size(); ++i)
    if (const double gap = std::abs(shares.share(pool[i].first, pool[i].second) - 0.5); gap <= best_gap + c.near)
      near.emplace_back(gap, i);
  std::stable_sort(near.begin(), near.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  if (near.size() > c.max_tried) near.resize(c.max_tried);
  for (const auto& [gap, i] : near) {
    const auto [a, b] = pool[i];
    const PartIndex first = at[a] < at[b] ? a : b, second = first == a ? b : a;
    std::vector<PartSet> other = state.closure;  // the other answer: second before first
    other[first].insert(second);
    const Optimum then = optimal_sequence(*c.model, other, c.soft, c.optimum);
    if (!then.exact() || then.objective <= now.objective + 1e-9) continue;
    best = PairQuestion{a, b, shares.share(a, b), shares.exact, best.candidate, best.open};
    best.changes_plan = true;
    best.slow_first = second;
    best.slower_by = then.objective - now.objective;
    return;
  }
}

}  // namespace

std::optional<PairQuestion> choose_question(const AskState& state, const PairShares& shares) {
  const auto open = open_pairs(state);
  if (open.empty()) return std::nullopt;
  const auto demonstrated = state.free_rate > 0 ? std::vector<std::pair<PartIndex, PartIndex>>{} : demonstrated_pairs(state);
  const auto& pool = demonstrated.empty() ? open : demonstrated;
  PairQuestion best;
  double best_gap = 2;
  for (const auto& [a, b] : pool) {
    const double p = shares.share(a, b);
    const double gap = std::abs(p - 0.5);
    if (gap < best_gap) {  // strictly: ties keep the earlier pair
      best_gap = gap;
      best = PairQuestion{a, b, p, shares.exact, !demonstrated.empty(), open.size()};
    }
  }
  if (state.costs != nullptr && state.costs->model != nullptr && state.costs->model->present())
    prefer_plan_changing(state, shares, pool, best_gap, best);
  if (!best.candidate && best.share < 0.5) {  // asked with the likelier order first
    std::swap(best.a, best.b);
    best.share = 1.0 - best.share;
  }
  return best;
}

namespace {

double entropy(double p) {
  if (p <= 0 || p >= 1) return 0;
  return -p * std::log2(p) - (1 - p) * std::log2(1 - p);
}

/// The set grown from `seed` within `within`: parts unordered with every member, most free
/// pairs first, while the open pairs stay within `max_open`.
SetQuestion grow_set(const AskState& s, std::size_t seed, std::size_t max_open, const PartSet& within) {
  const std::size_t n = s.closure.size();
  SetQuestion q;
  q.parts.insert(seed);
  for (;;) {
    std::size_t best = n, best_free = 0, best_open = 0;
    within.for_each([&](std::size_t y) {
      if (q.parts.contains(y)) return;
      std::size_t free = 0, open = 0;
      bool ok = true;
      q.parts.for_each([&](std::size_t x) {
        if (s.closure[y].contains(x) || s.closure[x].contains(y)) ok = false;
        else if (s.free[y].contains(x) || interchangeable(s, x, y)) ++free;
        else ++open;
      });
      if (!ok || q.open + open > max_open) return;
      if (best == n || free > best_free || (free == best_free && open < best_open)) best = y, best_free = free, best_open = open;
    });
    if (best == n) return q;
    q.parts.insert(best);
    q.open += best_open;
  }
}

std::size_t open_among(const AskState& s, const PartSet& parts) {
  std::size_t open = 0;
  parts.for_each([&](std::size_t a) {
    parts.for_each([&](std::size_t b) { open += a < b && !settled(s, a, b) ? 1 : 0; });
  });
  return open;
}

bool unordered_among(const AskState& s, const PartSet& parts) {
  bool ok = true;
  parts.for_each([&](std::size_t b) { ok = ok && !s.closure[b].intersects(parts); });
  return ok;
}

/// The chance of "no" for `parts` (docs in asking.hpp): 0 when it holds a set that matters.
double chance_of_no(const AskState& s, const PartSet& parts, std::size_t open) {
  const double r = s.free_rate;
  double p = std::pow(r, static_cast<double>(open));
  std::size_t inside = 0;  // the open pairs of the smallest set that matters and holds these parts
  for (const PartSet& m : s.matter) {
    if (m.subset_of(parts)) return 0;
    if (parts.subset_of(m)) {
      const std::size_t mo = open_among(s, m);
      if (inside == 0 || mo < inside) inside = mo;
    }
  }
  if (inside > open) p = p * (1 - std::pow(r, static_cast<double>(inside - open))) / (1 - std::pow(r, static_cast<double>(inside)));
  return inside == open && inside > 0 ? 0 : p;
}

/// The sets to try: grown from each part, the layers and groups cut down to `max_open`, the
/// halves of each set that matters.
std::vector<PartSet> candidate_sets(const AskState& s, std::size_t max_open) {
  const std::size_t n = s.closure.size();
  const PartSet all = PartSet::first_n(n);
  std::vector<PartSet> out;
  for (std::size_t seed = 0; seed < n; ++seed) out.push_back(grow_set(s, seed, max_open, all).parts);
  std::vector<std::size_t> depth(n, 0);
  for (std::size_t round = 0; round < n; ++round)  // the longest chain below each part
    for (std::size_t b = 0; b < n; ++b) s.closure[b].for_each([&](std::size_t a) { depth[b] = std::max(depth[b], depth[a] + 1); });
  std::vector<PartSet> within = s.groups;
  for (std::size_t d = 0; d < n; ++d) {
    PartSet layer;
    for (std::size_t x = 0; x < n; ++x)
      if (depth[x] == d) layer.insert(x);
    if (layer.size() >= 2) within.push_back(layer);
  }
  for (const PartSet& w : within) w.for_each([&](std::size_t seed) { out.push_back(grow_set(s, seed, max_open, w).parts); });
  for (const PartSet& m : s.matter) {
    std::vector<std::size_t> members;
    m.for_each([&](std::size_t x) { members.push_back(x); });
    PartSet low, high;
    for (std::size_t i = 0; i < members.size(); ++i) (i < members.size() / 2 ? low : high).insert(members[i]);
    out.push_back(low);
    out.push_back(high);
  }
  return out;
}

}  // namespace

std::optional<SetQuestion> choose_set_question(const AskState& s, const PairQuestion& pair) {
  const double r = s.free_rate;
  const std::size_t n = s.closure.size();
  if (r <= 0 || r >= 1 || n > 128) return std::nullopt;
  const double pair_bits = entropy(r) + (1 - r) * entropy(pair.share);
  // Sets of up to twice the open pairs at which "no" is an even chance: on the participants'
  // targets 10.5 questions against 11.5 with sets of up to once (heed bench --ask).
  const auto half = static_cast<std::size_t>(std::max(2.0, std::round(2 * std::log(0.5) / std::log(r))));
  std::optional<SetQuestion> best;
  double best_bits = pair_bits;
  for (const PartSet& parts : candidate_sets(s, half)) {
    SetQuestion q;
    q.parts = parts;
    q.open = open_among(s, parts);
    if (q.open < 2 || !unordered_among(s, parts)) continue;
    q.p_free = chance_of_no(s, parts, q.open);
    const double bits = entropy(q.p_free);
    if (bits > best_bits + 1e-12) best_bits = bits, best = q;
  }
  return best;
}

std::vector<PartIndex> random_sequence(const std::vector<PartSet>& closure, std::uint64_t seed, std::size_t steps) {
  std::vector<PartIndex> seq = first_sequence(closure);
  const std::size_t n = seq.size();
  if (n < 2) return seq;
  std::mt19937_64 rng(seed);
  for (std::size_t step = 0; step < steps; ++step) {
    const std::uint64_t r = rng();
    const std::size_t i = static_cast<std::size_t>((r >> 1) % (n - 1));
    if ((r & 1U) != 0 && !closure[seq[i + 1]].contains(seq[i])) std::swap(seq[i], seq[i + 1]);
  }
  return seq;
}

std::vector<PartSet> common_order(std::size_t parts, const std::vector<std::vector<PartIndex>>& demos) {
  std::vector<PartSet> out(parts);
  for (std::size_t b = 0; b < parts; ++b) out[b] = PartSet::first_n(parts) - PartSet{}.with(b);
  for (const auto& demo : demos) {
    PartSet seen;
    for (PartIndex x : demo) {
      if (x < parts) out[x] = out[x] & seen;
      seen.insert(x);
    }
  }
  return out;
}

}  // namespace heed
