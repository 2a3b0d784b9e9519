// Normalisation, the stage before the grammar (docs/grammar.md, "Pipeline"):
//   lex():          words and columns; contractions ("don't", "dont"); verb forms (WordNet's
//                   morphology: placing, fitted, went); British and American spellings; every
//                   other word classed by the English lexicon (english.hpp); typos read as the
//                   one known word they are close to ("purpel" -> "purple"), refused when two
//                   are as close;
//   canonicalise(): a chain of named stages (class Canonicaliser): instance adjectives, lists,
//                   phrase rewrites from grammar/phrases.hpp ("would you mind" -> nothing,
//                   "in front of" -> "before", "whenever you like" -> anyorder), negations,
//                   "until" and "wait for", remarks and reasons; then the words without
//                   ordering meaning are dropped by their class and listed.
// Plain C++: the grammar reads the result.
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "english.hpp"
#include "front.hpp"
#include "lexicon.hpp"
#include "phrases.hpp"

namespace heed::grammar {

using namespace detail;

namespace {


bool is_digits(std::string_view w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
}

template <class Range>
bool contains(const Range& r, std::string_view w) {
  for (const auto& x : r) {
    if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::string_view>) {
      if (x == w) return true;
    } else if (x.first == w) {
      return true;
    }
  }
  return false;
}

bool is_known(const Vocabulary& v, std::string_view w) {
  return is_digits(w) || std::binary_search(v.known_words.begin(), v.known_words.end(), w);
}

/// Words that change what a sentence means: never dropped, and preferred when a typo is as
/// close to one of them as to a word without meaning.
bool is_meaningful(const Vocabulary& v, std::string_view w) {
  if (is_assembly_word(v, w)) return true;
  static constexpr std::string_view kMeaning[] = {
      "before", "after", "until", "first", "last", "then", "next", "not", "never", "no", "except", "between",
      "start", "begin", "end", "finish", "both", "all", "every", "each", "other", "remaining", "rest", "same",
      "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "and", "or", "but",
      "it", "them", "precede", "follow", "ahead", "earlier", "later", "lastly", "finally", "prior", "cancel",
      "undo", "forget", "scratch", "meant", "mean", "actually", "order", "any", "matter", "mind", "care"};
  return contains(kMeaning, w);
}

/// The word a spelling variant stands for in this vocabulary, if any.
std::optional<std::string> spelling(const Vocabulary& v, std::string_view w) {
  for (const auto& [british, american] : phrases::kSpellings) {
    if (w == british && is_assembly_word(v, american)) return std::string(american);
    if (w == american && is_assembly_word(v, british)) return std::string(british);
    if (w == american) return std::string(british);
  }
  return std::nullopt;
}

struct Raw {
  std::string text;
  std::size_t begin, end;
  int column, end_column;
  bool word;
};

/// Splits the sentence into words and separators.
Expected<std::vector<Raw>> split(std::string_view s, bool& question_mark) {
  const auto cps = decode(s);
  std::vector<Raw> out;
  bool in_word = false;
  bool trailing_end_mark = false;
  question_mark = false;
  for (std::size_t i = 0; i < cps.size(); ++i) {
    const CodePoint& cp = cps[i];
    const int col = static_cast<int>(i) + 1;
    if (!cp.valid)
      return point_at(s, col, 1, fmt::format("invalid UTF-8 at column {} (byte 0x{:02X})", col, static_cast<unsigned>(cp.value)));
    if (is_control(cp.value) && !is_space(cp.value))
      return point_at(s, col, 1, fmt::format("control character U+{:04X} at column {}", static_cast<unsigned>(cp.value), col));
    const char32_t c = cp.value;
    if (c == 0xFEFF || (c >= 0x200B && c <= 0x200D) || c == 0x2060)
      return point_at(s, col, 1, fmt::format("invisible character U+{:04X} at column {}: delete it and type the line again",
                                             static_cast<unsigned>(c), col));
    const bool word_char = is_ascii_word(c) || is_apostrophe(c) ||
                           (c >= 0x80 && !is_space(c) && c != 0x201C && c != 0x201D && c != 0x2026 && c != 0x2013 &&
                            c != 0x2014 && c != 0x2192);
    if (word_char) {
      if (!in_word) {
        out.push_back({"", cp.offset, cp.offset, col, col, true});
        in_word = true;
      }
      Raw& t = out.back();
      if (is_apostrophe(c)) t.text += '\'';
      else if (c < 0x80) t.text += lower_ascii(std::string(1, static_cast<char>(c)));
      else t.text.append(s.substr(cp.offset, cp.length));
      t.end = cp.offset + cp.length;
      t.end_column = col + 1;
      trailing_end_mark = false;
      question_mark = false;
      continue;
    }
    in_word = false;
    // "charger/cable", "X/Y/Z": a slash between two words lists them ("w/ the foam" is no list).
    if (c == '/' && !out.empty() && out.back().word && out.back().end == cp.offset && i + 1 < cps.size() &&
        is_ascii_word(cps[i + 1].value) && out.back().text.size() > 1) {
      out.push_back({"and", cp.offset, cp.offset + 1, col, col + 1, true});
      continue;
    }
    // A dash with a space on each side, after a word, parts clauses like a comma ("hub before
    // disc - you know it"); one inside a word ("cam-lock") or a bullet's ("- the shaft") is a space.
    const bool dash = c == '-' || c == 0x2013 || c == 0x2014;
    if (dash && !out.empty() && i > 0 && is_space(cps[i - 1].value) && (i + 1 == cps.size() || is_space(cps[i + 1].value))) {
      out.push_back({",", cp.offset, cp.offset + cp.length, col, col + 1, false});
      continue;
    }
    if (is_space(c) || c == '-' || c == '(' || c == ')' || c == '"' || c == '/' || c == '*' || c == 0x201C ||
        c == 0x201D || c == 0x2013 || c == 0x2014)
      continue;
    if (c == '&' || c == '+') {
      out.push_back({"and", cp.offset, cp.offset + 1, col, col + 1, true});
      continue;
    }
    // "case > 4 brass > green board", "shaft -> lever", "shaft → lever": a sequence.
    if (c == '>' || c == 0x2192) {
      out.push_back({"then", cp.offset, cp.offset + cp.length, col, col + 1, true});
      continue;
    }
    if (c == ',' || c == ';' || c == ':') {
      out.push_back({c == ';' ? ";" : ",", cp.offset, cp.offset + 1, col, col + 1, false});
      continue;
    }
    if (c == '.' || c == '!' || c == '?' || c == 0x2026) {
      // Final punctuation is optional; inside the line it separates clauses like ';'.
      if (!trailing_end_mark) out.push_back({";", cp.offset, cp.offset + cp.length, col, col + 1, false});
      trailing_end_mark = true;
      if (c == '?') question_mark = true;
      continue;
    }
    const std::string shown = c < 0x80 ? std::string(1, static_cast<char>(c)) : std::string(s.substr(cp.offset, cp.length));
    return point_at(s, col, 1, fmt::format("unexpected character '{}' at column {}", shown, col));
  }
  // "i.e." and "e.g." are one word each, not two sentences.
  for (std::size_t k = 0; k + 2 < out.size(); ++k) {
    const bool ie = out[k].text == "i" && out[k + 2].text == "e", eg = out[k].text == "e" && out[k + 2].text == "g";
    if (!(ie || eg) || out[k + 1].text != ";" || out[k].end != out[k + 1].begin || out[k + 1].end != out[k + 2].begin) continue;
    std::size_t e = k + 3;
    if (e < out.size() && out[e].text == ";" && out[e].begin == out[k + 2].end) ++e;
    out[k].text = ie ? "ie" : "eg";
    out[k].end = out[e - 1].end;
    out[k].end_column = out[e - 1].end_column;
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(k + 1), out.begin() + static_cast<std::ptrdiff_t>(e));
  }
  while (!out.empty() && !out.back().word) out.pop_back();
  return out;
}

/// "don't" -> "do not", "it's" -> "it is", "shaft's" -> "shaft", "dont" -> "do not".
std::vector<std::string> expand(const std::string& w) {
  auto words = [](std::string_view s) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < s.size()) {
      std::size_t j = s.find(' ', i);
      if (j == std::string_view::npos) j = s.size();
      if (j > i) out.emplace_back(s.substr(i, j - i));
      i = j + 1;
    }
    return out;
  };
  if (w.size() > 3 && w.compare(w.size() - 3, 3, "n't") == 0) {
    std::string base = w.substr(0, w.size() - 3);
    if (base == "ca") base = "can";
    else if (base == "wo") base = "will";
    else if (base == "sha") base = "shall";
    else if (base == "ai") base = "is";
    return {base, "not"};
  }
  const auto apos = w.rfind('\'');
  if (apos != std::string::npos) {
    const std::string stem = w.substr(0, apos), suffix = w.substr(apos + 1);
    std::vector<std::string> out;
    if (!stem.empty()) {
      auto inner = expand(stem);
      out.insert(out.end(), inner.begin(), inner.end());
    }
    if (suffix == "d") out.emplace_back("would");
    else if (suffix == "ll") out.emplace_back("will");
    else if (suffix == "re") out.emplace_back("are");
    else if (suffix == "ve") out.emplace_back("have");
    else if (suffix == "m") out.emplace_back("am");
    else if (suffix == "s" && stem == "let") out.emplace_back("us");
    else if (suffix == "s" && contains(phrases::kIsHosts, stem)) out.emplace_back("is");
    else if (suffix != "s" && !suffix.empty()) out.push_back(suffix);
    return out;
  }
  for (const auto& [from, to] : phrases::kContractions)
    if (w == from) return words(to);
  return {w};
}

std::string join_quoted(const std::vector<std::string>& v, std::string_view last_sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) out += i + 1 == v.size() ? last_sep : std::string_view(", ");
    out += "'" + v[i] + "'";
  }
  return out;
}

std::size_t typo_limit(std::size_t length) { return length <= 2 ? 0 : length <= 5 ? 1 : 2; }


/// The one part or colour word of the assembly that `word`, an English word standing where a
/// reference does (after a determiner, a number, an instance adjective or a colour, or before a
/// part noun or "ones"), is one edit from; nothing when there is none or more than one.
std::optional<std::string> typo_in_reference(const std::string& word, const std::vector<Word>& before,
                                             const std::string* next, const Vocabulary& v) {
  if (word.size() < 3) return std::nullopt;
  static constexpr std::string_view kBefore[] = {"the", "a", "an", "one", "all", "both", "each", "every", "two",
                                                 "three", "four", "five", "six", "other", "another"};
  const std::string prev = before.empty() ? std::string() : before.back().text;
  const std::string nx = next == nullptr ? std::string() : lower_ascii(*next);
  const bool in_reference = contains(kBefore, prev) || contains(phrases::kInstanceAdjectives, prev) ||
                            std::find(v.colours.begin(), v.colours.end(), prev) != v.colours.end() ||
                            is_assembly_word(v, nx) || nx == "one" || nx == "ones";
  if (!in_reference) return std::nullopt;
  std::vector<std::string> found;
  for (const auto& a : v.assembly_words) {
    if (a.size() < 3 || a == word || a.size() + 1 < word.size() || word.size() + 1 < a.size()) continue;
    if (edit_distance(word, a) != 1) continue;
    if (std::find(found.begin(), found.end(), a) == found.end()) found.push_back(a);
  }
  if (found.size() == 2 && (found[0] + "s" == found[1] || found[1] + "s" == found[0]))
    found = {word.back() == 's' ? (found[0].size() > found[1].size() ? found[0] : found[1])
                                : (found[0].size() < found[1].size() ? found[0] : found[1])};
  if (found.size() != 1) return std::nullopt;
  return found.front();
}

