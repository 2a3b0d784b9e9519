// The reference semantics (docs/grammar.md, "Reference semantics" and "Dialogue context").
#include "resolver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <memory>
#include <utility>

#include "heed/closure.hpp"

namespace heed::grammar {

namespace {

struct Meaning {
  const ast::Ref* ref = nullptr;
  std::string text;
  PartSet kind;                     ///< every part the words name
  PartSet parts;                    ///< a set reference: the parts it stands for
  bool single = false;              ///< one part, chosen among `kind`
  std::optional<PartIndex> chosen;  ///< the part a single reference stands for, once chosen
  bool complement = false;          ///< "every other part": every part not named in the sentence
  bool excluded = false;            ///< after "except": taken out of its side
};
using Side = std::vector<Meaning>;

using Shape = DialogueContext::Shape;

class Resolver {
 public:
  Resolver(const Vocabulary& v, const Normalised& n, const KnowledgeBase& kb, const DialogueContext& ctx,
           std::size_t pick, const PartSet* earlier_singled)
      : v_(v), n_(n), kb_(kb), scratch_(kb), all_(kb.assembly().all()), ctx_(ctx), pick_(pick),
        given_singled_(earlier_singled) {
    weight_ = n.soft ? kSoftWeight : kDefaultWeight;
    out_.context.adjectives = ctx.adjectives;
  }

  Resolution run(const ast::Sentence& s) {
    for (const auto& clause : s.clauses) {
      clause_ = &clause;
      std::vector<Predicate> preds;
      clause_mentions_.clear();
      clause_named_ = PartSet{};
      std::visit([&](const auto& body) { this->clause(body, preds); }, clause.body);
      sentence_mentions_.insert(sentence_mentions_.end(), clause_mentions_.begin(), clause_mentions_.end());
      ++clause_index_;
      if (preds.empty()) continue;
      AddResult r = scratch_.add(n_.original, preds, weight_, n_.soft);
      if (!r.ok) {
        // Explain against the real knowledge base, with the whole sentence as one advice.
        std::vector<Predicate> whole = out_.predicates;
        whole.insert(whole.end(), preds.begin(), preds.end());
        AddResult real = kb_.check(whole, weight_, n_.soft);
        Failure f{clause.begin, clause.end, {}, real.conflict ? real.conflict : r.conflict};
        f.message = fmt::format("{}, so nothing was added: {}", contradiction_head(f.conflict),
                                f.conflict ? f.conflict->message : std::string("a cycle"));
        throw f;
      }
      // "bottom row first, then everything else" says the same twice: keep it once.
      for (const auto& p : preds)
        if (std::none_of(out_.predicates.begin(), out_.predicates.end(), [&](const Predicate& q) { return same(p, q); }))
          out_.predicates.push_back(p);
    }
    out_.context.mentions = sentence_mentions_;
    out_.singled = singled_;
    return std::move(out_);
  }

 private:
  static bool same(const Predicate& p, const Predicate& q) {
    if (p.index() != q.index()) return false;
    return std::visit(
        [&](const auto& a) {
          using T = std::decay_t<decltype(a)>;
          const T& b = std::get<T>(q);
          if constexpr (std::is_same_v<T, Before>) return a.a == b.a && a.b == b.b;
          else if constexpr (std::is_same_v<T, First> || std::is_same_v<T, Last>) return a.x == b.x;
          else if constexpr (std::is_same_v<T, SetBefore>) return a.earlier == b.earlier && a.later == b.later;
          else return a.parts == b.parts && a.p == b.p && a.q == b.q;
        },
        p);
  }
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

  /// The kind (the parts of one kind) of the last single part the dialogue mentioned; empty if none.
  PartSet kind_of_last_single_mention() const {
    for (auto it = ctx_.mentions.rbegin(); it != ctx_.mentions.rend(); ++it) {
      // A mention within one kind of several parts ("one sachet": sachet1, or the sachets)
      for (const auto& k : v_.kinds)
        if (k.parts.size() > 1 && !it->parts.empty() && (it->parts - k.parts).empty()) return k.parts;
    }
    return {};
  }

