#include "heed/assembly.hpp"
#include "heed/ascii.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <toml++/toml.h>

#include "heed/data_dir.hpp"
#include "heed/input_file.hpp"
#include "heed/reserved_words.hpp"
#include "heed/toml_limits.hpp"
#include "vocabulary.hpp"


namespace heed {
namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& builtin_assemblies();
}

namespace {

constexpr std::array<std::string_view, kActionCount> kActionNames = {"grasp", "transport", "position",
                                                                     "assemble", "release"};

std::string lower(std::string_view s) { return ascii_lower(s); }

std::string default_plural(const std::string& name) {
  if (name.empty()) return name;
  auto ends = [&](std::string_view suf) { return name.size() >= suf.size() && name.ends_with(suf); };
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh")) return name + "es";
  if (ends("y") && name.size() >= 2 && std::string_view("aeiou").find(name[name.size() - 2]) == std::string_view::npos)
    return name.substr(0, name.size() - 1) + "ies";
  return name + "s";
}

bool valid_id(std::string_view id) {
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id.front()))) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool valid_words(std::string_view s) {
  if (s.empty() || s.front() == ' ' || s.back() == ' ') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == ' ' || c == '-' ||
           std::isdigit(static_cast<unsigned char>(c));
  });
}

// Thrown inside the loader only, caught in parse_assembly.
struct LoadError {
  int line;
  int column;
  std::string message;
};

/// One word or phrase of an assembly's vocabulary, where the file gives it.
struct Use {
  enum What { Colour, Name, Plural, MadePlural, Synonym };
  PartIndex part;
  What what;
  std::string phrase;
  const toml::node* at;

  bool noun() const { return what != Colour; }
  std::string_view label() const {
    switch (what) {
      case Colour: return "colour";
      case Name: return "name";
      case Plural: return "plural";
      case MadePlural: return "plural (made from the name)";
      case Synonym: return "synonym";
    }
    return "word";
  }
};

/// The first word of `phrase` that is a word of the advice grammar ("before", "first", ...).
std::optional<std::string_view> reserved_word_in(std::string_view phrase) {
  std::size_t start = 0;
  while (start < phrase.size()) {
    const std::size_t sp = std::min(phrase.find(' ', start), phrase.size());
    const std::string_view word = phrase.substr(start, sp - start);
    if (is_reserved_word(word)) return word;
    start = sp + 1;
  }
  return std::nullopt;
}

struct Loader {
  std::string source;

  std::string where_text(const toml::node* at) const {
    if (at == nullptr) return source;
    return fmt::format("{}:{}:{}", source, at->source().begin.line, at->source().begin.column);
  }

  /// Refuses a vocabulary that a sentence could not read one way only: a colour, name,
  /// plural or synonym that uses a word of the grammar ("before", "first", ...), a noun of one
  /// kind of part that is a name or plural of another kind ("the shaft" would mean both), or
  /// a colour that is also a noun. Names both uses with file:line:column.
  void check_vocabulary(const Assembly& a, const std::vector<Use>& uses) const {
    for (const Use& u : uses)
      if (auto word = reserved_word_in(u.phrase))
        fail(u.at, fmt::format("the {} '{}' of part '{}' uses '{}', a word of the advice grammar (as in \"the red pegs "
                               "before the shaft\" or \"start with the lever\"): a sentence could not tell them apart; "
                               "choose another {}",
                               u.label(), u.phrase, a.parts[u.part].id, *word,
                               u.what == Use::MadePlural ? "name or give a plural" : std::string(u.label())));
    // Linear: each use is checked against the first uses of its phrase that it could clash
    // with (detail::VocabularyIndex), the same answer as comparing it with every earlier use.
    std::unordered_map<std::string_view, std::size_t> kinds;  // part name -> kind
    detail::VocabularyIndex index;
    for (std::size_t i = 0; i < uses.size(); ++i) {
      const Use& u = uses[i];
      const Part& pu = a.parts[u.part];
      const std::size_t kind = kinds.emplace(pu.name, kinds.size()).first->second;
      const auto j = index.add(u.phrase, {u.noun(), u.what == Use::Synonym, kind}, i);
      if (!j) continue;
      const Use& v = uses[*j];
      const Part& pv = a.parts[v.part];
      fail(u.at, fmt::format("the {} '{}' of part '{}' is also the {} of part '{}' ({}): \"the {}\" could mean either; "
                             "choose another {}",
                             u.label(), u.phrase, pu.id, v.label(), pv.id, where_text(v.at), u.phrase,
                             u.what == Use::MadePlural ? "name or give a plural" : std::string(u.label())));
    }
  }

