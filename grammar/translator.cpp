// The Translator: what a sentence is (advice, a question, a correction, or talk), and what it
// means. Lexing and normalisation are in normalise.cpp, the grammar behind parse_advice(),
// the reference semantics in resolver.cpp. docs/grammar.md describes the whole pipeline.
#include "grammar/translator.hpp"

#include "english.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <new>
#include <optional>
#include <utility>

#include "freedom.hpp"
#include "front.hpp"
#include "remarks.hpp"
#include "resolver.hpp"

namespace heed {

namespace grammar {
namespace {

/// Display cells (code points) of the original words behind text[begin, end): the caret line
/// underlines what was said, not the words the grammar dropped after it ("it goes before":
/// 'it', not "it goes ").
int width_of(const Normalised& n, std::size_t begin, std::size_t end) {
  if (end <= begin) return 1;
  std::string said = n.original_slice(begin, end);
  while (!said.empty() && said.back() == ' ') said.pop_back();
  return std::max(1, detail::display_cells(said));
}

/// Words that open a line without changing what it is: "ok, so", "wait,", "hmm".
bool discourse(std::string_view w) {
  return one_of(w, {",", ";", "ok", "okay", "so", "well", "right", "hmm", "um", "and", "then", "oh", "now", "alright",
                    "also", "but", "good", "great", "fine", "cool", "lovely", "understood", "perfect", "thanks",
                    "please"});
}

/// The canonical words of a normalised text, one per token.
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  for (auto& t : tokens_of(text)) out.push_back(std::move(t.text));
  return out;
}

/// The groups of parts a fragment names ("about the lever and the pegs": {lever}, {pegs}).
std::vector<PartSet> groups_named(const Normalised& n, const Vocabulary& v, const DialogueContext& ctx) {
  const auto words = tokens(n.text);
  std::vector<PartSet> out;
  std::optional<PartSet> colour;
  std::string adjective;
  for (std::size_t i = 0; i < words.size();) {
    std::size_t best = 0;
    std::optional<PartSet> noun;
    std::optional<PartSet> col;
    if (words[i].starts_with("^")) {
      adjective = words[i].substr(1);
      ++i;
      continue;
    }
    for (const auto& [phrase, nn] : v.nouns) {
      const auto pw = tokens(phrase);
      if (pw.size() <= best || i + pw.size() > words.size()) continue;
      if (!std::equal(pw.begin(), pw.end(), words.begin() + static_cast<std::ptrdiff_t>(i))) continue;
      best = pw.size();
      noun = nn.kind >= 0 ? std::optional<PartSet>(v.kinds[static_cast<std::size_t>(nn.kind)].parts) : std::nullopt;
      if (nn.kind < 0) noun = PartSet{};
    }
    for (std::size_t c = 0; c < v.colours.size(); ++c) {
      const auto pw = tokens(v.colours[c]);
      if (pw.size() < best || i + pw.size() > words.size()) continue;
      if (!std::equal(pw.begin(), pw.end(), words.begin() + static_cast<std::ptrdiff_t>(i))) continue;
      best = pw.size();
      col = v.colour_parts[c];
      noun.reset();
    }
    if (best == 0) {
      if (colour) out.push_back(*colour);
      colour.reset();
      adjective.clear();
      ++i;
      continue;
    }
    if (col) {
      colour = colour ? *colour | *col : *col;
    } else if (noun) {
      PartSet g = noun->empty() ? (colour ? *colour : PartSet{}) : (colour ? *noun & *colour : *noun);
      if (!adjective.empty())
        for (const auto& b : ctx.adjectives)
          if (b.adjective == adjective && g.contains(b.part)) g = PartSet{}.with(b.part);
      if (!g.empty()) out.push_back(g);
      colour.reset();
      adjective.clear();
    }
    i += best;
  }
  if (colour) out.push_back(*colour);
  return out;
}

PartSet parts_of(const Advice& a) {
  PartSet s;
  for (const auto& c : a.constraints) {
    if (c.level == Constraint::Level::Part) {
      s.insert(c.before);
      s.insert(c.after);
    } else {
      s.insert(c.part);
    }
  }
  return s;
}

/// What the line does before it gives any advice.
struct Frame {
  Intent intent = Intent::Advice;
  enum class Target : std::uint8_t { None, Last, About, Number } target = Target::None;
  std::size_t spec_begin = 0, spec_end = 0;  ///< words naming what to take back
  std::size_t body = 0;                       ///< first word of the advice part
  bool replace = false;                       ///< "no, I meant ...", "actually ...": retract and say anew
  AdviceId number = 0;
};

constexpr std::string_view kRetractVerbs[] = {"cancel", "undo", "scratch", "scrap", "forget", "delete", "remove",
                                              "drop", "disregard", "ignore", "revoke", "retract", "strike", "erase"};

unsigned number_word(std::string_view w) {
  static constexpr std::pair<std::string_view, unsigned> kWords[] = {
      {"one", 1}, {"two", 2}, {"three", 3}, {"four", 4}, {"five", 5}, {"six", 6}, {"seven", 7},
      {"eight", 8}, {"nine", 9}, {"ten", 10}, {"eleven", 11}, {"twelve", 12}};
  for (const auto& [word, n] : kWords)
    if (w == word) return n;
  if (!w.empty() && w.size() < 6 && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return static_cast<unsigned>(std::stoul(std::string(w)));
  return 0;
}

std::string_view word_at(const std::vector<Word>& w, std::size_t i) {
  return i < w.size() ? std::string_view(w[i].text) : std::string_view();
}

/// Skips the markers of a correction at the start ("no", "actually", "sorry", "wait,",
/// "correction:") and discourse words; says whether there was a marker. Returns where the rest starts.
std::size_t correction_markers(const std::vector<Word>& w, bool& marker) {
  auto at = [&](std::size_t k) { return word_at(w, k); };
  std::size_t i = 0;
  for (;;) {
    const auto t = at(i);
    if (t.empty()) break;
    // "no" is a correction's marker before a pause or another marker ("no, I meant", "no no",
    // "no wait"); before a part it is a determiner ("no lug nut before the wheel").
    const bool no_marker = t == "no" && (at(i + 1).empty() || one_of(at(i + 1), {",", ";", "no", "wait", "sorry", "actually",
                                                                                "i", "not", "scrap", "cancel", "forget",
                                                                                "hang", "hold", "that", "oops", "wrong"}));
    if (no_marker || one_of(t, {"actually", "sorry", "oops", "correction", "apologies", "instead"}) ||
        (t == "wait" && one_of(at(i + 1), {",", ";", "no", "go"})) ||
        ((t == "hang" || t == "hold") && at(i + 1) == "on") || (t == "go" && at(i + 1) == "back") ||
        (t == "i" && one_of(at(i + 1), {"am", "have"}) && one_of(at(i + 2), {"sorry", "wrong", "change"})) ||
        (t == "my" && one_of(at(i + 1), {"bad", "mistake"}))) {
      marker = true;
      i += (t == "hang" || t == "hold" || t == "go" || t == "my") ? 2 : t == "i" ? 3 : 1;
      continue;
    }
    if (discourse(t)) {
      ++i;
      continue;
    }
    break;
  }
  return i;
}

/// Does the line ask something ("how many are left?", "why is ...", "tell me the plan")?
bool asks(const Lexed& lx) {
  const auto& w = lx.words;
  auto at = [&](std::size_t k) { return word_at(w, k); };
  std::size_t q = 0;
  while (q < w.size() && (discourse(w[q].text) || w[q].text == "wait")) ++q;
  const auto t = at(q);
  bool question = one_of(t, {"how", "why", "what", "count", "cardinality"}) ||
                  (t == "when" && lx.question_mark) || (t == "which" && lx.question_mark);
  if (!question && lx.question_mark && one_of(t, {"is", "are", "do", "did", "have", "should", "am", "was", "were",
                                                  "where", "who", "shall"}))
    question = !(t == "is" && at(q + 1) == "possible");
  if (!question && lx.question_mark && one_of(t, {"can", "could", "would", "will", "may"}))
    question = at(q + 1) == "i" || (at(q + 1) == "you" && one_of(at(q + 2), {"tell", "remind", "show", "say", "explain"}));
  for (std::size_t k = 0; k + 1 < w.size() && !question; ++k)
    question = (one_of(w[k].text, {"tell", "remind", "show"}) && w[k + 1].text == "me") ||
               (w[k].text == "may" && w[k + 1].text == "i" && at(k + 2) == "ask") ||
               (w[k].text == "i" && w[k + 1].text == "wonder");
  if (!question && lx.question_mark && !w.empty() && w.back().text == "right") question = true;
  return question;
}

/// A retraction from word `i` on ("cancel that", "forget what I said about the shaft", "delete
/// constraint five", "the bit about the centre block, scrap that", "I've changed my mind about
/// the spacer"): fills `f` and says whether there is one.
bool read_retraction(const std::vector<Word>& w, std::size_t i, Frame& f) {
  auto at = [&](std::size_t k) { return word_at(w, k); };
  for (std::size_t k = i; k < w.size(); ++k) {
    const auto t = at(k);
    if (t == ";") break;
    // "drop", "ignore", "remove" and "scratch" take something back only when they point at it
    // or begin a clause ("scratch that", "scratch the gear one"; "it scratched" is no correction).
    const bool pointing = t == "drop" || t == "ignore" || t == "remove" || t == "scratch";
    const bool always = std::find(std::begin(kRetractVerbs), std::end(kRetractVerbs), t) != std::end(kRetractVerbs) &&
                        (!pointing || (t == "scratch" && (k == i || !w[k - 1].word)));
    const bool pointed = pointing &&
                         one_of(at(k + 1), {"that", "what", "my", "it", "this", "everything", "advice", "constraint",
                                            "rule", "line", "item", "point", "requirement"});
    const bool pointed_the = pointing && at(k + 1) == "the" &&
                             one_of(at(k + 2), {"bit", "one", "last", "line", "part", "advice", "constraint", "wish", "rule"});
    const bool phrase = (t == "take" && (at(k + 1) == "back" || at(k + 2) == "back")) || (t == "never" && at(k + 1) == "mind") ||
                        (t == "mind" && k > 0 && at(k - 1) == "my" && at(k + 1) == "about");
    const bool negated = k > 0 && (at(k - 1) == "not" || at(k - 1) == "never");
    if (!(always || pointed || pointed_the || phrase) || negated) continue;
    f.intent = Intent::Correction;
    std::size_t s = k + 1;
    if (t == "take") s = at(k + 1) == "back" ? k + 2 : k + 3;
    if (t == "never") s = k + 2;
    std::size_t e = s;
    while (e < w.size() && w[e].text != ";") ++e;
    f.body = e < w.size() ? e + 1 : e;
    // "scrap that, do the top before the shelves": after a comma, what says an order is the new
    // advice, not more of what to take back.
    for (std::size_t j = s; j + 1 < e; ++j) {
      if (w[j].text != ",") continue;
      bool says_order = false;
      for (std::size_t q = j + 1; q < e && !says_order; ++q)
        says_order = one_of(w[q].text, {"before", "after", "until", "first", "last", "then", "start", "begin", "end",
                                        "finish", "precede", "follow"});
      if (says_order) {
        f.body = j + 1;
        e = j;
        break;
      }
    }
    // "... about X ...": X is what to take back, wherever "about" stands.
    std::size_t about = w.size();
    for (std::size_t j = i; j < e; ++j)
      if (w[j].text == "about" || (w[j].text == "on" && j > 0 && w[j - 1].text == "wait")) {
        about = j;
        break;
      }
    if (about < e) {
      f.spec_begin = about + 1;
      f.spec_end = about < k ? k : e;
    } else {
      f.spec_begin = s;
      f.spec_end = e;
    }
    // What it names: a number, parts, or nothing (the last advice).
    f.target = Frame::Target::Last;
    for (std::size_t j = f.spec_begin; j < f.spec_end; ++j) {
      if (one_of(w[j].text, {"constraint", "advice", "rule", "line", "number", "sentence", "item"}) && j + 1 < f.spec_end) {
        if (unsigned n = number_word(w[j + 1].text)) {
          f.target = Frame::Target::Number;
          f.number = n;
        }
      }
    }
    if (f.target == Frame::Target::Last) {
      for (std::size_t j = f.spec_begin; j < f.spec_end; ++j)
        if (!one_of(w[j].text, {"last", "one", "that", "it", "this", ",", "the", "please", "what", "i", "just", "say",
                                "said", "my", "advice", "previous", "sentence", "line", "bit", "too"}))
          f.target = Frame::Target::About;
    }
    return true;
  }
  return false;
}

/// A correction that says anew from word `i` on ("no, I meant the square pegs", "actually, the
/// lever last"): the rest is new advice.
void read_replacement(const std::vector<Word>& w, std::size_t i, Frame& f) {
  auto at = [&](std::size_t k) { return word_at(w, k); };
  // "no, I meant the square pegs", "actually, the lever last": the rest is new advice.
  std::size_t b = i;
  for (;;) {
    const auto t = at(b);
    if (t == "i" && one_of(at(b + 1), {"meant", "mean", "misspeak", "misspoke", "say"})) {
      b += 2;
      if (at(b) == "wrong") ++b;
      if (at(b) == "about") {  // "I misspoke about the oil plug; it should go ..."
        f.spec_begin = b + 1;
        while (b < w.size() && w[b].text != ";") ++b;
        f.spec_end = b;
        f.target = Frame::Target::About;
      }
      continue;
    }
    if (t == "i" && at(b + 1) == "want" && at(b + 2) == "to" && at(b + 3) == "say") {
      b += 4;
      continue;
    }
    if (t == "to" && at(b + 1) == "say") {
      b += 2;
      continue;
    }
    if (discourse(t) || one_of(t, {"no", "actually", "sorry", "instead", "rather"})) {
      ++b;
      continue;
    }
    break;
  }
  f.intent = Intent::Correction;
  f.replace = true;
  f.body = b;
}

Frame frame_of(const Lexed& lx) {
  Frame f;
  bool marker = false;
  const std::size_t i = correction_markers(lx.words, marker);
  if (asks(lx)) {
    f.intent = Intent::Question;
    return f;
  }
  if (read_retraction(lx.words, i, f)) return f;
  if (marker) read_replacement(lx.words, i, f);
  return f;
}

/// The diagnostic for a failed resolution.
Diagnostic failure_at(const Normalised& n, Failure& f) {
  return point_at(n.original, n.column_at(f.begin), width_of(n, f.begin, f.end), std::move(f.message));
}

/// An unknown word inside or next to a reference could be a part: refuse rather than guess.
const Word* unknown_in_reference(const Normalised& n, const Vocabulary& v) {
  if (n.unknown.empty()) return nullptr;
  const auto words = tokens(n.text);
  std::vector<std::size_t> starts;  // byte in the original where each canonical token starts
  std::size_t off = 0;
  for (const auto& t : words) {
    starts.push_back(n.source[off]);
    off += t.size() + 1;
  }
  auto is_ref_word = [&](const std::string& t) {
    if (t.starts_with("^")) return true;
    for (const auto& c : v.colours)
      if (c == t || c.starts_with(t + " ") || c.ends_with(" " + t)) return true;
    for (const auto& [noun, nn] : v.nouns)
      if (noun == t || noun.starts_with(t + " ") || noun.ends_with(" " + t)) return true;
    return one_of(t, {"the", "a", "an", "one", "all", "every", "each", "both", "other", "remaining", "another",
                      "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"});
  };
  // A noun that names one part whatever is said before it ("the pivot shaft").
  auto names_one_part = [&](const std::string& t) {
    for (const auto& [noun, nn] : v.nouns)
      if (noun == t && nn.kind >= 0 && v.kinds[static_cast<std::size_t>(nn.kind)].parts.size() == 1) return true;
    return false;
  };
  for (const Word& u : n.unknown) {
    std::size_t k = 0;
    while (k < starts.size() && starts[k] < u.begin) ++k;
    // A colour the assembly does not have is refused even before a noun that names one part.
    if (k < words.size() && names_one_part(words[k]) && !(u.english & grammar::english::kColour)) continue;
    const bool next_ref = k < words.size() && is_ref_word(words[k]) && words[k] != "the" && words[k] != "a";
    const bool prev_ref = k > 0 && is_ref_word(words[k - 1]);
    if (next_ref || prev_ref) return &u;
  }
  return nullptr;
}

bool has_content(const Normalised& n, const Vocabulary& v) {
  for (const auto& t : tokens(n.text)) {
    if (t == "," || t == ";" || one_of(t, {"the", "a", "an", "and", "or", "but", "not", "never"})) continue;
    for (const auto& c : v.colours)
      if (c == t || c.starts_with(t + " ")) return true;
    for (const auto& [noun, nn] : v.nouns)
      if ((noun == t || noun.starts_with(t + " ")) && nn.kind >= 0) return true;
    if (one_of(t, {"before", "after", "first", "last", "start", "begin", "end", "finish", "then", "next", "it", "them",
                   "that", "this", "both", "anyorder", "same", "between", "except", "every", "all"}))
      return true;
  }
  return false;
}

}  // namespace
}  // namespace grammar

namespace {
/// "say for example 'A', 'B' or 'C'": of each slot the first candidate this translator
/// understands and an empty knowledge base accepts (so the physics allows it).
std::string checked_hint(const Translator& t, const Assembly& a, const std::vector<std::vector<std::string>>& slots) {
  std::vector<std::string> chosen;
  for (const auto& slot : slots)
    for (const auto& sentence : slot) {
      KnowledgeBase kb(a);
      const AdviceOutcome o = give_advice(t, kb, sentence);
      if (o.ok() && o.left_out_ids.empty() && !o.added.added.empty()) {  // all of it, and something new
        chosen.push_back(fmt::format("'{}'", sentence));
        break;
      }
    }
  if (chosen.empty()) return "say which part should come before which, as in 'the PART before the PART'";
  std::string hint = "say for example " + chosen.front();
  for (std::size_t i = 1; i < chosen.size(); ++i) hint += (i + 1 == chosen.size() ? " or " : ", ") + chosen[i];
  return hint;
}
}  // namespace

Translator::Translator(const Assembly& assembly) {
  auto v = std::make_shared<grammar::Vocabulary>(grammar::make_vocabulary(assembly));
  vocabulary_ = v;
  v->example_hint = checked_hint(*this, assembly, v->hint_candidates);  // with this vocabulary: it is ours
}
Translator::~Translator() = default;
Translator::Translator(const Translator&) = default;
const std::vector<std::string>& Translator::known_words() const { return vocabulary_->known_words; }
Translator& Translator::operator=(const Translator&) = default;

namespace {

/// A statement of freedom that names no part ("it doesn't matter, honestly"): accepted, adds
/// nothing.
Translation left_free(Translation t, const grammar::Normalised& n) {
  t.ok = true;
  t.soft = n.soft;
  t.echo = "the order is left free";
  t.notes.push_back("adds nothing: the order is left free");
  return t;
}

/// Parses and resolves a canonical sentence; `t` holds what canonicalisation said so far.
Translation read_parsed(Translation t, const grammar::Vocabulary& v, const grammar::Lexed& lx,
                        const grammar::Normalised& norm, const KnowledgeBase& kb, const DialogueContext& ctx) {
  using namespace grammar;
  auto tree = parse_advice(norm, v);
  if (!tree) {
    t.error = norm.unknown.empty() ? tree.error() : unknown_word(norm, norm.unknown.front(), v);
    return t;
  }
  if (const Word* u = unknown_in_reference(norm, v)) {
    t.error = unknown_word(norm, *u, v);
    return t;
  }
  for (const Word& u : norm.unknown)
    t.ignored.push_back(lx.original.substr(u.begin, u.end - u.begin) + " (a word Heed does not know)");
  try {
    Resolution r = resolve(v, norm, *tree, kb, ctx, 0);
    if (r.ambiguous_pronoun) {
      Resolution other = resolve(v, norm, *tree, kb, ctx, 1);
      std::vector<std::string> a, b;
      for (const auto& p : r.predicates) a.push_back(describe(kb.assembly(), p));
      for (const auto& p : other.predicates) b.push_back(describe(kb.assembly(), p));
      if (a != b) {
        for (Resolution* x : {&r, &other}) {
          Translation alt;
          alt.ok = true;
          alt.predicates = x->predicates;
          alt.soft = norm.soft;
          alt.weight = norm.soft ? kSoftWeight : kDefaultWeight;
          alt.notes = x->notes;
          alt.resolved = x->resolved;
          alt.context = x->context;
          alt.echo = paraphrase(kb.assembly(), alt.predicates, alt.soft);
          t.readings_to_pick.push_back(std::move(alt));
        }
        t.error = Diagnostic{"", 0, 0,
                             fmt::format("this can be read two ways; say which part you mean:\n  1) {}\n  2) {}",
                                         t.readings_to_pick[0].echo, t.readings_to_pick[1].echo)};
        return t;
      }
    }
    t.ok = true;
    t.predicates = std::move(r.predicates);
    t.soft = norm.soft;
    t.weight = norm.soft ? kSoftWeight : kDefaultWeight;
    r.left_out.for_each([&](std::size_t i) { t.left_out.push_back(static_cast<PartIndex>(i)); });
    t.notes = std::move(r.notes);
    t.resolved = std::move(r.resolved);
    t.context = std::move(r.context);
    t.echo = paraphrase(kb.assembly(), t.predicates, t.soft);
    if (t.predicates.empty())
      for (const auto& note : t.notes)
        if (note.starts_with("adds nothing: ")) t.echo = note.substr(14);
    if (t.soft)
      t.notes.push_back(fmt::format("soft advice ('{}'): weight {}, never a contradiction",
                                    fmt::join(norm.soft_words, "', '"), kSoftWeight));
  } catch (grammar::Failure& f) {
    t.error = failure_at(norm, f);
    t.conflict = std::move(f.conflict);
  }
  return t;
}

/// A retraction verb ("I don't mind really. ignore that one": a correction the frame did not
/// find) or a condition ("doesn't matter where the spacer goes as long as the blue pegs are
/// in", which orders) in words [first, last): such a line is no statement of freedom.
bool says_more_than_a_freedom(const grammar::Lexed& lx, std::size_t first, std::size_t last) {
  using grammar::kRetractVerbs;
  using grammar::one_of;
  return std::any_of(lx.words.begin() + static_cast<std::ptrdiff_t>(first),
                     lx.words.begin() + static_cast<std::ptrdiff_t>(std::min(last, lx.words.size())),
                     [](const grammar::Word& x) {
                       return std::find(std::begin(kRetractVerbs), std::end(kRetractVerbs), x.text) !=
                                  std::end(kRetractVerbs) ||
                              one_of(x.text, {"long", "provided", "providing", "unless", "once", "if", "only", "while",
                                              "moment", "soon"});
                     });
}

/// Drops from what `t` lists as ignored the words that are part of `remark` (which is listed,
/// or said, as a whole) and not of `advice`, the words before it.
void forget_ignored_within(Translation& t, const std::string& remark, const std::string& advice) {
  std::erase_if(t.ignored, [&](const std::string& x) {
    return remark.find(x) != std::string::npos && advice.find(x) == std::string::npos;
  });
}

/// The readings tried, in this order, when the grammar refused a whole line (docs/grammar.md,
/// "Pipeline", stage 6). Each returns nothing when it does not apply.
struct SecondReadings {
  const grammar::Vocabulary& v;
  const grammar::Lexed& lx;
  const KnowledgeBase& kb;
  const DialogueContext& ctx;
  const Translation& said;  ///< what canonicalisation said of the line (ignored words, readings)
  bool more;                ///< says_more_than_a_freedom()

