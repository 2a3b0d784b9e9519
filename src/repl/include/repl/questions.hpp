#pragma once
// Answers to the questions a worker asks between pieces of advice ("how many are left?",
// "why is the spacer before the lever?", "what is still free?", "is that too strict?"),
// computed from the knowledge base and the physics, and the plan when there is one.
// Used by the REPL and by heed translate; never prints.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "grammar/translator.hpp"
#include "heed/constraints.hpp"

namespace heed::repl {

struct Answer {
  std::string text;     ///< for a person
  nlohmann::json json;  ///< the same facts
};

/// `plan` is the learner's greedy part order when there is a learner (the REPL); without one
/// (heed translate) the answer uses one order that meets the advice and the physics.
Answer answer(const Question& q, const KnowledgeBase& kb, const std::vector<PartIndex>* plan = nullptr);

/// One order of all parts that meets the hard advice and the physics (lowest index first).
std::vector<PartIndex> example_order(const KnowledgeBase& kb);

}  // namespace heed::repl
