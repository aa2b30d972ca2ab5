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

/// "" if the panels form a topological disk, whatever their order: every directed edge in at most
/// one panel (so an edge is in at most two, oppositely oriented), the panels around each node one
/// fan (at most one boundary edge leaving it), connected, one boundary loop, V − E + F = 1.
inline std::string diskError(const ZomeModel& m) {
  std::map<std::pair<int, int>, int> half;  // directed edge -> panel
  for (size_t p = 0; p < m.panels.size(); ++p)
    for (size_t i = 0; i < m.panels[p].size(); ++i) {
      const std::pair<int, int> e{m.panels[p][i], m.panels[p][(i + 1) % m.panels[p].size()]};
      if (!half.emplace(e, (int)p).second) return "an edge is used twice in the same direction";
    }
  std::map<int, int> boundaryOut, boundaryIn;  // node -> boundary edges leaving / entering it
  std::map<int, int> next;                     // boundary successor
  std::set<std::pair<int, int>> edges;
  for (const auto& [e, p] : half) {
    edges.insert({std::min(e.first, e.second), std::max(e.first, e.second)});
    if (!half.count({e.second, e.first})) {
      ++boundaryOut[e.first];
      ++boundaryIn[e.second];
      next[e.first] = e.second;
    }
  }
  for (const auto& [v, k] : boundaryOut)
    if (k != 1 || boundaryIn[v] != 1) return "the boundary touches itself at node " + std::to_string(v);
  // Each node's panels form one fan: connected through the edges at that node.
  std::map<int, std::vector<int>> panelsAt;
  for (size_t p = 0; p < m.panels.size(); ++p)
    for (int v : m.panels[p]) panelsAt[v].push_back((int)p);
  for (const auto& [v, ps] : panelsAt) {
    std::set<int> seen{ps[0]}, todo{ps[0]};
    while (!todo.empty()) {
      const int p = *todo.begin();
      todo.erase(todo.begin());
      const auto& f = m.panels[p];
      for (size_t i = 0; i < f.size(); ++i)
        if (f[i] == v)
          for (int w : {f[(i + 1) % f.size()], f[(i + f.size() - 1) % f.size()]})
            for (const std::pair<int, int>& e : {std::pair<int, int>{v, w}, std::pair<int, int>{w, v}})
              if (auto it = half.find(e); it != half.end() && seen.insert(it->second).second) todo.insert(it->second);
    }
    if (seen.size() != ps.size()) return "node " + std::to_string(v) + " is not manifold";
  }
  // Connected (through edges) and one boundary loop.
  std::set<int> reached{0}, todo{0};
  while (!todo.empty()) {
    const int p = *todo.begin();
    todo.erase(todo.begin());
    const auto& f = m.panels[p];
    for (size_t i = 0; i < f.size(); ++i)
      if (auto it = half.find({f[(i + 1) % f.size()], f[i]}); it != half.end() && reached.insert(it->second).second)
        todo.insert(it->second);
  }
  if (reached.size() != m.panels.size()) return "the panels are not connected";
  if (next.empty()) return "no boundary";
  size_t loop = 0;
  int v = next.begin()->first;
  do {
    v = next[v];
    ++loop;
  } while (v != next.begin()->first && loop <= next.size());
  if (loop != next.size()) return "more than one boundary loop";
  if ((long)panelsAt.size() - (long)edges.size() + (long)m.panels.size() != 1) return "Euler characteristic is not 1";
  return "";
}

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
  return diskError(m);
}

}  // namespace zome::test