  /// A statement of freedom ("for the nuts I have no preference, take them how you want"): the
  /// freedom of the parts it names, or, when it names none or they cannot be read, "the order
  /// is left free".
  std::optional<Translation> as_a_freedom(const grammar::Normalised& n) const {
    const auto free = more ? std::nullopt : grammar::freedom_statement(n, v);
    if (!free || !free->unknown.empty()) return std::nullopt;
    if (free->text != "anyorder")
      if (Translation named = read_parsed(said, v, lx, *free, kb, ctx); named.ok) return named;
    return left_free(said, *free);
  }

  /// Advice, then a freedom in a sentence of its own ("... then the divider. The order of the
  /// charger and the lead does not matter to me"): the advice, and the freedom as a note.
  std::optional<Translation> before_a_freedom(const grammar::Normalised& n) const {
    if (more) return std::nullopt;
    for (const std::size_t at : grammar::sentence_boundaries(n)) {
      const auto free = grammar::freedom_statement(grammar::after_separator(n, at), v);
      if (!free || !free->unknown.empty()) continue;
      Translation r = read_parsed(said, v, lx, grammar::before_separator(n, at), kb, ctx);
      if (!r.ok) continue;
      const Translation named = free->text == "anyorder" ? Translation{} : read_parsed(said, v, lx, *free, kb, ctx);
      bool noted = false;
      for (const auto& note : named.notes)
        if (named.ok && note.starts_with("adds nothing: ")) {
          r.notes.push_back(note);
          noted = true;
        }
      if (!noted) r.notes.push_back("adds nothing: the order is left free");
      return r;
    }
    return std::nullopt;
  }

