#include "heed/constraints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <unordered_set>

namespace heed {

namespace {

Constraint part_pair(PartIndex a, PartIndex b, double w, bool soft) {
  Constraint c;
  c.level = Constraint::Level::Part;
  c.before = a;
  c.after = b;
  c.weight = w;
  c.soft = soft;
  return c;
}

/// Position of action x in a recipe, or -1.
int recipe_pos(const std::vector<Action>& recipe, Action x) {
  auto it = std::find(recipe.begin(), recipe.end(), x);
  return it == recipe.end() ? -1 : static_cast<int>(it - recipe.begin());
}

/// Can the action constraint hold on its part? (q absent: vacuous; p absent or after q: never.)
bool action_satisfiable(const Assembly& as, const Constraint& c) {
  const auto& r = as.parts[c.part].recipe;
  const int pq = recipe_pos(r, c.q);
  if (pq < 0) return true;
  const int pp = recipe_pos(r, c.p);
  return pp >= 0 && pp < pq;
}

std::string recipe_text(const Assembly& as, PartIndex part) {
  std::vector<std::string_view> names;
  for (Action a : as.parts[part].recipe) names.push_back(to_string(a));
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

std::vector<Constraint> expand(const Assembly& assembly, const std::vector<Predicate>& preds, double weight,
                               bool soft) {
  std::vector<Constraint> out;
  const auto n = static_cast<PartIndex>(assembly.size());
  // Every constraint of one call has the same weight and softness: a pair (or a part's two
  // actions) identifies it. A hash set keeps this linear (a set form of 250 x 250 parts is
  // 62,500 pairs; comparing each with those before it took seconds).
  std::unordered_set<std::uint64_t> seen;
  auto push = [&](const Constraint& c) {
    const std::uint64_t key = c.level == Constraint::Level::Part
                                  ? (std::uint64_t{c.before} << 32 | c.after)
                                  : (std::uint64_t{1} << 63 | std::uint64_t{c.part} << 16 |
                                     std::uint64_t{static_cast<std::uint8_t>(c.p)} << 8 | static_cast<std::uint8_t>(c.q));
    if (seen.insert(key).second) out.push_back(c);
  };
  for (const auto& pred : preds) {
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Before>) {
            if (p.a != p.b) push(part_pair(p.a, p.b, weight, soft));
          } else if constexpr (std::is_same_v<T, First>) {
            for (PartIndex o = 0; o < n; ++o)
              if (o != p.x) push(part_pair(p.x, o, weight, soft));
          } else if constexpr (std::is_same_v<T, Last>) {
            for (PartIndex o = 0; o < n; ++o)
              if (o != p.x) push(part_pair(o, p.x, weight, soft));
          } else if constexpr (std::is_same_v<T, SetBefore>) {
            p.earlier.for_each([&](std::size_t a) {
              p.later.for_each([&](std::size_t b) {
                if (a != b) push(part_pair(static_cast<PartIndex>(a), static_cast<PartIndex>(b), weight, soft));
              });
            });
          } else if constexpr (std::is_same_v<T, ActionBefore>) {
            if (p.p == p.q) return;
            p.parts.for_each([&](std::size_t x) {
              Constraint c;
              c.level = Constraint::Level::Action;
              c.part = static_cast<PartIndex>(x);
              c.p = p.p;
              c.q = p.q;
              c.weight = weight;
              c.soft = soft;
              push(c);
            });
          }
        },
        pred);
  }
  return out;
}

KnowledgeBase::KnowledgeBase(const Assembly& assembly) : assembly_(&assembly) { rebuild(); }

std::vector<const Advice*> KnowledgeBase::active() const {
  std::vector<const Advice*> out;
  for (const auto& a : history_)
    if (!a.retracted) out.push_back(&a);
  return out;
}

const Advice* KnowledgeBase::find(AdviceId id) const {
  for (const auto& a : history_)
    if (a.id == id) return &a;
  return nullptr;
}

std::size_t KnowledgeBase::part_constraint_count() const {
  return static_cast<std::size_t>(std::count_if(effective_.begin(), effective_.end(),
                                                [](const Constraint& c) { return c.level == Constraint::Level::Part; }));
}
std::size_t KnowledgeBase::action_constraint_count() const { return effective_.size() - part_constraint_count(); }

