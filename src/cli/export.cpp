// heed export --db FILE --json: the advice history and the current greedy plan of a stored
// session, for other tools.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>

#include "stored_session.hpp"

namespace heed::cli {

namespace {

struct ExportOptions {
  std::string db;
  bool json = false;
};

int run_export(const ExportOptions& o, Io& io) {
  if (!o.json) {
    fmt::print(io.err, "heed export: only --json is supported: heed export --db FILE --json\n");
    return 2;
  }
  auto s = read_stored_session(o.db, io, "export");
  if (!s) return 2;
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
    j["advice"].push_back({{"id", adv.id},
                           {"sentence", adv.text},
                           {"episode", adv.episode},
                           {"unix_ms", adv.unix_ms},
                           {"retracted", adv.retracted},
                           {"soft", adv.soft},
                           {"weight", adv.weight},
                           {"predicates", preds},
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
  app.add_flag("--json", o->json, "Print one JSON object: advice, plan, actions, violations (required)");
  return [o](Io& io) { return run_export(*o, io); };
}

}  // namespace heed::cli
