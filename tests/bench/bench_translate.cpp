// Sentences per second through the Constraint Translator (Cranfield): parsing, resolution
// against the knowledge base, and the atomic add.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "grammar/translator.hpp"

namespace {

const heed::Assembly& cranfield() {
  static const heed::Assembly a = std::move(heed::load_assembly("cranfield")).value();
  return a;
}

const std::vector<std::string> kParticipant5 = {
    "Start with yellow",   "Yellow after red",     "Blue before yellow", "White before yellow",
    "Green before yellow", "Purple before yellow", "Green after blue",   "Purple after white"};

/// translate() of one sentence against an empty knowledge base.
void BM_TranslateOneSentence(benchmark::State& state) {
  const heed::Translator tr(cranfield());
  const heed::KnowledgeBase kb(cranfield());
  const std::string s = "Place all red, blue and white objects before the green, purple and yellow block";
  for (auto _ : state) benchmark::DoNotOptimize(tr.translate(s, kb));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TranslateOneSentence);

/// The whole participant 5 dialogue through give_advice(), on a fresh knowledge base each time.
void BM_GiveAdviceDialogue(benchmark::State& state) {
  const heed::Translator tr(cranfield());
  for (auto _ : state) {
    heed::KnowledgeBase kb(cranfield());
    for (const auto& s : kParticipant5) benchmark::DoNotOptimize(heed::give_advice(tr, kb, s));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kParticipant5.size()));
}
BENCHMARK(BM_GiveAdviceDialogue);

/// An unknown word: the error path with suggestions.
void BM_TranslateUnknownWord(benchmark::State& state) {
  const heed::Translator tr(cranfield());
  const heed::KnowledgeBase kb(cranfield());
  for (auto _ : state) benchmark::DoNotOptimize(tr.translate("Green before purpel", kb));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TranslateUnknownWord);

}  // namespace

BENCHMARK_MAIN();
