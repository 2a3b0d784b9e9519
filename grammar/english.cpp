// The English lexicon: look-ups in the generated tables and WordNet's morphology.
#include "english.hpp"

#include <algorithm>
#include <array>

namespace heed::grammar::english {

namespace {

std::string_view nth(const char* blob, const std::uint32_t* offsets, std::size_t i) {
  return std::string_view(blob + offsets[i], offsets[i + 1] - offsets[i] - 1);
}

/// The index of `word` among the sorted words of a blob, or `count` when absent.
std::size_t index_of(const char* blob, const std::uint32_t* offsets, std::size_t count, std::string_view word) {
  std::size_t lo = 0, hi = count;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (nth(blob, offsets, mid) < word) lo = mid + 1;
    else hi = mid;
  }
  return lo < count && nth(blob, offsets, lo) == word ? lo : count;
}

std::uint8_t lookup(std::string_view word) {
  const std::size_t i = index_of(detail::kWords, detail::kWordOffsets, detail::kWordCount, word);
  return i == detail::kWordCount ? 0 : detail::kWordFlags[i];
}

struct Rule {
  std::string_view suffix, ending;
};

/// WordNet's detachment rules (morph.c), by part of speech.
constexpr std::array<Rule, 8> kNounRules{{{"s", ""}, {"ses", "s"}, {"xes", "x"}, {"zes", "z"}, {"ches", "ch"},
                                          {"shes", "sh"}, {"men", "man"}, {"ies", "y"}}};
constexpr std::array<Rule, 8> kVerbRules{{{"s", ""}, {"ies", "y"}, {"es", "e"}, {"es", ""}, {"ed", "e"},
                                          {"ed", ""}, {"ing", "e"}, {"ing", ""}}};
constexpr std::array<Rule, 4> kAdjectiveRules{{{"er", ""}, {"est", ""}, {"er", "e"}, {"est", "e"}}};

template <std::size_t N>
void detach(std::string_view word, const std::array<Rule, N>& rules, Flag pos, std::vector<std::string>& out) {
  for (const Rule& r : rules) {
    if (word.size() <= r.suffix.size() || !word.ends_with(r.suffix)) continue;
    std::string base(word.substr(0, word.size() - r.suffix.size()));
    base += r.ending;
    std::uint8_t f = lookup(base);
    // A doubled final consonant ("fitted", "snapping") is undone too.
    if (!(f & pos) && r.ending.empty() && base.size() >= 3 && base[base.size() - 1] == base[base.size() - 2] &&
        (r.suffix == "ed" || r.suffix == "ing")) {
      base.pop_back();
      f = lookup(base);
    }
    if ((f & pos) && std::find(out.begin(), out.end(), base) == out.end()) out.push_back(base);
  }
}

}  // namespace

std::uint8_t flags_of(std::string_view word) { return lookup(word); }

std::vector<std::string> bases(std::string_view word, Flag pos) {
  std::vector<std::string> out;
  if (lookup(word) & pos) out.emplace_back(word);
  // The irregular forms: a form may be listed once per part of speech ("saw" as a verb and a noun).
  std::size_t lo = 0, hi = detail::kIrregularCount;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (nth(detail::kForms, detail::kFormOffsets, mid) < word) lo = mid + 1;
    else hi = mid;
  }
  for (std::size_t i = lo; i < detail::kIrregularCount && nth(detail::kForms, detail::kFormOffsets, i) == word; ++i) {
    const std::string_view base = nth(detail::kBases, detail::kBaseOffsets, i);
    if (detail::kFormPos[i] == pos && std::find(out.begin(), out.end(), base) == out.end()) out.emplace_back(base);
  }
  if (pos == kNoun) detach(word, kNounRules, pos, out);
  if (pos == kVerb) detach(word, kVerbRules, pos, out);
  if (pos == kAdjective) detach(word, kAdjectiveRules, pos, out);
  return out;
}

std::uint8_t classify(std::string_view word) {
  std::uint8_t flags = flags_of(word);
  // A listed word keeps its own frequency: "mater" is a rare noun, not a common "mat" + "er".
  const std::uint8_t inherited = flags == 0 ? (kColour | kCommon) : kColour;
  for (Flag pos : {kNoun, kVerb, kAdjective, kAdverb}) {
    if (flags & pos) continue;
    for (const auto& b : bases(word, pos)) {
      const std::uint8_t f = flags_of(b);
      // A noun's plural names a thing as its singular does ("packets").
      const std::uint8_t thing = pos == kNoun ? kThing : 0;
      flags = static_cast<std::uint8_t>(flags | (f & (pos | inherited | thing)));
    }
  }
  return flags;
}

std::size_t size() { return detail::kWordCount; }

}  // namespace heed::grammar::english