  PartSet earlier_singled() {
    if (given_singled_) return *given_singled_;
    if (!earlier_cache_) {
      // Replays the accepted advice in order to see which parts its single references bound.
      KnowledgeBase replay(as());
      PartSet acc;
      DialogueContext ctx;
      for (const Advice* adv : kb_.active()) {
        auto norm = normalise(adv->text, v_);
        if (norm) {
          auto tree = parse_advice(*norm, v_);
          if (tree) {
            try {
              Resolution r = resolve(v_, *norm, *tree, replay, ctx, 0, &acc);
              acc = acc | r.singled;
              ctx = std::move(r.context);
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

  /// Does the physical precedence alone put a before b?
  bool physically_before(std::size_t a, std::size_t b) {
    if (!physical_closure_) physical_closure_ = precedence_closure(kb_, /*with_advice=*/false);
    return b < physical_closure_->size() && (*physical_closure_)[b].contains(a);
  }

  /// The parts of `within` whose ids have `word` between underscores or ends ("centre" in
  /// "centre_block").
  /// The parts of `within` with `word` as a word of their name or of a synonym ("top" in "top
  /// board", "base" in "base panel").
  PartSet with_word_in_name(const std::string& word, const PartSet& within) const {
    PartSet named;
    auto has = [&](const std::string& name) {
      for (std::size_t at = name.find(word); at != std::string::npos; at = name.find(word, at + 1))
        if ((at == 0 || name[at - 1] == ' ') && (at + word.size() == name.size() || name[at + word.size()] == ' '))
          return true;
      return false;
    };
    within.for_each([&](std::size_t i) {
      const Part& part = as().parts[i];
      bool yes = has(part.name);
      for (const auto& syn : part.synonyms) yes = yes || has(syn);
      if (yes) named.insert(i);
    });
    return named;
  }

  /// Whether a part of `within` has another instance adjective than `adjective` in its id or name
  /// ("the bottom board" when the only board is the "top board").
  bool says_another_place(const std::string& adjective, const PartSet& within) const {
    static constexpr std::string_view kPlaces[] = {"left", "right", "top", "bottom", "front", "back", "inner", "outer",
                                                   "centre"};
    const std::string_view said = place_word(adjective);
    if (std::find(std::begin(kPlaces), std::end(kPlaces), said) == std::end(kPlaces)) return false;  // "second"
    for (std::string_view other : kPlaces) {
      if (other == said) continue;
      const std::string o(other);
      if (!with_word_in_id(o, within).empty() || !with_word_in_name(o, within).empty()) return true;
    }
    return false;
  }

  /// One word for each place: "middle" and "center" are "centre", "upper" is "top", "lower"
  /// "bottom", "lefthand" "left", "righthand" "right".
  static std::string_view place_word(std::string_view adjective) {
    if (adjective == "middle" || adjective == "center") return "centre";
    if (adjective == "upper") return "top";
    if (adjective == "lower") return "bottom";
    if (adjective == "lefthand") return "left";
    if (adjective == "righthand") return "right";
    return adjective;
  }

  /// Whether every part of `within` has the same colour and name: identical parts, which only
  /// the dialogue can tell apart ("the top plate" of two plates).
  bool identical(const PartSet& within) const {
    const Part* first = nullptr;
    bool same = true;
    within.for_each([&](std::size_t i) {
      const Part& part = as().parts[i];
      if (!first) first = &part;
      else same = same && part.colour == first->colour && part.name == first->name;
    });
    return same;
  }

  PartSet with_word_in_id(const std::string& word, const PartSet& within) const {
    PartSet named;
    within.for_each([&](std::size_t i) {
      const std::string& id = as().parts[i].id;
      for (std::size_t at = id.find(word); at != std::string::npos; at = id.find(word, at + 1)) {
        const bool starts = at == 0 || id[at - 1] == '_';
        const bool ends = at + word.size() == id.size() || id[at + word.size()] == '_';
        if (starts && ends) named.insert(i);
      }
    });
    return named;
  }

  /// Parts bound to an instance adjective other than `adjective`, within `kind`.
  PartSet bound_elsewhere(const std::string& adjective, const PartSet& kind) const {
    PartSet out;
    for (const auto& b : out_.context.adjectives)
      if (b.adjective != adjective && kind.contains(b.part)) out.insert(b.part);
    return out;
  }

  /// What a pronoun stands for: a mention of this sentence's earlier clauses, else of the
  /// previous line; agreeing in number, the subject preferred.
  Meaning pronoun(const ast::Ref& r) {
    Meaning m;
    m.ref = &r;
    m.text = n_.original_slice(r.begin, r.end);
    const bool plural = r.pronoun == 2;
    auto agrees = [&](const DialogueContext::Mention& x) { return plural ? x.parts.size() >= 2 : x.parts.size() == 1; };
    // Not what this clause already names: "so that comes before it".
    auto usable = [&](const DialogueContext::Mention& x) { return (x.parts & clause_named_).empty() || clause_named_.empty(); };
    std::vector<const DialogueContext::Mention*> best;
    const std::vector<DialogueContext::Mention>* pools[] = {&sentence_mentions_, &ctx_.mentions};
    for (int pass = 0; pass < 2 && best.empty(); ++pass) {
      for (const auto* p : pools) {
        if (!best.empty()) break;
        for (const auto& x : *p) {
          if (!usable(x)) continue;
          // In the same sentence any part that agrees ("the pegs before the spacer, it seats
          // on them"); from the line before, its subject first.
          const bool ok = pass == 0 && p == &ctx_.mentions ? agrees(x) && x.subject : agrees(x);
          if (!ok) continue;
          // The same parts said twice are one candidate.
          if (std::none_of(best.begin(), best.end(), [&](const auto* y) { return y->parts == x.parts; }))
            best.push_back(&x);
        }
      }
    }
    if (best.empty() && plural) {
      // "those two", "both": the single parts the previous clause or line placed.
      for (const auto* p : pools) {
        PartSet u;
        std::size_t n = 0;
        std::string words;
        for (const auto& x : *p)
          if (x.subject && x.parts.size() == 1 && usable(x)) {
            u = u | x.parts;
            ++n;
            words += (words.empty() ? "" : " and ") + x.words;
          }
        if (n >= 2) {
          union_.push_back({u, true, words});
          best.push_back(&union_.back());
          break;
        }
      }
    }
    if (best.empty())
      fail(r, fmt::format("'{}': nothing {} was mentioned just before, so I cannot tell what it means; name the part{}",
                          m.text, plural ? "plural" : "single", plural ? "s" : ""));
    // Two different candidates that are equally good: an ambiguity the user resolves. The
    // latest is the default reading.
    const DialogueContext::Mention* chosen = best.back();
    if (best.size() >= 2) {
      out_.ambiguous_pronoun = best.size();
      chosen = best[best.size() - 1 - std::min(pick_, best.size() - 1)];
    }
    m.kind = chosen->parts;
    m.parts = chosen->parts;
    if (chosen->parts.size() == 1) {
      m.single = true;
      chosen->parts.for_each([&](std::size_t i) { m.chosen = static_cast<PartIndex>(i); });
    }
    out_.resolved.push_back(fmt::format("'{}' = {}", m.text, chosen->words.empty() ? name_parts(as(), chosen->parts)
                                                                                    : chosen->words));
    return m;
  }

  /// A reference with an instance adjective ("the top plate", "the outer reds", "the right
  /// block"), of the parts `kind`: the part the dialogue bound to the adjective, the parts whose
  /// ids have it, or one part that its id or name picks; refused where that would be a guess.
  Meaning with_adjective(const ast::Ref& r, Meaning m, PartSet kind, bool plural, bool names_kind) {
    // "the top plate": the part this adjective was bound to, or one not bound to another.
    for (const auto& b : out_.context.adjectives) {
      if (b.adjective == r.adjective && kind.contains(b.part)) {
        m.single = true;
        m.kind = kind;
        m.chosen = b.part;
        singled_.insert(b.part);
        return m;
      }
    }
    // Several parts with one adjective ("the outer reds", "both middle ones"): the parts whose
    // ids have the adjective in them, or refused; one part picked would be a guess.
    if (plural || r.number >= 2 || r.det == ast::Det::Both || r.det == ast::Det::All) {
      const PartSet by_id = with_word_in_id(r.adjective, kind);
      if (by_id.size() < 2 || (r.number >= 2 && r.number != by_id.size()))
        fail(r, fmt::format("'{}': '{}' does not say which {} parts here ({}); name them", m.text,
                            r.adjective, kind.size(), ids(kind)));
      m.kind = by_id;
      m.parts = by_id;
      return m;
    }
    PartSet free = kind - bound_elsewhere(r.adjective, kind) - singled_;
    // The part whose id has the adjective in it ("centre_block" for "the centre red block");
    // with several such ids ("the right block": right_block, middle_right), one of them, never
    // a part whose id says otherwise.
    PartSet named = with_word_in_id(r.adjective, free);
    if (named.empty()) named = with_word_in_name(r.adjective, free);
    if (named.empty() && place_word(r.adjective) != r.adjective) {  // "the middle red": centre_block
      const std::string place(place_word(r.adjective));
      named = with_word_in_id(place, free);
      if (named.empty()) named = with_word_in_name(place, free);
    }
    // Among parts that are not identical, an adjective that no id or name has picks nothing
    // ("the bottom panel" of side, base, top and back panels; "the bottom board" that is only
    // the top board): a part would be a guess.
    if (named.empty() && (!identical(free.empty() ? kind : free) || says_another_place(r.adjective, kind)))
      fail(r, fmt::format("'{}': '{}' does not say which part here ({}); name it", m.text, r.adjective,
                          ids(free.empty() ? kind : free)));
    if (!named.empty()) free = named;
    // "the left blue ... the right one": "one" stands for the kind said (the blues), not for
    // the part the adjective picked.
    if (names_kind) antecedent_ = kind;
    if (!free.empty()) kind = free;
    if (names_kind) single_antecedent_ = kind | bound_elsewhere(r.adjective, kind);
    m.single = true;
    m.kind = kind;
    adjective_ = &r.adjective;
    return m;
  }

  Meaning meaning(const ast::Ref& r, bool edge) {
    if (r.pronoun != 0) return pronoun(r);
    Meaning m;
    m.ref = &r;
    m.text = n_.original_slice(r.begin, r.end);
    m.excluded = r.excluded;
    const bool plural = r.noun.plural || r.colours.size() > 1;
    PartSet nouns = r.noun.kind >= 0 ? v_.kinds[static_cast<std::size_t>(r.noun.kind)].parts : all_;
    PartSet kind;
    bool names_kind = true;
    if (!r.colours.empty()) {
      for (int c : r.colours) kind = kind | (v_.colour_parts[static_cast<std::size_t>(c)] & nouns);
    } else if (r.noun.kind >= 0) {
      kind = nouns;
    } else if ((r.det == ast::Det::Other || r.det == ast::Det::AllOther) && r.noun.kind != ast::kGeneric &&
               (single_antecedent_ || antecedent_)) {
      kind = single_antecedent_ ? *single_antecedent_ : *antecedent_;
      names_kind = false;
    } else if (r.det == ast::Det::Other && r.noun.kind == ast::kOne && !plural) {
      // "The other one goes in after the paperwork" after "one sachet before the tray": the
      // other part of the kind last singled out in the dialogue, never every other part.
      kind = kind_of_last_single_mention();
      if (kind.empty())
        fail(r, fmt::format("'{}': nothing was named before it that 'one' could stand for; name the part", m.text));
      antecedent_ = kind;  // what "one" stands for
      names_kind = false;
    } else if (r.det == ast::Det::Other || r.det == ast::Det::AllOther ||
               (r.det == ast::Det::All && r.noun.kind == ast::kGeneric && r.noun.plural)) {
      m.complement = true;
      m.kind = all_;
      return m;
    } else {
      kind = all_;
    }
    if (r.noun.kind == ast::kOne && r.colours.empty() && antecedent_) kind = *antecedent_;
    // "the one before the shaft" with nothing said before that "one" could stand for (and no
    // adjective such as "the left one" to pick it out): the part would be a guess, and a
    // guessed part is worse than a refusal.
    if (r.noun.kind == ast::kOne && r.colours.empty() && r.adjective.empty() && !antecedent_ && r.det != ast::Det::All)
      fail(r, fmt::format("'{}': nothing was named before it that 'one' could stand for; name the part", m.text));
    if (r.noun.kind == ast::kOne && !r.colours.empty() && antecedent_ && !(kind & *antecedent_).empty())
      kind = kind & *antecedent_;
    if (kind.empty()) fail(r, fmt::format("'{}' names no part of {}", m.text, as().name));
    if (!r.adjective.empty()) return with_adjective(r, std::move(m), kind, plural, names_kind);
    if (r.det == ast::Det::Both && kind.size() != 2)
      fail(r, fmt::format("'{}': 'both' means two parts, but there are {} ({})", m.text, kind.size(), ids(kind)));
    if (r.number >= 2 && r.number != kind.size() && r.det != ast::Det::Other && r.det != ast::Det::AllOther)
      fail(r, fmt::format("'{}': there {} {} such part{} ({}), not {}", m.text, kind.size() == 1 ? "is" : "are",
                          kind.size(), kind.size() == 1 ? "" : "s", ids(kind), r.number));
    if (r.det == ast::Det::Other || r.det == ast::Det::AllOther) {
      PartSet taken = kind & (singled_ | earlier_singled());
      // Parts named elsewhere in the sentence are not "the other" ones either.
      for (const auto& x : sentence_mentions_) taken = taken | (kind & x.parts);
      for (const auto& x : clause_mentions_) taken = taken | (kind & x.parts);
      taken = taken | (kind & clause_named_);
      if (taken.empty() && r.det == ast::Det::Other && !plural && kind.size() != 2)
        fail(r, fmt::format("'{}': no such part has been singled out yet, so there is no other one", m.text));
      PartSet rest = kind - taken;
      if (rest.empty())
        fail(r, fmt::format("'{}': every such part has already been singled out ({})", m.text, ids(taken)));
      if (r.number >= 2 && r.number != rest.size())
        fail(r, fmt::format("'{}': there {} {} other such part{} ({}), not {}", m.text, rest.size() == 1 ? "is" : "are",
                            rest.size(), rest.size() == 1 ? "" : "s", ids(rest), r.number));
      kind = rest;
    }
    if (names_kind && !single_antecedent_) antecedent_ = kind;
    switch (r.det) {
      case ast::Det::A: m.single = true; break;
      case ast::Det::The: m.single = !plural && kind.size() > 1 && r.number == 0; break;
      case ast::Det::Other: m.single = !plural && r.number == 0; break;
      case ast::Det::None: m.single = edge && !plural && kind.size() > 1 && r.number == 0; break;
      case ast::Det::All:
      case ast::Det::Both:
      case ast::Det::AllOther: m.single = false; break;
    }
    m.kind = kind;
    if (!m.single) m.parts = kind;
    if (m.single && names_kind) {
      single_antecedent_ = kind;
      antecedent_ = kind;
    }
    return m;
  }

  Side side(const ast::RefList& refs, bool edge) {
    Side s;
    for (const auto& r : refs) {
      adjective_ = nullptr;
      s.push_back(meaning(r, edge));
      adjectives_.push_back(adjective_);
      const Meaning& m = s.back();
      if (!m.complement && !m.excluded && (!m.single || m.kind.size() == 1)) clause_named_ = clause_named_ | m.kind;
      if (m.single && m.chosen) clause_named_.insert(*m.chosen);
    }
    return s;
  }

  static PartSet known(const Side& s) {
    PartSet out;
    for (const auto& m : s) {
      if (m.excluded) continue;
      if (m.single) {
        if (m.chosen) out.insert(*m.chosen);
      } else if (!m.complement) {
        out = out | m.parts;
      }
    }
    return out;
  }
  static PartSet excluded(const Side& s) {
    PartSet out;
    for (const auto& m : s)
      if (m.excluded) out = m.single && m.chosen ? out.with(*m.chosen) : out | m.kind;
    return out;
  }

  /// The lowest-numbered candidate that can go before (`before`) or after every part of `other`.
  void choose(Meaning& m, const PartSet& other, bool before) {
    if (m.chosen) return;
    std::optional<PartIndex> pick;
    m.kind.for_each([&](std::size_t c) {
      if (pick) return;
      bool ok = !singled_.contains(c) || m.kind.size() == 1;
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
    singled_.insert(*pick);
  }

  /// Leaves out of a set reference the parts that accepted advice already orders the other way
  /// round with every part of `other`.
  void leave_out(Meaning& m, const PartSet& other, bool before) {
    if (m.single || m.excluded) return;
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
      // "every other part" leaves out only what the physics puts elsewhere: if only accepted
      // advice is in the way, that is a contradiction to report, not a part to drop silently.
      if (m.complement) {
        bool physics = true;
        rest.for_each([&](std::size_t o) {
          if (physics && !physically_before(before ? o : x, before ? x : o)) physics = false;
        });
        if (!physics) return;
      }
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
    out_.left_out = out_.left_out | out;
    out_.notes.push_back(fmt::format("left out {} from '{}': {} already puts {} {} {}", ids(out), m.text,
                                     by_advice ? "accepted advice" : "the physical precedence",
                                     out.size() == 1 ? "it" : "them", before ? "after" : "before", ids(other)));
  }

  /// Records the parts a side stands for, for pronouns and "the same" in later clauses and lines.
  void mention(const Side& s, bool subject) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Meaning& m = s[i];
      if (m.excluded) continue;
      PartSet p = m.single ? (m.chosen ? PartSet{}.with(*m.chosen) : PartSet{}) : m.parts;
      if (p.empty()) continue;
      clause_mentions_.push_back({p, subject, m.text});
    }
  }
  void bind_adjectives(const Side& s, std::size_t first) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string* adj = first + i < adjectives_.size() ? adjectives_[first + i] : nullptr;
      if (adj && s[i].chosen) out_.context.adjectives.push_back({*adj, s[i].kind, *s[i].chosen});
    }
  }

  /// Every part of `a` before every part of `b`, resolving single and kind references.
  void order(Side& a, Side& b, std::vector<Predicate>& out) {
    // "every part except the top plate before the lever": the one part left out is one that
    // can stand on the other side.
    for (auto& m : a)
      if (m.excluded && m.single && m.kind.size() > 1) choose(m, known(b), false);
    for (auto& m : b)
      if (m.excluded && m.single && m.kind.size() > 1) choose(m, known(a), true);
    const PartSet xa = excluded(a), xb = excluded(b);
    const bool ca = std::any_of(a.begin(), a.end(), [](const Meaning& m) { return m.complement; });
    const bool cb = std::any_of(b.begin(), b.end(), [](const Meaning& m) { return m.complement; });
    // A single part beside "every other part" is chosen against every part of another kind.
    for (auto& m : a)
      if (m.single) choose(m, cb ? all_ - m.kind : known(b), true);
    PartSet sa = known(a);
    // "one bolt before the other bolts": the others are the ones not chosen on the other side.
    auto not_chosen = [](Side& s, const PartSet& chosen) {
      for (auto& m : s) {
        const bool other = m.ref && m.ref->pronoun == 0 && (m.ref->det == ast::Det::Other || m.ref->det == ast::Det::AllOther);
        if (!other || m.single || m.complement || (m.parts & chosen).empty() || (m.parts - chosen).empty()) continue;
        m.parts = m.parts - chosen;
        m.kind = m.kind - chosen;
      }
    };
    not_chosen(b, sa);
    for (auto& m : b)
      if (m.single) choose(m, ca ? all_ - m.kind : sa, false);
    PartSet sb = known(b);
    not_chosen(a, sb);
    sa = known(a);
    if (ca && cb) fail_clause("'other' on both sides: say which parts you mean on one side");
    PartSet named;  // parts named elsewhere in the sentence are not "every other part"
    for (const auto& x : sentence_mentions_) named = named | x.parts;
    for (auto& m : a)
      if (m.complement) m.parts = all_ - sb - xa - (named - sa);
    for (auto& m : b)
      if (m.complement) m.parts = all_ - known(a) - xb - (named - sb);
    sa = known(a) | (ca ? all_ - sb - xa - (named - known(a)) : PartSet{});
    sb = known(b) | (cb ? all_ - sa - xb - (named - known(b)) : PartSet{});
    for (auto& m : a) {
      if (!m.single && !m.complement) m.parts = m.parts - xa;
      leave_out(m, sb, true);
    }
    for (auto& m : b) {
      if (!m.single && !m.complement) m.parts = m.parts - xb;
      leave_out(m, sa, false);
    }
    sa = PartSet{};
    sb = PartSet{};
    for (const auto& m : a)
      if (!m.excluded) sa = sa | (m.single ? PartSet{}.with(*m.chosen) : m.parts);
    for (const auto& m : b)
      if (!m.excluded) sb = sb | (m.single ? PartSet{}.with(*m.chosen) : m.parts);
    if (sa.empty() || sb.empty()) fail_clause("this names no part on one side");
    if (!(sa & sb).empty())
      fail_clause(fmt::format("this puts {} before itself: a part cannot come before itself",
                              name_parts(as(), sa & sb)));
    if (a.size() == 1 && b.size() == 1 && a[0].single && b[0].single)
      out.push_back(Before{*a[0].chosen, *b[0].chosen});
    else
      out.push_back(SetBefore{sa, sb});
    last_before_ = sa;
    last_after_ = sb;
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
      last_before_ = last ? all_ - PartSet{}.with(*s[0].chosen) : PartSet{}.with(*s[0].chosen);
      last_after_ = last ? PartSet{}.with(*s[0].chosen) : all_ - PartSet{}.with(*s[0].chosen);
      return;
    }
    const PartSet rest0 = all_ - known(s);
    for (auto& m : s) leave_out(m, rest0, !last);
    const PartSet set = known(s);
    const PartSet rest = all_ - set;
    if (rest.empty()) fail_clause("this names every part, so nothing can come " + std::string(last ? "before" : "after") + " it");
    if (last) out.push_back(SetBefore{rest, set});
    else out.push_back(SetBefore{set, rest});
    last_before_ = last ? rest : set;
    last_after_ = last ? set : rest;
  }

  /// The line's relation, for "the same goes for X", and what it ends with, for "next, X".
  void remember(Shape shape, const PartSet& subject, const PartSet& other) {
    out_.context.shape = shape;
    out_.context.subject = subject;
    out_.context.other = other;
    out_.context.has_tail = shape != Shape::Last;
    out_.context.tail = shape == Shape::First ? subject : last_after_;
  }

  void clause(const ast::Precedence& p, std::vector<Predicate>& out) {
    const std::size_t first = adjectives_.size();
    Side lhs = side(p.lhs, false);
    Side rhs = side(p.rhs, false);
    bool after = p.rel == ast::Rel::After;
    if (p.negated_front != p.negated_mid) after = !after;
    if (after) order(rhs, lhs, out);
    else order(lhs, rhs, out);
    bind_adjectives(lhs, first);
    bind_adjectives(rhs, first + lhs.size());
    mention(lhs, true);
    mention(rhs, false);
    remember(after ? Shape::After : Shape::Before, after ? last_after_ : last_before_,
             after ? last_before_ : last_after_);
  }

  void clause(const ast::Fronted& f, std::vector<Predicate>& out) {
    const std::size_t first = adjectives_.size();
    Side anchor = side(f.anchor, false);
    Side subject = side(f.subject, false);
    const bool before = (f.rel == ast::Rel::Before) != f.negated;
    if (before) order(subject, anchor, out);
    else order(anchor, subject, out);
    const PartSet sides[] = {last_before_, last_after_};  // the fronted relation, for remember()
    if (f.then_first && before) fail_clause("'before ... first' says two things at once: say them one at a time");
    if (f.then_first) {
      // After the anchor, the subject comes first: before every other part.
      const PartSet rest = all_ - known(subject) - known(anchor);
      if (!rest.empty()) {
        Side others = side_of(rest);
        order(subject, others, out);
      }
      last_before_ = sides[0];
      last_after_ = sides[1];
    }
    bind_adjectives(anchor, first);
    bind_adjectives(subject, first + anchor.size());
    mention(anchor, false);
    mention(subject, true);
    remember(before ? Shape::Before : Shape::After, before ? last_before_ : last_after_,
             before ? last_after_ : last_before_);
  }

  void clause(const ast::Edge& e, std::vector<Predicate>& out) {
    const std::size_t first = adjectives_.size();
    Side s = side(e.refs, true);
    edge_order(s, e.last, out);
    bind_adjectives(s, first);
    mention(s, true);
    remember(e.last ? Shape::Last : Shape::First, e.last ? last_after_ : last_before_, {});
  }

  void clause(const ast::Chain& c, std::vector<Predicate>& out) {
    std::vector<Side> items;
    const std::size_t first = adjectives_.size();
    if (c.listed) {
      Side flat;
      for (const auto& item : c.items)
        for (const auto& r : item) {
          if (r.colours.size() <= 1) {
            flat.push_back(meaning(r, false));
            adjectives_.push_back(nullptr);
            continue;
          }
          for (int col : r.colours) {
            ast::Ref one = r;
            one.colours = {col};
            one.noun.plural = r.noun.plural;
            flat_refs_.push_back(std::make_unique<ast::Ref>(std::move(one)));
            flat.push_back(meaning(*flat_refs_.back(), false));
            adjectives_.push_back(nullptr);
          }
        }
      if (flat.size() < 2) fail_clause("'in that order' needs at least two parts to order");
      for (auto& m : flat) items.push_back({std::move(m)});
    } else {
      for (const auto& item : c.items) {
        items.push_back(side(item, c.pinned_start && items.empty()));
        // "one bolt, then the other three": the head is chosen before "the other" is read.
        if (items.size() == 1)
          for (auto& m : items.front())
            if (m.single) choose(m, all_ - m.kind, true);
      }
    }
    // "one screw first, then the others": first among the screws, not first of all.
    bool pinned = c.pinned_start;
    if (pinned && items.size() >= 2 && c.items.size() >= 2) {
      PartSet head;
      for (const auto& m : items.front()) head = head | m.kind;
      const bool among = std::all_of(c.items[1].begin(), c.items[1].end(), [&](const ast::Ref& r) {
        return r.det == ast::Det::Other || r.det == ast::Det::AllOther;
      });
      PartSet rest;
      for (const auto& m : items[1]) rest = rest | m.kind;
      if (among && !rest.empty() && (rest - head).empty()) pinned = false;
    }
    if (pinned) edge_order(items.front(), false, out);
    for (std::size_t i = 0; i + 1 < items.size(); ++i) order(items[i], items[i + 1], out);
    std::size_t k = first;
    for (const auto& item : items) {
      bind_adjectives(item, k);
      k += item.size();
      mention(item, true);
    }
    remember(Shape::None, last_after_, last_before_);
  }

  void clause(const ast::AnyOrder& a, std::vector<Predicate>&) {
    Side s = side(a.refs, false);
    std::vector<std::string> texts;
    PartSet parts;
    PartSet named;
    for (const auto& x : sentence_mentions_) named = named | x.parts;
    for (const auto& m : s) {
      texts.push_back("'" + m.text + "'");
      parts = parts | (m.complement ? all_ - named : m.kind);
    }
    std::string ordered;
    parts.for_each([&](std::size_t x) {
      parts.for_each([&](std::size_t y) {
        if (ordered.empty() && scratch_.implies_before(static_cast<PartIndex>(x), static_cast<PartIndex>(y), true))
          ordered = fmt::format(" (but {} already comes before {})", as().parts[x].id, as().parts[y].id);
      });
    });
    out_.notes.push_back(fmt::format("adds nothing: the order of {} is left free{}", fmt::join(texts, " and "), ordered));
    mention(s, true);
    // A freedom orders nothing: "next, X" still follows what was ordered before it.
    // "next, X" after a freedom follows the parts it left free.
    if (out_.predicates.empty()) {
      out_.context.shape = Shape::None;
      out_.context.has_tail = !parts.empty();
      out_.context.tail = parts;
    }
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

  void clause(const ast::Between& b, std::vector<Predicate>& out) {
    const std::size_t first = adjectives_.size();
    Side after = side(b.after, false);
    Side subject = side(b.subject, false);
    Side before = side(b.before, false);
    order(after, subject, out);
    order(subject, before, out);
    bind_adjectives(after, first);
    bind_adjectives(subject, first + after.size());
    bind_adjectives(before, first + after.size() + subject.size());
    mention(subject, true);
    mention(after, false);
    mention(before, false);
    remember(Shape::None, {}, {});
  }

  /// A side made of the parts of a remembered set (for "the same" and "next").
  Side side_of(const PartSet& parts) {
    Meaning m;
    m.parts = parts;
    m.kind = parts;
    if (parts.size() == 1) {
      m.single = true;
      parts.for_each([&](std::size_t i) { m.chosen = static_cast<PartIndex>(i); });
    }
    m.text = name_parts(as(), parts);
    return {m};
  }

  void clause(const ast::Same& s, std::vector<Predicate>& out) {
    if (ctx_.shape == Shape::None)
      fail_clause("'the same' as what? The previous line gives no order to repeat; say it in full");
    const std::size_t first = adjectives_.size();
    Side refs = side(s.refs, ctx_.shape == Shape::First || ctx_.shape == Shape::Last);
    Side other = side_of(ctx_.other);
    switch (ctx_.shape) {
      case Shape::Before: order(refs, other, out); break;
      case Shape::After: order(other, refs, out); break;
      case Shape::First: edge_order(refs, false, out); break;
      case Shape::Last: edge_order(refs, true, out); break;
      case Shape::None: break;
    }
    bind_adjectives(refs, first);
    mention(refs, true);
    const PartSet subj = known(refs);
    out_.resolved.push_back(fmt::format("'the same' = {} {}", ctx_.shape == Shape::Before  ? "before"
                                                              : ctx_.shape == Shape::After ? "after"
                                                              : ctx_.shape == Shape::First ? "first"
                                                                                           : "last",
                                        ctx_.shape == Shape::Before || ctx_.shape == Shape::After
                                            ? name_parts(as(), ctx_.other)
                                            : std::string()));
    if (!out_.resolved.back().empty() && out_.resolved.back().back() == ' ') out_.resolved.back().pop_back();
    remember(ctx_.shape, subj, ctx_.other);
  }

  void clause(const ast::FollowUp& f, std::vector<Predicate>& out) {
    // After the previous clause of this sentence, or else after the previous line.
    const bool here = out_.context.has_tail && !out_.context.tail.empty() && clause_index_ > 0;
    const PartSet after = here ? out_.context.tail : ctx_.tail;
    if (!here && (!ctx_.has_tail || ctx_.tail.empty()))
      fail_clause("'then' after what? The previous line gives nothing for this to follow; say what it comes after");
    const std::size_t first = adjectives_.size();
    Side tail = side_of(after);
    Side refs = side(f.refs, false);
    order(tail, refs, out);
    bind_adjectives(refs, first);
    mention(refs, true);
    out_.resolved.push_back(fmt::format("'then' = after {}", name_parts(as(), after)));
    remember(Shape::After, last_after_, last_before_);
  }

  const Vocabulary& v_;
  const Normalised& n_;
  const KnowledgeBase& kb_;
  KnowledgeBase scratch_;
  PartSet all_;
  const DialogueContext& ctx_;
  std::size_t pick_ = 0;
  const PartSet* given_singled_;
  std::optional<PartSet> earlier_cache_;
  std::optional<PartSet> antecedent_;
  std::optional<std::vector<PartSet>> physical_closure_;
  std::optional<PartSet> single_antecedent_;  ///< the kind of the last single reference ("one red peg")
  const ast::Clause* clause_ = nullptr;
  std::size_t clause_index_ = 0;
  std::vector<std::unique_ptr<ast::Ref>> flat_refs_;
  std::vector<DialogueContext::Mention> sentence_mentions_, clause_mentions_;
  PartSet clause_named_;  ///< parts the references of the current clause name so far
  std::deque<DialogueContext::Mention> union_;  ///< "those two": mentions made of several
  std::vector<const std::string*> adjectives_;  ///< per resolved reference, its instance adjective
  const std::string* adjective_ = nullptr;
  PartSet singled_;
  PartSet last_before_, last_after_;  ///< the two sides of the last order() or edge_order()
  double weight_ = kDefaultWeight;
  Resolution out_;
};

}  // namespace

Resolution resolve(const Vocabulary& vocabulary, const Normalised& normalised, const ast::Sentence& sentence,
                   const KnowledgeBase& kb, const DialogueContext& context, std::size_t pick,
                   const PartSet* earlier_singled) {
  Resolver r(vocabulary, normalised, kb, context, pick, earlier_singled);
  return r.run(sentence);
}

}  // namespace heed::grammar