  /// Advice, then a remark that it is only a wish ("... before the upper shelf. This is not a
  /// hard requirement"): soft advice, with the remark as what made it soft.
  std::optional<Translation> before_a_softening(const grammar::Normalised& n) const {
    for (const std::size_t at : grammar::softening_boundaries(n, lx)) {
      grammar::Normalised advice = grammar::before_separator(n, at);
      // Only the advice of one sentence: "X. I would prefer Y, but this is only a preference"
      // softens Y alone, which these words cannot tell apart.
      if (advice.text.find(';') != std::string::npos) return std::nullopt;
      const grammar::Normalised remark = grammar::after_separator(n, at);
      advice.soft = true;
      advice.soft_words.push_back(remark.original_slice(0, remark.text.size()));
      Translation r = read_parsed(said, v, lx, advice, kb, ctx);
      if (!r.ok && r.readings_to_pick.empty()) continue;
      // The remark's own words were what made the advice soft, not words ignored.
      forget_ignored_within(r, advice.soft_words.back(), advice.original_slice(0, advice.text.size()));
      return r;
    }
    return std::nullopt;
  }

  /// A remark after the advice ("..., this is important", "... thats gonna wreck it"): the
  /// advice before it, with the remark listed as ignored.
  std::optional<Translation> before_a_remark(const grammar::Normalised& n) const {
    for (const std::size_t at : grammar::remark_boundaries(n, lx, v)) {
      const grammar::Normalised advice = grammar::before_separator(n, at);
      Translation r = read_parsed(said, v, lx, advice, kb, ctx);
      if (r.ok || !r.readings_to_pick.empty()) {
        const grammar::Normalised remark = grammar::after_separator(n, at);
        const std::string said_aside = remark.original_slice(0, remark.text.size());
        // listed once, as the whole remark
        forget_ignored_within(r, said_aside, advice.original_slice(0, advice.text.size()));
        r.ignored.push_back(said_aside);
        return r;
      }
    }
    return std::nullopt;
  }
};

/// Translates words [first, last) of a lexed sentence as advice.
Translation translate_advice(const grammar::Vocabulary& v, const grammar::Lexed& lx, std::size_t first,
                             std::size_t last, const KnowledgeBase& kb, const DialogueContext& ctx) {
  using namespace grammar;
  Translation t;
  auto norm = canonicalise(lx, first, last, v);
  if (!norm) {
    t.intent = Intent::Chat;
    t.error = norm.error();
    return t;
  }
  t.ignored = norm->ignored;
  t.readings = norm->readings;
  if (!norm->unread.empty()) {
    const auto& [w, why] = norm->unread.front();
    t.error = point_at(norm->original, w.column, w.end_column - w.column, why);
    return t;
  }
  if (!has_content(*norm, v)) {
    if (!norm->unknown.empty()) {
      t.error = unknown_word(*norm, norm->unknown.front(), v);
      return t;
    }
    t.intent = Intent::Chat;
    t.error = Diagnostic{"", 0, 0, "nothing in this says what should come before what"};
    return t;
  }
  Translation read = read_parsed(t, v, lx, *norm, kb, ctx);
  if (read.ok || !read.readings_to_pick.empty()) return read;
  const SecondReadings second{v, lx, kb, ctx, t, says_more_than_a_freedom(lx, first, last)};
  if (auto r = second.as_a_freedom(*norm)) return *r;
  if (auto r = second.before_a_freedom(*norm)) return *r;
  if (auto r = second.before_a_softening(*norm)) return *r;
  if (auto r = second.before_a_remark(*norm)) return *r;
  return read;
}

/// The latest advice about these parts: first one whose own words name them all, then one
/// that orders them all (through "every other part", say), then one that orders any.
const Advice* latest_about(const KnowledgeBase& kb, const grammar::Vocabulary& v, const std::vector<PartSet>& groups) {
  const auto active = kb.active();
  for (int pass = 0; pass < 3; ++pass)
    for (auto it = active.rbegin(); it != active.rend(); ++it) {
      PartSet p;
      if (pass == 0) {
        auto said = grammar::normalise((*it)->text, v);
        if (said)
          for (const auto& g : grammar::groups_named(*said, v, DialogueContext{})) p = p | g;
      } else {
        p = grammar::parts_of(**it);
      }
      const bool all = std::all_of(groups.begin(), groups.end(), [&](const PartSet& g) { return !(g & p).empty(); });
      const bool any = std::any_of(groups.begin(), groups.end(), [&](const PartSet& g) { return !(g & p).empty(); });
      if (pass < 2 ? all : any) return *it;
    }
  return nullptr;
}

/// One sentence as Translator::translate() reads it, once lexed and framed: a question, a
/// retraction or a correction, each read by its own member; plain advice is translate_advice().
class Reading {
 public:
  Reading(const Translator& self, const grammar::Vocabulary& vocabulary, const KnowledgeBase& knowledge,
          const DialogueContext& context, std::string_view said, const grammar::Lexed& lexed, const grammar::Frame& frame)
      : translator(self), v(vocabulary), kb(knowledge), ctx(context), sentence(said), lx(lexed), f(frame) {}

