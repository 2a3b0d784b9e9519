#include "repl/outcome_json.hpp"

namespace heed::repl {

const char* kind_name(Intent intent) {
  switch (intent) {
    case Intent::Question: return "question";
    case Intent::Correction: return "correction";
    case Intent::Chat: return "chat";
    default: return "advice";
  }
}

bool failed(const AdviceOutcome& o) { return !o.ok() && !o.informational(); }

Diagnostic outcome_error(const AdviceOutcome& o) {
  Diagnostic d;
  if (o.translation.error) d = *o.translation.error;
  else d.message = o.message();
  if (d.message.empty()) d.message = "not understood";
  if (d.column <= 0) d.column = 1;
  return d;
}

nlohmann::json outcome_json(const Assembly& a, const std::string& input, const AdviceOutcome& o) {
  const Translation& t = o.translation;
  nlohmann::json j;
  j["input"] = input;
  j["ok"] = o.ok();
  j["kind"] = kind_name(t.intent);
  nlohmann::json added = nlohmann::json::array(), actions = nlohmann::json::array();
  if (o.ok()) {
    for (const auto& c : o.added.added) {
      if (c.level == Constraint::Level::Part)
        added.push_back({a.parts[c.before].id, a.parts[c.after].id});
      else
        actions.push_back({a.parts[c.part].id, std::string(to_string(c.p)), std::string(to_string(c.q))});
    }
    // The pairs the advice repeats, as `added` lists the new ones (docs/repl.md).
    nlohmann::json known = nlohmann::json::array();
    for (const auto& c : o.added.duplicates)
      if (c.level == Constraint::Level::Part) known.push_back({a.parts[c.before].id, a.parts[c.after].id});
      else known.push_back({a.parts[c.part].id, std::string(to_string(c.p)), std::string(to_string(c.q))});
    j["already_known"] = std::move(known);
  }
  j["added"] = std::move(added);
  j["added_actions"] = std::move(actions);
  j["left_out"] = o.left_out_ids;
  j["predicates"] = o.predicates_text;
  j["notes"] = o.ok() ? o.notes : t.notes;
  j["soft"] = t.soft;
  j["weight"] = t.weight;
  if (o.ok() && o.added.id != 0) j["advice_id"] = o.added.id;
  j["retracted"] = o.retracted;
  if (o.ok() && !t.echo.empty()) j["understood"] = t.echo;
  j["ignored"] = t.ignored;
  j["readings"] = t.readings;
  j["resolved"] = t.resolved;
  if (!t.readings_to_pick.empty()) {
    j["ambiguous"] = nlohmann::json::array();
    for (const auto& r : t.readings_to_pick) j["ambiguous"].push_back(r.echo);
  }
  if (failed(o)) {
    const Diagnostic d = outcome_error(o);
    j["error"] = d.message;
    j["column"] = d.column;
    if (t.conflict) j["conflict"] = t.conflict->message;
  }
  return j;
}

void add_translate_aliases(nlohmann::json& j) {
  if (j.contains("input")) j["sentence"] = j["input"];
  if (j.contains("kind")) j["intent"] = j["kind"];
  if (j.contains("advice_id")) j["advice"] = j["advice_id"];
  if (j.value("kind", "") == "chat") j["chat"] = true;
}

}  // namespace heed::repl
