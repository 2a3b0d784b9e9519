#pragma once
// One set of JSON keys for one sentence, shared by `heed --json` and `heed translate --json`
// (docs/repl.md lists them).
#include <nlohmann/json.hpp>

#include <string>

#include "grammar/translator.hpp"
#include "heed/assembly.hpp"

namespace heed::repl {

/// "advice", "correction", "question" or "chat".
const char* kind_name(Intent intent);

/// A sentence that was advice (or a correction) and could not be understood or accepted: a
/// failed line (exit status 1, an error on standard error). Questions and talk never fail.
bool failed(const AdviceOutcome& o);

/// The fields of a sentence's outcome: input, ok (accepted as advice), kind, added (pairs of
/// part ids), added_actions, already_known, left_out, predicates, notes, soft, weight,
/// advice_id (when advice was recorded), retracted, understood, ignored, readings, resolved,
/// ambiguous (two readings), and for a failed line error, column (1 when not known) and
/// conflict (a contradiction with earlier advice or the physics).
nlohmann::json outcome_json(const Assembly& a, const std::string& input, const AdviceOutcome& o);

/// The error of a failed line: its message and column (1 when not known).
Diagnostic outcome_error(const AdviceOutcome& o);

/// The keys `heed translate --json` used before these (sentence for input, intent for kind,
/// advice for advice_id, chat: true for talk): kept as aliases for one release.
void add_translate_aliases(nlohmann::json& j);

}  // namespace heed::repl