  /// A question: its kind and the parts it names (answered in src/repl/questions.cpp).
  Translation question() const {
    using namespace grammar;
    Translation t;
    t.intent = Intent::Question;
    t.readings = lx.readings;
    // What it asks about: the kind of question and the parts it names.
    auto has = [&](std::initializer_list<std::string_view> ws) {
      return std::any_of(lx.words.begin(), lx.words.end(), [&](const Word& w) {
        return std::find(ws.begin(), ws.end(), w.text) != ws.end();
      });
    };
    auto norm = canonicalise(lx, 0, lx.words.size(), v);
    std::vector<PartSet> groups = norm ? groups_named(*norm, v, ctx) : std::vector<PartSet>{};
    auto add = [&](std::vector<PartIndex>& to, const PartSet& g) {
      g.for_each([&](std::size_t i) { to.push_back(static_cast<PartIndex>(i)); });
    };
    if (!groups.empty()) add(t.question.a, groups[0]);
    if (groups.size() > 1) add(t.question.b, groups[1]);
    using K = Question::Kind;
    if (has({"why"})) t.question.kind = K::Why;
    else if (has({"many", "much", "count", "cardinality", "possibilities", "ways", "options"})) t.question.kind = K::Count;
    else if (has({"free", "open", "undecided", "unordered", "decide", "unconstrained", "undetermined"})) t.question.kind = K::Free;
    else if (has({"strict", "enough", "cycle", "pin", "over", "under", "constrain", "correct", "everything", "right", "happen"}))
      t.question.kind = K::Judge;
    else if (has({"plan", "sequence", "order"}) && groups.empty()) t.question.kind = K::Plan;
    else if (has({"after"}) && !groups.empty()) t.question.kind = K::After;
    else if (has({"before"}) && !groups.empty()) t.question.kind = K::Before;
    else if (has({"first", "start", "begin"})) t.question.kind = K::First;
    else if (has({"last", "end", "finish"})) t.question.kind = K::Last;
    else if (has({"plan", "sequence", "order"})) t.question.kind = K::Plan;
    t.context = ctx;
    return t;
  }