/// A word as the rules read it, if they do: a number, an assembly word (a spelling variant
/// read as the assembly's), an inflected form of a verb the rules name ("placing", "fitted",
/// "went", "has": WordNet's morphology; the phrase rules are read the same way), or a word of
/// the grammar. Rewrites `x` to the word read.
bool read_known(std::string& x, const Vocabulary& v) {
  if (is_digits(x) || is_assembly_word(v, x)) return true;
  if (auto sp = spelling(v, x)) {
    x = *sp;
    if (is_assembly_word(v, x)) return true;
  }
  if (!v.quiet.count(x))
    if (auto base = verb_base(x, v)) {
      x = *base;
      return true;
    }
  return is_known(v, x);
}

/// The known words a typo is closest to (within typo_limit()), a swap of two neighbouring
/// letters ("teh", "frist") preferred over other edits.
std::vector<std::string> typo_candidates(const std::string& word, const Vocabulary& v) {
  const std::size_t limit = typo_limit(word.size());
  std::size_t best = limit + 1;
  std::vector<std::string> candidates;
  if (limit == 0) return candidates;
  for (const auto& k : v.known_words) {
    if (k.size() < 3 || k.size() + limit < word.size() || word.size() + limit < k.size()) continue;
    const std::size_t d = edit_distance(word, k);
    if (d > limit || d > best) continue;
    if (d >= 2 && k[0] != word[0]) continue;  // two edits and another first letter: another word
    if (d < best) candidates.clear();
    best = d;
    candidates.push_back(k);
  }
  auto swap_of = [&](const std::string& k) {
    if (k.size() != word.size()) return false;
    std::size_t diff = 0, at = 0;
    for (std::size_t c = 0; c < k.size(); ++c)
      if (k[c] != word[c]) {
        if (diff == 0) at = c;
        ++diff;
      }
    return diff == 2 && at + 1 < k.size() && k[at] == word[at + 1] && k[at + 1] == word[at];
  };
  if (candidates.size() > 1 && std::count_if(candidates.begin(), candidates.end(), swap_of) == 1)
    std::erase_if(candidates, [&](const std::string& k) { return !swap_of(k); });
  return candidates;
}

/// Of a typo's candidates, those with ordering meaning (read as the rules read them): a noun
/// and its plural are one ("bolst": the plural only when the typo ends in 's'); of two, the one
/// that completes a phrase with the word before ("dont mater" is "do not matter").
std::vector<std::string> meaningful_candidates(const std::vector<std::string>& candidates, const std::string& word,
                                               const std::vector<Word>& before, const Vocabulary& v) {
  std::vector<std::string> meaningful;
  for (const auto& c : candidates) {
    std::string base = c;
    read_known(base, v);
    if (is_meaningful(v, base) && std::find(meaningful.begin(), meaningful.end(), base) == meaningful.end())
      meaningful.push_back(base);
  }
  if (meaningful.size() == 2 && (meaningful[1] == meaningful[0] + "s" || meaningful[0] == meaningful[1] + "s")) {
    const bool plural = word.back() == 's';
    const std::string& longer = meaningful[0].size() > meaningful[1].size() ? meaningful[0] : meaningful[1];
    const std::string& shorter = meaningful[0].size() > meaningful[1].size() ? meaningful[1] : meaningful[0];
    meaningful = {plural ? longer : shorter};
  }
  if (meaningful.size() > 1 && !before.empty()) {
    const std::string& prev = before.back().text;
    std::vector<std::string> fits;
    for (const auto& c : meaningful)
      for (const auto& [pattern, replacement] : v.rewrites) {
        (void)replacement;
        bool hit = false;
        for (std::size_t q = 0; q + 1 < pattern.size() && !hit; ++q) hit = pattern[q] == prev && pattern[q + 1] == c;
        if (hit) {
          if (std::find(fits.begin(), fits.end(), c) == fits.end()) fits.push_back(c);
          break;
        }
      }
    if (fits.size() == 1) meaningful = fits;
  }
  return meaningful;
}

/// Reads one word of a raw token (`said` as written) into `out`: a word the rules read, an
/// ordinary English word (a common one as it is, unless it is a one-letter slip of a part or
/// colour where a reference stands; a rare one may be a typo of a word with meaning), a typo,
/// or unknown. Fails when a typo is as close to two words with meaning.
std::optional<Diagnostic> read_word(Word word, const std::string& said, const std::string* next, std::string_view s,
                                    Lexed& out, const Vocabulary& v) {
  const bool known = read_known(word.text, v);
  const std::uint8_t english_flags = known ? 0 : english::classify(word.text);
  if (!known && (english_flags & english::kCommon)) {
    if (auto typo = typo_in_reference(word.text, out.words, next, v)) {
      out.readings.push_back(fmt::format("read '{}' as '{}'", said, *typo));
      word.text = *typo;
    } else {
      word.english = english_flags;
    }
  } else if (!known) {
    const std::vector<std::string> candidates = typo_candidates(word.text, v);
    const std::vector<std::string> meaningful = meaningful_candidates(candidates, word.text, out.words, v);
    if (meaningful.size() > 1)
      return point_at(s, word.column, word.end_column - word.column,
                      fmt::format("unknown word '{}' at column {}: did you mean {}?", said, word.column,
                                  join_quoted(meaningful, " or ")));
    const std::string chosen = meaningful.empty() ? (candidates.empty() ? std::string() : candidates.front()) : meaningful[0];
    if (english_flags != 0 && meaningful.empty()) {
      word.english = english_flags;  // a rare English word, not a typo of a word that matters
    } else if (chosen.empty()) {
      word.known = false;
    } else {
      out.readings.push_back(fmt::format("read '{}' as '{}'", said, chosen));
      word.text = chosen;
      read_known(word.text, v);
    }
  }
  out.words.push_back(std::move(word));
  return std::nullopt;
}

}  // namespace

Expected<Lexed> lex(std::string_view s, const Vocabulary& v) {
  if (s.size() > kMaxSentenceBytes) {
    Diagnostic d;
    d.message = fmt::format("the sentence is too long ({} bytes; at most {}): give one piece of advice at a time",
                            s.size(), kMaxSentenceBytes);
    return d;
  }
  Lexed out;
  out.original = std::string(s);
  auto raw = split(s, out.question_mark);
  if (!raw) return raw.error();
  for (std::size_t i = 0; i < raw->size(); ++i) {
    const Raw& r = (*raw)[i];
    if (!r.word) {
      out.words.push_back({r.text, r.begin, r.end, r.column, r.end_column, false, true, false, false});
      continue;
    }
    std::vector<std::string> parts = expand(r.text);
    // "the reds": a colour used as a plural noun.
    if (parts.size() == 1 && parts[0].size() > 3 && parts[0].back() == 's' && !is_known(v, parts[0])) {
      const std::string stem = parts[0].substr(0, parts[0].size() - 1);
      if (std::find(v.colours.begin(), v.colours.end(), stem) != v.colours.end()) parts = {stem, "ones"};
    }
    const std::string* next = i + 1 < raw->size() ? &(*raw)[i + 1].text : nullptr;
    for (const std::string& w : parts) {
      Word word{w, r.begin, r.end, r.column, r.end_column, true, true, false, false};
      if (auto failed = read_word(std::move(word), w, next, s, out, v)) return *failed;
    }
  }
  if (out.words.empty()) {
    Diagnostic d;
    d.message = "empty sentence: " + v.example_hint;
    return d;
  }
  return out;
}

