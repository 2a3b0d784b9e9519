#include "heed/closure.hpp"

#include "heed/asking.hpp"

namespace heed {

std::vector<PartSet> precedence_closure(const KnowledgeBase& kb, bool with_advice) {
  return transitive_closure(kb.predecessors(with_advice, true));
}

}  // namespace heed
