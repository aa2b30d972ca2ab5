// The growth's last step (GrowOptions::mergeTriangles, src/engine/triangle_merge.cpp): two
// triangles that share a strut and together form a quad of P become that quad.
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "model_checks.hpp"
#include "zome/front.hpp"
#include "zome/grower.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"

using namespace zome;

namespace {

// A flat quad of P in z = 0 (normal +z) whose diagonal q0–q2 is a strut, so that (q0, q1, q2) and
// (q0, q2, q3) are triangles of P.
std::vector<GVec3> flatQuadWithAStrutDiagonal() {
  const Lattice& L = Lattice::instance();
  const PanelTable& T = PanelTable::instance();
  for (int s = 0; s < kNumStruts; ++s)
    for (const Placement& pl : T.placements(Strut::fromId(s))) {
      if (pl.corners != 4 || !pl.normal.x.isZero() || !pl.normal.y.isZero() || pl.normal.z.sign() <= 0) continue;
      const std::vector<GVec3> q{pl.offset[0], pl.offset[1], pl.offset[2], pl.offset[3]};
      if (L.strutFor(q[2] - q[0]) && T.classify({q[0], q[1], q[2]}) >= 0 && T.classify({q[0], q[2], q[3]}) >= 0)
        return q;
    }
  return {};
}

// Pairs of triangles of `m` that share an edge and together form a quad of P.
int quadPairs(const ZomeModel& m) {
  std::map<std::pair<int, int>, std::vector<int>> byEdge;
  for (size_t p = 0; p < m.panels.size(); ++p)
    if (m.panels[p].size() == 3)
      for (int i = 0; i < 3; ++i) {
        const int a = m.panels[p][i], b = m.panels[p][(i + 1) % 3];
        byEdge[{std::min(a, b), std::max(a, b)}].push_back((int)p);
      }
  int pairs = 0;
  for (const auto& [e, ps] : byEdge) {
    if (ps.size() != 2) continue;
    auto other = [&](int p) {
      for (int v : m.panels[p])
        if (v != e.first && v != e.second) return v;
      return -1;
    };
    const std::vector<GVec3> quad{m.nodes[e.first], m.nodes[other(ps[0])], m.nodes[e.second], m.nodes[other(ps[1])]};
    pairs += PanelTable::instance().classify(quad) >= 0;
  }
  return pairs;
}

int triangles(const ZomeModel& m) {
  int n = 0;
  for (const auto& f : m.panels) n += f.size() == 3;
  return n;
}

}  // namespace

TEST(FrontMesh, TwoTrianglesThatAreAQuadOfPBecomeThatQuad) {
  const std::vector<GVec3> q = flatQuadWithAStrutDiagonal();
  ASSERT_EQ(q.size(), 4u);
  const PanelTable& T = PanelTable::instance();
  FrontMesh Z;
  std::vector<int> v;
  const int p0 = Z.addPanel({q[0], q[1], q[2]}, T.classify({q[0], q[1], q[2]}), &v);
  const int p1 = Z.addPanel({q[0], q[2], q[3]}, T.classify({q[0], q[2], q[3]}), &v);
  ASSERT_EQ(v.size(), 4u);
  ASSERT_TRUE(Z.isDisk());
  // The quad of the two, in their winding, from either side.
  const std::vector<GVec3> quad = Z.mergedQuad(p0, p1);
  ASSERT_EQ(quad.size(), 4u);
  EXPECT_EQ(std::set<GVec3>(quad.begin(), quad.end()), std::set<GVec3>(q.begin(), q.end()));
  EXPECT_GE(T.classify(quad), 0);
  EXPECT_EQ(Z.mergedQuad(p1, p0).size(), 4u);
  EXPECT_TRUE(Z.mergedQuad(p0, p0).empty());
  const int diagonal = Lattice::instance().strutFor(q[2] - q[0])->direction;
  ASSERT_EQ(Z.slotNeighbour(v[0], diagonal), v[2]);

  const int id = Z.mergeTriangles(p0, p1, T.classify(quad));
  EXPECT_EQ(Z.livePanels(), 1);
  EXPECT_FALSE(Z.panel(p0).alive);
  EXPECT_FALSE(Z.panel(p1).alive);
  EXPECT_EQ(Z.panel(id).n, 4);
  EXPECT_EQ(Z.corners(id), quad);
  EXPECT_TRUE(Z.isDisk());
  // The shared strut and its slots are gone; the four nodes, their other struts and the front stay.
  EXPECT_EQ(Z.slotNeighbour(v[0], diagonal), -1);
  EXPECT_FALSE(Z.hasEdge(v[0], v[2]));
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(Z.nodeAlive(v[i]));
    EXPECT_TRUE(Z.hasEdge(v[i], v[(i + 1) % 4]));
    EXPECT_EQ(Z.frontNext(v[i]), v[(i + 1) % 4]);  // the quad's own CCW order, as the two triangles had it
  }
  EXPECT_EQ(Z.frontSize(), 4);
}

// A growth merges every pair it may and changes nothing else: the same nodes in the same order,
// every other panel as it was, each new quad the union of two triangles of the unmerged model.
TEST(Grower, MergesTheTrianglePairsThatAreAQuadOfPAndNothingElse) {
  test::SphericalCap cap(6.0, 0.9);
  GrowOptions o;
  o.b0World = 1.0;
  GrowOptions off = o;
  off.mergeTriangles = false;
  Grower merged(cap, o), plain(cap, off);
  merged.run();
  plain.run();
  const ZomeModel a = merged.model(), b = plain.model();
  EXPECT_EQ(test::validateModel(a), "");
  const int pairs = merged.stats().trianglesMerged;
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(plain.stats().trianglesMerged, 0);
  EXPECT_EQ(merged.stats().toJson()["trianglesMerged"], pairs);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.panels.size() + pairs, b.panels.size());
  EXPECT_EQ(triangles(a) + 2 * pairs, triangles(b));
  EXPECT_LE(quadPairs(a), quadPairs(b) - pairs);
  // Every panel of `a` is a panel of `b` or the union of two of its triangles.
  std::set<std::set<int>> bPanels;
  for (const auto& f : b.panels) bPanels.insert(std::set<int>(f.begin(), f.end()));
  int unions = 0;
  for (const auto& f : a.panels)
    if (!bPanels.count(std::set<int>(f.begin(), f.end()))) {
      ASSERT_EQ(f.size(), 4u);
      ++unions;
      int halves = 0;
      for (const auto& g : b.panels)
        if (g.size() == 3) {
          int in = 0;
          for (int x : g) in += std::count(f.begin(), f.end(), x);
          halves += in == 3;
        }
      EXPECT_EQ(halves, 2);
    }
  EXPECT_EQ(unions, pairs);
  // The stats of the growth itself are the same.
  EXPECT_EQ(merged.stats().fills, plain.stats().fills);
  EXPECT_EQ(merged.stats().finishedInterior, plain.stats().finishedInterior);
}

// On a plane every sample lies on S, so every pair passes the panel rules: none is left.
TEST(Grower, NoTrianglePairThatIsAQuadOfPIsLeftOnAPlane) {
  test::PlaneDisk plane(4.0);
  GrowOptions o;
  o.b0World = 1.0;
  Grower g(plane, o);
  g.run();
  const ZomeModel m = g.model();
  EXPECT_EQ(test::validateModel(m), "");
  EXPECT_GT(g.stats().trianglesMerged, 0);
  EXPECT_EQ(quadPairs(m), 0);
}
