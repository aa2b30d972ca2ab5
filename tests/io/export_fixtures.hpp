#pragma once
// Hand-built valid Zome models for the export tests (the engine is not needed to make them).
#include <string>
#include <vector>

#include "zome/lattice.hpp"
#include "zome/model.hpp"
#include "zome/panels.hpp"

namespace zome::fixture {

/// An nx × ny grid of B0 squares in the plane z = zOffset·b0, counter-clockwise seen from +z.
inline ZomeModel gridModel(int nx, int ny, int zOffset = 0) {
  ZomeModel m;
  const Golden b0{2, 2};
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.push_back({Golden::integer(i) * b0, Golden::integer(j) * b0, Golden::integer(zOffset) * b0});
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.panels.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

/// A triangle on the strut b0 along +x, plus a panel of another plane glued on its first edge
/// (a quad when `secondIsQuad`), consistently oriented.
inline ZomeModel twoPanelModel(bool secondIsQuad) {
  const Lattice& lat = Lattice::instance();
  const PanelTable& table = PanelTable::instance();
  const Strut s = *lat.strutFor(GVec3{{2, 2}, {0, 0}, {0, 0}});
  const Placement& tri = table.placements(s)[0];
  ZomeModel m;
  for (int i = 0; i < 3; ++i) m.nodes.push_back(tri.offset[i]);
  m.panels.push_back({0, 1, 2});
  // The second panel runs along the reversed edge 1 → 0, starting at node 1.
  const Strut back{lat.direction(s.direction).opposite, s.length};
  const auto& list = table.placements(back);
  const int from = secondIsQuad ? table.triangleCount(back) : 0;
  const int to = secondIsQuad ? (int)list.size() : table.triangleCount(back);
  for (int k = from; k < to; ++k) {
    const Placement& p = list[k];
    if (p.plane == tri.plane) continue;
    std::vector<int> panel = {1, 0};
    for (int c = 2; c < p.corners; ++c) {
      m.nodes.push_back(m.nodes[1] + p.offset[c]);
      panel.push_back((int)m.nodes.size() - 1);
    }
    m.panels.push_back(panel);
    return m;
  }
  return m;
}

/// Node coordinates as the six integers of vZome's notation.
inline std::string coords(const GVec3& v) { return v.toString(); }

}  // namespace zome::fixture
