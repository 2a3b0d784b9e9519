#include "ask.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>

#include "grammar/translator.hpp"
#include "heed/ascii.hpp"

namespace heed::repl {

namespace {

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '\'' || c == '_'; }

/// Drops `prefix` (a whole word or words) from the front of `s`, if it is there.
bool drop_front(std::string& s, std::string_view prefix) {
  if (s == prefix) {
    s.clear();
    return true;
  }
  if (s.size() > prefix.size() && s.starts_with(prefix) && s[prefix.size()] == ' ') {
    s.erase(0, prefix.size() + 1);
    return true;
  }
  return false;
}

bool drop_back(std::string& s, std::string_view suffix) {
  if (s.size() > suffix.size() && s.ends_with(suffix) && s[s.size() - suffix.size() - 1] == ' ') {
    s.erase(s.size() - suffix.size() - 1);
    return true;
  }
  return false;
}

constexpr std::array kYes{"yes", "y", "yeah", "yep", "it must", "yes it must", "yes it does", "must", "correct", "right"};
constexpr std::array kNo{"no", "n", "nope", "the other way round", "the other way around", "other way round",
                         "other way around", "the other way", "no the other way round", "no the other way around",
                         "no the other way", "no other way round", "no other way around", "reverse", "the reverse",
                         "no it's the other way round", "no it is the other way round"};
constexpr std::array kEither{"either way",  "either",          "doesn't matter",   "does not matter", "it doesn't matter",
                             "it does not matter", "no matter", "either order", "either is fine", "any order",
                             "in any order", "whatever", "don't care", "i don't care", "no it doesn't matter",
                             "either way is fine", "both ways", "it can go either way", "free"};
constexpr std::array kAsk{"ask",           "ask me",         "ask me something",     "ask a question",
                          "any questions", "do you have any questions", "what should i tell you",
                          "what else should i tell you", "what do you need to know", "what do you want to know",
                          "what else do you need to know", "question"};

template <std::size_t N>
bool among(const std::string& s, const std::array<const char*, N>& list) {
  return std::any_of(list.begin(), list.end(), [&](const char* w) { return s == w; });
}

/// The parts an item names: a part id, a name only one part has (the part), or a kind's name
/// (singular: the first of its parts not placed yet; plural: all of them not placed yet).
std::string without_articles(std::string item) {
  for (bool dropped = true; dropped;) {
    dropped = false;
    for (std::string_view article : {"the", "a", "an", "one", "both", "all", "then", "and", "next"})
      dropped = drop_front(item, article) || dropped;
  }
  return item;
}

std::vector<PartIndex> parts_of_item(const Assembly& a, const std::string& item, const PartSet& placed) {
  std::vector<PartIndex> out;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (ascii_lower(a.parts[i].id) == item) {
      if (!placed.contains(i)) out.push_back(static_cast<PartIndex>(i));
      return out;
    }
  bool plural = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Part& p = a.parts[i];
    const std::string name = ascii_lower(p.name), colour = ascii_lower(p.colour);
    const std::string many = ascii_lower(p.plural.empty() ? p.name + "s" : p.plural);
    bool one = item == name || item == colour + " " + name;
    for (const auto& s : p.synonyms) one = one || item == ascii_lower(s) || item == colour + " " + ascii_lower(s);
    const bool several = item == many || item == colour + " " + many;
    if (several) plural = true;
    if ((one || several) && !placed.contains(i)) out.push_back(static_cast<PartIndex>(i));
  }
  if (!plural && out.size() > 1) out.erase(out.begin() + 1, out.end());
  return out;
}

/// The items of a demonstration: separated by commas (or "then") when there are any, else by spaces.
std::vector<std::string> demonstration_items(std::string_view text) {
  std::string s = plain_words(text);
  std::vector<std::string> items;
  const bool listed = text.find(',') != std::string_view::npos || s.find(" then ") != std::string::npos;
  std::string cur;
  std::size_t i = 0;
  const std::string raw = ascii_lower(text);
  auto flush = [&] {
    std::string t = plain_words(cur);
    if (!t.empty()) items.push_back(t);
    cur.clear();
  };
  for (; i < raw.size(); ++i) {
    const char c = raw[i];
    if (listed ? c == ',' || c == ';' : c == ' ' || c == '\t') flush();
    else cur += c;
  }
  flush();
  if (!listed) return items;
  std::vector<std::string> out;  // "a then b" inside one item
  for (auto& item : items) {
    std::size_t at = 0;
    while ((at = item.find(" then ")) != std::string::npos) {
      out.push_back(item.substr(0, at));
      item.erase(0, at + 6);
    }
    out.push_back(item);
  }
  return out;
}

}  // namespace

