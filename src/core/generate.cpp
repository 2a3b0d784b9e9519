#include "heed/generate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>
#include <random>

namespace heed {

namespace {
constexpr std::array<std::string_view, 16> kColours = {"red",    "blue",  "green", "yellow", "white", "black",
                                                       "purple", "orange", "pink", "grey",   "brown", "cyan",
                                                       "silver", "gold",  "violet", "teal"};
constexpr std::array<std::string_view, 12> kNames = {"peg",     "plate", "shaft",  "gear",    "bolt",   "washer",
                                                     "bracket", "spring", "bearing", "housing", "cover", "pin"};

// A portable uniform integer in [0, n): std::uniform_int_distribution differs between
// standard libraries, and the same seed must give the same file everywhere.
std::size_t below(std::mt19937_64& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }
}  // namespace

Expected<Assembly> generate_assembly(const GenerateOptions& opt) {
  if (opt.parts < 1 || opt.parts > kMaxParts)
    return Diagnostic{"", 0, 0, fmt::format("--parts must be between 1 and {}, not {}", kMaxParts, opt.parts)};
  // Kinds are distinct (colour, name) pairs; beyond them, parts of one kind are numbered.
  constexpr std::size_t kMaxKinds = kColours.size() * kNames.size();
  static_assert(kMaxKinds == kMaxGeneratedKinds);
  const std::size_t max_kinds = std::min(opt.parts, kMaxKinds);
  if (opt.kinds < 1 || opt.kinds > max_kinds)
    return Diagnostic{"", 0, 0,
                      opt.parts <= kMaxKinds
                          ? fmt::format("--kinds must be between 1 and {} (no more kinds than the {} part{}), not {}",
                                        max_kinds, opt.parts, opt.parts == 1 ? "" : "s", opt.kinds)
                          : fmt::format("--kinds must be between 1 and {} (the distinct colour and name pairs), not {}",
                                        max_kinds, opt.kinds)};
  if (!(opt.relations_per_part >= 0.0) || opt.relations_per_part > 16.0)
    return Diagnostic{"", 0, 0, fmt::format("--relations must be between 0 and 16, not {}", opt.relations_per_part)};

  std::mt19937_64 rng(opt.seed);
  Assembly a;
  a.name = fmt::format("generated-{}-{}-{}", opt.parts, opt.kinds, opt.seed);
  a.description = fmt::format("Random assembly: {} parts of {} kinds, seed {}", opt.parts, opt.kinds, opt.seed);
  a.source = a.name;
  // Kinds: distinct (colour, name) pairs, colours varying fastest so that colours alone
  // already tell most kinds apart.
  std::vector<std::pair<std::string_view, std::string_view>> kinds;
  for (std::size_t k = 0; k < opt.kinds; ++k)
    kinds.emplace_back(kColours[k % kColours.size()], kNames[(k / kColours.size() + k) % kNames.size()]);
  // Parts per kind: round robin, so every kind has at least one part.
  std::vector<std::size_t> count(opt.kinds, 0);
  for (std::size_t i = 0; i < opt.parts; ++i) {
    const std::size_t k = i < opt.kinds ? i : below(rng, opt.kinds);
    ++count[k];
  }
  for (std::size_t k = 0; k < opt.kinds; ++k) {
    for (std::size_t j = 1; j <= count[k]; ++j) {
      Part p;
      p.colour = std::string(kinds[k].first);
      p.name = std::string(kinds[k].second);
      p.plural = p.name + (p.name.ends_with("sh") ? "es" : "s");
      std::string base = fmt::format("{}_{}", p.colour, p.name);
      p.id = count[k] > 1 ? fmt::format("{}{}", base, j) : base;
      p.recipe = default_recipe();
      a.parts.push_back(std::move(p));
    }
  }
  // A random hidden build order; each relation goes from earlier to later in it, so the
  // relation is acyclic by construction. The build order is also the reference sequence.
  std::vector<PartIndex> order(opt.parts);
  std::iota(order.begin(), order.end(), PartIndex{0});
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[below(rng, i)]);
  const auto target = static_cast<std::size_t>(opt.relations_per_part * static_cast<double>(opt.parts) + 0.5);
  std::vector<std::vector<bool>> has(opt.parts, std::vector<bool>(opt.parts, false));
  const std::size_t max_pairs = opt.parts * (opt.parts - 1) / 2;
  for (std::size_t added = 0, tries = 0; added < std::min(target, max_pairs) && tries < 100 * (target + 1); ++tries) {
    std::size_t i = below(rng, opt.parts), j = below(rng, opt.parts);
    if (i == j) continue;
    if (i > j) std::swap(i, j);
    // favour nearby positions: parts rest on what was built shortly before them
    if (j - i > 1 + opt.parts / 4 && below(rng, 4) != 0) continue;
    const PartIndex b = order[i], af = order[j];
    if (has[b][af]) continue;
    has[b][af] = true;
    a.physical.push_back({b, af});
    ++added;
  }
  a.reference = order;
  if (opt.costs) {
    std::mt19937_64 crng(opt.seed ^ 0x636f737473ULL);
    Costs& c = a.costs;
    c.present = true;
    c.duration = {1.2, 2.0, 1.5, 2.5, 0.6};
    c.tool_change = 6.0;
    c.speed = 0.5;
    c.tools = {"", "tool_a", "tool_b", "tool_c"};
    std::vector<PartCost> kind_cost(opt.kinds);
    for (auto& kc : kind_cost) {
      kc.tool = static_cast<std::uint16_t>(1 + below(crng, 3));
      kc.feeder = {static_cast<double>(below(crng, 21)) / 10.0 - 1.0, static_cast<double>(below(crng, 21)) / 10.0 - 1.0};
      kc.failure = below(crng, 4) == 0 ? 0.1 : 0.0;
    }
    // Parts were made kind by kind, count[k] of each.
    for (std::size_t k = 0; k < opt.kinds; ++k)
      for (std::size_t j = 0; j < count[k]; ++j) c.parts.push_back(kind_cost[k]);
  }
  return a;
}

