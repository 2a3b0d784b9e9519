// The front of the grammar without Spirit: the vocabulary, normalisation, the word check
// with suggestions, and the caret-line diagnostics.
#include "front.hpp"

#include "english.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "lexicon.hpp"
#include "phrases.hpp"

namespace heed::grammar {

namespace {


/// Lower case, one space between words.
std::string clean_phrase(std::string_view s) {
  std::string out;
  bool space = false;
  for (char c : detail::lower_ascii(s)) {
    if (c == ' ' || c == '\t' || c == '-') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

std::string pluralise(const std::string& phrase) {
  auto ends = [&](std::string_view suf) {
    return phrase.size() >= suf.size() && phrase.compare(phrase.size() - suf.size(), suf.size(), suf) == 0;
  };
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh")) return phrase + "es";
  if (ends("y") && phrase.size() >= 2 && std::string_view("aeiou").find(phrase[phrase.size() - 2]) == std::string::npos)
    return phrase.substr(0, phrase.size() - 1) + "ies";
  return phrase + "s";
}

void add_words(std::vector<std::string>& out, std::string_view phrase) {
  std::size_t i = 0;
  while (i < phrase.size()) {
    std::size_t j = phrase.find(' ', i);
    if (j == std::string_view::npos) j = phrase.size();
    if (j > i) out.emplace_back(phrase.substr(i, j - i));
    i = j + 1;
  }
}

template <class Table>
void add_table(std::vector<std::string>& out, const Table& t) {
  for (const auto& e : t) {
    if constexpr (std::is_same_v<std::decay_t<decltype(e)>, std::string_view>) add_words(out, e);
    else add_words(out, e.first);
  }
}

void sort_unique(std::vector<std::string>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace



namespace detail {

/// Decodes UTF-8; an invalid byte becomes one invalid code point of one byte.
std::vector<CodePoint> decode(std::string_view s) {
  std::vector<CodePoint> out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    CodePoint cp;
    cp.offset = i;
    std::size_t len = 0;
    char32_t v = 0;
    char32_t min = 0;
    if (c < 0x80) {
      len = 1;
      v = c;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2;
      v = c & 0x1F;
      min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      v = c & 0x0F;
      min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      v = c & 0x07;
      min = 0x10000;
    }
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) ok = false;
      else v = (v << 6) | (cc & 0x3F);
    }
    if (ok && len > 1 && (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF))) ok = false;
    if (!ok) {
      cp.length = 1;
      cp.value = c;
      cp.valid = false;
      i += 1;
    } else {
      cp.length = len;
      cp.value = v;
      i += len;
    }
    out.push_back(cp);
  }
  return out;
}

}  // namespace detail

bool is_unprintable(char32_t c) {
  return is_control_character(c) || c == 0xFEFF || (c >= 0x200B && c <= 0x200F) || c == 0x2060 || c == 0x2028 ||
         c == 0x2029 || c == 0x061C || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

std::string escape_unprintable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  bool cut = false;
  for (const auto& cp : detail::decode(text)) {
    if (cp.offset + cp.length > max_bytes) {
      cut = true;
      break;
    }
    if (!cp.valid || (is_unprintable(cp.value) && cp.value < 0x100))
      out += fmt::format("\\x{:02x}", static_cast<unsigned>(cp.value));
    else if (is_unprintable(cp.value))
      out += fmt::format("\\u{{{:04x}}}", static_cast<unsigned>(cp.value));
    else
      out.append(text.substr(cp.offset, cp.length));
  }
  if (cut) out += "…";
  return out;
}

namespace {
/// Nouns that name a group of parts: a name ending in one is read as a plural.
bool collective(std::string_view noun) {
  static constexpr std::string_view kGroups[] = {"row", "layer", "tier", "level", "course", "group", "batch", "set"};
  return std::find(std::begin(kGroups), std::end(kGroups), noun) != std::end(kGroups);
}
}  // namespace

std::optional<std::string> verb_base(const std::string& word, const Vocabulary& v) {
  if (v.closed_words.count(word)) return std::nullopt;
  for (const auto& base : english::bases(word, english::kVerb))
    if (base != word && v.base_verbs.count(base)) return base;
  return std::nullopt;
}

namespace {

/// The index of the kind whose singular is `singular`, or -1.
int kind_of(const Vocabulary& v, const std::string& singular) {
  for (std::size_t k = 0; k < v.kinds.size(); ++k)
    if (v.kinds[k].singular == singular) return static_cast<int>(k);
  return -1;
}

/// Adds a noun unless it is there already (the first meaning wins).
void add_noun(Vocabulary& v, const std::string& word, ast::Noun n) {
  for (const auto& [w, existing] : v.nouns)
    if (w == word) return;
  v.nouns.emplace_back(word, n);
}

/// The colours, each with the parts of that colour.
void add_colours(Vocabulary& v, const Assembly& a) {
  for (const auto& c : a.colours()) {
    v.colours.push_back(clean_phrase(c));
    PartSet s;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a.parts[i].colour == c) s.insert(i);
    v.colour_parts.push_back(s);
  }
}

/// A kind per name and synonym, with the parts it names.
void add_part_names(Vocabulary& v, const Assembly& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Part& p = a.parts[i];
    std::vector<std::pair<std::string, std::string>> names;
    const std::string name = clean_phrase(p.name);
    names.emplace_back(name, p.plural.empty() ? pluralise(name) : clean_phrase(p.plural));
    for (const auto& syn : p.synonyms) {
      const std::string s = clean_phrase(syn);
      names.emplace_back(s, pluralise(s));
    }
    for (const auto& [singular, plural] : names) {
      if (singular.empty()) continue;
      int k = kind_of(v, singular);
      if (k < 0) {
        v.kinds.push_back({singular, plural, {}});
        k = static_cast<int>(v.kinds.size() - 1);
      }
      v.kinds[static_cast<std::size_t>(k)].parts.insert(i);
    }
  }
}

