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

/// A control character as the REPL's translator calls one (and refuses in a line): C0, DEL
/// and C1 (U+0000 to U+001F, U+007F, U+0080 to U+009F).
/// "an" before a word spelled with a vowel first ("an oak", "an orange"), else "a": the
/// article of the examples Heed suggests (spelling, not sound: "a uniform" would be missed).
inline std::string_view indefinite_article(std::string_view word) {
  return !word.empty() && std::string_view("aeioAEIO").find(word.front()) != std::string_view::npos ? "an" : "a";
}
inline bool is_control_character(char32_t c) { return c < 0x20 || c == 0x7F || (c >= 0x80 && c < 0xA0); }
/// What a terminal or a reader of a log would not see as written: a control character as
/// above, the invisible characters the translator refuses (U+200B to U+200D, U+2060, U+FEFF),
/// the line and paragraph separators (U+2028, U+2029) and the bidirectional controls
/// (U+061C, U+200E, U+200F, U+202A to U+202E, U+2066 to U+2069), which reorder what follows.
bool is_unprintable(char32_t c);
/// `text` for a terminal or a log line: every unprintable code point as \xNN (below U+0100)
/// or \u{NNNN}, every byte that is not UTF-8 as \xNN; at most `max_bytes` of `text` are
/// shown (cut at a code point), then "…".
std::string escape_unprintable(std::string_view text, std::size_t max_bytes);
}  // namespace grammar

/// What the Translator remembers of a dialogue between sentences (one per session): the
/// parts and relation of the previous accepted line, for "it", "them", "the same goes for X"
/// and "next, X", and the instance adjectives bound so far ("the top plate" is plate2).
struct DialogueContext {
  struct Mention {
    PartSet parts;
    bool subject = false;  ///< the part being placed, not the one it is placed relative to
    std::string words;     ///< as the worker said it
  };
  enum class Shape : std::uint8_t { None, Before, After, First, Last };
  std::vector<Mention> mentions;  ///< in the order they were said
  bool has_tail = false;
  PartSet tail;  ///< what the line ends with: "next, X" puts X after it
  Shape shape = Shape::None;  ///< the line's relation: subject before/after `other`, first, last
  PartSet subject, other;
  struct Binding {
    std::string adjective;
    PartSet kind;
    PartIndex part = 0;
  };
  std::vector<Binding> adjectives;
  /// The context before the previous line: "no, I meant X" says that line again.
  std::shared_ptr<const DialogueContext> previous;
  /// The line before was refused: "no, I meant X" would correct it, not older advice.
  bool after_refusal = false;
};

/// A question about the advice so far ("how many sequences are left?", "why is the spacer
/// before the lever?"): answered, never taken as advice (heed/questions.hpp answers it).
struct Question {
  enum class Kind : std::uint8_t { Count, Plan, First, Last, After, Before, Why, Free, Judge, General };
  Kind kind = Kind::General;
  std::vector<PartIndex> a, b;  ///< the parts it asks about
};

/// What a sentence is: advice, a question, a correction of earlier advice, or talk.
enum class Intent : std::uint8_t { Advice, Question, Correction, Chat };

/// What a sentence means, or why it means nothing.
struct Translation {
  Intent intent = Intent::Advice;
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
  std::vector<std::string> ignored;   ///< words skipped as carrying no ordering meaning
  std::vector<std::string> readings;  ///< "read 'purpel' as 'purple'"
  std::vector<std::string> resolved;  ///< "'it' = the white shaft"
  std::string echo;                   ///< what was understood, in plain English
  Question question;                  ///< when intent == Question
  std::vector<AdviceId> retract;      ///< when intent == Correction: advice it takes back (then adds predicates)
  /// When a correction says earlier advice anew ("no, I meant the square pegs"): that advice
  /// as it now reads, recorded as the new advice's text.
  std::string restated;
  /// Two readings that mean different things: the caller lets the user pick, or refuses.
  std::vector<Translation> readings_to_pick;
  DialogueContext context;            ///< the dialogue after this sentence, if it is accepted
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
  /// The same in a dialogue: pronouns and follow-ups resolve against `context`, and
  /// questions and corrections are recognised.
  Translation translate(std::string_view sentence, const KnowledgeBase& kb, const DialogueContext& context) const;
  const grammar::Vocabulary& vocabulary() const { return *vocabulary_; }
  /// Every single word the grammar reads on this assembly (the lexicon's words, their
  /// inflections and spellings, and the assembly's colours and names), sorted: what Tab
  /// completion offers.
  const std::vector<std::string>& known_words() const;