  /// "cancel that", "forget what I said about the shaft", "delete constraint five": takes back
  /// earlier advice, then (after ';' or a comma before an order) maybe says something new.
  Translation retraction() const {
    using namespace grammar;
    Translation t;
    // Take back earlier advice, then (after ';') maybe say something new.
    t.intent = Intent::Correction;
    t.readings = lx.readings;
    const Advice* target = nullptr;
    const auto active = kb.active();
    // Nothing to take back (no advice yet, or "scrap that" after a line that was refused): the
    // new advice after it, if any, stands on its own.
    const bool refused_before = ctx.after_refusal && f.target == Frame::Target::Last;
    if (active.empty() || refused_before) {
      const char* why = active.empty() ? "there is no advice to take back yet"
                                       : "the line before was not accepted, so there is nothing to take back";
      if (f.body < lx.words.size()) {
        Translation body = translate_advice(v, lx, f.body, lx.words.size(), kb, ctx);
        if (body.ok) {
          body.readings = lx.readings;
          body.notes.push_back(fmt::format("{}; the rest is read as new advice", why));
          return body;
        }
      }
      t.error = Diagnostic{"", 0, 0, why};
      return t;
    }
    std::string about;
    std::vector<PartSet> about_groups;  // what the retraction names: "it" in the next line
    if (f.target == Frame::Target::Number) {
      // "delete constraint five": the advice the worker labelled so, else advice number 5.
      for (const Advice* a : active) {
        auto al = lex(a->text, v);
        if (!al || al->words.size() < 2) continue;
        const auto& w0 = al->words[0].text;
        if (one_of(w0, {"constraint", "rule", "step", "requirement", "item", "point"}) &&
            number_word(al->words[1].text) == f.number)
          target = a;
      }
      if (!target) target = kb.find(f.number);
      if (!target || target->retracted) {
        t.error = Diagnostic{"", 0, 0, fmt::format("there is no advice {} to take back (see :advice)", f.number)};
        return t;
      }
    } else if (f.target == Frame::Target::About) {
      auto spec = canonicalise(lx, f.spec_begin, f.spec_end, v);
      std::vector<PartSet> groups = spec ? groups_named(*spec, v, ctx) : std::vector<PartSet>{};
      about_groups = groups;
      if (groups.empty()) {
        target = active.back();
      } else {
        target = latest_about(kb, v, groups);
        std::vector<std::string> names;
        for (const auto& g : groups) names.push_back(name_parts(kb.assembly(), g));
        about = fmt::format("{}", fmt::join(names, " and "));
        if (!target) {
          t.error = Diagnostic{"", 0, 0, fmt::format("no advice in force mentions {}, so nothing was taken back", about)};
          return t;
        }
      }
    } else {
      target = active.back();
    }
    t.retract.push_back(target->id);
    KnowledgeBase scratch = kb;
    scratch.retract(target->id);
    if (f.body < lx.words.size()) {
      DialogueContext about_ctx = ctx;
      if (f.target == Frame::Target::About) {
        auto spec = canonicalise(lx, f.spec_begin, f.spec_end, v);
        if (spec) {
          about_ctx.mentions.clear();
          for (const auto& g : groups_named(*spec, v, ctx))
            about_ctx.mentions.push_back({g, true, name_parts(kb.assembly(), g)});
        }
      }
      Translation body = translate_advice(v, lx, f.body, lx.words.size(), scratch, about_ctx);
      if (!body.ok && body.intent != Intent::Chat) {
        body.intent = Intent::Correction;
        body.retract.clear();
        return body;
      }
      if (body.ok) {
        body.intent = Intent::Correction;
        body.retract = t.retract;
        body.readings = lx.readings;
        return body;
      }
    }
    t.ok = true;
    // What was taken back cannot be referred to, but the parts the line named can ("take
    // that back, the plug one" / "it can go in at the very end instead").
    t.context.adjectives = ctx.adjectives;
    for (const auto& g : about_groups) t.context.mentions.push_back({g, true, name_parts(kb.assembly(), g)});
    t.echo = fmt::format("take back advice {} (\"{}\")", target->id, target->text);
    return t;
  }

