#pragma once
// The transitive closure of the hard precedence: which parts must come before each part.
#include <vector>

#include "heed/constraints.hpp"

namespace heed {

/// before[b]: every part that the hard advice (if `with_advice`) and the physical precedence
/// put before part b, directly or through others.
std::vector<PartSet> precedence_closure(const KnowledgeBase& kb, bool with_advice);

}  // namespace heed
