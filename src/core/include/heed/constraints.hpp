#pragma once
// The Constraint Library of the paper: first-order precedence predicates over the parts
// of an assembly, and the knowledge base that holds the accepted advice.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "heed/assembly.hpp"
#include "heed/diagnostic.hpp"
#include "heed/partset.hpp"

namespace heed {

using AdviceId = std::uint32_t;

inline constexpr double kDefaultWeight = 1.0;
/// Weight of soft advice ("preferably", "ideally", "if possible"); see docs/learning.md.
inline constexpr double kSoftWeight = 0.25;

// ---- predicates, as the translator produces them -------------------------------------
struct Before {      ///< before(a, b)
  PartIndex a = 0, b = 0;
};
struct First {       ///< first(x): x before every other part
  PartIndex x = 0;
};
struct Last {        ///< last(x): every other part before x
  PartIndex x = 0;
};
struct SetBefore {   ///< every part of `earlier` before every part of `later`
  PartSet earlier, later;
};
struct ActionBefore {  ///< for each part in `parts`, primitive p before primitive q
  PartSet parts;
  Action p = Action::Grasp, q = Action::Grasp;
};
using Predicate = std::variant<Before, First, Last, SetBefore, ActionBefore>;

// ---- constraints, the pairwise form the library stores -------------------------------
/// One pairwise constraint. Part level: `before` precedes `after` (part indices).
/// Action level: on part `part`, action `p` precedes action `q`.
struct Constraint {
  enum class Level : std::uint8_t { Part, Action };
  Level level = Level::Part;
  PartIndex before = 0, after = 0;  ///< part level
  PartIndex part = 0;               ///< action level
  Action p = Action::Grasp, q = Action::Grasp;  ///< action level
  double weight = kDefaultWeight;
  bool soft = false;
  AdviceId source = 0;  ///< the advice that first added it

  bool same_predicate(const Constraint& o) const {
    if (level != o.level || soft != o.soft) return false;
    return level == Level::Part ? (before == o.before && after == o.after)
                                : (part == o.part && p == o.p && q == o.q);
  }
  bool operator==(const Constraint&) const = default;  ///< every field, the source included
};

/// Expands predicates into pairwise constraints (set forms pairwise, first/last with every
/// other part, action predicates per part). Self-pairs are dropped.
std::vector<Constraint> expand(const Assembly& assembly, const std::vector<Predicate>& preds,
                               double weight, bool soft);

/// One accepted sentence (or programmatic piece of advice).
struct Advice {
  AdviceId id = 0;
  std::string text;
  std::vector<Predicate> predicates;
  std::vector<Constraint> constraints;  ///< its pairwise form, including duplicates of earlier advice
  double weight = kDefaultWeight;
  bool soft = false;
  std::int64_t episode = -1;  ///< training episode when it arrived, -1 if none
  std::int64_t unix_ms = 0;   ///< wall-clock time when it was accepted
  bool retracted = false;
  /// Pairs of parts the worker called free ("either way" to a question of :ask): no
  /// constraint, but never asked about again while this advice is in force.
  std::vector<std::pair<PartIndex, PartIndex>> free;
};

/// Why a piece of advice was refused: the pair that closes the cycle, and the chain of
/// accepted relations that it contradicts with where each came from.
struct Conflict {
  Constraint offending;
  struct Link {
    PartIndex before = 0, after = 0;
    std::optional<AdviceId> advice;  ///< nullopt: the assembly's physical precedence
  };
  std::vector<Link> path;  ///< from offending.after back to offending.before
  std::string message;     ///< human-readable explanation
};

struct AddResult {
  bool ok = false;
  AdviceId id = 0;                      ///< when ok
  std::vector<Constraint> added;        ///< new pairwise constraints (not already present)
  std::vector<Constraint> duplicates;   ///< already present, not added again
  std::vector<Constraint> unsatisfiable;  ///< soft constraints that hard advice or the physics rule out
  /// Soft constraints of this advice that hard advice and physics allow, but not together with
  /// earlier soft advice in force (the earlier wish is kept).
  std::vector<Constraint> against_wishes;
  /// Soft constraints of earlier advice that this (hard) advice now rules out.
  std::vector<Constraint> now_unmet;
  std::optional<Conflict> conflict;     ///< when !ok
};

/// The knowledge base: accepted advice, atomically added and retractable.
class KnowledgeBase {
 public:
  explicit KnowledgeBase(const Assembly& assembly);