  [[noreturn]] void fail(const toml::node* at, std::string message) const {
    int line = 0, col = 0;
    if (at != nullptr) {
      line = static_cast<int>(at->source().begin.line);
      col = static_cast<int>(at->source().begin.column);
    }
    throw LoadError{line, col, std::move(message)};
  }

  void check_keys(const toml::table& t, std::initializer_list<std::string_view> allowed, std::string_view where) const {
    for (auto&& [k, v] : t) {
      (void)v;
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += fmt::format("{}'{}'", list.empty() ? "" : ", ", a);
        throw LoadError{static_cast<int>(k.source().begin.line), static_cast<int>(k.source().begin.column),
                        fmt::format("unknown key '{}' in {} (expected one of {})", k.str(), where, list)};
      }
    }
  }

  std::string req_string(const toml::table& t, std::string_view key, std::string_view where) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail(&t, fmt::format("{} is missing the field '{}'", where, key));
    if (!n->is_string()) fail(n, fmt::format("'{}' in {} must be a string", key, where));
    return std::string(n->as_string()->get());
  }

  std::vector<std::pair<std::string, const toml::node*>> string_list(const toml::node& n, std::string_view what) const {
    std::vector<std::pair<std::string, const toml::node*>> out;
    if (n.is_string()) {
      out.emplace_back(std::string(n.as_string()->get()), &n);
    } else if (const auto* arr = n.as_array()) {
      for (const auto& e : *arr) {
        if (!e.is_string()) fail(&e, fmt::format("{} must be a list of strings", what));
        out.emplace_back(std::string(e.as_string()->get()), &e);
      }
    } else {
      fail(&n, fmt::format("{} must be a string or a list of strings", what));
    }
    return out;
  }

  std::vector<Action> recipe(const toml::node& n, std::string_view where) const {
    std::vector<Action> out;
    for (auto& [name, at] : string_list(n, fmt::format("the recipe of {}", where))) {
      auto a = parse_action(name);
      if (!a) fail(at, fmt::format("unknown action '{}' in the recipe of {} (expected grasp, transport, position, assemble or release)", name, where));
      if (std::find(out.begin(), out.end(), *a) != out.end())
        fail(at, fmt::format("action '{}' appears twice in the recipe of {}", name, where));
      out.push_back(*a);
    }
    if (out.empty()) fail(&n, fmt::format("the recipe of {} is empty", where));
    bool holding = false;
    for (Action a : out) {
      if (!action_allowed(a, holding))
        fail(&n, fmt::format("the recipe of {} cannot be executed: {} is not possible while {}holding the part", where,
                             to_string(a), holding ? "" : "not "));
      if (a == Action::Grasp) holding = true;
      if (a == Action::Release) holding = false;
    }
    if (holding) fail(&n, fmt::format("the recipe of {} never releases the part", where));
    return out;
  }

  /// A number (integer or float) at `n`, within [lo, hi] (hi_open: below hi).
  double number(const toml::node& n, std::string_view what, double lo, double hi, bool hi_open = false) const {
    double v = 0.0;
    if (const auto* f = n.as_floating_point()) v = f->get();
    else if (const auto* i = n.as_integer()) v = static_cast<double>(i->get());
    else fail(&n, fmt::format("{} must be a number", what));
    if (!(v >= lo) || !(hi_open ? v < hi : v <= hi))
      fail(&n, fmt::format("{} must be between {} and {}{}: {}", what, lo, hi, hi_open ? " (excluded)" : "", v));
    return v;
  }
  std::array<double, 2> point(const toml::node& n, std::string_view what) const {
    const toml::array* arr = n.as_array();
    if (arr == nullptr || arr->size() != 2) fail(&n, fmt::format("{} must be a position [x, y] in metres", what));
    return {number((*arr)[0], what, -1e6, 1e6), number((*arr)[1], what, -1e6, 1e6)};
  }

  /// The optional cost model: the [costs] table and the parts' tool, feeder and failure.
  void load_costs(const toml::table& root, const toml::array& part_tables, Assembly& a) const {
    const toml::node* cn = root.get("costs");
    if (cn == nullptr) {
      for (const auto& node : part_tables)
        for (std::string_view key : {"tool", "feeder", "failure"})
          if (const toml::node* v = node.as_table()->get(key))
            fail(v, fmt::format("part '{}' has '{}', but the assembly has no [costs] table (durations, tool_change, "
                                "speed): add one to give the part costs",
                                node.as_table()->get("id")->value_or(std::string_view{}), key));
      return;
    }
    const toml::table* ct = cn->as_table();
    if (ct == nullptr) fail(cn, "'costs' must be a table");
    check_keys(*ct, {"durations", "tool_change", "speed", "home", "noise"}, "[costs]");
    Costs& c = a.costs;
    c.present = true;
    if (const toml::node* d = ct->get("durations")) {
      const toml::table* dt = d->as_table();
      if (dt == nullptr) fail(d, "costs.durations must be a table of seconds per action: { grasp = 1.0, ... }");
      check_keys(*dt, {"grasp", "transport", "position", "assemble", "release"}, "costs.durations");
      for (Action act : kAllActions)
        if (const toml::node* v = dt->get(to_string(act)))
          c.duration[static_cast<std::size_t>(act)] =
              number(*v, fmt::format("costs.durations.{} (seconds)", to_string(act)), 0.0, 3600.0);
    }
    if (const toml::node* v = ct->get("tool_change")) c.tool_change = number(*v, "costs.tool_change (seconds)", 0.0, 3600.0);
    if (const toml::node* v = ct->get("speed")) {
      c.speed = number(*v, "costs.speed (metres per second)", 0.0, 100.0);
      if (c.speed == 0.0) fail(v, "costs.speed must be above 0 (leave it out for no travel time)");
    }
    if (const toml::node* v = ct->get("home")) c.home = point(*v, "costs.home");
    if (const toml::node* v = ct->get("noise")) c.noise = number(*v, "costs.noise (a share of each duration)", 0.0, 0.9);
    c.tools.assign(1, std::string{});
    for (const auto& node : part_tables) {
      const toml::table& t = *node.as_table();
      const std::string where = fmt::format("part '{}'", t.get("id")->value_or(std::string_view{}));
      PartCost pc;
      if (t.contains("tool")) {
        const std::string tool = req_string(t, "tool", where);
        if (!valid_id(tool)) fail(t.get("tool"), fmt::format("invalid tool '{}' of {}: use lower-case letters, digits and '_'", tool, where));
        auto it = std::find(c.tools.begin() + 1, c.tools.end(), tool);
        pc.tool = static_cast<std::uint16_t>(it - c.tools.begin());
        if (it == c.tools.end()) c.tools.push_back(tool);
      }
      if (const toml::node* f = t.get("feeder")) pc.feeder = point(*f, fmt::format("the feeder of {}", where));
      if (const toml::node* f = t.get("failure"))
        pc.failure = number(*f, fmt::format("the failure probability of {}", where), 0.0, 0.9);
      c.parts.push_back(pc);
    }
  }

  /// The [[group]] tables: collective names of several parts. A group's names obey the rules of
  /// part names (letters, no word of the grammar) and may not be a word of any part or of
  /// another group, so that "the hardware" reads one way only.
  void load_groups(const toml::table& root, Assembly& a, const std::vector<Use>& uses) const {
    const toml::node* g = root.get("group");
    if (g == nullptr) return;
    const toml::array* arr = g->as_array();
    if (arr == nullptr || !arr->is_array_of_tables()) fail(g, "'group' must be an array of tables ([[group]])");
    GroupNames names;
    for (std::size_t i = uses.size(); i-- > 0;) names.part_words[uses[i].phrase] = i;  // the first use of each
    for (const auto& node : *arr) {
      const toml::table& t = *node.as_table();
      check_keys(t, {"name", "synonyms", "parts"}, "a [[group]]");
      Group grp;
      grp.name = lower(req_string(t, "name", "a [[group]]"));
      std::vector<std::pair<std::string, const toml::node*>> own{{grp.name, t.get("name")}};
      if (const toml::node* s = t.get("synonyms"))
        for (auto& [syn, at] : string_list(*s, fmt::format("the synonyms of group '{}'", grp.name))) {
          grp.synonyms.push_back(lower(syn));
          own.emplace_back(grp.synonyms.back(), at);
        }
      for (const auto& [phrase, at] : own) check_group_name(a, uses, names, grp.name, phrase, at);
      for (const auto& [phrase, at] : own) names.groups.emplace(phrase, at);
      const toml::node* ps = t.get("parts");
      if (ps == nullptr) fail(&t, fmt::format("group '{}' is missing the field 'parts'", grp.name));
      for (auto& [id, at] : string_list(*ps, fmt::format("the parts of group '{}'", grp.name))) {
        auto idx = a.find(id);
        if (!idx) fail(at, fmt::format("unknown part id '{}' in group '{}'", id, grp.name));
        if (std::find(grp.parts.begin(), grp.parts.end(), *idx) != grp.parts.end())
          fail(at, fmt::format("part '{}' is listed twice in group '{}'", id, grp.name));
        grp.parts.push_back(*idx);
      }
      if (grp.parts.empty()) fail(ps, fmt::format("group '{}' lists no parts", grp.name));
      a.groups.push_back(std::move(grp));
    }
  }

  /// What a group name must not be, looked up in constant time: a word of a part (the first
  /// use of each phrase) or a name of an earlier group.
  struct GroupNames {
    std::unordered_map<std::string_view, std::size_t> part_words;
    std::unordered_map<std::string, const toml::node*> groups;
  };

  void check_group_name(const Assembly& a, const std::vector<Use>& uses, const GroupNames& earlier,
                        const std::string& group, const std::string& phrase, const toml::node* at) const {
    if (!valid_words(phrase)) fail(at, fmt::format("the name '{}' of group '{}' must be words made of letters", phrase, group));
    if (auto word = reserved_word_in(phrase))
      fail(at, fmt::format("the name '{}' of group '{}' uses '{}', a word of the advice grammar: a sentence could not "
                           "tell them apart; choose another name",
                           phrase, group, *word));
    if (auto it = earlier.part_words.find(phrase); it != earlier.part_words.end()) {
      const Use& u = uses[it->second];
      fail(at, fmt::format("the name '{}' of group '{}' is also the {} of part '{}' ({}): \"the {}\" could mean either; "
                           "choose another name",
                           phrase, group, u.label(), a.parts[u.part].id, where_text(u.at), phrase));
    }
    if (auto it = earlier.groups.find(phrase); it != earlier.groups.end())
      fail(at, fmt::format("the name '{}' of group '{}' is already a group name ({}); choose another name", phrase, group,
                           where_text(it->second)));
  }

  Assembly load(const toml::table& root) const {
    Assembly a;
    a.source = source;
    check_keys(root, {"name", "description", "defaults", "part", "group", "physical", "reference", "costs"}, "the assembly");
    if (root.contains("name")) a.name = req_string(root, "name", "the assembly");
    else a.name = std::filesystem::path(source).stem().string();
    if (root.contains("description")) a.description = req_string(root, "description", "the assembly");

    std::vector<Action> default_r = default_recipe();
    if (const toml::node* d = root.get("defaults")) {
      const toml::table* dt = d->as_table();
      if (dt == nullptr) fail(d, "'defaults' must be a table");
      check_keys(*dt, {"recipe"}, "[defaults]");
      if (const toml::node* r = dt->get("recipe")) default_r = recipe(*r, "every part ([defaults])");
    }

    const toml::node* parts = root.get("part");
    if (parts == nullptr) fail(nullptr, "the assembly has no parts (expected [[part]] tables)");
    const toml::array* arr = parts->as_array();
    if (arr == nullptr || !arr->is_array_of_tables()) fail(parts, "'part' must be an array of tables ([[part]])");
    if (arr->empty()) fail(parts, "the assembly has no parts");
    if (arr->size() > kMaxParts) fail(parts, fmt::format("too many parts: {} (at most {})", arr->size(), kMaxParts));
    std::map<std::string, int> seen;
    std::vector<Use> uses;
    for (const auto& node : *arr) {
      const toml::table& t = *node.as_table();
      check_keys(t, {"id", "colour", "color", "name", "plural", "synonyms", "recipe", "tool", "feeder", "failure"}, "a [[part]]");
      Part p;
      p.line = static_cast<int>(t.source().begin.line);
      p.id = req_string(t, "id", "a [[part]]");
      const std::string where = fmt::format("part '{}'", p.id);
      if (!valid_id(p.id)) fail(t.get("id"), fmt::format("invalid part id '{}': use lower-case letters, digits and '_', not starting with a digit", p.id));
      if (auto [it, fresh] = seen.emplace(p.id, p.line); !fresh)
        fail(t.get("id"), fmt::format("duplicate part id '{}' (first declared on line {})", p.id, it->second));
      // `color` is accepted for `colour`; the documented name is the one a missing field gets.
      if (t.contains("colour") && t.contains("color"))
        fail(t.get("color"), fmt::format("{} has both 'colour' and 'color': give one of them", where));
      const char* colour_key = t.contains("color") ? "color" : "colour";
      p.colour = lower(req_string(t, colour_key, where));
      p.name = lower(req_string(t, "name", where));
      for (auto* field : {&p.colour, &p.name})
        if (!valid_words(*field)) fail(&t, fmt::format("{} of {} must be words made of letters: '{}'", field == &p.colour ? "the colour" : "the name", where, *field));
      p.plural = t.contains("plural") ? lower(req_string(t, "plural", where)) : default_plural(p.name);
      if (const toml::node* s = t.get("synonyms"))
        for (auto& [syn, at] : string_list(*s, fmt::format("the synonyms of {}", where))) {
          if (!valid_words(syn)) fail(at, fmt::format("synonym '{}' of {} must be words made of letters", syn, where));
          p.synonyms.push_back(lower(syn));
        }
      p.recipe = t.contains("recipe") ? recipe(*t.get("recipe"), where) : default_r;
      const PartIndex index = static_cast<PartIndex>(a.parts.size());
      uses.push_back({index, Use::Colour, p.colour, t.get(colour_key)});
      uses.push_back({index, Use::Name, p.name, t.get("name")});
      uses.push_back({index, t.contains("plural") ? Use::Plural : Use::MadePlural, p.plural,
                      t.contains("plural") ? t.get("plural") : t.get("name")});
      if (const toml::node* s = t.get("synonyms")) {
        std::size_t k = 0;
        for (auto& [syn, at] : string_list(*s, "synonyms")) uses.push_back({index, Use::Synonym, p.synonyms[k++], at});
      }
      a.parts.push_back(std::move(p));
    }
    check_vocabulary(a, uses);
    load_costs(root, *arr, a);
    load_groups(root, a, uses);

    auto part_ref = [&](const std::pair<std::string, const toml::node*>& ref, std::string_view what) {
      auto idx = a.find(ref.first);
      if (!idx) fail(ref.second, fmt::format("unknown part id '{}' in {}", ref.first, what));
      return *idx;
    };

    std::vector<const toml::node*> where_pair;  // source of each physical pair
    std::unordered_set<std::uint32_t> pairs;     // the pairs so far: a repeated one costs nothing
    if (const toml::node* ph = root.get("physical")) {
      const toml::table* pt = ph->as_table();
      if (pt == nullptr) fail(ph, "'physical' must be a table");
      check_keys(*pt, {"first", "last", "precedence"}, "[physical]");
      auto add = [&](PartIndex b, PartIndex af, const toml::node* at) {
        if (b == af) fail(at, fmt::format("part '{}' cannot precede itself", a.parts[b].id));
        Precedence pr{b, af};
        if (pairs.insert(static_cast<std::uint32_t>(b * kMaxParts + af)).second) {
          a.physical.push_back(pr);
          where_pair.push_back(at);
        }
      };
      // Only one part can come before (after) every other one; say so, rather than report
      // a cycle through a relation the file never wrote.
      std::optional<std::pair<PartIndex, const toml::node*>> first;
      if (const toml::node* f = pt->get("first"))
        for (auto& ref : string_list(*f, "physical.first")) {
          PartIndex x = part_ref(ref, "physical.first");
          if (first && first->first != x)
            fail(ref.second, fmt::format("physical.first lists '{}' after '{}' ({}): only one part can come before every "
                                         "other part; use physical.precedence for the rest",
                                         ref.first, a.parts[first->first].id, where_text(first->second)));
          if (!first) first.emplace(x, ref.second);
          for (PartIndex o = 0; o < a.size(); ++o)
            if (o != x) add(x, o, ref.second);
        }
      std::optional<std::pair<PartIndex, const toml::node*>> last;
      if (const toml::node* l = pt->get("last"))
        for (auto& ref : string_list(*l, "physical.last")) {
          PartIndex x = part_ref(ref, "physical.last");
          if (first && first->first == x && a.size() > 1)
            fail(ref.second, fmt::format("part '{}' is in physical.last and in physical.first ({}): a part cannot be both "
                                         "first and last",
                                         ref.first, where_text(first->second)));
          if (last && last->first != x)
            fail(ref.second, fmt::format("physical.last lists '{}' after '{}' ({}): only one part can come after every "
                                         "other part; use physical.precedence for the rest",
                                         ref.first, a.parts[last->first].id, where_text(last->second)));
          if (!last) last.emplace(x, ref.second);
          for (PartIndex o = 0; o < a.size(); ++o)
            if (o != x) add(o, x, ref.second);
        }
      if (const toml::node* pr = pt->get("precedence")) {
        const toml::array* pa = pr->as_array();
        if (pa == nullptr) fail(pr, "physical.precedence must be a list of [before, after] pairs");
        for (const auto& e : *pa) {
          const toml::array* pair = e.as_array();
          if (pair == nullptr || pair->size() != 2 || !(*pair)[0].is_string() || !(*pair)[1].is_string())
            fail(&e, "each physical.precedence entry must be a pair of part ids: [\"before\", \"after\"]");
          auto b = part_ref({std::string((*pair)[0].as_string()->get()), &(*pair)[0]}, "physical.precedence");
          auto af = part_ref({std::string((*pair)[1].as_string()->get()), &(*pair)[1]}, "physical.precedence");
          add(b, af, &e);
        }
      }
    }
    // Cycle check: add the pairs one by one, reporting the one that closes a cycle.
    {
      std::vector<PartSet> reach(a.size());  // reach[x]: parts that must come after x
      for (std::size_t i = 0; i < a.physical.size(); ++i) {
        auto [b, af] = a.physical[i];
        if (b == af || reach[af].contains(b))
          fail(where_pair[i], fmt::format("physical precedence '{}' before '{}' closes a cycle: '{}' must already come before '{}'",
                                          a.parts[b].id, a.parts[af].id, a.parts[af].id, a.parts[b].id));
        PartSet add_set = reach[af].with(af);
        for (PartIndex x = 0; x < a.size(); ++x)
          if (x == b || reach[x].contains(b)) reach[x] = reach[x] | add_set;
      }
    }

    if (const toml::node* r = root.get("reference")) {
      std::vector<bool> used(a.size(), false);
      for (auto& ref : string_list(*r, "reference")) {
        PartIndex x = part_ref(ref, "reference");
        if (used[x]) fail(ref.second, fmt::format("part '{}' appears twice in the reference sequence", ref.first));
        used[x] = true;
        a.reference.push_back(x);
      }
      if (a.reference.size() != a.size())
        fail(r, fmt::format("the reference sequence lists {} of the {} parts; it must list every part once", a.reference.size(), a.size()));
      std::vector<std::size_t> pos(a.size());
      for (std::size_t i = 0; i < a.reference.size(); ++i) pos[a.reference[i]] = i;
      for (auto [b, af] : a.physical)
        if (pos[b] > pos[af])
          fail(r, fmt::format("the reference sequence puts '{}' before '{}', against the physical precedence", a.parts[af].id, a.parts[b].id));
    }
    return a;
  }
};

}  // namespace

