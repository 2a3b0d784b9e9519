#include "examples.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <optional>

#include "commands.hpp"

namespace heed::repl {

namespace {

/// Parts of one colour and one name.
struct Kind {
  std::string colour, name, plural;
  std::size_t count = 0;
};

std::vector<Kind> kinds_of(const Assembly& a) {
  std::vector<Kind> out;
  for (const auto& p : a.parts) {
    auto it = std::find_if(out.begin(), out.end(), [&](const Kind& k) { return k.colour == p.colour && k.name == p.name; });
    if (it == out.end()) out.push_back({p.colour, p.name, p.plural, 1});
    else ++it->count;
  }
  return out;
}

/// Distinct names, those of a single part first (so that "the NAME" means one part), each
/// group in declaration order.
std::vector<std::string> names_of(const Assembly& a) {
  std::map<std::string, std::size_t> count;
  std::vector<std::string> order;
  for (const auto& p : a.parts)
    if (count[p.name]++ == 0) order.push_back(p.name);
  std::stable_partition(order.begin(), order.end(), [&](const std::string& n) { return count[n] == 1; });
  return order;
}

std::string sentence_case(std::string s) {
  if (!s.empty()) s.front() = static_cast<char>(std::toupper(static_cast<unsigned char>(s.front())));
  return s + ".";
}

/// Tries candidates and takes the best: understood on an empty knowledge base and after the
/// examples taken so far (a worker may well say them in the order :help shows them), adding
/// a constraint, leaving out no part and needing no note; else the first understood both
/// ways; else the first understood on an empty knowledge base.
class Picker {
 public:
  Picker(const Assembly& a, const Translator& t) : assembly_(a), translator_(t), said_(a), after_(a.size()) {
    // after_[x]: the parts the physics puts after x (transitively).
    for (bool grew = true; grew;) {
      grew = false;
      for (auto [b, af] : a.physical) {
        const PartSet more = after_[b] | after_[af].with(af);
        if (!(more == after_[b])) {
          after_[b] = more;
          grew = true;
        }
      }
    }
  }

  /// `soft`: the note that soft advice always gets is expected.
  void take(std::vector<std::string>& out, const std::vector<std::string>& candidates, bool soft = false) {
    std::optional<std::string> fallback, alone;
    std::size_t tried = 0;
    for (const auto& c : candidates) {
      if (std::find(taken_.begin(), taken_.end(), c) != taken_.end()) continue;
      if (++tried > kMaxTries) break;
      KnowledgeBase empty(assembly_);
      if (!give_advice(translator_, empty, c).ok()) continue;
      if (!alone) alone = c;
      KnowledgeBase kb = said_;
      const AdviceOutcome o = give_advice(translator_, kb, c);
      if (!o.ok()) continue;
      // Soft advice is never refused: refuse here what the physics cannot do.
      const bool impossible = std::any_of(o.added.added.begin(), o.added.added.end(), [&](const Constraint& k) {
        return k.level == Constraint::Level::Part && after_[k.after].contains(k.before);
      });
      if (impossible) continue;
      const bool constrains = std::any_of(o.added.added.begin(), o.added.added.end(), [&](const Constraint& k) {
        return k.level == Constraint::Level::Part && !after_[k.before].contains(k.after);
      });
      if (constrains && o.translation.left_out.empty() && o.translation.notes.size() == (soft ? 1U : 0U)) {
        fallback = c;
        break;
      }
      if (!fallback) fallback = c;
    }
    if (!fallback) fallback = alone;
    if (fallback) {
      taken_.push_back(*fallback);
      out.push_back(sentence_case(*fallback));
      KnowledgeBase kb = said_;
      if (give_advice(translator_, kb, *fallback).ok()) said_ = std::move(kb);
    }
  }