  /// "no, I meant X", "actually, the lever last": X said anew in place of the advice it corrects.
  Translation replacement() const {
    using namespace grammar;
    const DialogueContext about_ctx = about_context();
    if (auto again = instead_of()) return *again;
    if (auto again = turned_round()) return *again;
    Translation body = translate_advice(v, lx, f.body, lx.words.size(), kb, about_ctx);
    const Advice* target = corrected_target(body);
    if (!target && !body.ok && !ctx.after_refusal && !kb.active().empty())
      if (auto again = parts_said_instead()) return *again;
    if (target) {
      KnowledgeBase scratch = kb;
      scratch.retract(target->id);
      Translation again = translate_advice(v, lx, f.body, lx.words.size(), scratch, about_ctx);
      if (again.ok) {
        again.intent = Intent::Correction;
        again.retract = {target->id};
        again.readings = lx.readings;
        again.notes.push_back(fmt::format("instead of advice {}: \"{}\"", target->id, target->text));
        return again;
      }
      return again;
    }
    body.readings = lx.readings;
    return body;
  }

 private:
  const Translator& translator;
  const grammar::Vocabulary& v;
  const KnowledgeBase& kb;
  const DialogueContext& ctx;
  std::string_view sentence;
  const grammar::Lexed& lx;
  const grammar::Frame& f;

  /// "I misspoke about the oil plug; it should go ...": "it" is what the line is about.
  DialogueContext about_context() const {
    using namespace grammar;
    DialogueContext about_ctx = ctx;
    if (f.target == Frame::Target::About) {
      auto spec = canonicalise(lx, f.spec_begin, f.spec_end, v);
      if (spec) {
        about_ctx.mentions.clear();
        for (const auto& g : groups_named(*spec, v, ctx)) about_ctx.mentions.push_back({g, true, name_parts(kb.assembly(), g)});
      }
    }
    return about_ctx;
  }

  /// Said again in other words, in place of `old`: the translation of `text` (a sentence that
  /// stands on its own, so that it is what the session records).
  std::optional<Translation> restate(const Advice& old, const std::string& text) const {
    KnowledgeBase scratch = kb;
    scratch.retract(old.id);
    Translation again = translator.translate(text, scratch, ctx.previous ? *ctx.previous : DialogueContext{});
    if (!again.ok || again.intent != Intent::Advice) return std::nullopt;
    again.intent = Intent::Correction;
    again.retract = {old.id};
    again.readings = lx.readings;
    again.notes.push_back(fmt::format("instead of advice {}: \"{}\"", old.id, old.text));
    again.restated = text;
    return again;
  }

  /// "wait for the spacer instead of the lever before the red pegs": the advice about the
  /// lever, said again with the spacer.
  std::optional<Translation> instead_of() const {
    using namespace grammar;
    for (std::size_t k = f.body; k + 2 < lx.words.size(); ++k) {
      if (lx.words[k].text != "instead" || lx.words[k + 1].text != "of") continue;
      std::size_t e = k + 2;
      while (e < lx.words.size() && lx.words[e].word && !one_of(lx.words[e].text, {"before", "after", "until", "then", "first", "last"}))
        ++e;
      auto old_spec = canonicalise(lx, k + 2, e, v);
      if (!old_spec || e == k + 2) break;
      const Advice* old = latest_about(kb, v, groups_named(*old_spec, v, ctx));
      if (!old) break;
      const std::size_t from = lx.words[f.body].begin;
      std::string text = lx.original.substr(from, lx.words[k].begin - from);
      if (e < lx.words.size()) text += lx.original.substr(lx.words[e].begin);
      while (!text.empty() && (text.back() == ' ' || text.back() == ',')) text.pop_back();
      return restate(*old, text);
    }
    return std::nullopt;
  }

  /// "I meant after the lever, not before": the last advice about the lever, turned round.
  std::optional<Translation> turned_round() const {
    using namespace grammar;
      std::size_t k = f.body;
      while (k < lx.words.size() && (discourse(lx.words[k].text) || !lx.words[k].word)) ++k;
      std::size_t not_at = k + 1;
      while (not_at < lx.words.size() && lx.words[not_at].text != "not") ++not_at;
      const std::string rel = k < lx.words.size() ? lx.words[k].text : "";
      const std::string other = not_at + 1 < lx.words.size() ? lx.words[not_at + 1].text : "";
      bool tail = not_at + 2 >= lx.words.size();  // nothing, or only "it" / "them", after the relation
      for (std::size_t j = not_at + 2; j < lx.words.size(); ++j)
        tail = !lx.words[j].word || one_of(lx.words[j].text, {"it", "them", "that"});
      if ((rel == "before" || rel == "after") && (other == "before" || other == "after") && rel != other && tail &&
          not_at > k + 1) {
        auto spec = canonicalise(lx, k + 1, not_at, v);
        const auto groups = spec ? groups_named(*spec, v, ctx) : std::vector<PartSet>{};
        const Advice* old = groups.empty() ? nullptr : latest_about(kb, v, groups);
        if (old) {
          PartSet x;
          for (const auto& g : groups) x = x | g;
          // Only the named parts change sides: "the red pegs before the lever and the shaft",
          // then "I meant after the lever": the shaft stays after the pegs.
          std::vector<Predicate> turned;
          for (const auto& p : old->predicates)
            std::visit(
                [&](const auto& q) {
                  using T = std::decay_t<decltype(q)>;
                  if constexpr (std::is_same_v<T, Before>) {
                    turned.push_back(x.contains(q.a) || x.contains(q.b) ? Before{q.b, q.a} : q);
                  } else if constexpr (std::is_same_v<T, SetBefore>) {
                    const PartSet e = q.earlier & x, l = q.later & x;
                    if (!e.empty() && !l.empty()) {
                      turned.push_back(SetBefore{q.later, q.earlier});
                    } else if (!l.empty()) {
                      if (!(q.later - x).empty()) turned.push_back(SetBefore{q.earlier, q.later - x});
                      turned.push_back(SetBefore{l, q.earlier});
                    } else if (!e.empty()) {
                      if (!(q.earlier - x).empty()) turned.push_back(SetBefore{q.earlier - x, q.later});
                      turned.push_back(SetBefore{q.later, e});
                    } else {
                      turned.push_back(q);
                    }
                  } else if constexpr (std::is_same_v<T, First>) {
                    turned.push_back(x.contains(q.x) ? Predicate{Last{q.x}} : Predicate{q});
                  } else if constexpr (std::is_same_v<T, Last>) {
                    turned.push_back(x.contains(q.x) ? Predicate{First{q.x}} : Predicate{q});
                  } else {
                    turned.push_back(q);
                  }
                },
                p);
          return restate(*old, paraphrase(kb.assembly(), turned, old->soft));
        }
      }
    return std::nullopt;
  }