std::string format_as(const Diagnostic& d) {
  std::string out;
  if (!d.source.empty()) out += d.source + ":";
  if (d.line > 0) out += fmt::format("{}:", d.line);
  if (d.line > 0 && d.column > 0) out += fmt::format("{}:", d.column);
  if (!out.empty()) out += " ";
  return out + d.message;
}

std::string_view to_string(Action a) { return kActionNames[static_cast<std::size_t>(a)]; }

std::optional<Action> parse_action(std::string_view name) {
  const std::string l = lower(name);
  for (std::size_t i = 0; i < kActionCount; ++i)
    if (kActionNames[i] == l) return static_cast<Action>(i);
  return std::nullopt;
}

std::optional<PartIndex> Assembly::find(std::string_view id) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].id == id) return static_cast<PartIndex>(i);
  return std::nullopt;
}

std::vector<std::string> Assembly::colours() const {
  std::vector<std::string> out;
  for (const auto& p : parts)
    if (std::find(out.begin(), out.end(), p.colour) == out.end()) out.push_back(p.colour);
  return out;
}

Expected<Assembly> parse_assembly(std::string_view toml_text, std::string source) {
  // A session file's stored assembly is held to the limit of an assembly file too; and toml++,
  // which recurses on dotted keys and nesting, never sees more than the limits allow.
  if (toml_text.size() > kAssemblyFile.limit) return Diagnostic{source, 0, 0, too_large(kAssemblyFile)};
  if (auto e = check_toml_limits(toml_text, source)) return *e;
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    return Diagnostic{source, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column),
                      std::string(e.description())};
  }
  try {
    return Loader{source}.load(root);
  } catch (const LoadError& e) {
    return Diagnostic{source, e.line, e.column, e.message};
  }
}

