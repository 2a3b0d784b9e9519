#pragma once
// Heed asks (issue 23): the question whose answers split the remaining sequences most evenly.
// A question is about one pair of parts that nothing settles yet (neither the physics, the
// advice nor an earlier answer, "either way" included); its share is the part of the
// remaining sequences that put its first part before its second. Shares are exact (a
// programme over the downsets, within a work budget) or estimated from uniform samples of
// the remaining sequences (a Karzanov-Khachiyan Markov chain, seeded). docs/repl.md, "Asking".
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "heed/costs.hpp"
#include "heed/partset.hpp"

namespace heed {

struct AskOptions {
  /// Shares are exact when the downsets of the relation number at most this many.
  std::size_t max_downsets = 60'000;
  /// Else they are estimated from a Markov chain of this many steps (adjacent swaps),
  /// sampled every 2 x `parts` steps after a burn-in of a tenth of them.
  std::size_t chain_steps = 800'000;
  std::uint64_t seed = 1;
};

/// The share of the remaining sequences with part a before part b, for every ordered pair.
struct PairShares {
  std::size_t parts = 0;
  std::vector<double> before;  ///< before[a * parts + b]
  bool exact = false;
  std::size_t downsets = 0;  ///< counted, when exact
  std::size_t samples = 0;   ///< sequences sampled, when estimated
  double share(PartIndex a, PartIndex b) const { return before[std::size_t{a} * parts + b]; }
};

/// `closure[b]`: every part required before b (transitively closed, acyclic).
PairShares pair_shares(const std::vector<PartSet>& closure, const AskOptions& options = {});

/// The transitive closure of a predecessor relation (pred[b]: parts directly before b).
std::vector<PartSet> transitive_closure(const std::vector<PartSet>& pred);

/// A cost model for the choice (docs/repl.md, "Asking and watching", "Costs"): among the
/// open pairs whose split is within `near` of the most even one, the most even whose other
/// answer would make the fastest plan slower is asked (its answer can change the optimal
/// plan); the optimum is computed for at most `max_tried` of them, the most even first.
struct AskCosts {
  const CostModel* model = nullptr;
  std::vector<Constraint> soft;  ///< the soft wishes that steer
  OptimumOptions optimum;
  double near = 0.05;
  std::size_t max_tried = 8;
};

/// What is known about the order beyond the relation: `free[a]` holds the parts b that the
/// worker said may go either way round with a (symmetric), `candidates[b]` the parts a that
/// came before b in every demonstration (not advice: asked about first).
struct AskState {
  std::vector<PartSet> closure;
  std::vector<PartSet> free;
  std::vector<PartSet> candidates;
  /// The share of the worker's answers to pair questions that were "either way" (0 until one
  /// was: then no question about a set is asked).
  double free_rate = 0;
  /// Sets the worker said the order among matters (no set that holds one is asked about; its
  /// halves are, to narrow it down).
  std::vector<PartSet> matter;
  /// Classes of identical parts (the same name, colour and recipe): a pair of them that the
  /// closure cannot tell apart (the same parts before and after each) is never asked about,
  /// since swapping them changes nothing a worker can see (docs/repl.md, "Identical parts").
  std::vector<PartSet> identical;
  /// Sets worth asking about as a whole beside the relation's layers: the assembly's kinds
  /// and groups.
  std::vector<PartSet> groups;
  /// With a cost model, the pair questions prefer those that can change the optimal plan.
  const AskCosts* costs = nullptr;
};

/// `identical` and `groups` of an assembly.
void describe_parts(AskState& state, const Assembly& assembly);

/// The free rate for choose_set_question from the answers to pair questions so far: 0 until
/// one was "either way", else the share of "either way" among them with one of each added
/// (Laplace). A rate over only the last few answers was tried (it rises as the relation
/// fills in) and asked more questions on the generated partial orders.
double free_rate_of(std::size_t free_answers, std::size_t pair_answers);

/// The pairs that some demonstration puts each way round: the worker showed both orders, so
/// both are allowed (free[a] holds b, symmetric).
std::vector<PartSet> demonstrated_free(std::size_t parts, const std::vector<std::vector<PartIndex>>& demos);

/// Whether a and b are identical parts that the closure cannot tell apart (never asked).
bool interchangeable(const AskState& state, std::size_t a, std::size_t b);

/// The pairs (a < b by index) that nothing settles: unordered by the closure, not free.
std::vector<std::pair<PartIndex, PartIndex>> open_pairs(const AskState& state);

/// The open covering pairs of the demonstrated order (a before b in every demonstration,
/// nothing demonstrated between them), asked about before any other pair.
std::vector<std::pair<PartIndex, PartIndex>> demonstrated_pairs(const AskState& state);

struct PairQuestion {
  PartIndex a = 0, b = 0;  ///< "must a go on before b?"
  double share = 0.5;      ///< of the remaining sequences with a before b
  bool exact = false;      ///< the share is exact, not estimated
  bool candidate = false;  ///< a demonstrated order (a came before b in every demonstration)
  std::size_t open = 0;    ///< open pairs, this one included
  /// False for a demonstrated pair chosen without counting (the shares would have to be
  /// sampled): the first open covering pair of the demonstrated order, `share` unknown.
  bool share_known = true;
  /// With costs: the fastest plan orders the pair one way, and the other answer (`slow_first`
  /// first) would make the optimum `slower_by` seconds (soft penalties included) slower.
  bool changes_plan = false;
  PartIndex slow_first = 0;
  double slower_by = 0;
};

/// The question to ask, or nullopt when no pair is open (teaching is complete). Until the
/// worker first says "either way" (`state.free_rate` 0), among the open pairs that are
/// covering pairs of the demonstrated order (a before b in every demonstration, nothing
/// demonstrated between them) the most even one, if any (once the worker has said "either
/// way", the demonstrations are not the target, and asking their order first asked more
/// questions than no demonstration at all); else the
/// open pair whose share is nearest one half. Ties go to the pair asked about first in
/// index order, so the choice depends only on the state and the seed. The question is put
/// with the part more often first as `a`. Demonstrated pairs are chosen by exact shares when
/// the downsets are few, else the first one is taken without counting (the chain is slow, and
/// a demonstrated order is asked about in any case).
std::optional<PairQuestion> choose_question(const AskState& state, const AskOptions& options = {});
/// The same with the shares of `state.closure` given (a caller whose relation did not change
/// since, after an answer "either way", need not count them again).
std::optional<PairQuestion> choose_question(const AskState& state, const PairShares& shares);

/// "Does the order among these parts matter at all?": "no" frees every open pair among them.
struct SetQuestion {
  PartSet parts;
  std::size_t open = 0;  ///< open pairs among them
  double p_free = 0;     ///< the chance of "no" if each open pair is free with state.free_rate
};

/// A set question worth more than `pair` (in expected bits: a set's H(p) against a pair's
/// H(r) + (1 - r) H(share), r the free rate, p the chance of "no": r^k for k open pairs
/// among the set, and for a set inside one the worker said matters, r^k (1 - r^(m-k)) /
/// (1 - r^m) with m the open pairs of that one), or nullopt. Only after an "either way", and
/// on at most 128 parts. The sets tried: the one grown from each part in turn (adding the part
/// unordered with all of it that has the most free pairs with it, while k stays at most twice
/// log(1/2) / log(r)), the layers of the relation (parts by the longest chain below them)
/// and `state.groups`, each cut down the same way, and the halves of each set that matters.
std::optional<SetQuestion> choose_set_question(const AskState& state, const PairQuestion& pair);

/// A sequence that meets `closure`, nearly uniform among them: the chain of pair_shares()
/// run `steps` steps (a few times parts³ is plenty) from the first sequence, seeded.
std::vector<PartIndex> random_sequence(const std::vector<PartSet>& closure, std::uint64_t seed, std::size_t steps);

/// The order common to every demonstration: candidates[b] holds a when a came before b in
/// each of `demos` (each a sequence of every part once).
std::vector<PartSet> common_order(std::size_t parts, const std::vector<std::vector<PartIndex>>& demos);

}  // namespace heed
