// heed info: what an assembly is made of and how many sequences it allows.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>

#include "common.hpp"
#include "heed/constraints.hpp"
#include "heed/count_json.hpp"
#include "heed/costs.hpp"
#include "heed/counting.hpp"
#include "heed/version.hpp"
#include "heed/learn/hyperparameters.hpp"

namespace heed::cli {

namespace {

struct InfoOptions {
  std::string assembly;
  bool json = false;
};

/// The cost model (issue 26, item 20): the figures, each part's tool, feeder and failure rate,
/// and the exact optimum with no advice. Nothing without a [costs] table.
struct CostFacts {
  std::string text;
  nlohmann::json json;
};
CostFacts cost_facts(const Assembly& a) {
  CostFacts f;
  if (!a.costs.present) return f;
  const Costs& c = a.costs;
  std::vector<std::string> durations;
  nlohmann::json jd;
  for (Action act : kAllActions) {
    durations.push_back(fmt::format("{} {:g} s", to_string(act), c.duration[static_cast<std::size_t>(act)]));
    jd[std::string(to_string(act))] = c.duration[static_cast<std::size_t>(act)];
  }
  f.text = fmt::format("\nCosts: {}; tool change {:g} s; travel {:g} m/s from home ({:g}, {:g}); noise {:g}%\n",
                       fmt::join(durations, ", "), c.tool_change, c.speed, c.home[0], c.home[1], 100.0 * c.noise);
  nlohmann::json parts = nlohmann::json::array();
  std::size_t w = 0;
  for (const auto& p : a.parts) w = std::max(w, p.id.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const PartCost& pc = c.parts[i];
    const std::string tool = pc.tool < c.tools.size() && !c.tools[pc.tool].empty() ? c.tools[pc.tool] : "default tool";
    const std::string feeder = fmt::format("feeder ({:g}, {:g})", pc.feeder[0], pc.feeder[1]);
    f.text += fmt::format("  {:<{}}  {:<16}  {:<20}  fails {:g}%\n", a.parts[i].id, w, tool, feeder, 100.0 * pc.failure);
    parts.push_back({{"id", a.parts[i].id}, {"tool", tool}, {"feeder", {pc.feeder[0], pc.feeder[1]}}, {"failure", pc.failure}});
  }
  const KnowledgeBase none(a);
  OptimumOptions o;
  o.weight = learn::Hyperparameters{}.weight;
  const Optimum best = optimal_sequence(CostModel(a), none, o);
  std::vector<std::string_view> ids;
  for (PartIndex t : best.sequence) ids.push_back(a.parts[t].id);
  f.text += best.exact() ? fmt::format("Fastest valid sequence without advice: {:.1f} s: {}\n", best.seconds, fmt::join(ids, ", "))
                         : std::string("Fastest valid sequence: beyond the optimum's work budget\n");
  f.json = {{"durations", jd},          {"tool_change", c.tool_change},
            {"speed", c.speed},         {"home", {c.home[0], c.home[1]}},
            {"noise", c.noise},         {"parts", parts},
            {"optimum_seconds", best.exact() ? nlohmann::json(best.seconds) : nlohmann::json(nullptr)},
            {"optimum_plan", ids}};
  return f;
}

int run_info(const InfoOptions& o, Io& io) {
  auto loaded = load_or_report(o.assembly, io);
  if (!loaded) return 2;
  const Assembly& a = *loaded;
  KnowledgeBase kb(a);
  const SequenceCount count = count_sequences(kb, /*with_physical=*/true);

  if (o.json) {
    nlohmann::json j;
    j["heed"] = {{"version", std::string(kVersion)}, {"commit", std::string(build_commit())}};
    j["name"] = a.name;
    j["description"] = a.description;
    j["source"] = a.source;
    j["parts"] = nlohmann::json::array();
    j["part_details"] = nlohmann::json::array();
    for (const auto& p : a.parts) {
      j["parts"].push_back(p.id);
      nlohmann::json recipe = nlohmann::json::array();
      for (Action act : p.recipe) recipe.push_back(std::string(to_string(act)));
      j["part_details"].push_back({{"id", p.id},
                                   {"colour", p.colour},
                                   {"name", p.name},
                                   {"plural", p.plural},
                                   {"synonyms", p.synonyms},
                                   {"recipe", recipe}});
    }
    j["groups"] = nlohmann::json::array();
    for (const Group& g : a.groups) {
      std::vector<std::string> ids;
      for (auto i : g.parts) ids.push_back(a.parts[i].id);
      j["groups"].push_back({{"name", g.name}, {"synonyms", g.synonyms}, {"parts", ids}});
    }
    j["physical"] = nlohmann::json::array();
    for (auto [b, af] : a.physical) j["physical"].push_back({a.parts[b].id, a.parts[af].id});
    j["reference"] = nlohmann::json::array();
    for (auto i : a.reference) j["reference"].push_back(a.parts[i].id);
    put_count(j, "sequences", count);
    if (a.costs.present) j["costs"] = cost_facts(a).json;
    io.out << j.dump() << '\n';
    return 0;
  }

  fmt::print(io.out, "{} ({})\n", a.name, a.source);
  if (!a.description.empty()) fmt::print(io.out, "{}\n", a.description);
  fmt::print(io.out, "\nParts ({}):\n", a.size());
  std::size_t w = 0;
  for (const auto& p : a.parts) w = std::max(w, p.id.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Part& p = a.parts[i];
    std::string also = p.synonyms.empty() ? "" : fmt::format("  (also {})", fmt::join(p.synonyms, ", "));
    fmt::print(io.out, "  {:>2}  {:<{}}  {} {}{}\n", i + 1, p.id, w, p.colour, p.name, also);
  }
  if (!a.groups.empty()) fmt::print(io.out, "\nCollective names ({}):\n", a.groups.size());
  for (const Group& g : a.groups) {
    std::vector<std::string> ids;
    for (auto i : g.parts) ids.push_back(a.parts[i].id);
    std::string also = g.synonyms.empty() ? "" : fmt::format(" (also {})", fmt::join(g.synonyms, ", "));
    fmt::print(io.out, "  {}{}: {}\n", g.name, also, fmt::join(ids, ", "));
  }
  fmt::print(io.out, "\nPhysical precedence ({} relations):\n", a.physical.size());
  if (a.physical.empty()) fmt::print(io.out, "  none: any order is physically possible\n");
  // A part before (after) every other part is shown once, not as n-1 relations.
  const std::size_t n = a.size();
  std::vector<std::size_t> later_count(n, 0), earlier_count(n, 0);
  for (auto [x, y] : a.physical) {
    ++later_count[x];
    ++earlier_count[y];
  }
  auto is_first = [&](PartIndex x) { return n > 2 && later_count[x] + 1 == n; };
  auto is_last = [&](PartIndex y) { return n > 2 && earlier_count[y] + 1 == n; };
  for (PartIndex b = 0; b < n; ++b) {
    if (is_first(b)) {
      fmt::print(io.out, "  {} before every other part\n", a.parts[b].id);
      continue;
    }
    std::vector<std::string_view> later;
    for (auto [x, y] : a.physical)
      if (x == b && !is_last(y)) later.push_back(a.parts[y].id);
    if (!later.empty()) fmt::print(io.out, "  {} before {}\n", a.parts[b].id, fmt::join(later, ", "));
  }
  for (PartIndex y = 0; y < n; ++y)
    if (is_last(y)) fmt::print(io.out, "  every other part before {}\n", a.parts[y].id);
  if (!a.reference.empty()) {
    std::vector<std::string_view> ids;
    for (auto i : a.reference) ids.push_back(a.parts[i].id);
    fmt::print(io.out, "\nReference sequence: {}\n", fmt::join(ids, ", "));
  }
  fmt::print(io.out, "\nPhysically valid sequences: {}\n", count.text());
  io.out << cost_facts(a).text;
  return 0;
}

}  // namespace

Runner register_info(CLI::App& app) {
  auto o = std::make_shared<InfoOptions>();
  add_assembly_option(app, o->assembly);
  app.add_flag("--json", o->json, "Print one JSON object");
  return [o](Io& io) { return run_info(*o, io); };
}

}  // namespace heed::cli
