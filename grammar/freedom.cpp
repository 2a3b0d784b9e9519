// freedom_statement(): a sentence that only leaves an order free (freedom.hpp).
#include "freedom.hpp"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace heed::grammar {

namespace {

/// Words a freedom statement may have besides its references and freedom words: joining words,
/// pronouns and the question words of "which one goes first" (drop_question_words_of_freedoms
/// leaves them). Any other word (a relation, a negation, "except", "or", a verb the grammar
/// reads, ...) says more than a freedom.
bool only_frees(std::string_view t) {
  return one_of(t, {"anyorder", "~", ",", ";", "and", "same", "which", "what", "whether", "who", "rest", "any", "about"});
}

bool is_pronoun(std::string_view t) { return one_of(t, {"it", "them", "this", "that"}); }

/// A determiner or a number, which begins a reference.
bool begins_reference(std::string_view t) {
  return one_of(t, {"the", "a", "an", "all", "every", "each", "both", "another", "two", "three", "four", "five", "six",
                    "seven", "eight", "nine", "ten"}) ||
         (!t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }));
}

/// A word of a reference: a determiner, a number, an instance adjective, "one", "other", or a
/// colour or noun word of the assembly.
bool in_reference(const std::string& t, const Vocabulary& v) {
  if (t.starts_with("^") || begins_reference(t) || one_of(t, {"one", "ones", "other"})) return true;
  auto word_of = [&](const std::string& phrase) { return has_word(phrase, t); };
  return std::any_of(v.colours.begin(), v.colours.end(), word_of) ||
         std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& n) { return word_of(n.first); });
}

/// Names a part: a colour, or a word of a noun of the assembly that is no generic noun ("part",
/// "things").
bool names_a_part(const std::string& t, const Vocabulary& v) {
  auto word_of = [&](const std::string& phrase) { return has_word(phrase, t); };
  return std::any_of(v.colours.begin(), v.colours.end(), word_of) ||
         std::any_of(v.nouns.begin(), v.nouns.end(), [&](const auto& n) { return n.second.kind >= 0 && word_of(n.first); });
}

/// "X before Y or after (it)", "X before or after Y": the relation words of a freedom, blanked
/// (their text made empty). Returns whether one was found.
bool blank_before_or_after(std::vector<Token>& w, const Vocabulary& v) {
  bool found = false;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i].text != "before" && w[i].text != "after") continue;
    std::size_t j = i + 1;
    while (j < w.size() && in_reference(w[j].text, v)) ++j;
    if (j + 1 >= w.size() || w[j].text != "or" || !one_of(w[j + 1].text, {"before", "after", "next"}) ||
        w[j + 1].text == w[i].text)
      continue;
    w[i].text.clear();
    w[j].text.clear();
    w[j + 1].text.clear();
    found = true;
  }
  return found;
}

/// The references among the words: runs of reference words that name a part. A determiner
/// after a part's word starts the next ("which hose the two"); pronouns are left out: a freedom
/// adds nothing, and "them" in "order between them doesn't matter" is the parts just named.
std::vector<std::vector<const Token*>> references(const std::vector<Token>& w, const Vocabulary& v) {
  std::vector<std::vector<const Token*>> named;
  std::vector<const Token*> run;
  bool names = false;
  auto close = [&] {
    if (names) named.push_back(run);
    run.clear();
    names = false;
  };
  for (const Token& t : w) {
    const bool part_word = names_a_part(t.text, v);
    if (!in_reference(t.text, v) || is_pronoun(t.text)) {
      close();  // a blanked relation word, a freedom word, a pronoun or another word ends a reference
      continue;
    }
    if (names && begins_reference(t.text)) close();
    run.push_back(&t);
    names = names || part_word;
  }
  close();
  return named;
}

/// A copy of `n` whose text is the given pieces of its text, joined by single spaces (a piece
/// of nullptr is the canonical word `fill`, which stands where the piece before it ended).
Normalised rewritten(const Normalised& n, const std::vector<std::pair<const Token*, std::string_view>>& pieces) {
  Normalised out = n;
  out.text.clear();
  out.column.clear();
  out.source.clear();
  out.source_end.clear();
  std::size_t at = 0;  // the byte of n.text the last piece ended at
  for (const auto& [t, fill] : pieces) {
    if (!out.text.empty()) {
      out.text += ' ';
      out.column.push_back(n.column[at]);
      out.source.push_back(n.source[at]);
      out.source_end.push_back(n.source_end[at]);
    }
    const std::size_t b = t ? t->begin : at, e = t ? t->end : at;
    const std::string_view text = t ? std::string_view(t->text) : fill;
    for (std::size_t k = 0; k < text.size(); ++k) {
      const std::size_t from = std::min(t ? b + k : b, n.column.size() - 1);
      out.column.push_back(n.column[from]);
      out.source.push_back(n.source[from]);
      out.source_end.push_back(n.source_end[std::min(t ? e - 1 : b, n.source_end.size() - 1)]);
    }
    out.text += text;
    at = e;
  }
  out.column.push_back(n.column.back());
  out.source.push_back(n.source.back());
  out.source_end.push_back(n.source_end.back());
  return out;
}

}  // namespace

std::optional<Normalised> freedom_statement(const Normalised& n, const Vocabulary& v) {
  if (n.column.empty() || n.source.empty() || n.source_end.empty()) return std::nullopt;
  std::vector<Token> w = tokens_of(n.text);
  const bool either_way = blank_before_or_after(w, v);
  const bool free = either_way || std::any_of(w.begin(), w.end(), [](const Token& t) { return t.text == "anyorder"; });
  const bool more = std::any_of(w.begin(), w.end(), [&](const Token& t) {
    return !t.text.empty() && !only_frees(t.text) && !is_pronoun(t.text) && !in_reference(t.text, v);
  });
  if (!free || more) return std::nullopt;
  std::vector<std::pair<const Token*, std::string_view>> pieces;
  for (const auto& ref : references(w, v)) {
    if (!pieces.empty()) pieces.push_back({nullptr, "and"});
    for (const Token* t : ref) pieces.push_back({t, {}});
  }
  pieces.push_back({nullptr, "anyorder"});
  return rewritten(n, pieces);
}

}  // namespace heed::grammar
