#pragma once
// Exact, brute-force checks of a grown model used by the engine tests (independent of the engine's
// incremental bookkeeping): every panel is a panel of P, no two panels intersect, no slot is used
// twice, no node lies inside a strut, and the panels form a disk.
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "zome/front.hpp"
#include "zome/geometry.hpp"
#include "zome/intersect.hpp"
#include "zome/model.hpp"
#include "zome/panels.hpp"

namespace zome::test {

inline std::string validateModel(const ZomeModel& m) {
  const PanelTable& T = PanelTable::instance();
  const Lattice& L = Lattice::instance();
  if (m.panels.empty()) return "no panels";
  std::vector<std::vector<GVec3>> polys;
  for (size_t p = 0; p < m.panels.size(); ++p) {
    std::vector<GVec3> c;
    for (int v : m.panels[p]) c.push_back(m.nodes[v]);
    if (T.classify(c) < 0) return "panel " + std::to_string(p) + " is not a panel of P";
    polys.push_back(c);
  }
  for (size_t a = 0; a < polys.size(); ++a)
    for (size_t b = a + 1; b < polys.size(); ++b)
      if (panelsIntersect(polys[a], polys[b]))
        return "panels " + std::to_string(a) + " and " + std::to_string(b) + " intersect";
  std::map<int, std::map<int, int>> slots;  // node -> direction -> other node
  std::set<std::pair<int, int>> edges;
  for (const auto& f : m.panels)
    for (size_t i = 0; i < f.size(); ++i) {
      const int a = f[i], b = f[(i + 1) % f.size()];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  for (const auto& e : edges) {
    const auto s = L.strutFor(m.nodes[e.second] - m.nodes[e.first]);
    if (!s) return "edge is not a strut";
    const int d = s->direction, o = L.direction(d).opposite;
    for (auto [node, dir, other] : {std::tuple<int, int, int>{e.first, d, e.second}, {e.second, o, e.first}}) {
      auto it = slots[node].find(dir);
      if (it != slots[node].end() && it->second != other) return "slot conflict at node " + std::to_string(node);
      slots[node][dir] = other;
    }
  }
  for (const auto& e : edges)
    for (size_t v = 0; v < m.nodes.size(); ++v)
      if (strictlyInsideSegment(m.nodes[v], m.nodes[e.first], m.nodes[e.second]))
        return "node " + std::to_string(v) + " lies inside a strut";
  FrontMesh Z;
  for (const auto& c : polys) Z.addPanel(c, -1);
  if (!Z.isDisk()) return "not a disk";
  return "";
}

}  // namespace zome::test