/// The head noun of a multi-word name names every part it heads: "peg" for "round peg" and "square
/// peg", so that "the red pegs" works.
void add_head_nouns(Vocabulary& v) {
  const std::size_t named = v.kinds.size();
  for (std::size_t k = 0; k < named; ++k) {
    const auto sp = v.kinds[k].singular.rfind(' ');
    const auto pp = v.kinds[k].plural.rfind(' ');
    if (sp == std::string::npos || pp == std::string::npos) continue;
    const std::string head = v.kinds[k].singular.substr(sp + 1);
    const std::string heads = v.kinds[k].plural.substr(pp + 1);
    if (collective(head)) continue;  // "bottom row" and "middle row" are not two of a kind "row"
    int h = kind_of(v, head);
    if (h < 0) {
      v.kinds.push_back({head, heads, {}});
      h = static_cast<int>(v.kinds.size() - 1);
    } else if (static_cast<std::size_t>(h) < named) {
      continue;  // a name of its own
    }
    v.kinds[static_cast<std::size_t>(h)].parts = v.kinds[static_cast<std::size_t>(h)].parts | v.kinds[k].parts;
  }
}

/// Collective names ([[group]]): every part listed, in the singular too ("the hardware", "the
/// electronics"). Declared, so they win over a plural made from a head noun.
void add_groups(Vocabulary& v, const Assembly& a) {
  for (const Group& g : a.groups) {
    PartSet members;
    for (auto i : g.parts) members.insert(i);
    std::vector<std::string> names{clean_phrase(g.name)};
    for (const auto& syn : g.synonyms) names.push_back(clean_phrase(syn));
    for (const auto& name : names) {
      v.kinds.push_back({name, name, members});
      add_noun(v, name, {static_cast<int>(v.kinds.size() - 1), true});
      // "every electronic part", "each fitting": a plural name's singular (WordNet's base of its
      // last word) after a quantifier; read_phrase_rules() makes it the whole group. Not a noun
      // of its own: "the brake saddle" is no brake part, and "the board" no panel.
      const auto sp = name.rfind(' ');
      const std::string last = sp == std::string::npos ? name : name.substr(sp + 1);
      const auto base = english::bases(last, english::kNoun);
      const auto other = std::find_if(base.begin(), base.end(), [&](const std::string& b) { return b != last; });
      if (last.ends_with('s') && other != base.end())
        v.group_singulars.emplace_back((sp == std::string::npos ? "" : name.substr(0, sp + 1)) + *other, name);
    }
  }
}

/// A noun for every kind: its singular (a group's or a row's name means all its parts) and its plural.
void add_kind_nouns(Vocabulary& v) {
  for (std::size_t k = 0; k < v.kinds.size(); ++k) {
    // A name for a group ("the bottom row") means all its parts, as a plural does.
    const auto sp = v.kinds[k].singular.rfind(' ');
    const bool group = collective(sp == std::string::npos ? v.kinds[k].singular : v.kinds[k].singular.substr(sp + 1));
    add_noun(v, v.kinds[k].singular, {static_cast<int>(k), group});
    add_noun(v, v.kinds[k].plural, {static_cast<int>(k), true});
  }
}

