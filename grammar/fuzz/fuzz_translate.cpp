// libFuzzer target: any bytes through a Dialogue on Cranfield (advice, questions, corrections,
// references back across lines). Every input must give a translation, an answer or a message,
// never a crash, hang, leak or UB.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "grammar/translator.hpp"

namespace {
const heed::Assembly& cranfield() {
  static const heed::Assembly a = [] {
    auto loaded = heed::load_assembly("cranfield");
    if (!loaded) std::abort();
    return std::move(loaded).value();
  }();
  return a;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const heed::Translator translator(cranfield());
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  heed::KnowledgeBase kb(cranfield());
  heed::Dialogue dialogue(translator);
  // Give a first sentence so that "the other", left-out parts, conflicts, pronouns and
  // corrections are reached.
  (void)heed::give_advice(dialogue, kb, "Start with a yellow block");
  // Lines of the input are sentences applied in order, as in `heed translate`.
  std::size_t start = 0;
  for (int n = 0; n < 8 && start <= text.size(); ++n) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const heed::AdviceOutcome o = heed::give_advice(dialogue, kb, text.substr(start, end - start));
    if (!o.ok() && !o.informational() && (!o.translation.error || o.translation.error->message.empty())) std::abort();
    // Messages are for people: what was expected is a rule's name, never a parser's type.
    // An expectation message starts "expected <rule> at column"; the sentence it quotes comes
    // later, so only the start is checked.
    if (o.translation.error && o.translation.error->message.rfind("expected N5", 0) == 0) std::abort();
    start = end + 1;
  }
  return 0;
}
