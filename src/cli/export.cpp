// heed export --db FILE --json: the advice history and the current greedy plan of a stored
// session, for other tools. --transcript: the advice in force as a replay transcript
// (`episode: sentence`, docs/experiments.md), so that a session can be learned again over
// many seeded runs with heed replay.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <memory>

#include "stored_session.hpp"

namespace heed::cli {

namespace {

struct ExportOptions {
  std::string db;
  bool json = false;
  bool transcript = false;
};

/// The advice in force, in the order given, at the episodes it was given (retracted advice
/// is left out and said so in a comment: a transcript has no retractions).
void print_transcript(const ExportOptions& o, const StoredSession& s, Io& io) {
  const Assembly& a = s.db->assembly();
  fmt::print(io.out, "# The advice of the session {} on {}, as a transcript.\n", o.db, a.name);
  fmt::print(io.out, "# Each line: the training episode at which the sentence was given, a colon, the sentence.\n");
  const auto names = builtin_assembly_names();
  const bool builtin = std::find(names.begin(), names.end(), a.name) != names.end() &&
                       to_toml(*load_assembly(a.name)) == to_toml(a);
  const std::string spec = builtin ? a.name : "FILE.toml (the assembly file this session was made with)";
  fmt::print(io.out, "# Replay with: heed replay FILE --assembly {}\n", spec);
  std::int64_t last = 0;
  for (const auto& adv : s.kb->history()) {
    if (adv.retracted) {
      fmt::print(io.out, "# advice {} was retracted and is left out: {}\n", adv.id, adv.text);
      continue;
    }
    last = std::max(last, adv.episode);  // non-decreasing, as heed replay requires
    fmt::print(io.out, "{}: {}\n", last, adv.text);
  }
}

int run_export(const ExportOptions& o, Io& io) {
  if (o.json == o.transcript) {
    fmt::print(io.err, "heed export: say which form: heed export --db FILE --json, or --transcript\n");
    return 2;
  }
  auto s = read_stored_session(o.db, io, "export");
  if (!s) return 2;
  if (o.transcript) {
    print_transcript(o, *s, io);
    return 0;
  }
  const Assembly& a = s->db->assembly();
  nlohmann::json j;
  j["db"] = o.db;
  j["schema_version"] = s->db->schema_version();
  j["assembly"] = {{"name", a.name}, {"hash", s->db->assembly_hash()}, {"parts", nlohmann::json::array()}};
  for (const auto& p : a.parts) j["assembly"]["parts"].push_back(p.id);
  j["method"] = std::string(learn::to_string(s->db->settings().method));
  j["seed"] = s->db->settings().seed;
  j["created_ms"] = s->db->created_ms();
  j["advice"] = nlohmann::json::array();
  for (const auto& adv : s->kb->history()) {
    nlohmann::json preds = nlohmann::json::array();
    for (const auto& p : adv.predicates) preds.push_back(describe(a, p));
    nlohmann::json free = nlohmann::json::array();  // pairs an answer "either way" called free
    for (auto [x, y] : adv.free) free.push_back(nlohmann::json::array({a.parts[x].id, a.parts[y].id}));
    j["advice"].push_back({{"id", adv.id},
                           {"sentence", adv.text},
                           {"episode", adv.episode},
                           {"unix_ms", adv.unix_ms},
                           {"retracted", adv.retracted},
                           {"soft", adv.soft},
                           {"weight", adv.weight},
                           {"predicates", preds},
                           {"free", free},
                           {"constraints", adv.constraints.size()}});
  }
  nlohmann::json constraints = nlohmann::json::array();
  for (const auto& c : s->kb->constraints()) constraints.push_back(describe(a, c));
  j["constraints"] = constraints;
  const nlohmann::json plan = plan_json(a, s->plan);
  for (auto it = plan.begin(); it != plan.end(); ++it) j[it.key()] = it.value();
  j["episodes"] = s->episodes;
  j["checkpoint"] = s->checkpoint.has_value();
  j["checkpoint_current"] = s->current;
  io.out << j.dump() << '\n';
  return 0;
}

}  // namespace

Runner register_export(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  app.add_option("--db", o->db, "The session database (heed --db FILE writes it)")->required();
  app.add_flag("--json", o->json, "Print one JSON object: advice, plan, actions, violations");
  app.add_flag("--transcript", o->transcript,
               "Print the advice in force as a replay transcript (episode: sentence), for heed replay");
  return [o](Io& io) { return run_export(*o, io); };
}

}  // namespace heed::cli