/// "the small one", "the round ones", "the big": the first word of a two-word name, when it is no
/// colour and names one kind only.
void add_first_words(Vocabulary& v, std::size_t part_kinds) {
  for (std::size_t k = 0; k < part_kinds; ++k) {
    const auto sp = v.kinds[k].singular.find(' ');
    if (sp == std::string::npos) continue;
    const std::string m = v.kinds[k].singular.substr(0, sp);
    const bool colour = std::find(v.colours.begin(), v.colours.end(), m) != v.colours.end();
    std::size_t uses = 0;
    for (std::size_t o = 0; o < part_kinds; ++o)
      uses += v.kinds[o].singular.rfind(m + " ", 0) == 0 && v.kinds[o].parts != v.kinds[k].parts;
    const bool noun = std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& x) { return x.first == m; });
    if (colour || uses > 0 || noun) continue;
    add_noun(v, m, {static_cast<int>(k), false});
    add_noun(v, m + " one", {static_cast<int>(k), false});
    add_noun(v, m + " ones", {static_cast<int>(k), true});
    add_noun(v, pluralise(m), {static_cast<int>(k), true});  // "the squares", "the spacers"
  }
}

/// An engineer's names: every part id names that one part ("bearing1", "bolt3", and "round_peg1" as
/// :plan and heed info print it).
void add_part_ids(Vocabulary& v, const Assembly& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string id = detail::lower_ascii(a.parts[i].id);
    if (std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& x) { return x.first == id; })) continue;
    v.kinds.push_back({id, id, PartSet{}.with(i)});
    add_noun(v, id, {static_cast<int>(v.kinds.size() - 1), false});
  }
}

/// The generic nouns ("part", "objects", "one").
void add_generic_nouns(Vocabulary& v) {
  for (const auto& [w, plural] : lexicon::kGenericNouns)
    add_noun(v, std::string(w), {w == "one" || w == "ones" ? ast::kOne : ast::kGeneric, plural});

}

/// The words a sentence may use: the assembly's, then the grammar's.
void collect_words(Vocabulary& v) {
  for (const auto& c : v.colours) add_words(v.assembly_words, c);
  for (const auto& [noun, n] : v.nouns)
    if (n.kind >= 0 && !noun.ends_with(" one") && !noun.ends_with(" ones"))
      add_words(v.assembly_words, noun);  // "squares", "small": the nouns made from names
  for (const auto& k : v.kinds) {
    add_words(v.assembly_words, k.singular);
    add_words(v.assembly_words, k.plural);
  }
  sort_unique(v.assembly_words);
  v.known_words = v.assembly_words;
  add_table(v.known_words, lexicon::kDeterminers);
  add_table(v.known_words, lexicon::kNumbers);
  add_table(v.known_words, lexicon::kGenericNouns);
  add_table(v.known_words, lexicon::kRelations);
  add_table(v.known_words, lexicon::kNegations);
  add_table(v.known_words, lexicon::kFillers);
  add_table(v.known_words, lexicon::kThen);
  add_table(v.known_words, lexicon::kActionVerbs);
  add_table(v.known_words, lexicon::kActionGerunds);
  add_table(v.known_words, lexicon::kOtherWords);
  for (std::string_view base : phrases::kVerbs) v.known_words.emplace_back(base);
  for (const auto& [british, american] : phrases::kSpellings) {
    v.known_words.emplace_back(british);
    v.known_words.emplace_back(american);
  }
  for (const auto& [from, to] : phrases::kContractions) {
    v.known_words.emplace_back(from);
    add_words(v.known_words, to);
  }
  add_table(v.known_words, phrases::kIsHosts);
  add_table(v.known_words, phrases::kInstanceAdjectives);
  add_table(v.known_words, phrases::kQuietWords);
  add_table(v.known_words, phrases::kReportedWords);
  add_table(v.known_words, phrases::kQuestionWords);
}

