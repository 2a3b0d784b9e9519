// remark_boundaries(), before_separator(), after_separator(): a remark after the advice (remarks.hpp).
#include "remarks.hpp"

#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>

namespace heed::grammar {

namespace {

/// Words that order, free, condition, hedge, correct or count: a clause with one says more than
/// a remark.
bool says_more(std::string_view t) {
  return one_of(t, {// order, place and time
                    "before", "after", "until", "till", "then", "next", "first", "last", "start", "begin", "end",
                    "finish", "between", "except", "precede", "follow", "earlier", "later", "sooner", "prior",
                    "ahead", "behind", "top", "bottom", "under", "underneath", "above", "below", "beneath", "over",
                    "onto", "into", "inside", "around", "together", "simultaneously", "immediately", "straight",
                    "directly", "right", "away", "yet", "afterwards", "afterward", "eventually", "finally",
                    "lastly", "firstly", "initially", "beforehand", "previously", "earliest", "latest", "early",
                    "late", "order", "sequence", "turn", "reverse", "opposite", "swap", "switch", "flip",
                    "change", "than",
                    // freedom, conditions and hedges
                    "or", "either", "neither", "nor", "any", "whatever", "whenever", "wherever", "whichever",
                    "matter", "care", "mind", "free", "unless", "only", "if", "once", "when", "while",
                    "provided", "long", "prefer", "rather", "ideally", "preferably", "wish", "soft", "allowed",
                    "possible", "maybe", "perhaps", "probably", "possibly", "unsure", "think", "guess",
                    "suppose", "hope",
                    // corrections and other parts
                    "forget", "scrap", "cancel", "ignore", "undo", "delete", "remove", "drop", "mean", "meant",
                    "wrong", "sorry", "correction", "actually", "wait", "same", "also", "too", "instead",
                    // qualifications: "..., but do not hold up the line on my account"
                    "but", "though", "although", "however", "whereas",
                    "other", "another", "rest", "everything", "anything", "nothing", "all", "every", "each",
                    "both", "one", "ones", "none", "some", "few", "many", "several", "half", "twice"});
}

/// Words of firmness ("this is important"): a remark only when nothing negates them ("not
/// important" frees, "not essential" softens).
bool says_how_firm(std::string_view t) {
  return one_of(t, {"important", "essential", "critical", "crucial", "vital", "necessary", "must", "optional",
                    "compulsory", "mandatory", "obligatory", "required", "need", "needed", "strict", "strictly",
                    "rule", "firm", "flexible", "negotiable", "preference", "priority", "big", "deal",
                    "requirement", "hard", "obligation", "strong", "binding", "absolute"});
}

/// "last week", "the first time": an edge word that only says when something happened.
bool says_when(const std::vector<Word>& w, std::size_t i) {
  if (!one_of(w[i].text, {"last", "first", "next"}) || i + 1 >= w.size()) return false;
  return one_of(w[i + 1].text, {"week", "time", "year", "month", "night", "shift", "batch", "day", "weekend",
                                "monday", "tuesday", "wednesday", "thursday", "friday", "summer", "winter"});
}

/// Words [from, end) of `lexed` are a remark.
bool is_remark(const Lexed& lexed, std::size_t from, const Normalised& n, const Vocabulary& v) {
  const auto& w = lexed.words;
  std::size_t said = 0;
  bool negated = false, firmness = false;
  const std::string* last_word = nullptr;
  for (std::size_t i = from; i < w.size(); ++i) {
    const std::string& t = w[i].text;
    if (!w[i].word) continue;
    ++said;
    last_word = &t;
    if (is_assembly_word(v, t) || (says_more(t) && !says_when(w, i))) return false;
    negated = negated || t == "not" || t == "never" || t == "no";
    firmness = firmness || says_how_firm(t);
  }
  if (negated && firmness) return false;
  for (const Word& u : n.unknown)
    if (u.begin >= (from < w.size() ? w[from].begin : lexed.original.size())) return false;
  // A question after the advice ("..., is that allowed?") asks about it.
  if (from < w.size() && lexed.original.find('?', w[from].begin) != std::string::npos) return false;
  const bool lone_no = said == 1 && *last_word == "no";
  return said > 0 && !lone_no;
}

/// Words [from, end) of `lexed` say only that the advice before them is a wish: "This is not a
/// hard requirement", "but it is not essential", "but this is only a preference and not a
/// strict rule". Every word is one of a remark about firmness, and the remark negates firmness
/// or calls the advice only a preference.
bool softens(const Lexed& lexed, std::size_t from) {
  const auto& w = lexed.words;
  bool negated = false, firm = false, only = false, wish = false, said = false;
  for (std::size_t i = from; i < w.size(); ++i) {
    if (!w[i].word) continue;
    const std::string& t = w[i].text;
    said = true;
    if (one_of(t, {"not", "no", "never"})) negated = true;
    else if (one_of(t, {"only", "just", "merely", "simply"})) only = true;
    else if (one_of(t, {"preference", "wish", "suggestion", "nicety"})) wish = true;
    // "not important", "no big deal", "not critical" could say the order is free as well:
    // those are no softening
    else if (says_how_firm(t) && !one_of(t, {"preference", "optional", "flexible", "negotiable", "important",
                                             "big", "deal", "critical", "crucial", "vital"}))
      firm = true;
    else if (!one_of(t, {"but", "though", "however", "although", "this", "it", "that", "thats", "is", "be", "are",
                         "a", "an", "the", "and", "really", "very", "so", "at", "all", "of", "course", "mind",
                         "you", "please", "remember", "note", "to", "my", "personal", "particular"}))
      return false;
  }
  return said && ((negated && firm) || (only && wish) || (wish && !negated && !firm));
}

}  // namespace

std::vector<std::size_t> softening_boundaries(const Normalised& n, const Lexed& lexed) {
  std::vector<std::size_t> out;
  if (n.source.empty()) return out;
  for (std::size_t at = n.text.size(); at-- > 1;) {
    const char c = n.text[at];
    if ((c != ',' && c != ';') || n.text[at - 1] != ' ') continue;
    std::size_t from = 0;
    while (from < lexed.words.size() && lexed.words[from].begin <= n.source[at]) ++from;
    if (softens(lexed, from)) out.push_back(at);
  }
  return out;
}

std::vector<std::size_t> remark_boundaries(const Normalised& n, const Lexed& lexed, const Vocabulary& v) {
  std::vector<std::size_t> out;
  if (n.source.empty()) return out;
  for (std::size_t at = n.text.size(); at-- > 0;) {
    const char c = n.text[at];
    if ((c != ',' && c != ';') || (at > 0 && n.text[at - 1] != ' ') || at == 0) continue;
    // The first word of the original after this separator.
    std::size_t from = 0;
    while (from < lexed.words.size() && lexed.words[from].begin <= n.source[at]) ++from;
    if (!is_remark(lexed, from, n, v)) break;  // an earlier separator leaves a longer rest
    out.push_back(at);
  }
  return out;
}

Normalised before_separator(const Normalised& n, std::size_t at) {
  Normalised out = n;
  std::size_t end = at;
  while (end > 0 && n.text[end - 1] == ' ') --end;
  out.text.resize(end);
  out.column.resize(end + 1);
  out.source.resize(end + 1);
  out.source_end.resize(end + 1);
  out.column[end] = n.column[at];
  out.source[end] = n.source[at];
  out.source_end[end] = n.source_end[at];
  return out;
}

std::vector<std::size_t> sentence_boundaries(const Normalised& n) {
  std::vector<std::size_t> out;
  for (std::size_t at = n.text.size(); at-- > 1;)
    if (n.text[at] == ';' && n.text[at - 1] == ' ') out.push_back(at);
  return out;
}

Normalised after_separator(const Normalised& n, std::size_t at) {
  Normalised out = n;
  const std::size_t from = std::min(at + 2, n.text.size());  // past "; "
  out.text = n.text.substr(from);
  out.column.assign(n.column.begin() + static_cast<std::ptrdiff_t>(from), n.column.end());
  out.source.assign(n.source.begin() + static_cast<std::ptrdiff_t>(from), n.source.end());
  out.source_end.assign(n.source_end.begin() + static_cast<std::ptrdiff_t>(from), n.source_end.end());
  return out;
}

}  // namespace heed::grammar