void KnowledgeBase::rebuild() {
  effective_.clear();
  for (const auto& adv : history_) {
    if (adv.retracted) continue;
    for (Constraint c : adv.constraints) {
      c.source = adv.id;
      auto it = std::find_if(effective_.begin(), effective_.end(), [&](const Constraint& e) {
        Constraint probe = c;
        probe.soft = e.soft;
        return e.same_predicate(probe);
      });
      if (it == effective_.end()) {
        effective_.push_back(c);
      } else if (it->soft && !c.soft) {
        *it = c;  // hard advice supersedes the same soft advice
      }
    }
  }
  // steering(): hard advice, physics, then each soft wish in turn that leaves them acyclic.
  const std::size_t n = assembly_->size();
  std::vector<PartSet> below(n);  // below[x]: every part that must come before x
  auto add_edge = [&](PartIndex a, PartIndex b) {
    const PartSet gained = below[a].with(a);
    for (std::size_t y = 0; y < n; ++y)
      if (y == b || below[y].contains(b)) below[y] = below[y] | gained;
  };
  for (auto [b, a] : assembly_->physical) add_edge(b, a);
  for (const auto& c : effective_)
    if (c.level == Constraint::Level::Part && !c.soft) add_edge(c.before, c.after);
  steering_.clear();
  unmet_.clear();
  for (const auto& c : effective_) {
    if (!c.soft) {
      steering_.push_back(c);
      continue;
    }
    const bool possible = c.level == Constraint::Level::Part
                              ? c.before != c.after && !below[c.before].contains(c.after)
                              : action_satisfiable(*assembly_, c);
    if (!possible) {
      unmet_.push_back(c);
      continue;
    }
    if (c.level == Constraint::Level::Part) add_edge(c.before, c.after);
    steering_.push_back(c);
  }
}

std::vector<PartSet> KnowledgeBase::predecessors(bool with_advice, bool with_physical) const {
  std::vector<PartSet> pred(assembly_->size());
  if (with_physical)
    for (auto [b, a] : assembly_->physical) pred[a].insert(b);
  if (with_advice)
    for (const auto& c : effective_)
      if (c.level == Constraint::Level::Part && !c.soft) pred[c.after].insert(c.before);
  return pred;
}

bool KnowledgeBase::implies_before(PartIndex a, PartIndex b, bool with_physical) const {
  if (a == b) return false;
  const auto pred = predecessors(true, with_physical);
  // search backwards from b for a
  PartSet seen;
  std::vector<PartIndex> stack{b};
  while (!stack.empty()) {
    PartIndex x = stack.back();
    stack.pop_back();
    bool found = false;
    pred[x].for_each([&](std::size_t p) {
      if (p == a) found = true;
      if (!seen.contains(p)) {
        seen.insert(p);
        stack.push_back(static_cast<PartIndex>(p));
      }
    });
    if (found) return true;
  }
  return false;
}

std::optional<Conflict> KnowledgeBase::find_conflict(const std::vector<Constraint>& extra) const {
  const Assembly& as = *assembly_;
  const std::size_t n = as.size();
  // Edge provenance: 0 = this new advice, nullopt = physics, else an earlier advice.
  struct Edge {
    PartIndex to;
    std::optional<AdviceId> advice;
  };
  std::vector<std::vector<Edge>> out(n);
  auto has_edge = [&](PartIndex u, PartIndex v) {
    return std::any_of(out[u].begin(), out[u].end(), [&](const Edge& e) { return e.to == v; });
  };
  for (const auto& c : effective_)
    if (c.level == Constraint::Level::Part && !c.soft) out[c.before].push_back({c.after, c.source});
  for (auto [b, a] : as.physical)
    if (!has_edge(b, a)) out[b].push_back({a, std::nullopt});

  for (const auto& c : extra) {
    if (c.soft) continue;
    if (c.level == Constraint::Level::Action) {
      if (!action_satisfiable(as, c)) {
        Conflict conf;
        conf.offending = c;
        conf.message = fmt::format("{} {} before {} contradicts the recipe of {} ({})", as.parts[c.part].id,
                                   to_string(c.p), to_string(c.q), as.parts[c.part].id, recipe_text(as, c.part));
        return conf;
      }
      continue;
    }
    // Is there a path after -> ... -> before? BFS with parents.
    std::vector<int> parent(n, -1);
    std::vector<std::optional<AdviceId>> via(n);
    std::vector<bool> seen(n, false);
    std::deque<PartIndex> q{c.after};
    seen[c.after] = true;
    bool found = false;
    while (!q.empty() && !found) {
      PartIndex u = q.front();
      q.pop_front();
      for (const auto& e : out[u]) {
        if (seen[e.to]) continue;
        seen[e.to] = true;
        parent[e.to] = u;
        via[e.to] = e.advice;
        if (e.to == c.before) {
          found = true;
          break;
        }
        q.push_back(e.to);
      }
    }
    if (!found) {
      out[c.before].push_back({c.after, AdviceId{0}});
      continue;
    }
    Conflict conf;
    conf.offending = c;
    for (PartIndex v = c.before; v != c.after; v = static_cast<PartIndex>(parent[v]))
      conf.path.push_back({static_cast<PartIndex>(parent[v]), v, via[v]});
    std::reverse(conf.path.begin(), conf.path.end());
    std::vector<std::string> reasons;
    for (const auto& l : conf.path) {
      std::string why;
      if (!l.advice) why = "the assembly's physical precedence";
      else if (*l.advice == 0) why = "this same sentence";
      else if (const Advice* adv = find(*l.advice)) why = fmt::format("advice {}: \"{}\"", adv->id, adv->text);
      else why = fmt::format("advice {}", *l.advice);
      reasons.push_back(fmt::format("{} before {} ({})", as.parts[l.before].id, as.parts[l.after].id, why));
    }
    conf.message = fmt::format("{} before {} contradicts {}", as.parts[c.before].id, as.parts[c.after].id,
                               fmt::join(reasons, ", then "));
    return conf;
  }
  return std::nullopt;
}