/// The phrase rules (read through the same morphology as sentences) and the quiet words.
void read_phrase_rules(Vocabulary& v) {
  for (std::string_view b : phrases::kVerbs) v.base_verbs.emplace(b);
  for (std::string_view q : phrases::kQuietWords) v.base_verbs.emplace(q);
  {
    // The grammar's own words are never read as another word's inflection ("left", "remaining").
    std::vector<std::string> closed;
    add_table(closed, lexicon::kDeterminers);
    add_table(closed, lexicon::kNumbers);
    add_table(closed, lexicon::kGenericNouns);
    add_table(closed, phrases::kIsHosts);
    add_table(closed, phrases::kInstanceAdjectives);
    add_table(closed, phrases::kReportedWords);
    add_table(closed, phrases::kQuestionWords);
    v.closed_words.insert(closed.begin(), closed.end());
  }
  for (const auto& [pattern, replacement] : phrases::kRewrites) {
    std::vector<std::string> p, r;
    add_words(p, pattern);
    add_words(r, replacement);
    // A pattern reads words as lex() leaves them: "which one goes first" is "which one go first".
    for (auto& word : p)
      if (std::find(std::begin(phrases::kQuietWords), std::end(phrases::kQuietWords), word) == std::end(phrases::kQuietWords))
        if (auto base = verb_base(word, v)) word = *base;
    v.known_words.insert(v.known_words.end(), p.begin(), p.end());
    v.rewrites.emplace_back(std::move(p), std::move(r));
  }
  // "every electronic part" is all the electronic parts (add_groups)
  for (const auto& [singular, name] : v.group_singulars)
    for (std::string_view quantifier : {"every", "each", "any"}) {
      std::vector<std::string> p{std::string(quantifier)}, r{"all", "the"};
      add_words(p, singular);
      add_words(r, name);
      v.rewrites.emplace_back(std::move(p), std::move(r));
    }
  std::stable_sort(v.rewrites.begin(), v.rewrites.end(),
                   [](const auto& x, const auto& y) { return x.first.size() > y.first.size(); });
  for (std::size_t i = 0; i < v.rewrites.size(); ++i) v.rewrites_by_first[v.rewrites[i].first.front()].push_back(i);
  for (std::string_view q : phrases::kQuietWords) v.quiet.emplace(q);
  for (std::string_view q : phrases::kReportedWords) v.quiet.emplace(q);
  // The assembly's own words are never dropped or rewritten.
  for (const auto& w : v.assembly_words) v.quiet.erase(w);
  std::erase_if(v.rewrites, [&](const auto& rw) {
    return std::any_of(rw.first.begin(), rw.first.end(), [&](const std::string& x) {
      return std::binary_search(v.assembly_words.begin(), v.assembly_words.end(), x) && rw.first.size() == 1;
    });
  });
  sort_unique(v.known_words);
  v.known_words.erase(std::remove_if(v.known_words.begin(), v.known_words.end(),
                                     [](const std::string& x) { return x.empty() || x[0] == '@' || x == ","; }),
                      v.known_words.end());
}

/// Phrasing examples in this assembly's words: a kind of several parts, and single parts.
/// Candidates for the example hint, four slots ("the red pegs before the shaft", "start with
/// a yellow faceplate", "the shaft then the lever", "the lever last"), a few each in the
/// assembly's own words; Translator keeps the first of each slot that is understood and
/// physically possible (issue 26, item 5: unchecked, they suggested refused sentences).
void make_example_hint(Vocabulary& v, const Assembly& a) {
  struct K {
    std::string colour, name, plural;
    std::size_t count = 0;
  };
  std::vector<K> ks;
  for (const auto& p : a.parts) {
    auto it = std::find_if(ks.begin(), ks.end(), [&](const K& k) { return k.colour == p.colour && k.name == p.name; });
    if (it == ks.end()) ks.push_back({clean_phrase(p.colour), clean_phrase(p.name),
                                      p.plural.empty() ? pluralise(clean_phrase(p.name)) : clean_phrase(p.plural), 1});
    else ++it->count;
  }
  constexpr std::size_t kPerSlot = 8;
  auto& c = v.hint_candidates;
  c.assign(4, {});
  // One part by its name, or its colour and name where other kinds share the name ("the
  // yellow block"); "" for a kind of several parts.
  auto one_part = [&](const K& k) -> std::string {
    if (k.count != 1) return {};
    const bool unique = std::count_if(ks.begin(), ks.end(), [&](const K& o) { return o.name == k.name; }) == 1;
    return unique ? "the " + k.name : fmt::format("the {} {}", k.colour, k.name);
  };
  for (const K& many : ks)
    for (const K& one : ks)
      if (&many != &one && !one_part(one).empty() && c[0].size() < kPerSlot)
        c[0].push_back(fmt::format("the {} {} before {}", many.colour, many.count > 1 ? many.plural : many.name, one_part(one)));
  for (const K& k : ks)
    if (c[1].size() < kPerSlot) c[1].push_back(fmt::format("start with {} {} {}", indefinite_article(k.colour), k.colour, k.name));
  for (const K& one : ks)
    for (const K& two : ks)
      if (&one != &two && !one_part(one).empty() && !one_part(two).empty() && c[2].size() < kPerSlot)
        c[2].push_back(fmt::format("{} then {}", one_part(one), one_part(two)));
  for (auto k = ks.rbegin(); k != ks.rend(); ++k)
    if (!one_part(*k).empty() && c[3].size() < kPerSlot) c[3].push_back(one_part(*k) + " last");
  v.example_colour = ks.empty() ? "" : ks.front().colour;
  for (const K& k : ks)
    if (v.example_part.empty() && !one_part(k).empty()) v.example_part = one_part(k);
  if (v.example_part.empty() && !ks.empty()) v.example_part = "the " + ks.front().name;
}

}  // namespace

