#pragma once
// Answers to the questions a worker asks between pieces of advice ("how many are left?",
// "why is the spacer before the lever?", "what is still free?", "is that too strict?"),
// computed from the knowledge base and the physics, and the plan when there is one.
// Used by the REPL and by heed translate; never prints.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "grammar/translator.hpp"
#include "heed/constraints.hpp"
#include "heed/counting.hpp"

namespace heed::repl {

struct Answer {
  std::string text;     ///< for a person
  nlohmann::json json;  ///< the same facts
  bool counting = false;  ///< a count it needs was not known yet: the text says "counting…"
};

/// The counts an answer may use, as far as they are known (a terminal never waits for them:
/// docs/design.md, "Counting never blocks a terminal").
struct KnownCounts {
  std::optional<SequenceCount> both;     ///< sequences that meet the advice and the physics
  std::optional<SequenceCount> advice;   ///< sequences that meet the advice alone
  std::optional<SequenceCount> physics;  ///< the assembly's physically valid sequences
};

/// `plan` is the learner's greedy part order when there is a learner (the REPL); without one
/// (heed translate) the answer uses one order that meets the advice and the physics.
/// `known`: the counts to use; nullptr counts them here (heed translate: no terminal waits).
Answer answer(const Question& q, const KnowledgeBase& kb, const std::vector<PartIndex>* plan = nullptr,
              const KnownCounts* known = nullptr);

/// One order of all parts that meets the hard advice and the physics (lowest index first).
std::vector<PartIndex> example_order(const KnowledgeBase& kb);

}  // namespace heed::repl
