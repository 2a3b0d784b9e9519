// heed translate: reads advice sentences from standard input, one per line, applies them in
// order to one knowledge base exactly as the REPL would (no training), and prints one result
// per sentence: readable text, or with --json one JSON object per line.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <istream>
#include <memory>
#include <string>

#include "common.hpp"
#include "grammar/translator.hpp"
#include "heed/bom.hpp"
#include "heed/count_json.hpp"
#include "heed/constraints.hpp"
#include "heed/counting.hpp"
#include "repl/questions.hpp"

namespace heed::cli {

namespace {

struct TranslateOptions {
  std::string assembly;
  bool json = false;
};

nlohmann::json outcome_json(const Assembly& a, const std::string& sentence, const AdviceOutcome& o,
                            const SequenceCount& count, const KnowledgeBase& kb_for_answers) {
  nlohmann::json j;
  const Translation& t = o.translation;
  j["sentence"] = sentence;
  j["ok"] = o.ok();
  j["intent"] = t.intent == Intent::Advice       ? "advice"
                : t.intent == Intent::Question   ? "question"
                : t.intent == Intent::Correction ? "correction"
                                                 : "chat";
  if (t.intent == Intent::Question) {
    j["question"] = true;
    const repl::Answer ans = repl::answer(t.question, kb_for_answers);
    j["answer"] = ans.text;
    j["answer_facts"] = ans.json;
  }
  j["added"] = nlohmann::json::array();
  j["added_actions"] = nlohmann::json::array();
  if (o.ok()) {
    for (const auto& c : o.added.added) {
      if (c.level == Constraint::Level::Part)
        j["added"].push_back({a.parts[c.before].id, a.parts[c.after].id});
      else
        j["added_actions"].push_back(
            {a.parts[c.part].id, std::string(to_string(c.p)), std::string(to_string(c.q))});
    }
  }
  j["left_out"] = o.left_out_ids;
  j["predicates"] = o.predicates_text;
  j["notes"] = o.ok() ? o.notes : t.notes;
  j["soft"] = o.translation.soft;
  j["weight"] = o.translation.weight;
  if (o.ok() && o.added.id != 0) j["advice"] = o.added.id;
  j["retracted"] = o.retracted;
  if (o.ok() && !t.echo.empty()) j["understood"] = t.echo;
  j["ignored"] = t.ignored;
  j["readings"] = t.readings;
  j["resolved"] = t.resolved;
  if (!t.readings_to_pick.empty()) {
    j["ambiguous"] = nlohmann::json::array();
    for (const auto& r : t.readings_to_pick) j["ambiguous"].push_back(r.echo);
  }
  put_count(j, "sequences", count);
  if (t.intent == Intent::Chat) {
    j["chat"] = true;
    j["note"] = o.text;
  } else if (!o.ok() && t.intent != Intent::Question) {
    const Diagnostic* d = o.translation.error ? &*o.translation.error : nullptr;
    j["error"] = d ? d->message : o.message();
    if (d && d->column > 0) j["column"] = d->column;
    if (o.translation.conflict) j["conflict"] = o.translation.conflict->message;
  }
  return j;
}

int run_translate(const TranslateOptions& opt, Io& io) {
  auto loaded = load_or_report(opt.assembly, io);
  if (!loaded) return 2;
  const Assembly& a = *loaded;
  KnowledgeBase kb(a);
  Dialogue dialogue(a);
  std::string line;
  for (bool first = true; std::getline(io.in, line); first = false) {
    if (first) strip_bom_in_place(line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const AdviceOutcome o = give_advice(dialogue, kb, line);
    const SequenceCount count = count_sequences(kb, /*with_physical=*/false);
    if (opt.json) {
      // Invalid UTF-8 in the sentence is replaced in the JSON text, never an exception.
      io.out << outcome_json(a, line, o, count, kb).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    } else {
      std::string shown = line;  // control characters would garble the terminal
      for (auto& c : shown)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
      std::string text = o.message();
      if (o.translation.intent == Intent::Question) text = repl::answer(o.translation.question, kb).text;
      fmt::print(io.out, "> {}\n{}\n  sequences (advice only): {}\n", shown, text, count.text());
    }
  }
  return 0;
}

}  // namespace

Runner register_translate(CLI::App& app) {
  auto o = std::make_shared<TranslateOptions>();
  add_assembly_option(app, o->assembly);
  app.add_flag("--json", o->json, "Print one JSON object per sentence");
  return [o](Io& io) { return run_translate(*o, io); };
}

}  // namespace heed::cli
