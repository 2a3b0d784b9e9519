// The reference semantics: resolves the syntax tree of a sentence against the knowledge
// base (which parts "a yellow block", "the other red peg", "yellow" mean now) and produces
// the predicates. Plain C++; the grammar is behind parse_advice().
#include "grammar/translator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <new>
#include <utility>

#include "grammar/front.hpp"

namespace heed {

namespace grammar {
namespace {

/// A semantic error: where (offsets in the normalised text) and what.
struct Failure {
  std::size_t begin = 0, end = 0;
  std::string message;
  std::optional<Conflict> conflict;
};

struct Meaning {
  const ast::Ref* ref = nullptr;
  std::string text;
  PartSet kind;                     ///< every part the words name
  PartSet parts;                    ///< a set reference: the parts it stands for
  bool single = false;              ///< one part, chosen among `kind`
  std::optional<PartIndex> chosen;  ///< the part a single reference stands for, once chosen
  bool complement = false;          ///< "every other part": every part not on the other side
};
using Side = std::vector<Meaning>;

class Resolver {
 public:
  Resolver(const Vocabulary& v, const Normalised& n, const KnowledgeBase& kb, const PartSet* earlier_singled)
      : v_(v), n_(n), kb_(kb), scratch_(kb), all_(kb.assembly().all()), given_singled_(earlier_singled) {
    weight_ = n.soft ? kSoftWeight : kDefaultWeight;
  }

  void run(const ast::Sentence& s) {
    for (const auto& clause : s.clauses) {
      clause_ = &clause;
      std::vector<Predicate> preds;
      std::visit([&](const auto& body) { this->clause(body, preds); }, clause.body);
      if (preds.empty()) continue;
      AddResult r = scratch_.add(n_.original, preds, weight_, n_.soft);
      if (!r.ok) {
        // Explain against the real knowledge base, with the whole sentence as one advice.
        std::vector<Predicate> whole = predicates;
        whole.insert(whole.end(), preds.begin(), preds.end());
        AddResult real = kb_.check(whole, weight_, n_.soft);
        Failure f{clause.begin, clause.end, {}, real.conflict ? real.conflict : r.conflict};
        f.message = fmt::format("this contradicts accepted advice, so nothing was added: {}",
                                f.conflict ? f.conflict->message : std::string("a cycle"));
        throw f;
      }
      predicates.insert(predicates.end(), preds.begin(), preds.end());
    }
  }

  std::vector<Predicate> predicates;
  PartSet left_out;
  std::vector<std::string> notes;
  PartSet singled;  ///< parts a single reference of this sentence bound
  double weight_ = kDefaultWeight;

 private:
  const Assembly& as() const { return kb_.assembly(); }

  [[noreturn]] void fail(const ast::Ref& r, std::string message) const { throw Failure{r.begin, r.end, std::move(message), {}}; }
  [[noreturn]] void fail_clause(std::string message) const {
    throw Failure{clause_->begin, clause_->end, std::move(message), {}};
  }

  std::string ids(const PartSet& s) const {
    std::vector<std::string_view> out;
    s.for_each([&](std::size_t i) { out.push_back(as().parts[i].id); });
    return fmt::format("{}", fmt::join(out, ", "));
  }

  bool contradicts(std::size_t a, std::size_t b) const {
    return a != b && scratch_.implies_before(static_cast<PartIndex>(b), static_cast<PartIndex>(a), true);
  }

  PartSet earlier_singled() {
    if (given_singled_) return *given_singled_;
    if (!earlier_cache_) {
      // Replays the accepted advice in order to see which parts its single references bound.
      KnowledgeBase replay(as());
      PartSet acc;
      for (const Advice* adv : kb_.active()) {
        auto norm = normalise(adv->text, v_);
        if (norm) {
          auto tree = parse_advice(*norm, v_);
          if (tree) {
            Resolver r(v_, *norm, replay, &acc);
            try {
              r.run(*tree);
              acc = acc | r.singled;
            } catch (const Failure&) {
            }
          }
        }
        replay.add(adv->text, adv->predicates, adv->weight, adv->soft);
      }
      earlier_cache_ = acc;
    }
    return *earlier_cache_;
  }

