// Answers to questions about the advice (docs/grammar.md, "Questions").
#include "repl/questions.hpp"

#include <fmt/format.h>

#include <deque>
#include <optional>

#include "heed/closure.hpp"
#include "heed/count_json.hpp"
#include "heed/counting.hpp"

namespace heed::repl {

namespace {

std::vector<PartSet> closure(const KnowledgeBase& kb, bool with_advice = true) {
  return precedence_closure(kb, with_advice);
}

std::string ids(const Assembly& a, const std::vector<PartIndex>& parts) {
  std::vector<std::string_view> out;
  for (auto p : parts) out.push_back(a.parts[p].id);
  return fmt::format("{}", fmt::join(out, " → "));
}


/// Why a comes before b: the chain of advice and physics from a to b, if there is one.
std::optional<std::vector<std::string>> chain(const KnowledgeBase& kb, PartIndex a, PartIndex b) {
  const Assembly& as = kb.assembly();
  struct Edge {
    PartIndex to;
    std::string why;
  };
  std::vector<std::vector<Edge>> out(as.size());
  for (const auto& c : kb.constraints()) {
    if (c.level != Constraint::Level::Part || c.soft) continue;
    const Advice* adv = kb.find(c.source);
    out[c.before].push_back({c.after, adv ? fmt::format("advice {}: \"{}\"", adv->id, adv->text) : "advice"});
  }
  for (const auto& p : as.physical) out[p.before].push_back({p.after, "the physical precedence"});
  std::vector<int> from(as.size(), -1);
  std::vector<std::string> how(as.size());
  std::deque<PartIndex> q{a};
  from[a] = a;
  while (!q.empty()) {
    const PartIndex x = q.front();
    q.pop_front();
    if (x == b) break;
    for (const auto& e : out[x])
      if (from[e.to] < 0) {
        from[e.to] = x;
        how[e.to] = e.why;
        q.push_back(e.to);
      }
  }
  if (from[b] < 0) return std::nullopt;
  std::vector<std::string> steps;
  for (PartIndex x = b; x != a; x = static_cast<PartIndex>(from[x]))
    steps.insert(steps.begin(), fmt::format("{} before {} ({})", as.parts[static_cast<std::size_t>(from[x])].id,
                                            as.parts[x].id, how[x]));
  return steps;
}

KnownCounts count_all(const KnowledgeBase& kb, const KnowledgeBase& empty) {
  return KnownCounts{count_sequences(kb, true), count_sequences(kb, false), count_sequences(empty, true)};
}

}  // namespace

std::vector<PartIndex> example_order(const KnowledgeBase& kb) {
  const auto pred = kb.predecessors(true, true);
  std::vector<PartIndex> order;
  PartSet done;
  while (order.size() < pred.size()) {
    bool progress = false;
    for (std::size_t i = 0; i < pred.size(); ++i) {
      if (done.contains(i) || !(pred[i] - done).empty()) continue;
      order.push_back(static_cast<PartIndex>(i));
      done.insert(i);
      progress = true;
      break;
    }
    if (!progress) break;  // a cycle cannot be in the knowledge base; kept for safety
  }
  return order;
}

namespace {

const char* kind_name(Question::Kind k) {
  using K = Question::Kind;
  switch (k) {
    case K::Count: return "count";
    case K::Plan: return "plan";
    case K::First: return "first";
    case K::Last: return "last";
    case K::After: return "after";
    case K::Before: return "before";
    case K::Why: return "why";
    case K::Free: return "free";
    case K::Judge: return "judge";
    case K::General: return "general";
  }
  return "general";
}

/// One question being answered: what every kind of answer may use, and the answer so far.
/// Each kind is one member (count, plan, edge, neighbours, why, free, judge).
struct Asking {
  const Question& q;
  const KnowledgeBase& kb;
  const Assembly& as;
  const std::vector<PartIndex> own;  // the plan, or one order that meets the advice
  const std::string plan_words;
  const std::vector<PartSet> before;  // the closure of advice and physics
  const KnownCounts counts;
  Answer r;

  std::string count_text(const std::optional<SequenceCount>& c) const { return c ? c->text() : std::string("counting…"); }
  std::string count_line() {
    if (!counts.both || !counts.physics) r.counting = true;
    const bool one = counts.both && counts.both->exact() && counts.both->digits == "1";
    return fmt::format("{} sequence{} {} the advice and the physical precedence ({} physically possible without "
                       "advice){}",
                       count_text(counts.both), one ? "" : "s", one ? "meets" : "meet", count_text(counts.physics),
                       r.counting ? "; the count follows when it is ready" : "");
  }
  // Counts in JSON are numbers (or null while counting), as `sequences` is everywhere else.
  void put(const char* key, const std::optional<SequenceCount>& c) {
    if (c) put_count(r.json, key, *c);
    else r.json[key] = nullptr, r.json[std::string(key) + "_kind"] = "counting";
  }

