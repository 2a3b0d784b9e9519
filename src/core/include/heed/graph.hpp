#pragma once
// The precedence graph that the advice builds (the paper's Figure 7 view): drawn in the
// terminal by layers, and written as Graphviz DOT.
#include <string>
#include <vector>

#include "heed/constraints.hpp"

namespace heed {

struct PrecedenceGraph {
  struct Edge {
    PartIndex before = 0, after = 0;
    bool physical = false;  ///< only the physics requires it (no advice does)
  };
  std::vector<std::vector<PartIndex>> layers;  ///< layer k: parts whose longest chain of predecessors has length k
  std::vector<Edge> edges;                     ///< transitive reduction of advice + physics
};

/// Builds the graph of hard advice, optionally with the physical precedence.
PrecedenceGraph precedence_graph(const KnowledgeBase& kb, bool with_physical = true);

/// Layers left to right as text columns, then the edges as "a -> b" lines.
std::string render_text(const Assembly& assembly, const PrecedenceGraph& g);

/// Graphviz DOT: left-to-right, parts filled with their colour, physics-only edges dashed.
std::string render_dot(const Assembly& assembly, const PrecedenceGraph& g);

}  // namespace heed