  /// The advice a correction replaces: the one it names, the one it contradicts, or the one it
  /// most resembles.
  const Advice* corrected_target(const Translation& body) const {
    using namespace grammar;
    const auto active = kb.active();
    if (active.empty()) return nullptr;
    const Advice* target = nullptr;
      if (f.target == Frame::Target::About) {
        auto spec = canonicalise(lx, f.spec_begin, f.spec_end, v);
        if (spec) target = latest_about(kb, v, groups_named(*spec, v, ctx));
      }
      if (!target && body.conflict) {
        // The advice it contradicts, latest first.
        AdviceId latest = 0;
        for (const auto& link : body.conflict->path)
          if (link.advice && *link.advice > latest) latest = *link.advice;
        if (latest != 0) target = kb.find(latest);
      }
      if (!target && body.ok) {
        PartSet mine;
        for (const auto& p : body.predicates) {
          const auto cs = expand(kb.assembly(), {p}, kDefaultWeight, false);
          for (const auto& c : cs) {
            mine.insert(c.before);
            mine.insert(c.after);
          }
        }
        // The advice it most resembles: the most parts in common for the parts they name
        // together; the latest of equals.
        double best = 0;
        for (auto it = active.rbegin(); it != active.rend(); ++it) {
          const PartSet theirs = grammar::parts_of(**it);
          const double common = static_cast<double>((theirs & mine).size());
          const double score = common / static_cast<double>(std::max<std::size_t>(1, (theirs | mine).size()));
          if (common > 0 && score > best + 1e-9) {
            best = score;
            target = *it;
          }
        }
      }
    return target;
  }

  /// "no, I meant the square pegs": the parts said instead, in the last advice.
  std::optional<Translation> parts_said_instead() const {
    using namespace grammar;
    const auto active = kb.active();
    // "no, I meant the square pegs": the parts said instead, in the last advice (not
    // when the line before was refused: that is the line the worker corrects).
    // "X, not Y" or "not Y, X": Y is what X replaces; split on the lexed words.
    std::size_t not_at = lx.words.size();
    for (std::size_t k = f.body; k < lx.words.size(); ++k)
      if (lx.words[k].text == "not") not_at = k;
    std::size_t new_b = f.body, new_e = lx.words.size(), old_b = 0, old_e = 0;
    if (not_at < lx.words.size()) {
      bool leading = true;  // nothing but discourse before "not"
      for (std::size_t k = f.body; k < not_at; ++k) leading = leading && discourse(lx.words[k].text);
      if (leading) {
        old_b = not_at + 1;
        old_e = old_b;
        while (old_e < lx.words.size() && lx.words[old_e].text != ",") ++old_e;
        new_b = old_e;
      } else {
        new_e = not_at;
        old_b = not_at + 1;
        old_e = lx.words.size();
      }
    }
    auto frag = canonicalise(lx, new_b, new_e, v);
    std::optional<std::vector<PartSet>> old_groups;
    if (old_e > old_b) {
      auto old_frag = canonicalise(lx, old_b, old_e, v);
      if (old_frag) old_groups = groups_named(*old_frag, v, ctx);
    }
    if (frag) {
      const auto words = grammar::tokens(frag->text);
      const Advice* last = active.back();
      std::string old_text = last->text;
      auto old_norm = normalise(old_text, v);
      auto old_tree = old_norm ? parse_advice(*old_norm, v) : Expected<ast::Sentence>(Diagnostic{});
      if (old_tree) {
        const std::vector<const ast::Ref*> refs = refs_of(*old_tree);
        // The byte range of the new words in the original sentence.
        std::size_t off = 0, b = std::string::npos, e = 0;
        for (std::size_t k = 0; k < words.size(); ++k) {
          if (words[k] != ",") {
            b = std::min(b, frag->source[off]);
            e = std::max(e, frag->source_end[off]);
          }
          off += words[k].size() + 1;
        }
        std::string new_words = b == std::string::npos ? std::string() : std::string(sentence.substr(b, e - b));
        const ast::Ref* victim = victim_of(refs, old_groups, new_words, *old_norm);
        if (victim && !new_words.empty()) {
          const std::size_t vb = old_norm->source[victim->begin];
          const std::size_t ve = old_norm->source_end[std::max(victim->begin, victim->end) - 1];
          std::string text = old_text.substr(0, vb) + new_words + old_text.substr(ve);
          // "red peg before the shaft, only one of them", then "I mean both red pegs": the
          // quantifier at the end went with the reference, and goes with it.
          if (const auto comma = text.rfind(','); comma != std::string::npos && comma > vb + new_words.size()) {
            bool quantifier = true;
            std::string tail = grammar::detail::lower_ascii(text.substr(comma + 1));
            std::erase_if(tail, [](char c) { return c == '.' || c == '!' || c == '?'; });
            for (const auto& word : tokens(tail))
              quantifier = quantifier && one_of(word, {"only", "just", "one", "of", "them", "both", "all", "each"});
            if (quantifier) text.erase(comma);
          }
          KnowledgeBase scratch = kb;
          scratch.retract(last->id);
          Translation again =
              translator.translate(text, scratch, ctx.previous ? *ctx.previous : DialogueContext{});
          if (again.ok && again.intent == Intent::Advice) {
            again.intent = Intent::Correction;
            again.retract = {last->id};
            again.readings = lx.readings;
            again.notes.push_back(fmt::format("instead of advice {}: \"{}\"", last->id, last->text));
            again.restated = text;
            return again;
          }
        }
      }
    }
    return std::nullopt;
  }

  /// Every reference of a parsed sentence, in order.
  static std::vector<const grammar::ast::Ref*> refs_of(const grammar::ast::Sentence& tree) {
    using namespace grammar;
    std::vector<const ast::Ref*> refs;
    for (const auto& c : tree.clauses)
      std::visit(
          [&](const auto& body_) {
            using T = std::decay_t<decltype(body_)>;
            if constexpr (std::is_same_v<T, ast::Precedence>) {
              for (const auto& r : body_.lhs) refs.push_back(&r);
              for (const auto& r : body_.rhs) refs.push_back(&r);
            } else if constexpr (std::is_same_v<T, ast::Fronted>) {
              for (const auto& r : body_.subject) refs.push_back(&r);
              for (const auto& r : body_.anchor) refs.push_back(&r);
            } else if constexpr (std::is_same_v<T, ast::Edge> || std::is_same_v<T, ast::AnyOrder> ||
                                 std::is_same_v<T, ast::Same> || std::is_same_v<T, ast::FollowUp>) {
              for (const auto& r : body_.refs) refs.push_back(&r);
            } else if constexpr (std::is_same_v<T, ast::Chain>) {
              for (const auto& item : body_.items)
                for (const auto& r : item) refs.push_back(&r);
            }
          },
          c.body);
    return refs;
  }

