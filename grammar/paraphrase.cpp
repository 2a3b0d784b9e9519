// Plain English for what the Translator understood (Attempto's paraphrase, for a worker):
// "both blue square pegs before the green spacer; the white shaft first".
#include <fmt/format.h>

#include <map>
#include <string>
#include <vector>

#include "grammar/translator.hpp"

namespace heed {

namespace {

std::string plural_of(const std::string& name) {
  auto ends = [&](std::string_view suf) { return name.size() >= suf.size() && name.ends_with(suf); };
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh")) return name + "es";
  if (ends("y") && name.size() >= 2 && std::string_view("aeiou").find(name[name.size() - 2]) == std::string::npos)
    return name.substr(0, name.size() - 1) + "ies";
  return name + "s";
}

constexpr const char* kNumberWords[] = {"no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"};

std::string count_word(std::size_t n) { return n < std::size(kNumberWords) ? kNumberWords[n] : std::to_string(n); }

}  // namespace

std::string name_parts(const Assembly& a, const PartSet& parts) {
  if (parts.empty()) return "nothing";
  const PartSet all = a.all();
  if (parts == all) return "every part";
  // Group by kind (colour and name), in declaration order.
  std::vector<std::pair<std::string, std::string>> kinds;
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> of_kind, chosen;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto key = std::make_pair(a.parts[i].colour, a.parts[i].name);
    if (!of_kind.count(key)) kinds.push_back(key);
    of_kind[key].push_back(i);
    if (parts.contains(i)) chosen[key].push_back(i);
  }
  std::vector<std::string> phrases;
  for (const auto& key : kinds) {
    const auto it = chosen.find(key);
    if (it == chosen.end()) continue;
    const auto& mine = it->second;
    const std::size_t total = of_kind[key].size();
    const std::string words = key.first + " " + key.second;
    const Part& part = a.parts[mine.front()];
    const std::string plural = part.plural.empty() ? plural_of(key.second) : part.plural;
    if (total == 1) {
      phrases.push_back("the " + words);
    } else if (mine.size() == total) {
      phrases.push_back(total == 2 ? "both " + key.first + " " + plural
                                   : fmt::format("all {} {} {}", count_word(total), key.first, plural));
    } else if (mine.size() == 1) {
      phrases.push_back(fmt::format("one {} ({})", words, part.id));
    } else {
      std::vector<std::string> ids;
      for (auto i : mine) ids.push_back(a.parts[i].id);
      phrases.push_back(fmt::format("{} {} {} ({})", count_word(mine.size()), key.first, plural, fmt::join(ids, ", ")));
    }
  }
  // A long list is clearer as "every part except ...".
  const PartSet rest = all - parts;
  if (phrases.size() > 3 && rest.size() < parts.size()) return "every part except " + name_parts(a, rest);
  std::string out;
  for (std::size_t i = 0; i < phrases.size(); ++i) {
    if (i > 0) out += i + 1 == phrases.size() ? " and " : ", ";
    out += phrases[i];
  }
  return out;
}

std::string paraphrase(const Assembly& a, const std::vector<Predicate>& preds, bool soft) {
  const PartSet all = a.all();
  std::vector<std::string> out;
  for (const auto& p : preds) {
    std::string s = std::visit(
        [&](const auto& x) -> std::string {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, Before>) {
            return name_parts(a, PartSet{}.with(x.a)) + " before " + name_parts(a, PartSet{}.with(x.b));
          } else if constexpr (std::is_same_v<T, First>) {
            return name_parts(a, PartSet{}.with(x.x)) + " first";
          } else if constexpr (std::is_same_v<T, Last>) {
            return name_parts(a, PartSet{}.with(x.x)) + " last";
          } else if constexpr (std::is_same_v<T, SetBefore>) {
            if ((x.earlier | x.later) == all && (x.earlier & x.later).empty()) {
              if (x.earlier.size() <= x.later.size()) return name_parts(a, x.earlier) + " first";
              return name_parts(a, x.later) + " last";
            }
            return name_parts(a, x.earlier) + " before " + name_parts(a, x.later);
          } else {
            return fmt::format("{} before {} for {}", to_string(x.p), to_string(x.q), name_parts(a, x.parts));
          }
        },
        p);
    out.push_back(std::move(s));
  }
  if (out.empty()) return "nothing new: no order between parts";
  return (soft ? "preferably " : "") + fmt::format("{}", fmt::join(out, "; "));
}

}  // namespace heed