namespace {

/// Open-class words that change what a sentence means (adjacency, time, exclusivity,
/// position): never skipped. If the grammar does not read them where they stand, the line is
/// refused rather than read without them.
constexpr std::string_view kNeverSkipped[] = {
    "immediately", "directly", "straight", "adjacent", "adjacently", "consecutive", "consecutively", "together",
    "simultaneously", "previous", "previously", "preceding", "subsequent", "subsequently", "former", "latter",
    "opposite", "alone", "unless", "without", "instead", "neither", "nor", "alternately", "alternating",
    "alternate", "early", "earliest", "late", "latest", "soon", "soonest", "eventually", "finally", "initially",
    "lastly", "firstly", "secondly", "thirdly", "half", "single", "none", "nothing", "nobody", "several", "few",
    "many", "most", "some", "any", "more", "less", "fewer", "least", "twice", "reversed", "backwards",
    "backward", "swapped", "inverse", "sequentially", "beside", "besides", "near", "far", "middle", "halfway",
    "meanwhile", "during", "while", "whilst", "whenever", "wherever", "whichever", "upper", "lower", "outer",
    "inner", "penultimate", "ultimate", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
    "ninth", "tenth", "last", "next", "nearest", "furthest", "beforehand", "afterwards", "afterward", "later",
    "earlier", "prior", "forward", "forwards", "ahead", "behind", "beyond", "below", "above", "under", "over",
    "forbidden", "prohibited", "banned", "disallowed",
};

bool orders(const std::string& t) {
  static constexpr std::string_view kOrderWords[] = {"before", "after", "until", "first", "last", "then", "start",
                                                     "begin", "end", "finish", "precede", "follow", "between"};
  return contains(kOrderWords, t);
}

/// A checklist's marker at the start of a line ("Step 3:", "3)", "3."): the first step
/// is first; a later one follows the step before ("then"), when the line says nothing of order
/// itself; otherwise the marker is only dropped. "2 bolts before the cover" has no marker.
void read_list_marker(std::vector<Word>& w, const std::string& original) {
  std::size_t at = 0;
  if (w.size() > 2 && w[0].text == "step" && is_digits(w[1].text)) at = 1;
  else if (w.size() < 2 || !is_digits(w[0].text)) return;
  const std::size_t after = w[at].end;
  const bool marked = at == 1 || (after < original.size() && (original[after] == ')' || original[after] == '.' ||
                                                              original[after] == ':'));
  if (!marked) return;
  const bool first_step = w[at].text == "1";
  const bool says_order = std::any_of(w.begin() + static_cast<std::ptrdiff_t>(at + 1), w.end(),
                                      [](const Word& x) { return orders(x.text); });
  Word marker = w[0];
  marker.end = w[at].end;
  marker.end_column = w[at].end_column;
  marker.text = first_step ? "first" : "then";
  marker.canonical = true;
  w.erase(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(at + 1));
  while (!w.empty() && !w.front().word) w.erase(w.begin());
  if (!says_order && !w.empty()) w.insert(w.begin(), marker);
}

/// Whether words [b, e) of `w` have a part or colour word of the assembly.
bool names_part(const std::vector<Word>& w, std::size_t b, std::size_t e, const Vocabulary& v) {
  for (std::size_t k = b; k < std::min(e, w.size()); ++k)
    if (is_assembly_word(v, w[k].text)) return true;
  return false;
}

/// Words [begin, end) are parts said with commas only: three comma-separated pieces or more
/// that each name a part, with nothing else but the words of a reference, a particle of placing
/// ("dowels in, base on") or a lead-in ("so", "the order:"). A verb ("we need the bolts, the
/// seal, the cover") or a word that joins, frees, offers a choice, negates or excepts makes it
/// no sequence.
bool is_bare_list(const std::vector<Word>& w, std::size_t begin, std::size_t end, const Vocabulary& v) {
  std::size_t items = 0;  // pieces between commas that name a part
  bool names_a_part = false;
  for (std::size_t k = begin; k <= end; ++k) {
    if (k == end || w[k].text == ",") {
      items += names_a_part ? 1 : 0;
      names_a_part = false;
      continue;
    }
    const std::string& t = w[k].text;
    if (is_assembly_word(v, t) || is_digits(t) || w[k].adjective) {
      names_a_part = names_a_part || is_assembly_word(v, t);
      continue;
    }
    const bool reference_word = one_of(t, {"the", "a", "an", "both", "all", "each", "every", "one", "two", "three",
                                           "four", "five", "six", "seven", "eight", "of", "them", "ones"});
    const bool placing = one_of(t, {"in", "on", "down", "up", "flat", "place", "open"});
    const bool lead_in = one_of(t, {"so", "ok", "okay", "right", "well", "order", "sequence", "plan", "is", "be",
                                    "go", "with", "let", "us", "usual", "normal", "as"});
    const bool adjective = (w[k].english & english::kAdjective) && !(w[k].english & english::kNoun);
    if (!reference_word && !placing && !lead_in && !adjective) return false;
  }
  return items >= 3;
}

/// "disc, pads, caliper, after the hub": a bare list with a relation after its last comma could
/// be one set after the hub or the sequence, after the hub. The offset of that relation's word
/// in words [begin, end) (one clause), or `end`.
std::size_t list_with_a_trailing_relation(const std::vector<Word>& w, std::size_t begin, std::size_t end,
                                          const Vocabulary& v) {
  std::size_t last_comma = end;
  for (std::size_t k = begin; k < end; ++k)
    if (w[k].text == ",") last_comma = k;
  if (last_comma == end || last_comma + 1 >= end) return end;
  const std::string& rel = w[last_comma + 1].text;
  if (rel != "after" && rel != "before") return end;
  return is_bare_list(w, begin, last_comma, v) ? last_comma + 1 : end;
}

/// Whether the heading before the colon that ends just before byte `at` of `original` (back to
/// the sentence's start) says an order: "The order:", "Everything else as normal:", "let's go
/// with:". No colon there: true.
bool heading_says_order(const std::string& original, std::size_t at) {
  std::size_t colon = std::string::npos;
  std::size_t start = 0;
  for (std::size_t k = 0; k < std::min(at, original.size()); ++k) {
    const char c = original[k];
    if (c == '.' || c == '!' || c == '?' || c == ';') start = k + 1, colon = std::string::npos;
    else if (c == ':') colon = k;
  }
  if (colon == std::string::npos) return true;
  const std::string heading = lower_ascii(std::string_view(original).substr(start, colon - start));
  for (std::string_view word : {"order", "sequence", "plan", "steps", "normal", "usual", "go with", "as before"})
    if (heading.find(word) != std::string::npos) return true;
  return false;
}

void chain_comma_lists(std::vector<Word>& w, const Vocabulary& v, const std::string& original) {
  std::size_t begin = 0;
  while (begin < w.size()) {
    std::size_t end = begin;
    while (end < w.size() && w[end].text != ";") ++end;
    std::size_t then = end;
    bool other_order = false;
    for (std::size_t k = begin; k < end; ++k) {
      if (w[k].text == "then" && then == end) then = k;
      else if (orders(w[k].text)) other_order = true;
    }
    // A bare list ("so blues, spacer, reds", "the order: plate, square pegs, spacer, ..."): three
    // parts or more said with commas only, in a clause that says nothing else of order, is the
    // sequence in that order (is_bare_list). A heading before a colon ("Brakes: disc, pads,
    // caliper") names the list and is no item; it must say the list is an order ("the order:",
    // "as normal:", "let's go with:"), for "job today: enclosure, standoffs, board, ..." lists
    // the parts. The heading may be gone already, dropped as a label: the original says.
    std::size_t items_begin = begin;
    for (std::size_t k = begin; k < end; ++k)
      if (w[k].text == "," && w[k].begin < original.size() && original[w[k].begin] == ':') items_begin = k + 1;
    const bool heading_orders = items_begin < end && heading_says_order(original, w[items_begin].begin);
    const bool bare_list = then == end && !other_order && heading_orders && is_bare_list(w, items_begin, end, v);
    if ((then < end && !other_order) || bare_list) {
      const std::size_t first = bare_list ? items_begin : begin;
      std::vector<std::size_t> commas;
      for (std::size_t k = first; k < then; ++k)
        if (w[k].text == ",") commas.push_back(k);
      std::size_t from = first;
      for (std::size_t c = 0; c < commas.size(); ++c) {
        const std::size_t to = c + 1 < commas.size() ? commas[c + 1] : then;
        if (names_part(w, from, commas[c], v) && names_part(w, commas[c] + 1, to, v)) {
          w[commas[c]].text = "then";
          w[commas[c]].word = true;
          w[commas[c]].canonical = true;
        }
        from = commas[c] + 1;
      }
    }
    begin = end + 1;
  }
}

enum class EnglishRole { Skipped, MaybeAPart, ChangesTheMeaning };

/// What an English word the grammar does not read ("tiny", "regarding", "installation") is to
/// the sentence: skipped, with the other words without ordering meaning; perhaps a part the
/// assembly does not have (a colour, or a noun at the head of a reference: "the magenta peg",
/// "the tiny spring"), which the translator refuses next to a reference; or a word that
/// changes the meaning (kNeverSkipped), which it always refuses.
EnglishRole english_role(const std::vector<Word>& out, std::size_t at, const Vocabulary& v) {
  const Word& x = out[at];
  if (contains(kNeverSkipped, x.text)) return EnglishRole::ChangesTheMeaning;
  if (x.english & english::kColour) return EnglishRole::MaybeAPart;
  // A verb made of a part's name ("before the box is taped", "once it is bolted down") says
  // that part is on: never skipped.
  if (x.english & english::kVerb)
    for (const auto& base : english::bases(x.text, english::kVerb))
      if (is_assembly_word(v, base)) return EnglishRole::ChangesTheMeaning;
  // A noun that names no thing ("the customer", "the foreman", "the audit") is no part.
  if (!(x.english & english::kNoun) || !(x.english & english::kThing)) return EnglishRole::Skipped;
  // A noun inside a reference: after a determiner, a number, a colour or an adjective.
  // Back over other English words of the same phrase ("the flux capacitor").
  std::size_t prev = at;
  while (prev > 0 && (out[prev - 1].text.empty() || (out[prev - 1].english != 0 &&
                                                     (out[prev - 1].english & (english::kNoun | english::kAdjective)))))
    --prev;
  if (prev == 0) return EnglishRole::Skipped;
  const Word& p = out[prev - 1];
  static constexpr std::string_view kDeterminers[] = {"the", "a", "an", "one", "all", "every", "each", "both", "this",
                                                      "that", "these", "those", "other", "another", "two", "three",
                                                      "four", "five", "six", "seven", "eight", "nine", "ten"};
  const bool in_reference = contains(kDeterminers, p.text) || is_digits(p.text) ||
                            std::find(v.colours.begin(), v.colours.end(), p.text) != v.colours.end();
  if (!in_reference) return EnglishRole::Skipped;
  std::size_t next = at + 1;
  while (next < out.size() && out[next].text.empty()) ++next;
  // A noun that is an adverb too, at the end of a clause, says when ("the two blues ... today",
  // "the lead before the adapter this time, ..."): no part.
  if ((next == out.size() || !out[next].word) && (x.english & english::kAdverb)) return EnglishRole::Skipped;
  if (next == out.size()) return EnglishRole::MaybeAPart;
  const Word& y = out[next];
  // A modifier before a noun ("the metal washer", "the rubber seal"), or a noun with "of" after
  // it ("the installation of the shaft"), is no part of its own.
  const bool noun_follows = y.word && ((y.english & english::kNoun) || is_assembly_word(v, y.text) ||
                                       y.text == "one" || y.text == "ones");
  if (noun_follows || y.text == "of") return EnglishRole::Skipped;
  return EnglishRole::MaybeAPart;
}

/// The stages of canonicalise(), in order, over one sentence's words: each is one kind of
/// wording read into the grammar's canonical words (docs/grammar.md, "Pipeline"). Before the
/// phrase rewrites the words are `w`; from the rewrites on, `out`.
class Canonicaliser {
 public:
  Canonicaliser(const Lexed& sentence, std::size_t first, std::size_t last, const Vocabulary& vocabulary)
      : lexed(sentence),
        v(vocabulary),
        w(sentence.words.begin() + static_cast<std::ptrdiff_t>(first),
          sentence.words.begin() + static_cast<std::ptrdiff_t>(std::min(last, sentence.words.size()))) {
    n.original = sentence.original;
    n.readings = sentence.readings;
  }

  void read_list_marker() { heed::grammar::read_list_marker(w, lexed.original); }

  /// ", in this order" after a list: "the bearing, the hub, the disc, in this order" and "then
  /// processor, cooler, fan, in that order" are chains. In a clause that says nothing else of
  /// order, the commas and "and"s between its parts become "then". A clause with another order
  /// word keeps the words (the grammar reads "X and Y in that order" itself).
  void read_in_that_order() {
    for (std::size_t at = 0; at + 2 < out.size(); ++at) {
      if (out[at].text != "in" || out[at + 1].text != "that" || out[at + 2].text != "order") continue;
      std::size_t begin = at;
      while (begin > 0 && out[begin - 1].text != ";") --begin;
      bool other = false;
      for (std::size_t k = begin; k < at; ++k) other = other || (orders(out[k].text) && out[k].text != "then");
      std::size_t end = at + 3;
      bool parts_follow = false;  // "in this order: board, CPU, fan" names the list after it
      for (std::size_t k = end; k < out.size() && out[k].text != ";"; ++k)
        parts_follow = parts_follow || is_assembly_word(v, out[k].text);
      if (other || parts_follow) continue;
      if (at > begin && out[at - 1].text == ",") --at;
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(at), out.begin() + static_cast<std::ptrdiff_t>(end));
      // "the seal, then the lid and the bolts, in that order": the lid before the bolts too
      chain_joined_parts(begin, at);
      --at;
    }
  }

  /// The "," and "and" in out[begin, end) that have a part on each side become "then".
  void chain_joined_parts(std::size_t begin, std::size_t end) {
    std::size_t from = begin;
    for (std::size_t k = begin; k < end; ++k) {
      if (out[k].text != "," && out[k].text != "and") continue;
      if (k + 1 < end && (out[k + 1].text == "then" || out[k + 1].text == "and")) continue;  // ", then", ", and then"
      std::size_t next = k + 1;
      while (next < end && out[next].text != "," && out[next].text != "and") ++next;
      if (names_part(out, from, k, v) && names_part(out, k + 1, next, v)) {
        out[k].text = "then";
        out[k].word = true;
        out[k].canonical = true;
      }
      from = k + 1;
    }
  }
  void chain_lists() {
    // A list then a relation: a set or a sequence? Refused with both readings.
    for (std::size_t begin = 0; begin < out.size();) {
      std::size_t end = begin;
      while (end < out.size() && out[end].text != ";") ++end;
      const std::size_t rel = list_with_a_trailing_relation(out, begin, end, v);
      if (rel < end && rel >= begin + 2) {
        const std::size_t from = out[begin].begin, to = out[rel - 2].end;
        n.unread.emplace_back(out[rel], fmt::format("'{}': one set or a sequence? Say 'and' between the parts for one "
                                                    "set, or 'then' for a sequence",
                                                    lexed.original.substr(from, to - from)));
      }
      begin = end + 1;
    }
    chain_comma_lists(out, v, lexed.original);
  }