  Meaning meaning(const ast::Ref& r, bool edge) {
    Meaning m;
    m.ref = &r;
    m.text = n_.original_slice(r.begin, r.end);
    const bool plural = r.noun.plural || r.colours.size() > 1;
    PartSet nouns = r.noun.kind >= 0 ? v_.kinds[static_cast<std::size_t>(r.noun.kind)].parts : all_;
    PartSet kind;
    bool names_kind = true;
    if (!r.colours.empty()) {
      for (int c : r.colours) kind = kind | (v_.colour_parts[static_cast<std::size_t>(c)] & nouns);
    } else if (r.noun.kind >= 0) {
      kind = nouns;
    } else if ((r.det == ast::Det::Other || r.det == ast::Det::AllOther) && r.noun.kind != ast::kGeneric &&
               antecedent_) {
      kind = *antecedent_;
      names_kind = false;
    } else if (r.det == ast::Det::Other || r.det == ast::Det::AllOther) {
      m.complement = true;
      m.kind = all_;
      return m;
    } else {
      kind = all_;
    }
    if (kind.empty()) fail(r, fmt::format("'{}' names no part of {}", m.text, as().name));
    if (r.det == ast::Det::Both && kind.size() != 2)
      fail(r, fmt::format("'{}': 'both' means two parts, but there are {} ({})", m.text, kind.size(), ids(kind)));
    if (r.number >= 2 && r.number != kind.size())
      fail(r, fmt::format("'{}': there {} {} such part{} ({}), not {}", m.text, kind.size() == 1 ? "is" : "are",
                          kind.size(), kind.size() == 1 ? "" : "s", ids(kind), r.number));
    if (r.det == ast::Det::Other || r.det == ast::Det::AllOther) {
      const PartSet taken = kind & (singled | earlier_singled());
      if (taken.empty() && r.det == ast::Det::Other && !plural)
        fail(r, fmt::format("'{}': no such part has been singled out yet, so there is no other one", m.text));
      const PartSet rest = kind - taken;
      if (rest.empty())
        fail(r, fmt::format("'{}': every such part has already been singled out ({})", m.text, ids(taken)));
      kind = rest;
    }
    if (names_kind) antecedent_ = kind;
    switch (r.det) {
      case ast::Det::A: m.single = true; break;
      case ast::Det::The: m.single = !plural && kind.size() > 1 && r.number == 0; break;
      case ast::Det::Other: m.single = !plural; break;
      case ast::Det::None: m.single = edge && !plural && kind.size() > 1 && r.number == 0; break;
      case ast::Det::All:
      case ast::Det::Both:
      case ast::Det::AllOther: m.single = false; break;
    }
    m.kind = kind;
    if (!m.single) m.parts = kind;
    return m;
  }

  Side side(const ast::RefList& refs, bool edge) {
    Side s;
    for (const auto& r : refs) s.push_back(meaning(r, edge));
    return s;
  }

  static PartSet known(const Side& s) {
    PartSet out;
    for (const auto& m : s) {
      if (m.single) {
        if (m.chosen) out.insert(*m.chosen);
      } else if (!m.complement) {
        out = out | m.parts;
      }
    }
    return out;
  }

  /// The lowest-numbered candidate that can go before (`before`) or after every part of `other`.
  void choose(Meaning& m, const PartSet& other, bool before) {
    if (m.chosen) return;
    std::optional<PartIndex> pick;
    m.kind.for_each([&](std::size_t c) {
      if (pick) return;
      bool ok = true;
      other.for_each([&](std::size_t o) {
        if (ok && o != c && (before ? contradicts(c, o) : contradicts(o, c))) ok = false;
      });
      if (ok) pick = static_cast<PartIndex>(c);
    });
    if (!pick) {  // none fits: take the first and let the knowledge base explain the conflict
      m.kind.for_each([&](std::size_t c) {
        if (!pick) pick = static_cast<PartIndex>(c);
      });
    }
    m.chosen = pick;
    singled.insert(*pick);
  }