Vocabulary make_vocabulary(const Assembly& a) {
  Vocabulary v;
  v.part_count = a.size();
  add_colours(v, a);
  add_part_names(v, a);
  add_head_nouns(v);
  const std::size_t part_kinds = v.kinds.size();
  add_groups(v, a);
  add_kind_nouns(v);
  add_first_words(v, part_kinds);  // not the groups': "the mounting" is no part
  v.named_kinds = v.kinds.size();
  add_part_ids(v, a);
  add_generic_nouns(v);
  collect_words(v);
  read_phrase_rules(v);
  make_example_hint(v, a);
  v.symbols = compile_symbols(v);
  return v;
}

std::vector<std::string> suggestions(std::string_view word, const Vocabulary& v) {
  const std::size_t limit = word.size() <= 3 ? 1 : word.size() <= 6 ? 2 : 3;
  struct Candidate {
    std::size_t distance;
    bool generic;
    std::string word;
  };
  // Only words worth suggesting: the assembly's own, and the words that order parts.
  static constexpr std::string_view kKey[] = {"before", "after", "until", "first", "last", "then", "next", "not",
                                              "never", "except", "between", "start", "begin", "end", "finish", "both",
                                              "all", "every", "each", "other", "remaining", "rest", "same", "order",
                                              "matter", "precedes", "follows", "ahead", "earlier", "later", "finally"};
  std::vector<Candidate> c;
  for (const auto& w : v.known_words) {
    if (w.size() < 2 && word.size() > 2) continue;
    const bool assembly = std::binary_search(v.assembly_words.begin(), v.assembly_words.end(), w);
    if (!assembly && std::find(std::begin(kKey), std::end(kKey), w) == std::end(kKey)) continue;
    const std::size_t d = edit_distance(word, w);
    if (d <= limit)
      c.push_back({d, !std::binary_search(v.assembly_words.begin(), v.assembly_words.end(), w), w});
  }
  std::sort(c.begin(), c.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.distance, x.generic, x.word) < std::tie(y.distance, y.generic, y.word);
  });
  std::vector<std::string> out;
  for (const auto& x : c) {
    if (out.size() == 3 || x.distance > c.front().distance) break;
    out.push_back(x.word);
  }
  return out;
}

Diagnostic point_at(std::string_view original, int column, int width, std::string message) {
  using namespace detail;
  // Display cells, one per code point (invalid bytes and control characters as '?').
  std::vector<std::string> cells;
  for (const auto& cp : decode(original)) {
    if (!cp.valid || (is_control(cp.value) && cp.value != '\t')) cells.emplace_back("?");
    else if (is_space(cp.value)) cells.emplace_back(" ");
    else cells.emplace_back(original.substr(cp.offset, cp.length));
  }
  const std::size_t col = static_cast<std::size_t>(std::max(1, column));
  std::size_t first = 0, last = cells.size();
  constexpr std::size_t kWindow = 72;
  if (cells.size() > kWindow) {
    first = col > kWindow / 2 ? col - kWindow / 2 : 0;
    if (first + kWindow > cells.size()) first = cells.size() > kWindow ? cells.size() - kWindow : 0;
    last = std::min(cells.size(), first + kWindow);
  }
  std::string line = first > 0 ? "..." : "";
  std::size_t caret_at = line.size() + (col - 1 >= first ? col - 1 - first : 0);
  for (std::size_t i = first; i < last; ++i) line += cells[i];
  if (last < cells.size()) line += "...";
  Diagnostic d;
  d.column = column;
  d.message = std::move(message);
  if (!cells.empty()) {
    // The carets stay under the window shown (a word of a thousand letters is cut too).
    const std::size_t shown = (first > 0 ? 3 : 0) + (last - first);
    const std::size_t room = shown > caret_at ? shown - caret_at : 1;
    d.message += "\n  " + line + "\n  " + std::string(caret_at, ' ') +
                 std::string(std::min(room, static_cast<std::size_t>(std::max(1, width))), '^');
  }
  return d;
}

}  // namespace heed::grammar