 private:
  static constexpr std::size_t kMaxTries = 64;  // bounded on a 128-part assembly
  const Assembly& assembly_;
  const Translator& translator_;
  KnowledgeBase said_;  ///< the examples taken so far, said in order
  std::vector<PartSet> after_;
  std::vector<std::string> taken_;
};

/// A way to name parts: "the shaft", "the blue square pegs".
struct Ref {
  std::string text;
  std::string kind;  ///< colour|name of the parts it names
};

}  // namespace

std::vector<std::string> example_sentences(const Assembly& a, const Translator& t) {
  const std::vector<Kind> kinds = kinds_of(a);
  std::map<std::string, std::size_t> per_name;
  for (const auto& p : a.parts) ++per_name[p.name];
  auto key = [](const Kind& k) { return k.colour + "|" + k.name; };
  // One part each: its name alone when no other part has it, else colour and name.
  std::vector<Ref> one, group;
  for (const auto& k : kinds)
    if (k.count == 1 && per_name[k.name] == 1) one.push_back({fmt::format("the {}", k.name), key(k)});
  for (const auto& k : kinds)
    if (k.count == 1 && per_name[k.name] > 1) one.push_back({fmt::format("the {} {}", k.colour, k.name), key(k)});
  for (const auto& k : kinds)
    if (k.count > 1) group.push_back({fmt::format("the {} {}", k.colour, k.plural), key(k)});
  // For the pairs of single parts, also one part of a larger kind ("the gear" takes one).
  std::vector<Ref> single = one;
  for (const auto& k : kinds)
    if (k.count > 1)
      single.push_back({per_name[k.name] == k.count ? fmt::format("the {}", k.name) : fmt::format("the {} {}", k.colour, k.name),
                        key(k)});

  Picker picker(a, t);
  std::vector<std::string> out;
  auto pairs = [](const std::vector<Ref>& xs, const std::vector<Ref>& ys, const char* pattern, bool backwards) {
    std::vector<std::string> c;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Ref& x = xs[backwards ? xs.size() - 1 - i : i];
      for (const Ref& y : ys)
        if (x.kind != y.kind) c.push_back(fmt::format(fmt::runtime(pattern), x.text, y.text));
    }
    return c;
  };
  // "the <colour> <plural> before the <name>"
  {
    auto c = pairs(group, one, "{} before {}", false);
    auto more = pairs(group, group, "{} before {}", false);
    c.insert(c.end(), more.begin(), more.end());
    more = pairs(one, one, "{} before {}", false);
    c.insert(c.end(), more.begin(), more.end());
    picker.take(out, c);
  }
  // "start with a <colour> <name>"
  {
    std::vector<std::string> c;
    for (const auto& k : kinds) c.push_back(fmt::format("start with {} {} {}", grammar::indefinite_article(k.colour), k.colour, k.name));
    picker.take(out, c);
  }
  // "<name> last": parts declared late first, they are more often last.
  {
    std::vector<std::string> c;
    for (auto it = one.rbegin(); it != one.rend(); ++it) c.push_back(fmt::format("{} last", it->text));
    for (auto it = kinds.rbegin(); it != kinds.rend(); ++it) c.push_back(fmt::format("the {} last", it->name));
    picker.take(out, c);
  }
  // A negation and soft advice, between parts that have names of their own first.
  auto both = [&](const char* pattern, bool backwards) {
    auto c = pairs(one, one, pattern, backwards);
    auto more = pairs(single, single, pattern, backwards);
    c.insert(c.end(), more.begin(), more.end());
    return c;
  };
  picker.take(out, both("don't place {} before {}", true));
  picker.take(out, both("preferably put {} before {}", false), /*soft=*/true);
  return out;
}

std::string help_text(const Assembly& a, const Translator& t) {
  const std::vector<std::string> examples = example_sentences(a, t);
  const std::vector<Kind> kinds = kinds_of(a);
  const std::vector<std::string> names = names_of(a);
  // How to refer to parts, in this assembly's words.
  std::vector<std::string> refs;
  refs.push_back(fmt::format("\"the {} {}\"", kinds.front().colour, kinds.front().name));
  const auto several = std::find_if(kinds.begin(), kinds.end(), [](const Kind& k) { return k.count > 1; });
  if (several != kinds.end()) {
    refs.push_back(fmt::format("\"{} {}\"", several->colour, several->plural));
    refs.push_back(fmt::format("\"one {} {}\"", several->colour, several->name));
    refs.push_back(fmt::format("\"the other {} {}\"", several->colour, several->name));
  }
  if (!names.empty()) refs.push_back(fmt::format("\"the {}\"", names.front()));
  refs.push_back(fmt::format("\"all {} parts\"", kinds.back().colour));

  std::string text =
      "Tell the cobot what you know about the order of the parts, the way you would tell a\n"
      "colleague. Refer to parts by colour, by name, or both:\n";
  std::vector<std::string> lines(1);
  for (std::size_t i = 0; i < refs.size(); ++i) {
    const std::string item = fmt::format(" {}{}", refs[i], i + 1 < refs.size() ? "," : ".");
    if (!lines.back().empty() && lines.back().size() + item.size() > 86) lines.emplace_back();
    lines.back().append(item);
  }
  for (const auto& l : lines) text += fmt::format(" {}\n", l);
  text += fmt::format("On the {} assembly you could say:\n\n", a.name);
  const char* actions = "Always position before assembling.";
  KnowledgeBase kb(a);
  const bool with_actions = give_advice(t, kb, actions).ok();
  std::size_t width = with_actions ? std::string_view(actions).size() : 0;
  for (const auto& e : examples) width = std::max(width, e.size());
  for (const auto& e : examples) {
    if (e.starts_with("Preferably")) text += fmt::format("  {:<{}}  (soft advice: a lower weight)\n", e, width);
    else text += fmt::format("  {}\n", e);
  }
  if (with_actions) text += fmt::format("  {:<{}}  (advice about the actions on a part)\n", actions, width);
  // Questions and corrections, in this assembly's words.
  // Two kinds, single parts first ("the white shaft", "the green spacer").
  std::vector<const Kind*> pick;
  for (const auto& k : kinds)
    if (k.count == 1 && pick.size() < 2) pick.push_back(&k);
  for (const auto& k : kinds)
    if (k.count > 1 && pick.size() < 2) pick.push_back(&k);
  if (pick.size() < 2) pick.push_back(pick.front());
  const std::string one = pick[0]->colour + " " + pick[0]->name;
  const std::string other = pick[1]->colour + " " + pick[1]->name;
  text += fmt::format(
      "\nAsk, and correct yourself, in words too:\n"
      "  How many sequences are left?   Why is the {0} before the {1}?   What is still free?\n"
      "  Is that too strict?            Cancel that.   Forget what I said about the {0}.\n"
      "  No, I meant the {1}.\n"
      "\"It\", \"them\", \"the same goes for ...\" and \"next, ...\" refer to the line before.\n",
      one, other);
  text += "\n";
  text += commands_help();
  return text;
}

}  // namespace heed::repl