  /// Leaves out of a set reference the parts that accepted advice already orders the other way
  /// round with every part of `other`.
  void leave_out(Meaning& m, const PartSet& other, bool before) {
    if (m.single) return;
    PartSet out;
    bool by_advice = false;
    m.parts.for_each([&](std::size_t x) {
      const PartSet rest = other - PartSet{}.with(x);
      if (rest.empty()) return;
      bool all = true;
      rest.for_each([&](std::size_t o) {
        if (all && !(before ? contradicts(x, o) : contradicts(o, x))) all = false;
      });
      if (!all) return;
      out.insert(x);
      rest.for_each([&](std::size_t o) {
        const auto a = static_cast<PartIndex>(before ? o : x), b = static_cast<PartIndex>(before ? x : o);
        if (scratch_.implies_before(a, b, false)) by_advice = true;
      });
    });
    // Leaving out every part would leave nothing: keep them, and let the knowledge base
    // refuse the sentence, naming the advice it contradicts.
    if (out.empty() || out == m.parts) return;
    m.parts = m.parts - out;
    left_out = left_out | out;
    notes.push_back(fmt::format("left out {} from '{}': {} already puts {} {} {}", ids(out), m.text,
                                by_advice ? "accepted advice" : "the physical precedence",
                                out.size() == 1 ? "it" : "them", before ? "after" : "before", ids(other)));
  }

  /// Every part of `a` before every part of `b`, resolving single and kind references.
  void order(Side& a, Side& b, std::vector<Predicate>& out) {
    const PartSet a0 = known(a), b0 = known(b);
    for (auto& m : a)
      if (m.single) choose(m, b0, true);
    PartSet sa = known(a);
    for (auto& m : b)
      if (m.single) choose(m, sa, false);
    PartSet sb = known(b);
    const bool ca = std::any_of(a.begin(), a.end(), [](const Meaning& m) { return m.complement; });
    const bool cb = std::any_of(b.begin(), b.end(), [](const Meaning& m) { return m.complement; });
    if (ca && cb) fail_clause("'other' on both sides: say which parts you mean on one side");
    for (auto& m : a)
      if (m.complement) m.parts = all_ - sb;
    for (auto& m : b)
      if (m.complement) m.parts = all_ - known(a);
    sa = known(a) | (ca ? all_ - sb : PartSet{});
    sb = known(b) | (cb ? all_ - sa : PartSet{});
    for (auto& m : a) leave_out(m, sb, true);
    for (auto& m : b) leave_out(m, sa, false);
    sa = PartSet{};
    sb = PartSet{};
    for (const auto& m : a) sa = sa | (m.single ? PartSet{}.with(*m.chosen) : m.parts);
    for (const auto& m : b) sb = sb | (m.single ? PartSet{}.with(*m.chosen) : m.parts);
    (void)a0;
    if (sa.empty() || sb.empty()) fail_clause("this names no part on one side");
    if (a.size() == 1 && b.size() == 1 && a[0].single && b[0].single)
      out.push_back(Before{*a[0].chosen, *b[0].chosen});
    else
      out.push_back(SetBefore{sa, sb});
  }

  /// The parts of `s` first (last == false) or last.
  void edge_order(Side& s, bool last, std::vector<Predicate>& out) {
    for (const auto& m : s)
      if (m.complement) fail(*m.ref, fmt::format("'{}': other than what?", m.text));
    const PartSet s0 = known(s);
    for (auto& m : s)
      if (m.single) choose(m, all_ - s0, !last);
    if (s.size() == 1 && s[0].single) {
      if (last) out.push_back(Last{*s[0].chosen});
      else out.push_back(First{*s[0].chosen});
      return;
    }
    const PartSet rest0 = all_ - known(s);
    for (auto& m : s) leave_out(m, rest0, !last);
    const PartSet set = known(s);
    const PartSet rest = all_ - set;
    if (rest.empty()) fail_clause("this names every part, so nothing can come " + std::string(last ? "before" : "after") + " it");
    if (last) out.push_back(SetBefore{rest, set});
    else out.push_back(SetBefore{set, rest});
  }