Expected<Assembly> load_assembly_file(const std::string& path) {
  auto text = read_input_file(path, kAssemblyFile);
  if (!text) return text.error();
  return parse_assembly(*text, path);
}

std::optional<std::string_view> builtin_assembly_text(std::string_view name) {
  for (const auto& [n, text] : detail::builtin_assemblies())
    if (n == name) return text;
  return std::nullopt;
}

std::vector<std::string> builtin_assembly_names() {
  std::vector<std::string> out;
  for (const auto& [n, text] : detail::builtin_assemblies()) out.emplace_back(n);
  return out;
}

Expected<Assembly> load_assembly(const std::string& spec) {
  std::error_code ec;
  if (std::filesystem::exists(spec, ec)) return load_assembly_file(spec);
  if (auto text = builtin_assembly_text(spec)) return parse_assembly(*text, "builtin:" + spec);
  // An installed heed also finds NAME in share/heed/assemblies (NAME.toml).
  if (auto shipped = installed_data_file("assemblies", spec, ".toml")) return load_assembly_file(*shipped);
  std::string names;
  for (const auto& n : builtin_assembly_names()) names += (names.empty() ? "" : ", ") + n;
  if (auto dir = installed_data_dir())
    return Diagnostic{spec, 0, 0,
                      fmt::format("no such file, not a built-in assembly (built-ins: {}), and not in {}/assemblies",
                                  names, *dir)};
  return Diagnostic{spec, 0, 0, fmt::format("no such file, and not a built-in assembly (built-ins: {})", names)};
}