AddResult KnowledgeBase::check(const std::vector<Predicate>& preds, double weight, bool soft) const {
  AddResult r;
  const auto cs = expand(*assembly_, preds, weight, soft);
  if (auto conf = find_conflict(cs)) {
    r.conflict = std::move(conf);
    return r;
  }
  r.ok = true;
  for (const auto& c : cs) {
    const bool dup = std::any_of(effective_.begin(), effective_.end(), [&](const Constraint& e) {
      if (e.soft && !c.soft) return false;  // hard advice upgrades soft advice
      Constraint probe = c;
      probe.soft = e.soft;
      return e.same_predicate(probe);
    });
    (dup ? r.duplicates : r.added).push_back(c);
    if (c.soft) {
      const bool impossible = c.level == Constraint::Level::Part ? contradicts(c.before, c.after)
                                                                 : !action_satisfiable(*assembly_, c);
      if (impossible) r.unsatisfiable.push_back(c);
    }
  }
  return r;
}

namespace {
std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

AddResult KnowledgeBase::add_free(std::string text, std::vector<std::pair<PartIndex, PartIndex>> pairs,
                                  std::int64_t episode) {
  Advice adv;
  adv.id = next_id_++;
  adv.text = std::move(text);
  adv.free = std::move(pairs);
  adv.episode = episode;
  adv.unix_ms = now_ms();
  AddResult r;
  r.ok = true;
  r.id = adv.id;
  history_.push_back(std::move(adv));
  return r;  // no constraint: nothing to rebuild
}

std::vector<PartSet> KnowledgeBase::free_pairs() const {
  std::vector<PartSet> out(assembly_->size());
  for (const auto& adv : history_)
    if (!adv.retracted)
      for (auto [a, b] : adv.free)
        if (a < out.size() && b < out.size() && a != b) out[a].insert(b), out[b].insert(a);
  return out;
}

AddResult KnowledgeBase::add(std::string text, const std::vector<Predicate>& preds, double weight, bool soft,
                             std::int64_t episode) {
  AddResult r = check(preds, weight, soft);
  if (!r.ok) return r;
  Advice adv;
  adv.id = next_id_++;
  adv.text = std::move(text);
  adv.predicates = preds;
  adv.constraints = expand(*assembly_, preds, weight, soft);
  adv.weight = weight;
  adv.soft = soft;
  adv.episode = episode;
  adv.unix_ms = now_ms();
  r.id = adv.id;
  for (auto* list : {&r.added, &r.duplicates, &r.unsatisfiable})
    for (auto& c : *list) c.source = adv.id;
  const std::vector<Constraint> unmet_before = unmet_;
  history_.push_back(std::move(adv));
  rebuild();
  // What this advice changed among the wishes that cannot be met.
  for (const auto& c : unmet_) {
    const bool known = std::any_of(unmet_before.begin(), unmet_before.end(), [&](const Constraint& e) { return e == c; });
    if (c.source == r.id) {
      const bool by_hard = std::any_of(r.unsatisfiable.begin(), r.unsatisfiable.end(),
                                       [&](const Constraint& e) { return e.same_predicate(c); });
      if (!by_hard) r.against_wishes.push_back(c);
    } else if (!known) {
      r.now_unmet.push_back(c);
    }
  }
  return r;
}

bool KnowledgeBase::retract(AdviceId id) {
  for (auto& a : history_)
    if (a.id == id && !a.retracted) {
      a.retracted = true;
      rebuild();
      return true;
    }
  return false;
}

void KnowledgeBase::restore(Advice advice) {
  next_id_ = std::max(next_id_, advice.id + 1);
  history_.push_back(std::move(advice));
  rebuild();
}

std::string describe(const Assembly& as, const Constraint& c) {
  std::string s = c.level == Constraint::Level::Part
                      ? fmt::format("before({}, {})", as.parts[c.before].id, as.parts[c.after].id)
                      : fmt::format("before({}, {}) on {}", to_string(c.p), to_string(c.q), as.parts[c.part].id);
  if (c.soft) s += fmt::format(" [soft, w={}]", c.weight);
  else if (c.weight != kDefaultWeight) s += fmt::format(" [w={}]", c.weight);
  return s;
}

namespace {
std::string set_text(const Assembly& as, const PartSet& s) {
  std::vector<std::string_view> ids;
  s.for_each([&](std::size_t i) { ids.push_back(as.parts[i].id); });
  return fmt::format("{{{}}}", fmt::join(ids, ", "));
}
}  // namespace

std::string contradiction_head(const std::optional<Conflict>& conflict) {
  if (!conflict) return "this contradicts accepted advice";
  bool advice = false, physics = false;
  for (const auto& l : conflict->path) {
    if (!l.advice) physics = true;
    else if (*l.advice != 0) advice = true;
  }
  if (advice && physics) return "this contradicts accepted advice and the physics";
  if (physics) return "this contradicts the physics";
  if (advice) return "this contradicts accepted advice";
  return "this contradicts itself";
}

namespace {
/// Does the physics (`preds`: each part's physical predecessors) put every other part before b,
/// transitively?
bool physically_last(const std::vector<std::vector<PartIndex>>& preds, PartIndex b) {
  std::vector<bool> seen(preds.size(), false);
  std::vector<PartIndex> todo{b};
  std::size_t reached = 0;
  while (!todo.empty()) {
    const PartIndex x = todo.back();
    todo.pop_back();
    for (PartIndex y : preds[x])
      if (!seen[y] && y != b) seen[y] = true, ++reached, todo.push_back(y);
  }
  return reached + 1 == preds.size();
}
}  // namespace

std::vector<std::string> describe_physics_broken(const Assembly& as, const std::vector<Constraint>& broken) {
  std::vector<PartIndex> order;  // the parts placed too early, first seen first
  std::vector<std::vector<std::string_view>> missing(as.size());
  for (const Constraint& c : broken) {
    if (c.level != Constraint::Level::Part) continue;
    if (missing[c.after].empty()) order.push_back(c.after);
    missing[c.after].push_back(as.parts[c.before].id);
  }
  std::vector<std::vector<PartIndex>> preds(as.size());
  if (!order.empty())
    for (const auto& p : as.physical) preds[p.after].push_back(p.before);
  std::vector<std::string> out;
  for (PartIndex b : order) {
    const auto& m = missing[b];
    if (physically_last(preds, b)) {
      out.push_back(fmt::format("{} must come last", as.parts[b].id));
      continue;
    }
    std::string list(m.front());
    for (std::size_t i = 1; i < m.size(); ++i) list += fmt::format("{}{}", i + 1 == m.size() ? " and " : ", ", m[i]);
    out.push_back(fmt::format("{} must come after {}", as.parts[b].id, list));
  }
  return out;
}

std::string describe(const Assembly& as, const Predicate& pred) {
  return std::visit(
      [&](const auto& p) -> std::string {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, Before>) return fmt::format("before({}, {})", as.parts[p.a].id, as.parts[p.b].id);
        else if constexpr (std::is_same_v<T, First>) return fmt::format("first({})", as.parts[p.x].id);
        else if constexpr (std::is_same_v<T, Last>) return fmt::format("last({})", as.parts[p.x].id);
        else if constexpr (std::is_same_v<T, SetBefore>)
          return fmt::format("before({}, {})", set_text(as, p.earlier), set_text(as, p.later));
        else return fmt::format("before({}, {}) on {}", to_string(p.p), to_string(p.q), set_text(as, p.parts));
      },
      pred);
}

}  // namespace heed