  void clause(const ast::Precedence& p, std::vector<Predicate>& out) {
    Side lhs = side(p.lhs, false);
    Side rhs = side(p.rhs, false);
    bool after = p.rel == ast::Rel::After;
    if (p.negated_front != p.negated_mid) after = !after;
    if (after) order(rhs, lhs, out);
    else order(lhs, rhs, out);
  }

  void clause(const ast::Fronted& f, std::vector<Predicate>& out) {
    Side anchor = side(f.anchor, false);
    Side subject = side(f.subject, false);
    if (f.rel == ast::Rel::Before) order(subject, anchor, out);
    else order(anchor, subject, out);
  }

  void clause(const ast::Edge& e, std::vector<Predicate>& out) {
    Side s = side(e.refs, true);
    edge_order(s, e.last, out);
  }

  void clause(const ast::Chain& c, std::vector<Predicate>& out) {
    std::vector<Side> items;
    if (c.listed) {
      Side flat;
      for (const auto& item : c.items)
        for (const auto& r : item) {
          if (r.colours.size() <= 1) {
            flat.push_back(meaning(r, false));
            continue;
          }
          for (int col : r.colours) {
            ast::Ref one = r;
            one.colours = {col};
            one.noun.plural = r.noun.plural;
            flat_refs_.push_back(std::make_unique<ast::Ref>(std::move(one)));
            flat.push_back(meaning(*flat_refs_.back(), false));
          }
        }
      if (flat.size() < 2) fail_clause("'in that order' needs at least two parts to order");
      for (auto& m : flat) items.push_back({std::move(m)});
    } else {
      for (const auto& item : c.items) items.push_back(side(item, c.pinned_start && items.empty()));
    }
    if (c.pinned_start) edge_order(items.front(), false, out);
    for (std::size_t i = 0; i + 1 < items.size(); ++i) order(items[i], items[i + 1], out);
  }

  void clause(const ast::AnyOrder& a, std::vector<Predicate>&) {
    Side s = side(a.refs, false);
    std::vector<std::string> texts;
    PartSet parts;
    for (const auto& m : s) {
      texts.push_back("'" + m.text + "'");
      parts = parts | m.kind;
    }
    std::string ordered;
    parts.for_each([&](std::size_t x) {
      parts.for_each([&](std::size_t y) {
        if (ordered.empty() && scratch_.implies_before(static_cast<PartIndex>(x), static_cast<PartIndex>(y), true))
          ordered = fmt::format(" (but {} already comes before {})", as().parts[x].id, as().parts[y].id);
      });
    });
    notes.push_back(fmt::format("adds nothing: the order of {} is left free{}", fmt::join(texts, " and "), ordered));
  }

  void clause(const ast::ActionOrder& a, std::vector<Predicate>& out) {
    PartSet parts;
    if (a.refs.empty()) parts = all_;
    for (const auto& r : a.refs) parts = parts | meaning(r, false).kind;
    Action p = a.p, q = a.q;
    if ((a.rel == ast::Rel::After) != a.negated) std::swap(p, q);
    if (p == q) fail_clause(fmt::format("this orders '{}' with itself", to_string(p)));
    out.push_back(ActionBefore{parts, p, q});
  }