std::string plain_words(std::string_view line) {
  std::string text(line);  // the apostrophe people type (U+2019) reads as '
  std::string out;
  bool space = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (text.compare(i, 3, "\xE2\x80\x99") == 0) c = '\'', i += 2;
    if (word_char(c)) {
      if (space && !out.empty()) out += ' ';
      space = false;
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      space = true;
    }
  }
  drop_front(out, "well");
  drop_front(out, "oh");
  drop_back(out, "please");
  drop_back(out, "thanks");
  return out;
}

std::optional<AnswerWord> answer_word(std::string_view line) {
  const std::string s = plain_words(line);
  if (among(s, kYes)) return AnswerWord::Yes;
  if (among(s, kEither)) return AnswerWord::Either;
  if (among(s, kNo)) return AnswerWord::No;
  return std::nullopt;
}

bool asks_for_a_question(std::string_view line) { return among(plain_words(line), kAsk); }

std::string question_text(const Assembly& a, const PairQuestion& q) {
  return fmt::format("Must {} go on before {}? (yes / no, the other way round / either way)",
                     name_parts(a, PartSet{}.with(q.a)), name_parts(a, PartSet{}.with(q.b)));
}

std::string set_question_text(const Assembly& a, const SetQuestion& q) {
  return fmt::format("Does the order among {} matter at all? (yes / no, any order)", name_parts(a, q.parts));
}

std::string set_answer_sentence(const Assembly& a, const SetQuestion& q) {
  std::vector<std::string_view> ids;
  q.parts.for_each([&](std::size_t i) { ids.push_back(a.parts[i].id); });
  std::string list;
  for (std::size_t i = 0; i < ids.size(); ++i)
    list += fmt::format("{}{}", i == 0 ? "" : i + 1 == ids.size() ? " and " : ", ", ids[i]);
  return list + " in any order";
}

std::string answer_sentence(const Assembly& a, const PairQuestion& q, AnswerWord word) {
  const std::string& x = a.parts[q.a].id;
  const std::string& y = a.parts[q.b].id;
  switch (word) {
    case AnswerWord::Yes: return fmt::format("{} before {}", x, y);
    case AnswerWord::No: return fmt::format("{} before {}", y, x);
    case AnswerWord::Either: break;
  }
  return fmt::format("{} and {} in either order", x, y);
}

Demonstration read_demonstration(const Assembly& a, std::string_view text) {
  Demonstration d;
  PartSet placed;
  for (const auto& words : demonstration_items(text)) {
    const std::string item = without_articles(words);
    const auto parts = parts_of_item(a, item, placed);
    if (parts.empty()) {
      bool known = !parts_of_item(a, item, PartSet{}).empty();
      d.error = known ? fmt::format("'{}' is placed already: a demonstration places every part once", item)
                      : fmt::format("'{}' names no part of {} (give part ids or names, in order)", item, a.name);
      return d;
    }
    for (PartIndex p : parts) {
      d.sequence.push_back(p);
      placed.insert(p);
    }
  }
  std::vector<std::string_view> missing;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!placed.contains(i)) missing.push_back(a.parts[i].id);
  if (!missing.empty())
    d.error = fmt::format("the demonstration leaves out {}: it must place every part once", fmt::join(missing, ", "));
  return d;
}

std::optional<std::string> watch_words(std::string_view line) {
  std::string s = ascii_lower(line);
  for (std::string_view head : {"watch:", "watch me:", "look:", "watch this:", "like this:"})
    if (s.starts_with(head)) return std::string(line.substr(head.size()));
  return std::nullopt;
}

}  // namespace heed::repl
