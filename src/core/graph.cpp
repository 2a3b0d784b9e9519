#include "heed/graph.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "heed/counting.hpp"

namespace heed {

PrecedenceGraph precedence_graph(const KnowledgeBase& kb, bool with_physical) {
  const Assembly& a = kb.assembly();
  const std::size_t n = a.size();
  PrecedenceGraph g;
  const auto pred = kb.predecessors(true, with_physical);
  const auto advice_pred = kb.predecessors(true, false);
  const auto order = topological_sequence(pred);
  if (!order) return g;  // cannot happen: the knowledge base refuses cycles
  std::vector<std::size_t> depth(n, 0);
  std::vector<PartSet> below(n);  // transitive predecessors
  for (PartIndex x : *order) {
    pred[x].for_each([&](std::size_t p) {
      depth[x] = std::max(depth[x], depth[p] + 1);
      below[x] = below[x] | below[p].with(p);
    });
  }
  const std::size_t levels = n == 0 ? 0 : *std::max_element(depth.begin(), depth.end()) + 1;
  g.layers.resize(levels);
  for (PartIndex x = 0; x < n; ++x) g.layers[depth[x]].push_back(x);
  // transitive reduction: keep p -> x unless p is below another direct predecessor of x
  for (PartIndex x = 0; x < n; ++x) {
    pred[x].for_each([&](std::size_t p) {
      bool implied = false;
      pred[x].for_each([&](std::size_t q) {
        if (q != p && below[q].contains(p)) implied = true;
      });
      if (!implied)
        g.edges.push_back({static_cast<PartIndex>(p), x, !advice_pred[x].contains(p)});
    });
  }
  std::sort(g.edges.begin(), g.edges.end(), [](const PrecedenceGraph::Edge& x, const PrecedenceGraph::Edge& y) {
    return x.before != y.before ? x.before < y.before : x.after < y.after;
  });
  return g;
}

std::string render_text(const Assembly& a, const PrecedenceGraph& g) {
  std::string out;
  if (a.size() == 0) return out;
  std::size_t rows = 0, width = 0;
  for (const auto& l : g.layers) rows = std::max(rows, l.size());
  for (const auto& p : a.parts) width = std::max(width, p.id.size());
  for (std::size_t k = 0; k < g.layers.size(); ++k)
    out += fmt::format("{:<{}}", fmt::format("{}.", k + 1), width + 4);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  out += "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    std::string line;
    for (std::size_t k = 0; k < g.layers.size(); ++k) {
      const auto& l = g.layers[k];
      const bool last = k + 1 == g.layers.size();
      std::string cell = r < l.size() ? a.parts[l[r]].id : "";
      line += last ? cell : fmt::format("{:<{}}", cell, width + 4);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  if (!g.edges.empty()) {
    out += "\n";
    for (const auto& e : g.edges)
      out += fmt::format("  {} -> {}{}\n", a.parts[e.before].id, a.parts[e.after].id, e.physical ? "  (physical)" : "");
  }
  return out;
}

namespace {
std::string dot_colour(const std::string& c) {
  static const std::set<std::string> known = {"yellow", "red", "blue", "white", "green", "purple", "orange",
                                              "pink", "grey", "gray", "brown", "cyan", "black", "gold",
                                              "silver", "violet", "teal"};
  return known.count(c) != 0 ? c : "lightgrey";
}
std::string font_colour(const std::string& c) {
  return (c == "blue" || c == "purple" || c == "black" || c == "brown" || c == "teal" || c == "violet") ? "white"
                                                                                                        : "black";
}
}  // namespace

std::string render_dot(const Assembly& a, const PrecedenceGraph& g) {
  std::string out = fmt::format("digraph \"{}\" {{\n  rankdir=LR;\n  node [shape=box, style=\"rounded,filled\", fontname=\"Helvetica\"];\n", a.name);
  for (std::size_t k = 0; k < g.layers.size(); ++k) {
    out += "  { rank=same;";
    for (PartIndex x : g.layers[k]) out += fmt::format(" \"{}\";", a.parts[x].id);
    out += " }\n";
  }
  for (const auto& p : a.parts)
    out += fmt::format("  \"{}\" [label=\"{}\\n{} {}\", fillcolor=\"{}\", fontcolor=\"{}\"];\n", p.id, p.id, p.colour,
                       p.name, dot_colour(p.colour), font_colour(p.colour));
  for (const auto& e : g.edges)
    out += fmt::format("  \"{}\" -> \"{}\"{};\n", a.parts[e.before].id, a.parts[e.after].id,
                       e.physical ? " [style=dashed, color=grey50]" : "");
  out += "}\n";
  return out;
}

}  // namespace heed