  const Vocabulary& v_;
  const Normalised& n_;
  const KnowledgeBase& kb_;
  KnowledgeBase scratch_;
  PartSet all_;
  const PartSet* given_singled_;
  std::optional<PartSet> earlier_cache_;
  std::optional<PartSet> antecedent_;
  const ast::Clause* clause_ = nullptr;
  std::vector<std::unique_ptr<ast::Ref>> flat_refs_;
};

int width_of(const Normalised& n, std::size_t begin, std::size_t end) {
  if (end <= begin) return 1;
  return std::max(1, n.column_at(end) - n.column_at(begin));
}

}  // namespace
}  // namespace grammar

Translator::Translator(const Assembly& assembly)
    : vocabulary_(std::make_shared<const grammar::Vocabulary>(grammar::make_vocabulary(assembly))) {}
Translator::~Translator() = default;
Translator::Translator(const Translator&) = default;
Translator& Translator::operator=(const Translator&) = default;

Translation Translator::translate(std::string_view sentence, const KnowledgeBase& kb) const {
  Translation t;
  try {
    auto norm = grammar::normalise(sentence, *vocabulary_);
    if (!norm) {
      t.error = norm.error();
      return t;
    }
    auto tree = grammar::parse_advice(*norm, *vocabulary_);
    if (!tree) {
      t.error = tree.error();
      return t;
    }
    grammar::Resolver r(*vocabulary_, *norm, kb, nullptr);
    try {
      r.run(*tree);
    } catch (grammar::Failure& f) {
      t.error = grammar::point_at(norm->original, norm->column_at(f.begin), grammar::width_of(*norm, f.begin, f.end),
                                  std::move(f.message));
      t.conflict = std::move(f.conflict);
      return t;
    }
    t.ok = true;
    t.predicates = std::move(r.predicates);
    t.soft = norm->soft;
    t.weight = norm->soft ? kSoftWeight : kDefaultWeight;
    r.left_out.for_each([&](std::size_t i) { t.left_out.push_back(static_cast<PartIndex>(i)); });
    t.notes = std::move(r.notes);
    if (t.soft)
      t.notes.push_back(fmt::format("soft advice ('{}'): weight {}, never a contradiction",
                                    fmt::join(norm->soft_words, "', '"), kSoftWeight));
  } catch (const std::bad_alloc&) {
    t = Translation{};
    t.error = Diagnostic{"", 0, 0, "out of memory while reading the sentence"};
  } catch (const std::exception& e) {
    t = Translation{};
    t.error = Diagnostic{"", 0, 0, fmt::format("internal error while reading the sentence: {}", e.what())};
  }
  return t;
}

Translation translate(std::string_view sentence, const KnowledgeBase& kb) {
  return Translator(kb.assembly()).translate(sentence, kb);
}

AdviceOutcome give_advice(const Translator& translator, KnowledgeBase& kb, std::string_view sentence,
                          std::int64_t episode) {
  AdviceOutcome o;
  o.translation = translator.translate(sentence, kb);
  Translation& t = o.translation;
  const Assembly& as = kb.assembly();
  if (t.ok) {
    if (t.predicates.empty()) o.added.ok = true;
    else o.added = kb.add(std::string(sentence), t.predicates, t.weight, t.soft, episode);
    if (!o.added.ok) {  // the translation checked this; kept for safety
      t.ok = false;
      t.conflict = o.added.conflict;
      t.error = Diagnostic{"", 0, 0,
                           fmt::format("this contradicts accepted advice, so nothing was added: {}",
                                       o.added.conflict ? o.added.conflict->message : std::string("a cycle"))};
    }
  } else {
    o.added.ok = false;
    o.added.conflict = t.conflict;
  }
  for (const auto& p : t.predicates) o.predicates_text.push_back(describe(as, p));
  for (auto i : t.left_out) o.left_out_ids.push_back(as.parts[i].id);

  std::string text;
  if (!o.ok()) {
    text = t.error ? t.error->message : "not understood";
  } else if (t.predicates.empty()) {
    text = "accepted, but adds nothing";
    for (const auto& n : t.notes) text += "\n  " + n;
  } else {
    text = fmt::format("accepted as advice {}: {}", o.added.id, fmt::join(o.predicates_text, "; "));
    std::size_t parts = 0, actions = 0;
    for (const auto& c : o.added.added) (c.level == Constraint::Level::Part ? parts : actions) += 1;
    text += fmt::format("\n  {} new pairwise constraint{}", parts + actions, parts + actions == 1 ? "" : "s");
    if (!o.added.duplicates.empty()) text += fmt::format(" ({} already known)", o.added.duplicates.size());
    for (const auto& n : t.notes) text += "\n  " + n;
    for (const auto& c : o.added.unsatisfiable)
      text += fmt::format("\n  kept, but impossible to meet under hard advice: {}", describe(as, c));
  }
  o.text = std::move(text);
  return o;
}

AdviceOutcome give_advice(KnowledgeBase& kb, std::string_view sentence, std::int64_t episode) {
  return give_advice(Translator(kb.assembly()), kb, sentence, episode);
}

}  // namespace heed