Expected<std::vector<Constraint>> generate_advice(const Assembly& assembly, const AdviceOptions& opt) {
  const std::size_t n = assembly.size();
  if (n == 0 || assembly.reference.size() != n)
    return Diagnostic{assembly.source, 0, 0,
                      fmt::format("{} has no reference order naming every part to draw advice from", assembly.name)};
  if (!(opt.per_part >= 0.0) || opt.per_part > 64.0) return Diagnostic{"--advice", 0, 0, "must be between 0 and 64 per part"};
  if (!(opt.weight > 0.0)) return Diagnostic{"--weight", 0, 0, "must be positive"};
  const auto& order = assembly.reference;
  const std::size_t max_pairs = n * (n - 1) / 2;
  const std::size_t target = std::min(max_pairs, static_cast<std::size_t>(opt.per_part * static_cast<double>(n) + 0.5));
  std::mt19937_64 rng(opt.seed ^ 0x5bd1e9955bd1e995ULL);
  std::vector<std::vector<bool>> has(n, std::vector<bool>(n, false));
  std::vector<Constraint> out;
  auto add = [&](std::size_t i, std::size_t j) {
    if (has[i][j]) return;
    has[i][j] = true;
    Constraint c;
    c.before = order[i];
    c.after = order[j];
    c.weight = opt.weight;
    out.push_back(c);
  };
  for (std::size_t tries = 0; out.size() < target && tries < 64 * (target + 1); ++tries) {
    const std::size_t i = below(rng, n - 1);
    // span 1 + (trailing zeros of a random word): 1 with probability 1/2, 2 with 1/4, ...
    const std::size_t span = 1 + static_cast<std::size_t>(std::countr_zero(rng() | (std::uint64_t{1} << 63)));
    add(i, std::min(n - 1, i + span));
  }
  // Dense requests (near every pair) that random spans cannot fill: the remaining pairs in order.
  for (std::size_t i = 0; i + 1 < n && out.size() < target; ++i)
    for (std::size_t j = i + 1; j < n && out.size() < target; ++j) add(i, j);
  return out;
}

}  // namespace heed
