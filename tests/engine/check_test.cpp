#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "zome/check.hpp"
#include "zome/intersect.hpp"
#include "zome/panels.hpp"
#include "zome/statistics.hpp"

using namespace zome;

namespace {

const Golden kB{2, 2};  // b0 length along an axis: 2 + 2φ

GVec3 Q(int x, int y, int z = 0) { return GVec3{(int64_t)x * kB, (int64_t)y * kB, (int64_t)z * kB}; }

// A flat nx × ny grid of b0 squares (z = 0), counter-clockwise seen from +z; `skip` removes squares.
ZomeModel grid(int nx, int ny, const std::vector<std::pair<int, int>>& skip = {}) {
  ZomeModel m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.push_back(Q(i, j));
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (std::find(skip.begin(), skip.end(), std::make_pair(i, j)) != skip.end()) continue;
      m.panels.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

ZomeModel single(const std::vector<GVec3>& corners) {
  ZomeModel m;
  m.nodes = corners;
  for (size_t i = 0; i < corners.size(); ++i) m.panels.push_back({});
  m.panels.assign(1, {});
  for (size_t i = 0; i < corners.size(); ++i) m.panels[0].push_back((int)i);
  return m;
}

bool has(const CheckReport& r, const std::string& kind) { return r.counts.count(kind) > 0; }

std::string kinds(const CheckReport& r) {
  std::string s;
  for (const auto& [k, n] : r.counts) s += k + "(" + std::to_string(n) + ") ";
  return s;
}

const Strut kB0x = *Lattice::instance().strutFor(Q(1, 0));

}  // namespace

TEST(Statistics, GridCounts) {
  const ModelStatistics s = computeStatistics(grid(3, 2));
  EXPECT_EQ(s.nodes, 12u);
  EXPECT_EQ(s.faces, 6u);
  EXPECT_EQ(s.quads, 6u);
  EXPECT_EQ(s.triangles, 0u);
  EXPECT_EQ(s.struts, 3u * 3 + 4u * 2);
  EXPECT_EQ(s.strutsByKind[(StrutKind{Color::Blue, 0}).index()], s.struts);
  EXPECT_DOUBLE_EQ(s.percentBlue, 100.0);
  EXPECT_TRUE(std::isinf(s.quadTriRatio));
  EXPECT_TRUE(s.toJson()["quad_tri_ratio"].is_null());
  EXPECT_EQ(s.toJson()["struts_by_kind"]["B0"], 17);
  EXPECT_NE(s.toText().find("quad:tri inf"), std::string::npos);
}

TEST(Statistics, MixedPanelsAndNonStrutEdges) {
  // Every triangle placement on b0 +x, fanned around the origin is not a mesh, but counts must add up.
  const PanelTable& T = PanelTable::instance();
  const Placement& tri = T.placements(kB0x)[0];
  ZomeModel m = single({tri.offset[0], tri.offset[1], tri.offset[2]});
  m.nodes.push_back(Q(5, 5, 5));
  m.nodes.push_back(Q(5, 6, 7));
  m.panels.push_back({0, 3, 4});  // two edges that are not struts (0-3 is along a yellow axis but too long)
  const ModelStatistics s = computeStatistics(m);
  EXPECT_EQ(s.triangles, 2u);
  EXPECT_EQ(s.struts, 3u);
  EXPECT_EQ(s.nonStrutEdges, 3u);
  EXPECT_DOUBLE_EQ(s.quadTriRatio, 0.0);
  EXPECT_NEAR(s.percentRed + s.percentBlue + s.percentYellow, 100.0, 1e-9);
  // Malformed indices are skipped, not a crash.
  m.panels.push_back({0, 99, -1});
  EXPECT_EQ(computeStatistics(m).struts, 3u);
}

TEST(Check, ValidSinglePanelsAndGrid) {
  const PanelTable& T = PanelTable::instance();
  const auto& list = T.placements(kB0x);
  const Placement& tri = list[0];
  const Placement& quad = list[T.triangleCount(kB0x)];
  for (const Placement* p : {&tri, &quad}) {
    std::vector<GVec3> c(p->offset.begin(), p->offset.begin() + p->corners);
    const CheckReport r = checkModel(single(c));
    EXPECT_TRUE(r.ok()) << kinds(r);
  }
  const CheckReport r = checkModel(grid(4, 3));
  EXPECT_TRUE(r.ok()) << kinds(r);
  EXPECT_EQ(r.stats.faces, 12u);
  EXPECT_TRUE(r.toJson()["valid"].get<bool>());
}

TEST(Check, TwoPanelDisksFromThePanelTable) {
  // Two placements glued along one b0: valid unless they fold over; the validator must agree with
  // panelsIntersect on which ones are fine.
  const PanelTable& T = PanelTable::instance();
  const Lattice& L = Lattice::instance();
  const Strut back{L.direction(kB0x.direction).opposite, 0};
  const auto& A = T.placements(kB0x);
  const auto& B = T.placements(back);
  int valid = 0, folded = 0;
  for (size_t i = 0; i < A.size(); i += 37)
    for (size_t j = 0; j < B.size(); j += 41) {
      ZomeModel m;
      for (int k = 0; k < A[i].corners; ++k) m.nodes.push_back(A[i].offset[k]);
      std::vector<int> pa, pb;
      for (int k = 0; k < A[i].corners; ++k) pa.push_back(k);
      const GVec3 end = A[i].offset[1];
      pb = {1, 0};
      for (int k = 2; k < B[j].corners; ++k) {
        m.nodes.push_back(end + B[j].offset[k]);
        pb.push_back((int)m.nodes.size() - 1);
      }
      m.panels = {pa, pb};
      std::vector<GVec3> ca, cb;
      for (int k : pa) ca.push_back(m.nodes[k]);
      for (int k : pb) cb.push_back(m.nodes[k]);
      const bool clash = panelsIntersect(ca, cb);
      const CheckReport r = checkModel(m);
      // Other corners may coincide or land inside struts (then other kinds fire too).
      bool sharedExtra = false;
      for (size_t a = 2; a < ca.size(); ++a)
        for (size_t b = 2; b < cb.size(); ++b) sharedExtra |= ca[a] == cb[b];
      if (sharedExtra) continue;
      EXPECT_EQ(has(r, "intersection"), clash) << i << " " << j << " " << kinds(r);
      if (!clash) {
        EXPECT_TRUE(r.ok()) << i << " " << j << " " << kinds(r);
      }
      valid += r.ok();
      folded += clash;
    }
  EXPECT_GT(valid, 10);
  EXPECT_GT(folded, 3);
}

TEST(Check, EachViolationKind) {
  // Non-strut edge: a corner moved off the lattice strut.
  {
    ZomeModel m = grid(1, 1);
    m.nodes[2] = Q(2, 1);
    const CheckReport r = checkModel(m);
    EXPECT_TRUE(has(r, "non-strut-edge")) << kinds(r);
    EXPECT_FALSE(r.ok());
  }
  // Non-planar quad.
  {
    const CheckReport r = checkModel(single({Q(0, 0), Q(1, 0), Q(1, 1, 1), Q(0, 1)}));
    EXPECT_TRUE(has(r, "non-planar")) << kinds(r);
  }
  // Non-convex (dart) quad and a straight-corner quad.
  {
    EXPECT_TRUE(has(checkModel(single({Q(0, 0), Q(4, 0), Q(2, 1), Q(0, 4)})), "non-convex"));
    EXPECT_TRUE(has(checkModel(single({Q(0, 0), Q(1, 0), Q(2, 0), Q(1, 1)})), "non-convex"));
  }
  // Flipped orientation.
  {
    ZomeModel m = grid(2, 1);
    std::reverse(m.panels[1].begin(), m.panels[1].end());
    const CheckReport r = checkModel(m);
    EXPECT_TRUE(has(r, "orientation")) << kinds(r);
    EXPECT_EQ(r.counts.at("orientation"), 1u);
  }
  // Duplicate node (one copy used by the second square).
  {
    ZomeModel m = grid(2, 1);
    m.nodes.push_back(m.nodes[1]);
    m.panels[1][0] = (int)m.nodes.size() - 1;
    const CheckReport r = checkModel(m);
    EXPECT_TRUE(has(r, "duplicate-node")) << kinds(r);
  }
  // Two panels crossing (no shared node).
  {
    ZomeModel m = grid(1, 1);
    const GVec3 h{Golden(1, 1), Golden(1, 1), Golden(-1, -1)};  // centre, half a b0 below
    m.nodes.push_back(h);
    m.nodes.push_back(h + Q(0, 0, 1));
    m.nodes.push_back(h + Q(1, 0, 0));
    m.panels.push_back({4, 5, 6});
    const CheckReport r = checkModel(m);
    EXPECT_TRUE(has(r, "intersection")) << kinds(r);
    EXPECT_NE(r.toJson().dump().find("no shared node"), std::string::npos);
  }
  // Fold-over: a panel of P glued to the square's edge 0-1 but lying on the square's side of it.
  {
    const PanelTable& T = PanelTable::instance();
    bool found = false;
    for (const Placement& p : T.placements(kB0x)) {
      if (!parallel(p.normal, Q(0, 0, 1)) || p.offset[2].y.sign() <= 0) continue;
      ZomeModel m = grid(1, 1);
      std::vector<int> panel = {1, 0};  // the shared edge, run the other way
      for (int k = p.corners - 1; k >= 2; --k) {
        m.nodes.push_back(p.offset[k]);
        panel.push_back((int)m.nodes.size() - 1);
      }
      m.panels.push_back(panel);
      const CheckReport r = checkModel(m);
      EXPECT_TRUE(has(r, "intersection")) << kinds(r);
      EXPECT_FALSE(has(r, "orientation")) << kinds(r);
      found = true;
    }
    EXPECT_TRUE(found);
  }
  // A node inside a strut and a slot conflict: a b2 square next to a b0 square on its edge.
  {
    const Golden b2 = Golden::phiPow(2) * kB;
    ZomeModel m;
    m.nodes = {Q(0, 0), {b2, {}, {}}, {b2, b2, {}}, {{}, b2, {}}, Q(1, 0), Q(1, -1), Q(0, -1)};
    m.panels = {{0, 1, 2, 3}, {0, 6, 5, 4}};
    const CheckReport r = checkModel(m);
    EXPECT_TRUE(has(r, "node-in-strut")) << kinds(r);
    EXPECT_TRUE(has(r, "slot-conflict")) << kinds(r);
  }
  // Annulus: a 3 × 3 grid without its centre.
  {
    const CheckReport r = checkModel(grid(3, 3, {{1, 1}}));
    EXPECT_TRUE(has(r, "boundary-loops")) << kinds(r);
    EXPECT_TRUE(has(r, "euler")) << kinds(r);
    EXPECT_FALSE(has(r, "intersection"));
  }
  // Two squares touching at one corner: a non-manifold vertex, two boundary loops? no: one
  // boundary walk through the pinch; the validator names the vertex.
  {
    const CheckReport r = checkModel(grid(2, 2, {{1, 0}, {0, 1}}));
    EXPECT_TRUE(has(r, "non-manifold-vertex")) << kinds(r);
    EXPECT_TRUE(has(r, "disconnected")) << kinds(r);
  }
  // Non-manifold edge: three squares on one edge.
  {
    ZomeModel m = grid(1, 1);
    m.nodes.push_back(Q(0, 0, 1));
    m.nodes.push_back(Q(1, 0, 1));
    m.nodes.push_back(Q(0, 0, -1));
    m.nodes.push_back(Q(1, 0, -1));
    m.panels.push_back({1, 0, 4, 5});
    m.panels.push_back({0, 1, 7, 6});
    EXPECT_TRUE(has(checkModel(m), "non-manifold-edge"));
  }
  // Malformed panels never crash; they are named.
  {
    ZomeModel m = grid(1, 1);
    m.panels.push_back({0, 1});
    m.panels.push_back({0, 1, 42});
    m.panels.push_back({0, 1, 1});
    m.nodes.push_back(Q(9, 9));
    const CheckReport r = checkModel(m);
    EXPECT_TRUE(has(r, "panel-size"));
    EXPECT_TRUE(has(r, "bad-index"));
    EXPECT_TRUE(has(r, "repeated-corner"));
    EXPECT_TRUE(has(r, "unused-node"));
  }
  EXPECT_TRUE(has(checkModel(ZomeModel{}), "empty"));
}

TEST(Check, CapsListedViolationsAndValidatesOptions) {
  ZomeModel m = grid(1, 1);
  for (int i = 0; i < 100; ++i) m.nodes.push_back(Q(10 + i, 0));
  CheckOptions o;
  o.maxPerKind = 5;
  const CheckReport r = checkModel(m, o);
  EXPECT_EQ(r.counts.at("unused-node"), 100u);
  EXPECT_EQ(r.violations.size(), 5u);
  EXPECT_EQ(r.total(), 100u);
  EXPECT_EQ(r.toJson()["violation_count"], 100);
  o.maxPerKind = 0;
  EXPECT_THROW(checkModel(m, o), OptionsError);
}

TEST(Check, HugeCoordinatesDoNotCrash) {
  ZomeModel m;
  const int64_t big = int64_t(1) << 61;
  m.nodes = {GVec3{{big, 0}, {0, 0}, {0, 0}}, GVec3{{-big, 0}, {big, 0}, {0, 0}}, GVec3{{0, big}, {0, -big}, {big, 1}}};
  m.panels = {{0, 1, 2}};
  const CheckReport r = checkModel(m);
  EXPECT_FALSE(r.ok());
}

TEST(Check, LargeModelIsFast) {
  // 45 × 45 = 2025 squares, plus a second layer of 2025 squares b0 above: every panel has
  // close neighbours for the broad phase.
  ZomeModel m = grid(45, 45);
  const auto t0 = std::chrono::steady_clock::now();
  const CheckReport r = checkModel(m);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.ok()) << kinds(r);
  EXPECT_EQ(r.stats.faces, 2025u);
  std::cout << "checkModel on 2025 panels: " << s << " s\n";
  EXPECT_LT(s, 5.0);  // well under a second on an idle machine; generous for sanitizer builds
}