 private:
  std::shared_ptr<const grammar::Vocabulary> vocabulary_;
};

/// Translates a sentence against the current knowledge base without changing it.
Translation translate(std::string_view sentence, const KnowledgeBase& kb);

/// The Translator and the context of one dialogue: what heed translate and the REPL hold.
class Dialogue {
 public:
  explicit Dialogue(const Assembly& assembly) : translator_(assembly) {}
  /// Shares the translator's vocabulary (built once per assembly).
  explicit Dialogue(const Translator& translator) : translator_(translator) {}
  /// Reads a sentence against the knowledge base and the dialogue so far (changes nothing).
  Translation understand(std::string_view sentence, const KnowledgeBase& kb) const {
    return translator_.translate(sentence, kb, context_);
  }
  /// The caller applied `t` (advice recorded, correction carried out): remember it.
  void accepted(const Translation& t) {
    auto before = std::make_shared<DialogueContext>(context_);
    before->previous.reset();  // one line back is enough
    context_ = t.context;
    context_.previous = std::move(before);
  }
  /// A line that was not understood: "it" and "next" cannot refer past it, so they refer to
  /// nothing until a line is accepted again (the instance adjectives stay bound).
  void refused() {
    DialogueContext kept;
    kept.adjectives = context_.adjectives;
    kept.after_refusal = true;
    context_ = std::move(kept);
  }
  const Translator& translator() const { return translator_; }
  const DialogueContext& context() const { return context_; }
  void reset() { context_ = {}; }

 private:
  Translator translator_;
  DialogueContext context_;
};

/// A sentence translated and (when it means something consistent) added to the knowledge base.
struct AdviceOutcome {
  Translation translation;
  AddResult added;  ///< what the knowledge base did; added.id == 0 when nothing was recorded
  std::vector<AdviceId> retracted;  ///< advice a correction took back
  std::vector<std::string> predicates_text;  ///< describe() of each predicate
  std::vector<std::string> left_out_ids;     ///< part ids of translation.left_out
  /// The notes the text shows, in its order: translation.notes, then "kept, but impossible to
  /// meet under hard advice: ..." for each soft constraint that hard advice rules out.
  std::vector<std::string> notes;
  std::string text;                          ///< see message()
  /// The sentence was understood and accepted (possibly adding nothing, e.g. "in any order").
  bool ok() const { return translation.ok && added.ok; }
  /// A question or talk: answered, but neither accepted as advice nor an error.
  bool informational() const {
    return translation.intent == Intent::Question || translation.intent == Intent::Chat;
  }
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
/// In a dialogue: also carries out corrections ("cancel that", "no, I meant the square pegs")
/// on `kb`, and remembers the line for the next one. Questions and talk change nothing.
AdviceOutcome give_advice(Dialogue& dialogue, KnowledgeBase& kb, std::string_view sentence, std::int64_t episode = -1);
/// Applies an understood sentence to `kb`: retracts what a correction takes back, then adds
/// the predicates as one advice; all or nothing.
AdviceOutcome carry_out(const Translation& t, KnowledgeBase& kb, std::string_view sentence, std::int64_t episode = -1);

/// Plain English for predicates: "both blue square pegs before the green spacer".
std::string paraphrase(const Assembly& assembly, const std::vector<Predicate>& predicates, bool soft = false);
/// Plain English for a set of parts: "the white shaft", "both red round pegs", "plate1".
std::string name_parts(const Assembly& assembly, const PartSet& parts);

}  // namespace heed
