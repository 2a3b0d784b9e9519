// heed translate: reads advice sentences from standard input, one per line, applies them in
// order to one knowledge base exactly as the REPL would (no training), and prints one result
// per sentence: readable text, or with --json one JSON object per line.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <istream>
#include <memory>
#include <string>

#include "common.hpp"
#include "heed/input_file.hpp"
#include "grammar/translator.hpp"
#include "heed/bom.hpp"
#include "heed/count_json.hpp"
#include "heed/constraints.hpp"
#include "heed/counting.hpp"
#include "repl/outcome_json.hpp"
#include "repl/questions.hpp"

namespace heed::cli {

namespace {

struct TranslateOptions {
  std::string assembly;
  bool json = false;
};

/// One line's JSON: the REPL's keys (repl/outcome_json.hpp), the answer to a question, the
/// note on talk, the count, and the keys of earlier releases as aliases.
nlohmann::json line_json(const Assembly& a, const std::string& sentence, const AdviceOutcome& o,
                         const SequenceCount& count, const KnowledgeBase& kb_for_answers) {
  nlohmann::json j = repl::outcome_json(a, sentence, o);
  const Translation& t = o.translation;
  if (t.intent == Intent::Question) {
    j["question"] = true;
    const repl::Answer ans = repl::answer(t.question, kb_for_answers);
    j["answer"] = ans.text;
    j["answer_facts"] = ans.json;
  }
  if (t.intent == Intent::Chat) j["note"] = o.text;
  put_count(j, "sequences", count);
  repl::add_translate_aliases(j);
  return j;
}

/// A blank line or a `#` comment: not a sentence (as in the REPL).
bool is_comment(const std::string& line) {
  const auto b = line.find_first_not_of(" \t\r\n");
  return b == std::string::npos || line[b] == '#';
}

int run_translate(const TranslateOptions& opt, Io& io) {
  auto loaded = load_or_report(opt.assembly, io);
  if (!loaded) return 2;
  const Assembly& a = *loaded;
  KnowledgeBase kb(a);
  Dialogue dialogue(a);
  std::string line;
  std::size_t line_no = 0;
  int failures = 0;
  for (LineRead got; (got = read_line(io.in, line)) != LineRead::End;) {
    ++line_no;
    if (got == LineRead::TooLong || got == LineRead::Endless) {  // bounded memory and time
      const std::string why = line_too_long(got == LineRead::Endless);
      if (opt.json) io.out << nlohmann::json{{"input", nullptr}, {"ok", false}, {"error", why}}.dump() << '\n';
      fmt::print(io.err, "<stdin>:{}: {}\n", line_no, why);
      ++failures;
      if (got == LineRead::Endless) break;
      continue;
    }
    if (line_no == 1) strip_bom_in_place(line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (is_comment(line)) {
      if (opt.json) {
        nlohmann::json j = {{"input", line}, {"ok", true}, {"kind", "comment"}};
        put_count(j, "sequences", count_sequences(kb, /*with_physical=*/false));
        repl::add_translate_aliases(j);
        io.out << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
      }
      continue;
    }
    const AdviceOutcome o = give_advice(dialogue, kb, line);
    const SequenceCount count = count_sequences(kb, /*with_physical=*/false);
    if (opt.json) {
      // Invalid UTF-8 in the sentence is replaced in the JSON text, never an exception.
      io.out << line_json(a, line, o, count, kb).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    } else {
      std::string shown = line;  // control characters would garble the terminal
      for (auto& c : shown)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
      std::string text = o.message();
      if (o.translation.intent == Intent::Question) text = repl::answer(o.translation.question, kb).text;
      fmt::print(io.out, "> {}\n{}\n  sequences (advice only): {}\n", shown, text, count.text());
    }
    io.out.flush();
    // As the REPL: a failed line is an error on standard error, and the exit status is 1.
    if (repl::failed(o)) {
      ++failures;
      const Diagnostic d = repl::outcome_error(o);
      fmt::print(io.err, "<stdin>:{}:{}: {}\n", line_no, d.column, d.message);
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

Runner register_translate(CLI::App& app) {
  auto o = std::make_shared<TranslateOptions>();
  add_assembly_option(app, o->assembly);
  app.add_flag("--json", o->json, "Print one JSON object per sentence");
  return [o](Io& io) { return run_translate(*o, io); };
}

}  // namespace heed::cli