namespace {
/// A TOML basic string: quotes and backslashes escaped, and every control character (which
/// TOML forbids in strings, all but tab) written as \uXXXX.
std::string toml_quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if ((u < 0x20 && c != '\t') || u == 0x7f) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(u));
    } else {
      out += c;
    }
  }
  return out + "\"";
}
/// A TOML float that reads back as the same double.
std::string toml_number(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

std::string to_toml(const Assembly& a) {
  std::string out;
  out += fmt::format("name = {}\n", toml_quote(a.name));
  if (!a.description.empty()) out += fmt::format("description = {}\n", toml_quote(a.description));
  if (!a.reference.empty()) {  // root keys must precede the first table
    std::vector<std::string> q;
    for (auto i : a.reference) q.push_back(toml_quote(a.parts[i].id));
    out += fmt::format("reference = [{}]\n", fmt::join(q, ", "));
  }
  const Costs& c = a.costs;
  if (c.present) {
    out += "\n[costs]\ndurations = { ";
    for (std::size_t i = 0; i < kActionCount; ++i)
      out += fmt::format("{}{} = {}", i == 0 ? "" : ", ", to_string(static_cast<Action>(i)), toml_number(c.duration[i]));
    out += " }\n";
    out += fmt::format("tool_change = {}\n", toml_number(c.tool_change));
    if (c.speed > 0.0) out += fmt::format("speed = {}\n", toml_number(c.speed));
    out += fmt::format("home = [{}, {}]\n", toml_number(c.home[0]), toml_number(c.home[1]));
    if (c.noise > 0.0) out += fmt::format("noise = {}\n", toml_number(c.noise));
  }
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const Part& p = a.parts[i];
    out += fmt::format("\n[[part]]\nid = {}\ncolour = {}\nname = {}\n", toml_quote(p.id), toml_quote(p.colour), toml_quote(p.name));
    if (c.present && i < c.parts.size()) {
      const PartCost& pc = c.parts[i];
      if (pc.tool != 0) out += fmt::format("tool = {}\n", toml_quote(c.tools[pc.tool]));
      out += fmt::format("feeder = [{}, {}]\n", toml_number(pc.feeder[0]), toml_number(pc.feeder[1]));
      if (pc.failure > 0.0) out += fmt::format("failure = {}\n", toml_number(pc.failure));
    }
    if (p.plural != default_plural(p.name)) out += fmt::format("plural = {}\n", toml_quote(p.plural));
    if (!p.synonyms.empty()) {
      std::vector<std::string> q;
      for (const auto& s : p.synonyms) q.push_back(toml_quote(s));
      out += fmt::format("synonyms = [{}]\n", fmt::join(q, ", "));
    }
    if (p.recipe != default_recipe()) {
      std::vector<std::string> q;
      for (Action act : p.recipe) q.push_back(toml_quote(to_string(act)));
      out += fmt::format("recipe = [{}]\n", fmt::join(q, ", "));
    }
  }
  for (const Group& g : a.groups) {
    std::vector<std::string> q, ids;
    for (const auto& syn : g.synonyms) q.push_back(toml_quote(syn));
    for (auto i : g.parts) ids.push_back(toml_quote(a.parts[i].id));
    out += fmt::format("\n[[group]]\nname = {}\n", toml_quote(g.name));
    if (!q.empty()) out += fmt::format("synonyms = [{}]\n", fmt::join(q, ", "));
    out += fmt::format("parts = [{}]\n", fmt::join(ids, ", "));
  }
  if (!a.physical.empty()) {
    out += "\n[physical]\nprecedence = [\n";
    for (auto [b, af] : a.physical) out += fmt::format("  [{}, {}],\n", toml_quote(a.parts[b].id), toml_quote(a.parts[af].id));
    out += "]\n";
  }
  return out;
}

}  // namespace heed