  void mark_instance_adjectives() {
    // Instance adjectives: "the top plate", "the second faceplate", "the left red block".
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const std::string& t = w[i].text;
      const bool ordinal = t == "first" || t == "last";
      if (!contains(phrases::kInstanceAdjectives, t) && !ordinal && t != "close" && t != "other") continue;
      if (t == "other") continue;
      if (ordinal && (i == 0 || (w[i - 1].text != "the" && w[i - 1].text != "one"))) continue;
      // "after the last bolt", "before the first bolt": every bolt (a phrase rewrite), no one bolt
      // ("after the first plate" is that plate: marked)
      if (ordinal && i >= 2 && ((t == "last" && (w[i - 2].text == "after" || w[i - 2].text == "until")) ||
                                (t == "first" && w[i - 2].text == "before")))
        continue;
      if (ordinal && i + 1 < w.size() && (w[i + 1].text == "part" || w[i + 1].text == "one" || w[i + 1].text == "thing" ||
                                          w[i + 1].text == "piece" || w[i + 1].text == "parts"))
        continue;
      if (!is_noun_start(i + 1)) continue;
      if (is_assembly_word(v, t)) continue;
      w[i].adjective = true;
      w[i].canonical = true;
    }
  }

  void move_adjectives_after_the_part() {
    // After the part, as non-native speakers put it: "the red block of the left", "the red of
    // the middle", "blue left", "the blue one on the right": the adjective moves before the part.
    for (std::size_t i = 1; i < w.size(); ++i) {
      const std::string t = w[i].text;
      static constexpr std::string_view kAfterThePart[] = {"left", "right", "middle", "centre", "center", "top", "bottom"};
      if (w[i].adjective || !contains(kAfterThePart, t) || is_assembly_word(v, t)) continue;
      if (i + 1 < w.size() && is_noun_start(i + 1)) continue;
      std::size_t k = i;  // the last word of the part before the adjective
      if (w[k - 1].text == "the" && k >= 2) --k;
      if (k >= 1 && (w[k - 1].text == "of" || w[k - 1].text == "on" || w[k - 1].text == "at")) --k;
      // An adverb, not a part's side: "the valves right at the end", "the block left over".
      static constexpr std::string_view kAdverbial[] = {"at", "away", "now", "here", "there", "then", "next", "on", "in",
                                                        "into", "onto", "up", "down", "off", "over", "behind", "before",
                                                        "after", "to", "from", "by", "until", "of"};
      if (i + 1 < w.size() && contains(kAdverbial, w[i + 1].text)) continue;  // and "on top of"
      if (k == 0 || !is_colour_or_noun(k - 1)) continue;
      std::size_t start = k - 1;  // back over the part's colour and noun words
      while (start > 0 && is_colour_or_noun(start - 1)) --start;
      Word adj = w[i];
      adj.adjective = true;
      adj.canonical = true;
      for (std::size_t j = k; j <= i; ++j) w[j].text = "";
      w.insert(w.begin() + static_cast<std::ptrdiff_t>(start), adj);
      ++i;
    }
    std::erase_if(w, [](const Word& x) { return x.text.empty(); });
  }

  /// "the back board" for "backboard", "hard board" for "hardboard": two words that, written as
  /// one, are a name of the assembly are that name.
  void join_split_names() {
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      if (!w[i].word || !w[i + 1].word || w[i].canonical || w[i + 1].canonical) continue;
      const std::string joined = w[i].text + w[i + 1].text;
      const bool name = std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& noun) {
        return noun.first == joined && noun.second.kind >= 0;
      });
      if (!name) continue;
      w[i].text = joined;
      w[i].end = w[i + 1].end;
      w[i].end_column = w[i + 1].end_column;
      w[i].known = true;
      w[i].english = 0;
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(i + 1));
    }
  }

  /// "the sink bowl", "the flexi hoses": two names of the same part side by side, which are no
  /// name of the assembly together, name it once. "the shelf boards", "the dowel fittings": a
  /// name before the name of a group or kind that holds its parts narrows it to them, in the
  /// number of the second ("the shelves").
  void merge_same_names() {
    auto noun_of = [&](const std::string& t) -> const ast::Noun* {
      for (const auto& [noun, nn] : v.nouns)
        if (noun == t && nn.kind >= 0) return &nn;
      return nullptr;
    };
    auto parts_of = [&](const ast::Noun* nn) { return v.kinds[static_cast<std::size_t>(nn->kind)].parts; };
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const ast::Noun *a = noun_of(w[i].text), *b = noun_of(w[i + 1].text);
      if (!a || !b || w[i].canonical || !parts_of(a).subset_of(parts_of(b))) continue;
      const std::string joined = w[i].text + " " + w[i + 1].text;
      if (std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& x) { return x.first.starts_with(joined); })) continue;
      if (parts_of(a) != parts_of(b)) {
        const auto& kind = v.kinds[static_cast<std::size_t>(a->kind)];
        w[i + 1].text = b->plural ? kind.plural : kind.singular;
      }
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }

  void share_adjectives() {
    // "the centre and left reds": each adjective takes the part words.
    for (std::size_t i = 0; i + 3 < w.size(); ++i) {
      if (w[i].adjective || !contains(phrases::kInstanceAdjectives, w[i].text) || is_assembly_word(v, w[i].text)) continue;
      if (w[i + 1].text != "and" || !w[i + 2].adjective) continue;
      std::size_t e = i + 3;
      while (e < w.size() && is_colour_or_noun(e)) ++e;
      if (e == i + 3) continue;
      w[i].adjective = true;
      w[i].canonical = true;
      std::vector<Word> part(w.begin() + static_cast<std::ptrdiff_t>(i + 3), w.begin() + static_cast<std::ptrdiff_t>(e));
      w.insert(w.begin() + static_cast<std::ptrdiff_t>(i + 1), part.begin(), part.end());
      i = e + part.size();
    }
  }

  void keep_action_verbs() {
    // Action level ("grasp the block before transporting it"): keep the action verbs there.
    action_mode = false;
    for (std::size_t r = 1; r + 1 < w.size() && !action_mode; ++r) {
      if (w[r].text != "before" && w[r].text != "after") continue;
      const bool next = contains(lexicon::kActionVerbs, w[r + 1].text);
      bool earlier = false;
      for (std::size_t i = 0; i < r; ++i) earlier = earlier || contains(lexicon::kActionVerbs, w[i].text);
      action_mode = next && earlier;
    }
    if (action_mode)
      for (auto& x : w)
        if (contains(lexicon::kActionVerbs, x.text) || x.text == "it" || x.text == "them") x.canonical = true;
  }

  void read_demonstratives_and_of() {
    // "those two red ones" is a reference, "those two" alone a pronoun; "the others bolts" is
    // "the other bolts"; "the plug of oil" is "the oil plug"; "reverse the gear order" says
    // nothing the rest of the line does not.
    for (std::size_t i = 0; i < w.size(); ++i) {
      std::string& t = w[i].text;
      if (w[i].canonical) continue;
      if (t == "those" || t == "these") {
        std::size_t j = i + 1;
        if (j < w.size() && (w[j].text == "two" || w[j].text == "three" || w[j].text == "four")) ++j;
        t = is_noun_start(j) ? "the" : "them";
        if (t == "them" && j > i + 1) w[i + 1].text = "";
      } else if (t == "others" && is_noun_start(i + 1)) {
        t = "other";
      } else if ((t == "reverse" || t == "swap" || t == "flip") && !action_mode) {
        std::size_t j = i;
        while (j < w.size() && j < i + 6 && w[j].text != "order" && w[j].text != "," && w[j].text != ";") ++j;
        if (j < w.size() && w[j].text == "order") {
          n.ignored.push_back(slice(i, j + 1));
          for (std::size_t k = i; k <= j; ++k) w[k].text = "";
        }
      } else if (t == "of" && i > 0 && i + 1 < w.size()) {
        // "plug of oil" -> "oil plug", when that is a name of the assembly
        std::size_t j = i + 1;
        if (w[j].text == "the" && j + 1 < w.size()) ++j;
        const std::string joined = w[j].text + " " + w[i - 1].text;
        const bool name = std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& x) { return x.first == joined; });
        if (name) {
          w[i].text = w[i - 1].text;  // "plug of the oil" -> "oil plug"
          w[i - 1].text = w[j].text;
          for (std::size_t k = i + 1; k <= j; ++k) w[k].text = "";
        }
      }
    }
  }

  /// "But the extras must go after the partition": a "but" that opens the line only joins it to
  /// what was said before, and is listed as ignored. Not before what restricts ("but not the
  /// lever", "but only after the shaft", "but except ...").
  void drop_opening_but() {
    if (w.size() < 3 || w[0].text != "but" || !w[1].word) return;
    if (one_of(w[1].text, {"not", "no", "only", "except", "without", "if", "unless", "rather", "instead", "first",
                           "last", "before", "after", "then"}))
      return;
    n.ignored.push_back(lexed.original.substr(w[0].begin, w[0].end - w[0].begin));
    w.erase(w.begin());
  }

  void drop_labels() {
    // "Constraint two: ...", "Final constraint: ...", "Rule 3: ...": a label, not advice.
    {
      std::size_t k = 0;
      if (k < w.size() && (w[k].text == "final" || w[k].text == "next" || w[k].text == "soft" || w[k].text == "hard")) ++k;
      if (k < w.size() && (w[k].text == "constraint" || w[k].text == "rule" || w[k].text == "step" ||
                           w[k].text == "requirement" || w[k].text == "item" || w[k].text == "point")) {
        std::size_t c = k + 1;
        while (c < w.size() && c <= k + 2 && w[c].text != ",") ++c;
        if (c < w.size() && w[c].text == ",") {
          if (w[0].text == "soft") n.soft = true;
          n.ignored.push_back(slice(0, c));
          for (std::size_t j = 0; j <= c; ++j) w[j].text = "";
        }
      }
    }
    // "today's checklist in one line: ...", "order for today: ...": a heading before a colon that
    // names no part and says no order is a label too.
    {
      std::size_t c = 0;
      while (c < w.size() && w[c].word) ++c;
      const bool colon = c > 0 && c + 1 < w.size() && w[c].begin < lexed.original.size() && lexed.original[w[c].begin] == ':';
      bool heading = colon;
      for (std::size_t k = 0; k < c && heading; ++k)
        heading = !w[k].text.empty() && !is_assembly_word(v, w[k].text) && !orders(w[k].text) && w[k].text != "not" &&
                  w[k].text != "never" && w[k].text != "no" && !contains(phrases::kInstanceAdjectives, w[k].text);
      if (heading) {
        // "Preference: ...", "Nice to have: ...": a heading that says the advice is a wish.
        static constexpr std::string_view kWishes[] = {"preference", "preferences", "wish", "wishes", "optional",
                                                       "soft", "nice", "ideally", "preferably", "suggestion"};
        bool wish = false;
        for (std::size_t k = 0; k < c; ++k) wish = wish || contains(kWishes, w[k].text);
        if (wish) {
          n.soft = true;
          n.soft_words.push_back(slice(0, c));
        } else {
          n.ignored.push_back(slice(0, c));
        }
        for (std::size_t k = 0; k <= c; ++k) w[k].text = "";
      }
    }
    std::erase_if(w, [](const Word& x) { return x.text.empty(); });
  }

  void read_scope() {
    // A scope in front: "among the bolts, one goes in before all the others" is "one bolt
    // before all the other bolts"; "within the bottom row, the centre block ..." only sets the scene.
    if (w.size() > 3 && (w[0].text == "among" || w[0].text == "amongst" || w[0].text == "within")) {
      std::size_t c = 1;
      while (c < w.size() && w[c].word) ++c;
      std::vector<Word> scope;  // its colour and noun words
      bool names = false;
      for (std::size_t k = 1; k < c; ++k) {
        names = names || is_noun_start(k);
        if (w[k].text != "the" && w[k].text != "all" && w[k].text != "both") scope.push_back(w[k]);
      }
      if (c < w.size() && w[c].text == "," && names && !scope.empty()) {
        bool used = false;
        std::vector<Word> next;
        for (std::size_t k = c + 1; k < w.size(); ++k) {
          next.push_back(w[k]);
          const bool bare_one = w[k].text == "one" && !is_noun_start(k + 1) && !(k + 1 < w.size() && w[k + 1].text == "of");
          const bool others = (w[k].text == "others" || w[k].text == "rest") && k > c + 1 && w[k - 1].text == "the" &&
                              !(k + 1 < w.size() && w[k + 1].text == "of");
          if (others) next.back().text = "other";
          if (bare_one || others) {
            next.insert(next.end(), scope.begin(), scope.end());
            used = true;
          }
        }
        if (!used) n.ignored.push_back(slice(0, c));
        w = std::move(next);
      }
    }
  }

  void read_purpose() {
    // "to put the red pegs you need the spacer first": what is needed comes before.
    {
      std::size_t s = 0;
      if (w.size() > 4 && w[0].text == "for" && w[1].text == "to") s = 1;
      std::size_t need = w.size();
      if (w.size() > 3 && w[s].text == "to" && (contains(phrases::kVerbs, w[s + 1].text) || v.quiet.count(w[s + 1].text)))
        for (std::size_t k = s + 2; k < w.size() && need == w.size(); ++k)
          if (w[k].text == "need" || w[k].text == "require") need = k;
      std::size_t x_end = need;  // the subject before "need": "you", "we", "it"
      while (x_end > s + 2 && (w[x_end - 1].text == "you" || w[x_end - 1].text == "we" || w[x_end - 1].text == "i" ||
                               w[x_end - 1].text == "it" || w[x_end - 1].text == "," || w[x_end - 1].text == "do"))
        --x_end;
      bool x_names = false, y_names = false;
      for (std::size_t k = s + 2; k < x_end; ++k) x_names = x_names || is_noun_start(k) || w[k].text == "it" || w[k].text == "them";
      for (std::size_t k = need + 1; k < w.size(); ++k) y_names = y_names || is_noun_start(k);
      if (need < w.size() && x_names && y_names) {
        std::vector<Word> next;
        for (std::size_t k = need + 1; k < w.size(); ++k)
          if (w[k].text != "first" && w[k].text != "before") next.push_back(w[k]);
        Word before = w[need];
        before.text = "before";
        before.canonical = true;
        next.push_back(before);
        next.insert(next.end(), w.begin() + static_cast<std::ptrdiff_t>(s + 2), w.begin() + static_cast<std::ptrdiff_t>(x_end));
        w = std::move(next);
      }
    }
  }

  void rewrite_phrases() {
    // Phrase rewrites, longest first.
    for (std::size_t i = 0; i < w.size();) {
      bool matched = false;
      const auto candidates = w[i].canonical ? v.rewrites_by_first.end() : v.rewrites_by_first.find(w[i].text);
      if (candidates != v.rewrites_by_first.end()) {
        for (std::size_t index : candidates->second) {
          const auto& [pattern, replacement] = v.rewrites[index];
          if (i + pattern.size() > w.size()) continue;
          bool ok = true;
          for (std::size_t k = 0; k < pattern.size() && ok; ++k) ok = !w[i + k].canonical && w[i + k].text == pattern[k];
          if (!ok) continue;
          const std::size_t e = i + pattern.size();
          Word span = w[i];
          span.end = w[e - 1].end;
          span.end_column = w[e - 1].end_column;
          span.canonical = true;
          span.word = true;
          span.known = true;
          if (replacement.empty()) {
            n.ignored.push_back(slice(i, e));
          } else if (replacement.front() == "~") {
            // dropped without comment
          } else if (replacement.front() == "@soft") {
            n.soft = true;
            n.soft_words.push_back(slice(i, e));
          } else if (replacement.front() == "@adjacent") {
            n.unread.emplace_back(span, fmt::format("'{}' asks for two parts side by side in the sequence, with nothing "
                                                    "in between, and Heed cannot promise that (it orders parts, it does "
                                                    "not keep them together); say plain 'before' or 'after' if that is "
                                                    "what you need",
                                                    slice(i, e)));
          } else {
            for (const auto& r : replacement) {
              Word x = span;
              x.text = r;
              x.word = r != "," && r != ";";
              out.push_back(std::move(x));
            }
          }
          i = e;
          matched = true;
          break;
        }
      }
      if (!matched) out.push_back(w[i++]);
    }
  }

  /// "never the yellow before a blue", "don't put a red peg before the shaft", "no lug nut before
  /// the wheel": an indefinite under a negation means any, so every part of its kind.
  void read_negated_indefinites() {
    // "no lug nut before the wheel": "no" before a part is the negation of the clause.
    for (std::size_t k = 0; k + 1 < out.size(); ++k)
      if (out[k].text == "no" && !out[k].canonical && noun_start_in(out, k + 1)) {
        out[k].text = "never";
        out[k].canonical = true;
      }
    std::size_t begin = 0;
    while (begin < out.size()) {
      std::size_t end = begin;
      while (end < out.size() && out[end].text != ";") ++end;
      bool negated = false, relation = false;
      for (std::size_t k = begin; k < end; ++k) {
        negated = negated || out[k].text == "not" || out[k].text == "never" || out[k].text == "no";
        relation = relation || out[k].text == "before" || out[k].text == "after" || out[k].text == "until";
      }
      if (negated && relation)
        for (std::size_t k = begin; k + 1 < end; ++k)
          if ((out[k].text == "a" || out[k].text == "an" || out[k].text == "any") && noun_start_in(out, k + 1)) {
            out[k].text = "every";
            out[k].canonical = true;
          }
      begin = end + 1;
    }
  }

  void move_fronted_part() {
    // A part put in front and taken up again by a pronoun ("the drain plug, wait for the bolts
    // before that", "base faceplate, it has to be first"): the part takes the pronoun's place.
    auto rel_word = [](const std::string& t) {
      return t == "before" || t == "after" || t == "first" || t == "last" || t == "then" || t == "until" ||
             t == "wait" || t == "start" || t == "end" || t == "finish" || t == "begin";
    };
    {
      std::size_t comma = 0;
      while (comma < out.size() && out[comma].word) ++comma;
      bool fronted = comma > 0 && comma < out.size() && out[comma].text == ",";
      bool noun = false;
      for (std::size_t k = 0; k < comma && fronted; ++k) {
        const std::string& t = out[k].text;
        if (out[k].adjective || noun_start_in(out, k) || t == "one" || t == "ones") noun = true;
        else if (rel_word(t) || t == "anyorder" || t == "it" || t == "them" || t == "same" || t == "every" ||
                 t == "except" || t == "between" || t == "not" || t == "never" || t == "no" || out[k].canonical)
          fronted = false;
        else if (!(t == "the" || t == "a" || t == "both" || t == "all" || t == "and" || t == "two" || t == "three" ||
                   t == "four" || v.quiet.count(t) || is_assembly_word(v, t)))
          fronted = false;
      }
      // "The back panel: nailed last", "the lid, last": a part, then an edge alone, is that
      // part's edge.
      if (fronted && noun) {
        std::size_t edges = 0, others = 0;
        for (std::size_t k = comma + 1; k < out.size() && out[k].text != ";"; ++k) {
          if (out[k].text == "first" || out[k].text == "last") ++edges;
          else if (out[k].word && (out[k].canonical || !v.quiet.count(out[k].text)) && out[k].english == 0) ++others;
        }
        if (edges == 1 && others == 0) {
          out.erase(out.begin() + static_cast<std::ptrdiff_t>(comma));
          return;
        }
      }
      std::size_t pronoun = out.size();
      if (fronted && noun) {
        for (std::size_t k = comma + 1; k < out.size() && out[k].text != ";"; ++k) {
          const std::string& t = out[k].text;
          // A pronoun in a reason ("..., because the heatsink clamps down on top of it") is no
          // place for the fronted part: the reason is dropped later, and the part with it.
          if (one_of(t, {"because", "since", "otherwise", "cos", "cause"})) break;
          // "shelves: both after the plinth": a quantifier standing alone for the fronted parts
          const bool alone = (t == "both" || t == "all") && k + 1 < out.size() && !noun_start_in(out, k + 1) &&
                             !one_of(out[k + 1].text, {"of", "the", "two", "three", "four", "five", "six", "other"}) &&
                             !is_digits(out[k + 1].text);
          if (t != "it" && t != "them" && t != "that" && !alone) continue;
          std::size_t p = k, q = k + 1;
          while (p > comma + 1 && v.quiet.count(out[p - 1].text) && !out[p - 1].canonical) --p;
          while (q < out.size() && v.quiet.count(out[q].text) && !out[q].canonical) ++q;
          const bool beside_rel = (p > comma + 1 && rel_word(out[p - 1].text)) || (q < out.size() && rel_word(out[q].text)) ||
                                  q == out.size() || !out[q].word;
          if (beside_rel) pronoun = k;
          break;
        }
      }
      if (pronoun < out.size()) {
        std::vector<Word> moved(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(comma));
        std::vector<Word> next(out.begin() + static_cast<std::ptrdiff_t>(comma + 1),
                               out.begin() + static_cast<std::ptrdiff_t>(pronoun));
        next.insert(next.end(), moved.begin(), moved.end());
        next.insert(next.end(), out.begin() + static_cast<std::ptrdiff_t>(pronoun + 1), out.end());
        out = std::move(next);
      }
    }
  }

  void read_fronted_relation() {
    // "after the round pegs are done, close it up with the other plate": the plate after the
    // pegs, not last of all; "when the blue blocks go on, either one first is fine" is a freedom.
    if (!out.empty() && (out[0].text == "after" || out[0].text == "before")) {
      std::size_t c = 1;
      while (c < out.size() && out[c].word) ++c;
      std::size_t k = c + 1;
      while (k < out.size() && v.quiet.count(out[k].text) && !out[k].canonical) ++k;
      if (c < out.size() && out[c].text == "," && k + 1 < out.size() && out[k + 1].text == "with" &&
          (out[k].text == "end" || out[k].text == "finish" || out[k].text == "start" || out[k].text == "begin")) {
        out[k].text = "";
        out[k + 1].text = "";
        std::erase_if(out, [](const Word& x) { return x.text.empty(); });
      }
      // A freedom about the fronted parts themselves ("either one first is fine"), not about a
      // part named after the comma ("once the disc is on, the pads whenever you like": after
      // the disc).
      const bool free = std::any_of(out.begin(), out.end(), [](const Word& x) { return x.text == "anyorder"; });
      bool names_another = false;
      for (std::size_t j = c; j < out.size(); ++j) names_another = names_another || is_assembly_word(v, out[j].text);
      if (free && !names_another && out[0].text == "after" && out[0].canonical && c < out.size()) out.erase(out.begin());
    }
  }

  void read_quantifier_clauses() {
    // A quantifier in a clause of its own: "blue peg before green spacer, both of them" and
    // "bottom row first, all of it, then the rest" say the kind means all of its parts, as it
    // does anyway; "red peg before the shaft, only one of them" makes the first part said one
    // of its kind.
    for (std::size_t comma = 1; comma < out.size(); ++comma) {
      if (out[comma].text != "," && out[comma].text != ";") continue;
      std::size_t end = comma + 1;
      while (end < out.size() && out[end].word) ++end;
      std::array<const std::string*, 3> tail{};  // the clause's words that are not quiet, up to three
      std::size_t said = 0;
      for (std::size_t k = comma + 1; k < end && said < tail.size(); ++k)
        if (out[k].canonical || !v.quiet.count(out[k].text)) tail[said++] = &out[k].text;
      // "; all four", ", both", ", every one": a quantifier alone, with a number or "one" at most
      static constexpr std::string_view kQuantifiers[] = {"all", "both", "each", "every"};
      static constexpr std::string_view kCounts[] = {"one", "two", "three", "four", "five", "six", "them"};
      const bool counted = said >= 2 && (contains(kCounts, *tail[1]) || is_digits(*tail[1]));
      const bool bare = (said == 1 || (said == 2 && counted) || (said == 3 && counted && *tail[2] == "them")) &&
                        contains(kQuantifiers, *tail[0]);  // "all four of 'em"
      const bool all = (said == 1 && *tail[0] == "them") || bare;
      const bool one = said == 2 && *tail[0] == "one" && *tail[1] == "them" && end == out.size();
      if (!all && !one) continue;
      std::size_t ref = 0;
      while (ref < comma && !(out[ref].text == "the" || out[ref].text == "both" || out[ref].text == "all" ||
                              out[ref].adjective || noun_start_in(out, ref)))
        ++ref;
      if (!(all || one) || ref >= comma) continue;
      if (all) n.ignored.push_back(lexed.original.substr(out[comma + 1].begin, out[end - 1].end - out[comma + 1].begin));
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(comma), out.begin() + static_cast<std::ptrdiff_t>(end));
      --comma;
      if (one) {
        if (out[ref].text == "the" || out[ref].text == "both" || out[ref].text == "all") {
          out[ref].text = "one";
          out[ref].canonical = true;
        } else {
          Word x = out[ref];
          x.text = "one";
          x.canonical = true;
          x.adjective = false;
          out.insert(out.begin() + static_cast<std::ptrdiff_t>(ref), x);
        }
      }
    }
  }

  /// "don't fit the caliper while either pad is still missing", "never seal it while anything is
  /// still waiting to go in": "while ... missing" is "until ..." with every part it names (one
  /// missing part is enough to wait for), read by read_until_and_wait() next.
  void read_while_missing() {
    static constexpr std::string_view kMissing[] = {"missing", "outstanding", "absent", "lacking", "wait", "left"};  // "waiting" is read as "wait"
    for (std::size_t k = 0; k < out.size(); ++k) {
      if ((out[k].text != "while" && out[k].text != "whilst") || out[k].canonical) continue;
      std::size_t e = k + 1;
      while (e < out.size() && out[e].word && !contains(kMissing, out[e].text)) ++e;
      if (e >= out.size() || !out[e].word) continue;
      out[k].text = "until";
      out[k].canonical = true;
      for (std::size_t j = k + 1; j < e; ++j) {
        std::string& t = out[j].text;
        if (t == "a" || t == "an" || t == "one" || t == "any" || t == "either" || t == "all") {
          t = "every";
          out[j].canonical = true;
        } else if (t == "even" || t == "still" || t == "remain" || t == "is" || t == "are") {
          t = "";
        }
      }
      // what follows the missing word ("to go in") says nothing more
      std::size_t f = e;
      while (f < out.size() && out[f].word) out[f++].text = "";
    }
    std::erase_if(out, [](const Word& x) { return x.text.empty(); });
  }

  /// "the top board last among the oak panels", "cable is the last of the electronics": after
  /// all the other parts of that kind ("first": before them).
  void read_last_among() {
    for (std::size_t i = 1; i + 2 < out.size(); ++i) {
      const std::string& t = out[i].text;
      if ((t != "last" && t != "first") || out[i].canonical) continue;
      if (out[i + 1].text != "among" && out[i + 1].text != "amongst" && out[i + 1].text != "of") continue;
      std::size_t the = i;  // "is the last of": the "the" before goes
      if (out[i - 1].text == "the") {
        if (i < 2 || (out[i - 2].text != "is" && out[i - 2].text != "are" && out[i - 2].text != "be")) continue;
        the = i - 1;
      }
      std::size_t ref = i + 2;
      if (ref < out.size() && (out[ref].text == "the" || out[ref].text == "all")) ++ref;
      if (!noun_start_in(out, ref)) continue;
      const bool last = t == "last";
      std::vector<Word> words = {out[i], out[i], out[i], out[i]};
      words[0].text = last ? "after" : "before";
      words[1].text = "all";
      words[2].text = "the";
      words[3].text = "other";
      for (Word& x : words) x.canonical = true;
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(the), out.begin() + static_cast<std::ptrdiff_t>(ref));
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(the), words.begin(), words.end());
    }
  }

  /// "the pads can't go on without the disc there", "the hub can't go in without the bearing":
  /// under a negation, X without Y is X after Y.
  void read_negated_without() {
    if (std::none_of(out.begin(), out.end(), [](const Word& x) { return x.text == "without"; })) return;
    std::size_t b = 0;
    while (b < out.size()) {
      std::size_t e = b;
      while (e < out.size() && out[e].text != ";") ++e;
      std::size_t without = e;
      bool negated = false, x_names = false, y_names = false;
      for (std::size_t k = b; k < e; ++k) {
        if (out[k].text == "without" && without == e) without = k;
        else if (out[k].text == "not" || out[k].text == "never") negated = true;
        else if (noun_start_in(out, k)) (without == e ? x_names : y_names) = true;
      }
      if (without < e && negated && x_names && y_names) {
        out[without].text = "after";
        out[without].canonical = true;
        for (std::size_t k = b; k < e; ++k)
          if (out[k].text == "not" || out[k].text == "never") out[k].text = "";
      }
      b = e + 1;
    }
    std::erase_if(out, [](const Word& x) { return x.text.empty(); });
  }

  /// The length of a condition marker at w[at] ("as long as", "so long as", "long as",
  /// "provided (that)", "providing", "the moment"), 0 if none.
  std::size_t condition_marker(std::size_t at) const {
    auto is = [&](std::size_t k, std::string_view t) { return at + k < w.size() && w[at + k].text == t; };
    if ((is(0, "as") || is(0, "so")) && is(1, "long") && is(2, "as")) return 3;
    if (is(0, "long") && is(1, "as") && (at == 0 || w[at - 1].text == "," || w[at - 1].text == ";")) return 2;
    if (is(0, "provided") || is(0, "providing")) return is(1, "that") ? 2 : 1;
    if (is(0, "the") && (is(1, "moment") || is(1, "minute") || is(1, "instant")) && at + 2 < w.size() &&
        w[at + 2].word && !is(2, "of"))
      return 2;
    return 0;
  }

  /// Conditions: "the fan whenever, as long as it is after the heatsink" and "as long as all
  /// five nuts are on before the cap, I don't mind what order they go in": a condition that
  /// orders is the advice, said beside a freedom; "the disc, the moment the hub's on" is "once".
  /// "As long as" with a condition that only says a part is in ("as long as the board's already
  /// there") is left as said.
  void read_conditions() {
    for (std::size_t at = 0; at < w.size(); ++at) {
      const std::size_t len = condition_marker(at);
      if (len == 0) continue;
      const bool fronted = at == 0 || w[at - 1].text == ";";
      std::size_t end = at + len;  // the condition: to the comma of a fronted one, else to the sentence's end
      while (end < w.size() && w[end].text != ";" && !(fronted && w[end].text == ",")) ++end;
      bool orders_itself = false;
      for (std::size_t k = at + len; k < end; ++k) orders_itself = orders_itself || orders(w[k].text);
      // "as long as the board's already there": whether that is "once" or a remark depends on
      // more than these words; left as said.
      const bool the_moment = w[at].text == "the";
      if (!orders_itself && !the_moment) continue;
      Word marker = w[at];
      marker.text = "once";  // as the worker might have said it
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(at), w.begin() + static_cast<std::ptrdiff_t>(at + len));
      // An ordering condition is the advice: said after the freedom, it follows it as its
      // relation ("the fan whenever after the heatsink"); said in front, it is a sentence of its
      // own before the freedom.
      if (!orders_itself) w.insert(w.begin() + static_cast<std::ptrdiff_t>(at), marker);
      else if (fronted && end - len < w.size()) w[end - len].text = ";";
    }
  }

  void read_until_and_wait() {
    // "until": "don't put the lever on until the shaft is in" is "the lever after the shaft",
    // whatever the negation; "wait for X before Y" at the start of a clause is "X before Y",
    // "the lever has to wait for the shaft" is "the lever after the shaft".
    std::size_t clause_start = 0;
    for (std::size_t i = 0; i <= out.size(); ++i) {
      if (i < out.size() && out[i].text != ";") continue;
      bool until = false;
      for (std::size_t k = clause_start; k < i; ++k) until = until || out[k].text == "until";
      if (until) {
        for (std::size_t k = clause_start; k < i; ++k) {
          if (out[k].text == "until") {
            out[k].text = "after";
            out[k].canonical = true;
            if (k + 1 < i && out[k + 1].text == "after") out[k + 1].text = "";
          } else if (out[k].text == "not" || out[k].text == "never") {
            out[k].text = "";
          }
        }
      }
      for (std::size_t k = clause_start; k < i; ++k) {
        if (out[k].text != "wait" || out[k].canonical) continue;
        bool first_content = true;
        for (std::size_t j = clause_start; j < k; ++j)
          first_content = first_content && (v.quiet.count(out[j].text) > 0 || out[j].text == "," || out[j].text.empty());
        const bool with_for = k + 1 < i && (out[k + 1].text == "for" || out[k + 1].text == "on");
        if (first_content) {
          out[k].text = "";
          if (with_for) out[k + 1].text = "";
        } else {
          out[k].text = "after";
          out[k].canonical = true;
          if (with_for) out[k + 1].text = "";
        }
      }
      clause_start = i + 1;
    }
  }

  void drop_question_words_of_freedoms() {
    // Freedom: "whether you do the shaft or the spacer first is up to you".
    if (std::any_of(out.begin(), out.end(), [](const Word& x) { return x.text == "anyorder"; })) {
      for (std::size_t k = 0; k < out.size(); ++k) {
        const std::string& t = out[k].text;
        if (t != "which" && t != "who" && t != "whether" && t != "what") continue;
        out[k].text = "";
        for (std::size_t j = k + 1; j < out.size() && j < k + 12; ++j)
          if (out[j].text == "first" || out[j].text == "last") out[j].text = "";
      }
    }
  }

  void read_clauses() {
    // Clause by clause (',' and ';' segments): freedom words beside an order say nothing ("the
    // spacer can go on at any point after the square pegs, up to you"); ", not after" and
    // ", not the blue ones" only restate; a reason ("so it passes through the bore") is not advice.
    auto is_separator = [](const Word& x) { return !x.word; };
    for (std::size_t b = 0; b < out.size();) {
      std::size_t e = b;
      while (e < out.size() && !is_separator(out[e])) ++e;
      bool rel = false, free = false, other = false;
      for (std::size_t k = b; k < e; ++k) {
        if (out[k].text.empty()) continue;
        if (is_rel(out[k].text)) rel = true;
        else if (out[k].text == "anyorder") free = true;
        else if (!v.quiet.count(out[k].text) || out[k].canonical) other = true;
      }
      // The whole clause (up to ';'): does it order anything?
      std::size_t cb = b, ce = e;
      while (cb > 0 && out[cb - 1].text != ";") --cb;
      while (ce < out.size() && out[ce].text != ";") ++ce;
      bool clause_rel = false;
      for (std::size_t k = cb; k < ce; ++k) clause_rel = clause_rel || is_rel(out[k].text);
      if (free && (rel || (!other && clause_rel))) {
        for (std::size_t k = b; k < e; ++k)
          if (out[k].text == "anyorder") {
            n.ignored.push_back(lexed.original.substr(out[k].begin, out[k].end - out[k].begin));
            out[k].text = "";
          }
      }
      // ", left and right," after "the other two reds": an apposition that names nothing new
      bool only_adjectives = e > b;
      for (std::size_t k = b; k < e && only_adjectives; ++k)
        only_adjectives = out[k].text.empty() || out[k].text == "and" || contains(phrases::kInstanceAdjectives, out[k].text);
      if (only_adjectives && b > 0 && e > b) {
        n.ignored.push_back(lexed.original.substr(out[b].begin, out[e - 1].end - out[b].begin));
        for (std::size_t k = b; k < e; ++k) out[k].text = "";
      }
      // ", i.e. the red round pegs,": an apposition that says again what was just named
      {
        std::size_t f = b;
        while (f < e && out[f].text.empty()) ++f;
        if (b > 0 && f < e && (out[f].text == "ie" || out[f].text == "namely")) {
          n.ignored.push_back(lexed.original.substr(out[f].begin, out[e - 1].end - out[f].begin));
          for (std::size_t k = b; k < e; ++k) out[k].text = "";
        }
      }
      // ", not after" / ", not the blue ones" after something was said
      std::size_t first_word = b;
      while (first_word < e && (out[first_word].text.empty() || (v.quiet.count(out[first_word].text) && !out[first_word].canonical)))
        ++first_word;
      while (first_word < e && out[first_word].text == "and") ++first_word;
      const bool negated = b > 0 && first_word < e && (out[first_word].text == "not" || out[first_word].text == "never");
      const bool restates = negated && (e - first_word <= 2 || !std::any_of(out.begin() + static_cast<std::ptrdiff_t>(first_word),
                                                                            out.begin() + static_cast<std::ptrdiff_t>(e),
                                                                            [&](const Word& x) { return is_rel(x.text); }) ||
                                        denies_the_opposite(b, first_word, e));
      if (restates) {
        n.ignored.push_back(lexed.original.substr(out[first_word].begin, out[e - 1].end - out[first_word].begin));
        for (std::size_t k = b; k < e; ++k) out[k].text = "";
      }
      b = e + 1;
    }
  }

  /// ", never before it" after "X after Y" (and ", not after them" after "X before Y"): the
  /// negation of the opposite relation, with a pronoun at most, says the clause before again.
  bool denies_the_opposite(std::size_t clause, std::size_t negation, std::size_t end) const {
    if (end - negation > 3 || negation + 1 >= end) return false;
    const std::string& rel = out[negation + 1].text;
    if (rel != "before" && rel != "after") return false;
    if (end - negation == 3 && out[end - 1].text != "it" && out[end - 1].text != "them" && out[end - 1].text != "that")
      return false;
    for (std::size_t k = clause; k-- > 0;) {
      if (out[k].text == ";") return false;
      if (out[k].text == "before" || out[k].text == "after") return out[k].text != rel;
    }
    return false;
  }

  /// A clause after the first that names no part and says no order, freedom or negation
  /// (", that's a must", "; that", ", same as always", ", mind"): a remark, listed as ignored.
  /// A clause-final "after" or "afterwards" with nothing after it follows what came before:
  /// "the shaft first, the pendulum after" is "..., the pendulum next".
  void drop_remarks() {
    static constexpr std::string_view kRemark[] = {"that", "this", "it", "same", "mind", "one", "as", "always", "usual",
                                                   "so", "too", "well", "is", "the", "a"};
    for (std::size_t b = 0; b < out.size();) {
      std::size_t e = b;
      while (e < out.size() && out[e].word) ++e;
      // Words that say how firm the advice is, or negate, are no remark.
      static constexpr std::string_view kFirmness[] = {"must", "preference", "prefer", "compulsory", "mandatory",
                                                       "important", "rule", "wish", "optional", "required",
                                                       "necessary", "essential", "critical", "not", "never", "no",
                                                       "only", "ever", "should", "need", "want", "like"};
      bool remark = b > 0 && e > b;
      // "no lug nut before the wheel. Not one." / ", never ever": a negation said again, alone
      static constexpr std::string_view kEmphasis[] = {"not", "never", "ever", "one", "single", "no", "exceptions",
                                                       "seriously", "really", "at", "all"};
      bool negated_before = false;
      for (std::size_t k = 0; k < b; ++k) negated_before = negated_before || out[k].text == "not" || out[k].text == "never";
      bool emphasis = remark && negated_before;
      for (std::size_t k = b; k < e && emphasis; ++k) emphasis = out[k].text.empty() || contains(kEmphasis, out[k].text);
      for (std::size_t k = b; k < e && remark && !emphasis; ++k) remark = !contains(kFirmness, out[k].text);
      for (std::size_t k = b; k < e && remark; ++k) {
        const Word& x = out[k];
        remark = x.text.empty() || (!x.canonical && (contains(kRemark, x.text) || v.quiet.count(x.text) ||
                                                     (x.english != 0 && !contains(kNeverSkipped, x.text))));
      }
      if (remark) {
        std::size_t f = b;
        while (f < e && out[f].text.empty()) ++f;
        if (f < e) n.ignored.push_back(lexed.original.substr(out[f].begin, out[e - 1].end - out[f].begin));
        for (std::size_t k = b; k < e; ++k) out[k].text = "";
      } else if (e > b + 1 && (out[e - 1].text == "after" || out[e - 1].text == "afterwards") && !out[e - 1].canonical &&
                 (e == out.size() || out[e].text == "," || out[e].text == ";")) {
        out[e - 1].text = "next";
        out[e - 1].canonical = true;
      }
      b = e + 1;
    }
  }

  void drop_reasons() {
    for (std::size_t k = 1; k < out.size(); ++k) {
      static constexpr std::string_view kReasons[] = {"because", "since", "otherwise", "cos", "cause"};
      const std::string& t = out[k].text;
      const bool reason = contains(kReasons, t) || (t == "so" && k + 1 < out.size() && (out[k + 1].text == "that" ||
                                                     out[k + 1].text == "it" || out[k + 1].text == "them")) ||
                          (t == "to" && k + 1 < out.size() &&
                           (out[k + 1].text == "lock" || out[k + 1].text == "secure" || out[k + 1].text == "keep" ||
                            out[k + 1].text == "hold" || out[k + 1].text == "stop" || out[k + 1].text == "make"));
      if (!reason || out[k].canonical) continue;
      std::size_t e = k;
      while (e < out.size() && out[e].text != ";") ++e;
      n.ignored.push_back(lexed.original.substr(out[k].begin, out[e - 1].end - out[k].begin));
      for (std::size_t j = k; j < e; ++j) out[j].text = "";
      k = e;
    }
  }

  void read_onto_and_into() {
    // "the lever goes onto it": onto, into and over a part put it after that part.
    auto ref_word = [&](std::size_t j) {
      if (j >= out.size()) return false;
      const std::string& t = out[j].text;
      return t == "the" || t == "a" || t == "one" || t == "both" || t == "all" || out[j].adjective || noun_start_in(out, j);
    };
    for (std::size_t k = 0; k + 1 < out.size(); ++k) {
      if (out[k].text != "onto" && out[k].text != "into" && out[k].text != "on" && out[k].text != "over") continue;
      // "over" only after a verb of placing ("it goes over the blue"; "the cable over the charger"
      // may be a choice)
      static constexpr std::string_view kPlacing[] = {"go", "sit", "fit", "slide", "place", "put", "come", "lay",
                                                      "mount", "push", "set", "seat", "drop", "lie"};
      if (out[k].text == "over" && (k == 0 || !contains(kPlacing, out[k - 1].text))) continue;
      std::size_t j = k + 1;
      while (j < out.size() && out[j].text.empty()) ++j;
      const bool ref = j < out.size() && (out[j].text == "it" || out[j].text == "them" || out[j].text == "the" ||
                                          noun_start_in(out, j));
      bool other_rel = false;
      for (std::size_t c = 0; c < out.size() && out[c].text != ";"; ++c)
        other_rel = other_rel || (c != k && is_rel(out[c].text) && out[c].text != "then" && out[c].text != "next");
      if (ref && !other_rel) {
        out[k].text = "after";
        out[k].canonical = true;
      } else if (ref && (out[j].text == "it" || out[j].text == "them")) {
        out[j].text = "";
      } else if (ref && other_rel) {
        // "mount the gear wheel on the drive shaft before the pinion": where, not when.
        std::size_t e = j;
        while (ref_word(e)) ++e;
        n.ignored.push_back(lexed.original.substr(out[k].begin, out[e - 1].end - out[k].begin));
        for (std::size_t x = k; x < e; ++x) out[x].text = "";
      }
    }
  }

  /// "open the carton first", "after the box is opened": opening a part is placing it, as
  /// "put" is ("open with" is "start with", a rewrite). Not in a clause about the order itself
  /// ("the order of the nuts is open", "leave it open": a freedom).
  void read_opening_as_placing() {
    std::size_t begin = 0;
    while (begin < out.size()) {
      std::size_t end = begin;
      while (end < out.size() && out[end].text != ";" && out[end].text != ",") ++end;
      const bool about_the_order = std::any_of(out.begin() + static_cast<std::ptrdiff_t>(begin),
                                               out.begin() + static_cast<std::ptrdiff_t>(end), [&](const Word& x) {
                                                 return one_of(x.text, {"order", "sequence", "leave", "left", "free",
                                                                        "question", "to", "anyorder"});
                                               });
      if (!about_the_order && names_part(out, begin, end, v))
        for (std::size_t k = begin; k < end; ++k) {
          // A verb, not an adjective before a noun ("the open end of the pipe")
          const bool before_a_noun = k + 1 < end && out[k + 1].word && (out[k + 1].english & english::kNoun) &&
                                     !is_assembly_word(v, out[k + 1].text);
          if (out[k].text == "open" && !out[k].canonical && !before_a_noun) out[k].text = "place";
        }
      begin = end + 1;
    }
  }

  void drop_repeated_pronouns() {
    // A pronoun right after the part it repeats ("the shaft it goes before"), and a floating
    // quantifier ("the reds all have to", "those two both go") add nothing.
    auto is_noun_word = [&](const Word& x) {
      if (x.text == "ones" || x.text == "one") return true;
      return std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& nn) {
        return nn.second.kind >= 0 && (nn.first == x.text || nn.first.ends_with(" " + x.text));
      });
    };
    for (std::size_t k = 1; k < out.size(); ++k) {
      std::size_t p = k - 1;
      while (p > 0 && out[p].text.empty()) --p;
      const bool after_noun = is_noun_word(out[p]) || out[p].text == "them";
      if (!after_noun) continue;
      if ((out[k].text == "it" || out[k].text == "them") && out[p].text != "them") {
        std::size_t nx = k + 1;
        while (nx < out.size() && out[nx].text.empty()) ++nx;
        if (nx < out.size() && (is_rel(out[nx].text) || v.quiet.count(out[nx].text))) out[k].text = "";
      } else if ((out[k].text == "all" || out[k].text == "both" || out[k].text == "each")) {
        std::size_t nx = k + 1;
        while (nx < out.size() && (out[nx].text.empty() || (v.quiet.count(out[nx].text) && !out[nx].canonical))) ++nx;
        if (nx >= out.size() || is_rel(out[nx].text) || !out[nx].word) out[k].text = "";
      }
    }
  }

  void read_same_goes_for() {
    // "the same goes for the round pegs: after the shaft" is "the round pegs after the shaft".
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].text != "same") continue;
      bool rel = false;
      for (std::size_t j = k + 1; j < out.size() && out[j].text != ";"; ++j) {
        if (out[j].text == "," && j + 1 < out.size() && (out[j + 1].text == "it" || out[j + 1].text == "them")) break;
        rel = rel || is_rel(out[j].text);
      }
      if (!rel) continue;
      out[k].text = "";
      for (std::size_t j = k + 1; j < out.size() && out[j].text != ";"; ++j)
        if (out[j].text == ",") {
          out[j].text = "";
          break;
        }
    }
  }

  void share_the_subject() {
    // One subject, two relations: "the pegs after the shaft and (but) before the lever" is
    // "the pegs after the shaft; the pegs before the lever" (issue 26, item 15: the parser
    // stopped at the end, a part missing after "before the lever").
    auto pairwise = [](const std::string& t) { return t == "before" || t == "after"; };
    std::size_t start = 0;  // the clause's first word
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].text == ";") start = k + 1;
      if (!pairwise(out[k].text) || k == start) continue;
      for (std::size_t j = k + 2; j + 1 < out.size() && out[j].text != ";"; ++j) {
        if ((out[j].text != "and" && out[j].text != "but") || !pairwise(out[j + 1].text)) continue;
        std::vector<Word> subject(out.begin() + static_cast<std::ptrdiff_t>(start), out.begin() + static_cast<std::ptrdiff_t>(k));
        // Said twice, "one red peg" could name two different pegs: only a definite subject.
        const bool indefinite = std::any_of(subject.begin(), subject.end(), [](const Word& x) {
          return x.text == "a" || x.text == "an" || x.text == "one" || x.text == "another" || x.text == "other" ||
                 x.text == "some" || x.text == "any" || std::isdigit(static_cast<unsigned char>(x.text.empty() ? 'x' : x.text[0]));
        });
        if (indefinite) break;
        out[j].text = ";";
        out[j].word = false;
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(j + 1), subject.begin(), subject.end());
        k = j;  // the new clause is looked at from its separator on
        start = j + 1;
        break;
      }
    }
  }

  /// ", ," and "not ," left where a rewrite took out words between commas ("shall not, under
  /// any circumstances, be nailed"): one comma, and none after a negation.
  void tidy_commas() {
    std::size_t kept_to = 0;  // out[0, kept_to) is kept
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].text.empty()) continue;
      const std::string* before = kept_to == 0 ? nullptr : &out[kept_to - 1].text;
      if (out[k].text == "," && before && (*before == "," || *before == "not" || *before == "never")) continue;
      if (kept_to != k) out[kept_to] = std::move(out[k]);
      ++kept_to;
    }
    out.resize(kept_to);
  }

  void drop_meaningless() {
    // Drop what carries no ordering meaning.
    std::string run;  // consecutive ignored words, reported as one phrase
    auto flush = [&] {
      if (!run.empty()) n.ignored.push_back(run);
      run.clear();
    };
    for (std::size_t at = 0; at < out.size(); ++at) {
      const Word& x = out[at];
      if (x.text.empty()) continue;
      if (x.canonical || !x.word) {
        if (x.word || x.text != ",") flush();
        kept.push_back(x);
        continue;
      }
      if (!x.known) {
        n.unknown.push_back(x);
        flush();
        continue;
      }
      if (x.english != 0) {
        switch (english_role(out, at, v)) {
          case EnglishRole::Skipped:
            run += run.empty() ? "" : " ";
            run += lexed.original.substr(x.begin, x.end - x.begin);
            continue;
          case EnglishRole::MaybeAPart:
            n.unknown.push_back(x);
            break;
          case EnglishRole::ChangesTheMeaning:
            n.unread.emplace_back(x, fmt::format("'{}' may change what this means, and Heed cannot read it here",
                                                 lexed.original.substr(x.begin, x.end - x.begin)));
            break;
        }
        flush();
        continue;
      }
      if (v.quiet.count(x.text)) {
        if (contains(phrases::kReportedWords, x.text)) {
          run += run.empty() ? "" : " ";
          run += lexed.original.substr(x.begin, x.end - x.begin);
        }
        continue;
      }
      flush();
      kept.push_back(x);
    }
    flush();
  }

  Expected<Normalised> write_text() {
    // Separators at the ends, and doubled, carry nothing.
    std::vector<Word> tidy;
    for (const Word& x : kept) {
      if (!tidy.empty() && x.text == tidy.back().text && (x.text == "first" || x.text == "last")) {
        tidy.back().end = x.end;  // "last ... at the very end"
        continue;
      }
      if (!x.word && (tidy.empty() || !tidy.back().word)) {
        if (!tidy.empty() && x.text == ";") tidy.back().text = ";";
        continue;
      }
      tidy.push_back(x);
    }
    while (!tidy.empty() && !tidy.back().word) tidy.pop_back();
    // Only words nobody knows ("xqzt", a thousand letters): the reader is told which, as in
    // any other line, rather than answered as if nothing had been said (issue 26, item 19).
    if (tidy.empty() && !n.unknown.empty()) return n;
    if (tidy.empty()) {
      Diagnostic d;
      d.message = "nothing in this says what should come before what";
      return d;
    }
    for (const Word& x : tidy) {
      if (!n.text.empty()) {
        n.text += ' ';
        n.column.push_back(x.column);
        n.source.push_back(x.begin);
        n.source_end.push_back(x.begin);
      }
      const std::string shown = x.adjective ? "^" + x.text : x.text;
      n.text += shown;
      n.column.insert(n.column.end(), shown.size(), x.column);
      n.source.insert(n.source.end(), shown.size(), x.begin);
      n.source_end.insert(n.source_end.end(), shown.size(), x.end);
    }
    // The end of the text is the end of the last word said, dropped or not: "start with" is
    // missing a part after "with".
    n.column.push_back(std::max(tidy.back().end_column, w.empty() ? 0 : w.back().end_column));
    n.source.push_back(std::max(tidy.back().end, w.empty() ? std::size_t{0} : w.back().end));
    n.source_end.push_back(n.source.back());
    return n;
  }

 private:
  const Lexed& lexed;
  const Vocabulary& v;
  Normalised n;
  std::vector<Word> w;     ///< the words before the phrase rewrites
  std::vector<Word> out;   ///< the words from the phrase rewrites on
  std::vector<Word> kept;  ///< what drop_meaningless() keeps
  bool action_mode = false;

  std::string slice(std::size_t b, std::size_t e) const {  // original text of words [b, e)
    if (b >= e) return std::string();
    return lexed.original.substr(w[b].begin, w[e - 1].end - w[b].begin);
  }
  /// Does a colour or a noun of the assembly (or "one") start at word i of `ws`?
  bool noun_start_in(const std::vector<Word>& ws, std::size_t i) const {
      if (i >= ws.size() || !ws[i].word) return false;
      const std::string& t = ws[i].text;
      for (const auto& c : v.colours)
        if (c == t || c.rfind(t + " ", 0) == 0) return true;
      for (const auto& [noun, nn] : v.nouns)
        if (noun == t || noun.rfind(t + " ", 0) == 0) return nn.kind >= 0 || t == "one" || t == "ones" || t == "block";
      return false;
  }
  bool is_noun_start(std::size_t i) const { return noun_start_in(w, i); }
  bool is_colour_or_noun(std::size_t i) const {
      if (i >= w.size()) return false;
      const std::string& t = w[i].text;
      if (std::find(v.colours.begin(), v.colours.end(), t) != v.colours.end()) return true;
      return std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& x) {
        return x.first == t || x.first.ends_with(" " + t);
      });
  }
  static bool is_rel(const std::string& t) {
      return t == "before" || t == "after" || t == "first" || t == "last" || t == "then" || t == "between" ||
             t == "start" || t == "begin" || t == "end" || t == "finish" || t == "next";
  }
};
}  // namespace