  void count() {
    r.text = count_line();
    put("sequences", counts.both);
    put("physical_sequences", counts.physics);
    put("advice_only_sequences", counts.advice);
  }
  void plan() {
    r.text = fmt::format("{}: {}\n{}", plan_words, ids(as, own), count_line());
    r.json["plan"] = nlohmann::json::array();
    for (auto p : own) r.json["plan"].push_back(as.parts[p].id);
  }
  void edge();
  void neighbours();
  void why();
  void why_pair(PartIndex a, PartIndex b);
  void free();
  void judge();
};

void Asking::edge() {
  using K = Question::Kind;
  // The parts that can come first (nothing must precede them), or last.
  std::vector<std::string> can;
  for (std::size_t i = 0; i < as.size(); ++i) {
    bool ok = q.kind == K::First ? before[i].empty() : true;
    if (q.kind == K::Last)
      for (std::size_t j = 0; j < as.size() && ok; ++j) ok = !before[j].contains(i);
    if (ok) can.push_back(as.parts[i].id);
  }
  const char* edge = q.kind == K::First ? "first" : "last";
  const std::string in_plan = own.empty() ? "" : as.parts[q.kind == K::First ? own.front() : own.back()].id;
  r.text = can.size() == 1 ? fmt::format("{} must come {}", can.front(), edge)
                           : fmt::format("any of {} can come {}; {} has {} {}", fmt::join(can, ", "), edge,
                                         plan_words, in_plan, edge);
  r.json["can_be_" + std::string(edge)] = can;
}

void Asking::neighbours() {
  using K = Question::Kind;
  if (q.a.empty()) {
    r.text = "which part do you mean? Ask for example 'what comes after the shaft?'";
    return;
  }
  const PartIndex x = q.a.front();
  std::vector<std::string> must;
  for (std::size_t i = 0; i < as.size(); ++i) {
    const bool is = q.kind == K::After ? before[i].contains(x) : before[x].contains(i);
    if (is) must.push_back(as.parts[i].id);
  }
  const auto pos = std::find(own.begin(), own.end(), x);
  std::string next;
  if (pos != own.end()) {
    if (q.kind == K::After && pos + 1 != own.end()) next = as.parts[*(pos + 1)].id;
    if (q.kind == K::Before && pos != own.begin()) next = as.parts[*(pos - 1)].id;
  }
  const char* rel = q.kind == K::After ? "after" : "before";
  r.text = fmt::format("{} must come {} {}{}", must.empty() ? std::string("nothing") : fmt::format("{}", fmt::join(must, ", ")),
                       rel, as.parts[x].id,
                       next.empty() ? std::string() : fmt::format("; in {} it is directly {} {}", plan_words, rel == std::string("after") ? "followed by" : "preceded by", next));
  r.json["part"] = as.parts[x].id;
  r.json["must_come_" + std::string(rel)] = must;
}

void Asking::why() {
  if (q.a.empty()) {
    r.text = "why what? Ask for example 'why is the spacer before the lever?'";
    return;
  }
  const PartIndex a = q.a.front();
  if (!q.b.empty()) {
    why_pair(a, q.b.front());
    return;
  }
  std::vector<std::string> reasons;
  for (std::size_t i = 0; i < as.size(); ++i) {
    if (i == a) continue;
    if (before[a].contains(i)) {
      auto c = chain(kb, static_cast<PartIndex>(i), a);
      if (c && c->size() == 1) reasons.push_back(c->front());
    } else if (before[i].contains(a)) {
      auto c = chain(kb, a, static_cast<PartIndex>(i));
      if (c && c->size() == 1) reasons.push_back(c->front());
    }
  }
  const auto pos = std::find(own.begin(), own.end(), a);
  r.text = fmt::format("{} is number {} in {}{}", as.parts[a].id, pos - own.begin() + 1, plan_words,
                       reasons.empty() ? std::string(": no advice and no physics orders it")
                                       : fmt::format(", because:\n  {}", fmt::join(reasons, "\n  ")));
  r.json["because"] = reasons;
}

void Asking::why_pair(PartIndex a, PartIndex b) {
  auto fwd = chain(kb, a, b), back = chain(kb, b, a);
  if (fwd) {
    r.text = fmt::format("{} comes before {} because: {}", as.parts[a].id, as.parts[b].id, fmt::join(*fwd, "; "));
    r.json["because"] = *fwd;
  } else if (back) {  // a false premise: said first, then what is true
    r.text = fmt::format("{} does not come before {}: {} comes before {} because: {}", as.parts[a].id,
                         as.parts[b].id, as.parts[b].id, as.parts[a].id, fmt::join(*back, "; "));
    r.json["because"] = *back;
  } else {
    r.text = fmt::format("nothing orders {} and {}: either may come first", as.parts[a].id, as.parts[b].id);
    r.json["because"] = nlohmann::json::array();
  }
  r.json["premise_true"] = fwd.has_value();
}

void Asking::free() {
  // Pairs that neither the advice nor the physics orders.
  std::vector<std::string> pairs;
  std::size_t n = 0;
  for (std::size_t i = 0; i < as.size(); ++i)
    for (std::size_t j = i + 1; j < as.size(); ++j)
      if (!before[j].contains(i) && !before[i].contains(j)) {
        ++n;
        if (pairs.size() < 12) pairs.push_back(fmt::format("{}/{}", as.parts[i].id, as.parts[j].id));
      }
  PartSet mentioned;
  for (const Advice* adv : kb.active())
    for (const auto& c : adv->constraints) {
      if (c.level != Constraint::Level::Part) continue;
      mentioned.insert(c.before);
      mentioned.insert(c.after);
    }
  std::vector<std::string> untouched;
  (as.all() - mentioned).for_each([&](std::size_t i) { untouched.push_back(as.parts[i].id); });
  r.text = n == 0 ? "nothing is free: the advice and the physics fix one order"
                  : fmt::format("{} pair{} of parts are still free to go either way: {}{}", n, n == 1 ? "" : "s",
                                fmt::join(pairs, ", "), n > pairs.size() ? ", ..." : "");
  if (!untouched.empty()) r.text += fmt::format("\nno advice mentions {} yet", fmt::join(untouched, ", "));
  r.json["free_pairs"] = n;
  r.json["unmentioned"] = untouched;
}

void Asking::judge() {
  // The paper's Table 1 judgement, computed: what the advice rules out that the physics
  // allows (over-constraint), and what it still allows that the physics forbids.
  const auto phys = closure(KnowledgeBase(as));
  const auto adv = closure(kb, true);
  std::vector<std::string> over, under;
  for (std::size_t i = 0; i < as.size(); ++i)
    for (std::size_t j = 0; j < as.size(); ++j) {
      if (i == j) continue;
      if (adv[j].contains(i) && !phys[j].contains(i) && over.size() < 3)
        over.push_back(fmt::format("{} before {}", as.parts[i].id, as.parts[j].id));
      if (phys[j].contains(i) && !kb.implies_before(static_cast<PartIndex>(i), static_cast<PartIndex>(j), false) &&
          under.size() < 3)
        under.push_back(fmt::format("{} before {}", as.parts[j].id, as.parts[i].id));
    }
  std::string ruled_out = "none";
  if (!counts.both || !counts.physics) ruled_out = "(counting…)";
  else if (const auto d = exact_difference(*counts.physics, *counts.both)) ruled_out = d->text();
  r.text = fmt::format("{}\nover-constraining: the advice rules out {} of {} physically valid sequences{}\n"
                       "under-constraining: {}",
                       count_line(), ruled_out, count_text(counts.physics),
                       over.empty() ? std::string() : fmt::format(" (it insists on {})", fmt::join(over, "; ")),
                       under.empty() ? std::string("the advice alone already excludes every physically impossible order")
                                     : fmt::format("the advice alone would still allow physically impossible orders, "
                                                   "for example {}", fmt::join(under, "; ")));
  r.json["ruled_out"] = ruled_out;
  r.json["over"] = over;
  r.json["under"] = under;
}

}  // namespace

Answer answer(const Question& q, const KnowledgeBase& kb, const std::vector<PartIndex>* plan, const KnownCounts* known) {
  const Assembly& as = kb.assembly();
  Asking a{q, kb, as, plan ? *plan : example_order(kb), plan ? "the plan" : "one order that meets the advice",
           closure(kb), known ? *known : count_all(kb, KnowledgeBase(as)), Answer{}};
  a.r.json["question_kind"] = kind_name(q.kind);
  using K = Question::Kind;
  switch (q.kind) {
    case K::Count: a.count(); break;
    case K::Plan:
    case K::General: a.plan(); break;
    case K::First:
    case K::Last: a.edge(); break;
    case K::After:
    case K::Before: a.neighbours(); break;
    case K::Why: a.why(); break;
    case K::Free: a.free(); break;
    case K::Judge: a.judge(); break;
  }
  return std::move(a.r);
}

}  // namespace heed::repl
