#pragma once
// The Constraint Translator: English advice -> precedence predicates, resolved against the
// knowledge base. The public front of heed_grammar; it includes no Spirit header.
//
//   Translation t = translate("Yellow after red", kb);          // look, do not touch
//   AdviceOutcome o = give_advice(kb, "Start with yellow", 12); // translate and add, atomically
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "heed/constraints.hpp"
#include "heed/diagnostic.hpp"

namespace heed {

namespace grammar {
struct Vocabulary;
}

/// What a sentence means, or why it means nothing.
struct Translation {
  bool ok = false;
  std::vector<Predicate> predicates;  ///< all clauses, in order
  double weight = kDefaultWeight;     ///< kSoftWeight for soft advice
  bool soft = false;                  ///< "preferably", "ideally", "if possible"
  std::vector<PartIndex> left_out;    ///< parts a kind reference left out (ascending)
  std::vector<std::string> notes;     ///< e.g. "adds nothing: ...", "left out plate1 from 'yellow': ..."
  /// When !ok: the message (with the sentence and a caret line under the culprit) and the
  /// 1-based column (0 when it concerns the whole sentence).
  std::optional<Diagnostic> error;
  /// When the sentence contradicts accepted advice (or the physics): the knowledge base's
  /// explanation, naming the earlier advice.
  std::optional<Conflict> conflict;
};

/// Reuses the vocabulary of one assembly across sentences.
class Translator {
 public:
  explicit Translator(const Assembly& assembly);
  ~Translator();
  Translator(const Translator&);
  Translator& operator=(const Translator&);
  /// Never throws for any input bytes; `kb` must be over the same assembly.
  Translation translate(std::string_view sentence, const KnowledgeBase& kb) const;

 private:
  std::shared_ptr<const grammar::Vocabulary> vocabulary_;
};

/// Translates a sentence against the current knowledge base without changing it.
Translation translate(std::string_view sentence, const KnowledgeBase& kb);

/// A sentence translated and (when it means something consistent) added to the knowledge base.
struct AdviceOutcome {
  Translation translation;
  AddResult added;  ///< what the knowledge base did; added.id == 0 when nothing was recorded
  std::vector<std::string> predicates_text;  ///< describe() of each predicate
  std::vector<std::string> left_out_ids;     ///< part ids of translation.left_out
  std::string text;                          ///< see message()
  /// The sentence was understood and accepted (possibly adding nothing, e.g. "in any order").
  bool ok() const { return translation.ok && added.ok; }
  /// The readable result: the predicates (describe()), how many pairwise constraints are new,
  /// left-out parts, notes, soft advice that cannot be met; or the error with its caret line,
  /// or the contradiction with the earlier advice it conflicts with.
  std::string message() const { return text; }
};

/// Translates and adds atomically: all predicates of the sentence or none. A sentence that
/// adds no predicate ("X and Y in any order") is accepted but not recorded.
AdviceOutcome give_advice(KnowledgeBase& kb, std::string_view sentence, std::int64_t episode = -1);
AdviceOutcome give_advice(const Translator& translator, KnowledgeBase& kb, std::string_view sentence,
                          std::int64_t episode = -1);

}  // namespace heed