Expected<Normalised> canonicalise(const Lexed& lexed, std::size_t first, std::size_t last, const Vocabulary& v) {
  Canonicaliser c(lexed, first, last, v);
  c.read_list_marker();
  c.drop_opening_but();
  c.join_split_names();
  c.mark_instance_adjectives();
  c.move_adjectives_after_the_part();
  c.merge_same_names();
  c.share_adjectives();
  c.keep_action_verbs();
  c.read_demonstratives_and_of();
  c.drop_labels();
  c.read_scope();
  c.read_purpose();
  c.read_conditions();
  c.rewrite_phrases();
  c.tidy_commas();
  c.read_in_that_order();
  c.chain_lists();
  c.read_negated_indefinites();
  c.move_fronted_part();
  c.read_fronted_relation();
  c.read_quantifier_clauses();
  c.read_while_missing();
  c.read_negated_without();
  c.read_last_among();
  c.read_until_and_wait();
  c.drop_question_words_of_freedoms();
  c.read_clauses();
  c.drop_remarks();
  c.drop_reasons();
  c.read_onto_and_into();
  c.read_opening_as_placing();
  c.drop_repeated_pronouns();
  c.read_same_goes_for();
  c.share_the_subject();
  c.drop_meaningless();
  return c.write_text();
}

