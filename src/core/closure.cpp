#include "heed/closure.hpp"

namespace heed {

std::vector<PartSet> precedence_closure(const KnowledgeBase& kb, bool with_advice) {
  const auto pred = kb.predecessors(with_advice, true);
  std::vector<PartSet> out(pred.size());
  for (std::size_t i = 0; i < pred.size(); ++i) {
    PartSet seen = pred[i], frontier = pred[i];
    while (!frontier.empty()) {
      PartSet next;
      frontier.for_each([&](std::size_t p) { next = next | pred[p]; });
      frontier = next - seen;
      seen = seen | next;
    }
    out[i] = seen;
  }
  return out;
}

}  // namespace heed
