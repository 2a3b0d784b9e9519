#pragma once
// The reference semantics, apart from the grammar (as calc9 keeps its compiler apart from its
// parser): resolves the syntax tree of one sentence against the knowledge base and the
// dialogue so far (which parts "a yellow block", "the other red peg", "it", "the top plate"
// mean now) and produces the predicates. Plain C++, no Spirit.
#include <optional>
#include <string>
#include <vector>

#include "ast.hpp"
#include "front.hpp"
#include "grammar/translator.hpp"

namespace heed::grammar {

/// A semantic error: where (offsets in the normalised text) and what.
struct Failure {
  std::size_t begin = 0, end = 0;
  std::string message;
  std::optional<Conflict> conflict;
};

/// What one sentence means.
struct Resolution {
  std::vector<Predicate> predicates;
  PartSet left_out;
  std::vector<std::string> notes;
  std::vector<std::string> resolved;  ///< "'it' = the white shaft"
  PartSet singled;                    ///< parts a single reference bound
  DialogueContext context;            ///< the dialogue after this sentence
  /// A pronoun that could mean either of two things: the other reading's context choice.
  std::optional<std::size_t> ambiguous_pronoun;
};

/// Resolves `sentence`; throws Failure. `pick` chooses among equally good antecedents of an
/// ambiguous pronoun (0 or 1). `earlier_singled`, when given, replaces replaying the active
/// advice to find the parts single references bound before.
Resolution resolve(const Vocabulary& vocabulary, const Normalised& normalised, const ast::Sentence& sentence,
                   const KnowledgeBase& kb, const DialogueContext& context, std::size_t pick = 0,
                   const PartSet* earlier_singled = nullptr);

}  // namespace heed::grammar