Expected<Normalised> normalise(std::string_view sentence, const Vocabulary& vocabulary) {
  auto lexed = lex(sentence, vocabulary);
  if (!lexed) return lexed.error();
  return canonicalise(*lexed, 0, lexed->words.size(), vocabulary);
}

Diagnostic unknown_word(const Normalised& n, const Word& w, const Vocabulary& v) {
  const auto sugg = suggestions(w.text, v);
  // A run of letters longer than any word is shown by its start and its length.
  const int cells = std::max(0, w.end_column - w.column);
  std::string msg;
  if (cells > 40) {
    std::size_t cut = std::min<std::size_t>(24, w.text.size());
    while (cut > 0 && cut < w.text.size() && (static_cast<unsigned char>(w.text[cut]) & 0xC0) == 0x80) --cut;
    msg = fmt::format("unknown word '{}…' ({} characters) at column {}", w.text.substr(0, cut), cells, w.column);
  } else {
    msg = fmt::format("unknown word '{}' at column {}", w.text, w.column);
  }
  if (!sugg.empty()) {
    msg += fmt::format(": did you mean {}?", join_quoted(sugg, " or "));
  } else {
    std::vector<std::string> kinds;
    for (std::size_t k = 0; k < v.named_kinds; ++k) kinds.push_back(v.kinds[k].singular);
    std::string colours, names;
    for (std::size_t i = 0; i < v.colours.size(); ++i)
      colours += (i == 0 ? "" : i + 1 == v.colours.size() ? " and " : ", ") + v.colours[i];
    for (std::size_t i = 0; i < kinds.size(); ++i)
      names += (i == 0 ? "" : i + 1 == kinds.size() ? " and " : ", ") + kinds[i];
    msg += fmt::format(": the colours here are {}, and the parts are {}", colours, names);
  }
  return point_at(n.original, w.column, w.end_column - w.column, std::move(msg));
}

}  // namespace heed::grammar