  /// Which reference of the old advice the new words replace: the one naming the replaced
  /// parts, else the only one, else the one with the same head noun as the new words.
  const grammar::ast::Ref* victim_of(const std::vector<const grammar::ast::Ref*>& refs,
                                     const std::optional<std::vector<PartSet>>& old_groups, const std::string& new_words,
                                     const grammar::Normalised& old_norm) const {
    using namespace grammar;
    const ast::Ref* victim = nullptr;
    // Which old reference to replace: the one naming the replaced parts, else the
    // one with the same noun as the new words, else the first.
    auto kind_of = [&](const ast::Ref& r) {
      PartSet nouns = r.noun.kind >= 0 ? v.kinds[static_cast<std::size_t>(r.noun.kind)].parts : kb.assembly().all();
      PartSet k;
      if (r.colours.empty()) return nouns;
      for (int c : r.colours) k = k | (v.colour_parts[static_cast<std::size_t>(c)] & nouns);
      return k;
    };
    if (old_groups && !old_groups->empty())
      for (const auto* r : refs)
        if (!victim && r->pronoun == 0 && !(kind_of(*r) & old_groups->front()).empty()) victim = r;
    auto new_norm = normalise(new_words, v);
    auto new_groups = new_norm ? groups_named(*new_norm, v, ctx) : std::vector<PartSet>{};
    // An advice with one part named: that is the part meant instead.
    if (!victim && refs.size() == 1 && refs.front()->pronoun == 0 && !new_groups.empty()) victim = refs.front();
    if (!victim && !new_groups.empty()) {
      for (const auto* r : refs) {
        const std::string old_words = old_norm.original_slice(r->begin, r->end);
        auto on = normalise(old_words, v);
        // Same head noun: compare the last canonical word.
        if (!victim && on && new_norm) {
          const auto ow = grammar::tokens(on->text), nw = grammar::tokens(new_norm->text);
          if (!ow.empty() && !nw.empty()) {
            std::string oh = ow.back(), nh = nw.back();
            for (const auto& [noun, nn] : v.nouns) {
              if (noun == oh && nn.kind >= 0) oh = v.kinds[static_cast<std::size_t>(nn.kind)].singular;
              if (noun == nh && nn.kind >= 0) nh = v.kinds[static_cast<std::size_t>(nn.kind)].singular;
            }
            auto head = [](const std::string& s) {
              const auto sp = s.rfind(' ');
              return sp == std::string::npos ? s : s.substr(sp + 1);
            };
            if (head(oh) == head(nh)) victim = r;
          }
        }
      }
    }
    return victim;
  }
};

}  // namespace

Translation Translator::translate(std::string_view sentence, const KnowledgeBase& kb) const {
  return translate(sentence, kb, DialogueContext{});
}

Translation Translator::translate(std::string_view sentence, const KnowledgeBase& kb, const DialogueContext& ctx) const {
  using namespace grammar;
  const Vocabulary& v = *vocabulary_;
  Translation t;
  try {
    auto lexed = lex(sentence, v);
    if (!lexed) {
      t.error = lexed.error();
      return t;
    }
    const Lexed& lx = *lexed;
    const Frame f = frame_of(lx);
    const Reading reading(*this, v, kb, ctx, sentence, lx, f);
    if (f.intent == Intent::Question) return reading.question();
    if (f.intent == Intent::Correction && !f.replace) return reading.retraction();
    if (f.intent == Intent::Correction && f.replace) return reading.replacement();
    t = translate_advice(v, lx, 0, lx.words.size(), kb, ctx);
    t.readings = lx.readings;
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

AdviceOutcome carry_out(const Translation& tr, KnowledgeBase& kb, std::string_view sentence, std::int64_t episode) {
  AdviceOutcome o;
  o.translation = tr;
  Translation& t = o.translation;
  const Assembly& as = kb.assembly();
  if (t.ok) {
    // Retract first (a correction), on a copy, so that a refused addition changes nothing.
    KnowledgeBase next = kb;
    for (AdviceId id : t.retract) next.retract(id);
    if (t.predicates.empty()) o.added.ok = true;
    else o.added = next.add(t.restated.empty() ? std::string(sentence) : t.restated, t.predicates, t.weight, t.soft, episode);
    if (!o.added.ok) {  // the translation checked this; kept for safety
      t.ok = false;
      t.conflict = o.added.conflict;
      t.error = Diagnostic{"", 0, 0,
                           fmt::format("{}, so nothing was added: {}", contradiction_head(o.added.conflict),
                                       o.added.conflict ? o.added.conflict->message : std::string("a cycle"))};
    } else {
      kb = std::move(next);
      o.retracted = t.retract;
    }
  } else {
    o.added.ok = false;
    o.added.conflict = t.conflict;
  }
  for (const auto& p : t.predicates) o.predicates_text.push_back(describe(as, p));
  for (auto i : t.left_out) o.left_out_ids.push_back(as.parts[i].id);

  std::string text;
  auto extras = [&] {
    std::string s;
    for (const auto& r : t.readings) s += "\n  " + r;
    for (const auto& r : t.resolved) s += "\n  " + r;
    if (!t.ignored.empty()) {
      std::vector<std::string> q;
      for (const auto& w : t.ignored) q.push_back("'" + w + "'");
      s += fmt::format("\n  ignored: {}", fmt::join(q, ", "));
    }
    return s;
  };
  if (!o.ok()) {
    text = t.error ? t.error->message : "not understood";
  } else {
    if (!o.retracted.empty()) {
      std::vector<std::string> ids;
      for (auto id : o.retracted) ids.push_back(std::to_string(id));
      text = fmt::format("took back advice {}", fmt::join(ids, ", "));
      if (!t.predicates.empty()) text += "\n";
    }
    if (t.predicates.empty()) {
      if (o.retracted.empty()) text = "accepted, but adds nothing";
    } else {
      text += fmt::format("understood: {}\n  accepted as advice {}: {}", t.echo, o.added.id,
                          fmt::join(o.predicates_text, "; "));
      std::size_t parts = 0, actions = 0;
      for (const auto& c : o.added.added) (c.level == Constraint::Level::Part ? parts : actions) += 1;
      text += fmt::format("\n  {} new pairwise constraint{}", parts + actions, parts + actions == 1 ? "" : "s");
      if (!o.added.duplicates.empty()) text += fmt::format(" ({} already known)", o.added.duplicates.size());
    }
    text += extras();
    o.notes = t.notes;
    for (const auto& c : o.added.unsatisfiable)
      o.notes.push_back(fmt::format("kept, but impossible to meet under hard advice: {}", describe(as, c)));
    for (const auto& c : o.added.against_wishes)
      o.notes.push_back(fmt::format("kept, but it cannot be met together with earlier soft advice (the earlier wish wins): {}",
                                    describe(as, c)));
    for (const auto& c : o.added.now_unmet)
      o.notes.push_back(fmt::format("the soft wish {} of advice {} can no longer be met: this advice rules it out",
                                    describe(as, c), c.source));
    for (const auto& n : o.notes) text += "\n  " + n;
  }
  o.text = std::move(text);
  return o;
}

AdviceOutcome give_advice(const Translator& translator, KnowledgeBase& kb, std::string_view sentence,
                          std::int64_t episode) {
  return carry_out(translator.translate(sentence, kb), kb, sentence, episode);
}

AdviceOutcome give_advice(KnowledgeBase& kb, std::string_view sentence, std::int64_t episode) {
  return give_advice(Translator(kb.assembly()), kb, sentence, episode);
}

AdviceOutcome give_advice(Dialogue& dialogue, KnowledgeBase& kb, std::string_view sentence, std::int64_t episode) {
  Translation t = dialogue.understand(sentence, kb);
  if (t.intent == Intent::Question || t.intent == Intent::Chat) {
    AdviceOutcome o;
    o.translation = std::move(t);
    o.text = o.translation.error ? o.translation.error->message : "a question";
    return o;
  }
  AdviceOutcome o = carry_out(t, kb, sentence, episode);
  if (o.ok()) dialogue.accepted(o.translation);
  else dialogue.refused();
  return o;
}

}  // namespace heed
