#pragma once
// Example advice in the loaded assembly's own words, for :help: not Cranfield's sentences on
// every assembly.
#include <string>
#include <vector>

#include "grammar/translator.hpp"
#include "heed/assembly.hpp"

namespace heed::repl {

/// Three to five example sentences built from the assembly's colours, names and plurals:
/// "The red round pegs before the shaft.", "Start with a yellow faceplate.", "The lever
/// last.", a negated and a soft one. Each is translated on an empty knowledge base and kept
/// only when it is understood and physically possible on this assembly; sentences that
/// constrain something are preferred to ones the physics already implies. Deterministic.
std::vector<std::string> example_sentences(const Assembly& assembly, const Translator& translator);

/// The :help text: how to refer to parts, in the assembly's words, example_sentences(),
/// advice about actions (when the assembly's recipes allow it), and the commands.
std::string help_text(const Assembly& assembly, const Translator& translator);

}  // namespace heed::repl