TEST(Check, HolesLeftOpenAreCountedInExtraOpenHoles) {
  // A 5 × 5 grid without two inner squares apart from each other: three boundary loops.
  ZomeModel m = grid(5, 5, {{1, 1}, {3, 3}});
  CheckReport r = checkModel(m);
  EXPECT_TRUE(has(r, "boundary-loops")) << kinds(r);
  EXPECT_TRUE(has(r, "euler")) << kinds(r);
  m.extra["openHoles"] = 2;  // what open_holes.hpp writes when it opened two holes
  r = checkModel(m);
  EXPECT_TRUE(r.ok()) << kinds(r);
  m.extra["openHoles"] = 1;  // a count that does not match the loops
  r = checkModel(m);
  EXPECT_TRUE(has(r, "boundary-loops")) << kinds(r);
  EXPECT_NE(r.violations.front().message.find("a disk with 1 holes left open has 2"), std::string::npos)
      << r.violations.front().message;
  m.extra["openHoles"] = "two";
  r = checkModel(m);
  EXPECT_TRUE(has(r, "open-holes")) << kinds(r);
  // A disk that claims an open hole is refused too.
  ZomeModel disk = grid(3, 3);
  disk.extra["openHoles"] = 1;
  EXPECT_TRUE(has(checkModel(disk), "boundary-loops"));
  // Two holes that touch at a node pinch it: refused whatever the count says.
  ZomeModel pinched = grid(4, 4, {{1, 1}, {2, 2}});
  pinched.extra["openHoles"] = 2;
  EXPECT_TRUE(has(checkModel(pinched), "non-manifold-vertex")) << kinds(checkModel(pinched));
}