  const Assembly& assembly() const { return *assembly_; }

  /// Adds all of the advice's constraints or none. Hard constraints that would close a cycle
  /// (with earlier advice or the physical precedence) refuse the whole advice.
  AddResult add(std::string text, const std::vector<Predicate>& preds, double weight = kDefaultWeight,
                bool soft = false, std::int64_t episode = -1);
  /// Checks what add() would do without changing anything.
  AddResult check(const std::vector<Predicate>& preds, double weight = kDefaultWeight,
                  bool soft = false) const;
  /// Records that the order of each pair does not matter (an answer "either way"): advice
  /// with no constraint, undone and forgotten like any other. Always accepted.
  AddResult add_free(std::string text, std::vector<std::pair<PartIndex, PartIndex>> pairs, std::int64_t episode = -1);
  /// free[a] holds b when advice in force calls the pair free (symmetric).
  std::vector<PartSet> free_pairs() const;
  /// Retracts one advice; false if there is no such active advice.
  bool retract(AdviceId id);
  /// Re-adds previously stored advice verbatim (used when resuming a session).
  void restore(Advice advice);

  /// All advice ever given, including retracted (in order).
  const std::vector<Advice>& history() const { return history_; }
  std::vector<const Advice*> active() const;
  const Advice* find(AdviceId id) const;

  /// The effective constraints: the union of active advice, one per predicate, with the
  /// earliest advice as its source.
  const std::vector<Constraint>& constraints() const { return effective_; }
  /// What shapes a learner: the effective constraints without the soft wishes that cannot be
  /// met, so that a plan meeting every one of them exists and the learner does not chase a
  /// penalty it cannot avoid. A soft wish cannot be met when hard advice or the physics put
  /// its parts the other way round, or when it contradicts earlier soft advice in force (the
  /// earlier wish wins, as the earlier hard advice does). Recomputed on every change.
  const std::vector<Constraint>& steering() const { return steering_; }
  /// The soft wishes left out of steering(), in the order of the advice.
  const std::vector<Constraint>& unmet_wishes() const { return unmet_; }
  std::size_t part_constraint_count() const;
  std::size_t action_constraint_count() const;

  /// Does the transitive closure of hard advice (optionally with physics) put a before b?
  bool implies_before(PartIndex a, PartIndex b, bool with_physical = true) const;
  /// Would hard before(a, b) contradict accepted advice or physics?
  bool contradicts(PartIndex a, PartIndex b) const { return implies_before(b, a, true) || a == b; }
  /// Hard part-level relation as an adjacency of predecessors: pred[b] = parts required before b.
  std::vector<PartSet> predecessors(bool with_advice, bool with_physical) const;

 private:
  void rebuild();
  std::optional<Conflict> find_conflict(const std::vector<Constraint>& extra) const;

  const Assembly* assembly_;
  std::vector<Advice> history_;
  std::vector<Constraint> effective_;
  std::vector<Constraint> steering_;
  std::vector<Constraint> unmet_;
  AdviceId next_id_ = 1;
};

/// The head of a refusal: "this contradicts accepted advice", "this contradicts the
/// physics" (every link of the cycle is the assembly's), "this contradicts accepted advice and
/// the physics", or "this contradicts itself" (the sentence's own parts, nothing earlier).
std::string contradiction_head(const std::optional<Conflict>& conflict);

/// A readable form: "before(plate1, round_peg1)", "before(grasp, transport) on lever".
std::string describe(const Assembly& assembly, const Constraint& c);
std::string describe(const Assembly& assembly, const Predicate& p);
/// The physical precedences an order breaks, one phrase per part placed too early, in plan
/// order of that part: "plate2 must come last" (the physics puts every other part before
/// it), else "spacer must come after shaft and lever" (the ones it was placed before).
std::vector<std::string> describe_physics_broken(const Assembly& assembly, const std::vector<Constraint>& broken);

}  // namespace heed
