#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "zome/panels.hpp"
#include "zome/planes.hpp"

using namespace zome;

namespace {

const Lattice& L() { return Lattice::instance(); }
const PanelTable& T() { return PanelTable::instance(); }

bool leftTurn(const GVec3& a, const GVec3& b, const GVec3& n) { return dot(cross(a, b), n).sign() > 0; }

std::vector<GVec3> cornersOf(const Placement& p) { return {p.offset.begin(), p.offset.begin() + p.corners}; }

// Independent enumeration (no plane set): every closed loop s, t, u, c of struts that is exactly
// planar and turns strictly left at all four corners; and every closed triangle s, t, c.
std::pair<int, int> bruteForceCounts(Strut s) {
  const GVec3& v = L().strutVector(s);
  int tri = 0, quad = 0;
  for (int tid = 0; tid < kNumStruts; ++tid) {
    const GVec3& vt = L().strutVector(Strut::fromId(tid));
    const GVec3 n = cross(v, vt);
    if (n.isZero()) continue;
    if (L().strutFor(-(v + vt))) ++tri;
    for (int uid = 0; uid < kNumStruts; ++uid) {
      const GVec3& vu = L().strutVector(Strut::fromId(uid));
      if (!triple(v, vt, vu).isZero()) continue;
      auto c = L().strutFor(-(v + vt + vu));
      if (!c) continue;
      const GVec3& vc = L().strutVector(*c);
      if (leftTurn(v, vt, n) && leftTurn(vt, vu, n) && leftTurn(vu, vc, n) && leftTurn(vc, v, n)) ++quad;
    }
  }
  return {tri, quad};
}

}  // namespace

TEST(PanelTable, ClassCounts) {
  EXPECT_EQ(T().triangleCount(), 29);
  EXPECT_EQ(T().quadCount(), 118);
  EXPECT_EQ(T().classes().size(), 147u);
  EXPECT_EQ(T().parallelogramCount(), 45);
  int nonParallelogram = 0;
  for (const PanelClass& c : T().classes()) nonParallelogram += c.corners == 4 && !c.parallelogram;
  EXPECT_EQ(nonParallelogram, 73);
}

TEST(PanelTable, ClassesAreOrderedNamedAndCanonical) {
  std::set<std::string> names;
  int flexible = 0;
  for (const PanelClass& c : T().classes()) {
    EXPECT_EQ(&T().panelClass(c.index), &c);
    const bool tri = c.index < 29;
    EXPECT_EQ(c.corners, tri ? 3 : 4) << c.name;
    EXPECT_EQ((int)c.edgeKinds.size(), c.corners);
    char buf[8];
    std::snprintf(buf, sizeof buf, tri ? "T%02d" : "Q%03d", tri ? c.index + 1 : c.index - 28);
    EXPECT_EQ(c.name, buf);
    names.insert(c.name);
    std::vector<int> k;
    for (const StrutKind& s : c.edgeKinds) k.push_back(s.index());
    EXPECT_EQ(canonicalKindSequence(k), k) << c.name;
    EXPECT_EQ(c.parallelogram, c.corners == 4 && k[0] == k[2] && k[1] == k[3]) << c.name;
    EXPECT_EQ(T().classOfKinds(c.edgeKinds), c.index);
    EXPECT_GT(c.placements, 0) << c.name;
    // Triangles and non-parallelogram quads are one shape each; parallelogram sequences flex.
    if (c.corners == 3 || !c.parallelogram) {
      EXPECT_EQ(c.shapes, 1) << c.name;
    } else {
      EXPECT_GE(c.shapes, 1) << c.name;
      flexible += c.shapes > 1;
    }
    if (c.index > 0 && c.corners == T().panelClass(c.index - 1).corners) {
      std::vector<int> prev;
      for (const StrutKind& s : T().panelClass(c.index - 1).edgeKinds) prev.push_back(s.index());
      EXPECT_LT(prev, k) << "classes sorted by canonical sequence";
    }
  }
  EXPECT_EQ(names.size(), 147u);
  // Only the six all-red parallelograms (red axes meet only in type-1 planes) have one shape.
  EXPECT_EQ(flexible, 39);
  EXPECT_EQ(T().panelClass(0).name, "T01");
  EXPECT_EQ(T().panelClass(29).name, "Q001");
  EXPECT_EQ(T().panelClass(146).name, "Q118");
  // 29 triangles + 73 one-shape quads + 123 parallelogram shapes.
  EXPECT_EQ(T().shapeCount(), 225);
  // The equilateral B0 triangle and the B0 rhombi (square, 60°, 72°, 36°).
  const int t = T().classOfKinds({{Color::Blue, 0}, {Color::Blue, 0}, {Color::Blue, 0}});
  ASSERT_GE(t, 0);
  EXPECT_EQ(T().panelClass(t).name, "T01");
  const int q = T().classOfKinds(std::vector<StrutKind>(4, StrutKind{Color::Blue, 0}));
  ASSERT_GE(q, 0);
  EXPECT_EQ(T().panelClass(q).shapes, 4);
}

TEST(PanelTable, TriangleClassesAreCongruenceClasses) {
  // The 9 strut kinds have 9 distinct lengths, so a triangle is fixed by its kind multiset; the
  // oriented sequences (rotation only) give 39 = 29 + 10 chiral pairs merged by reversal.
  std::set<double> kindLengths;
  for (int sid = 0; sid < kNumStruts; ++sid) kindLengths.insert(std::round(L().strutLength(Strut::fromId(sid)) * 1e6));
  EXPECT_EQ(kindLengths.size(), 9u);
  std::set<std::vector<int>> oriented;
  for (int sid = 0; sid < kNumStruts; ++sid)
    for (const Placement& p : T().placements(Strut::fromId(sid))) {
      if (p.corners != 3) continue;
      std::vector<int> k = {L().kind(p.edges[0]).index(), L().kind(p.edges[1]).index(), L().kind(p.edges[2]).index()};
      std::vector<int> best = k;
      for (int r = 1; r < 3; ++r) best = std::min(best, std::vector<int>{k[r], k[(r + 1) % 3], k[(r + 2) % 3]});
      oriented.insert(best);
    }
  EXPECT_EQ(oriented.size(), 39u);
}

TEST(PanelTable, TotalsAndAverages) {
  EXPECT_EQ(T().totalTrianglePlacements(), 8100);
  EXPECT_EQ(T().totalQuadPlacements(), 68520);
  EXPECT_DOUBLE_EQ(T().averageTriangles(), 8100.0 / 186);  // 43.548...
  EXPECT_DOUBLE_EQ(T().averageQuads(), 68520.0 / 186);     // 368.387...
  EXPECT_NEAR(T().averageTriangles(), 43.5, 0.1);
  EXPECT_NEAR(T().averageQuads(), 368, 0.5);
  long sumClasses = 0;
  for (const PanelClass& c : T().classes()) sumClasses += c.placements;
  EXPECT_EQ(sumClasses, 8100 + 68520);
}

TEST(PanelTable, CountsPerStrutKind) {
  // Icosahedral symmetry: every strut of a kind has the same placements count.
  const int tri[9] = {28, 52, 34, 36, 54, 42, 60, 70, 40};   // B0 B1 B2 Y0 Y1 Y2 R0 R1 R2
  const int quad[9] = {342, 350, 336, 366, 366, 354, 470, 450, 410};
  for (int sid = 0; sid < kNumStruts; ++sid) {
    const Strut s = Strut::fromId(sid);
    const int k = L().kind(s).index();
    EXPECT_EQ(T().triangleCount(s), tri[k]) << L().kind(s).name();
    EXPECT_EQ((int)T().placements(s).size() - T().triangleCount(s), quad[k]) << L().kind(s).name();
  }
}

TEST(PanelTable, EveryPlacementIsExact) {
  const PlaneSet& P = PlaneSet::instance();
  for (int sid = 0; sid < kNumStruts; ++sid) {
    const Strut s = Strut::fromId(sid);
    const auto& list = T().placements(s);
    for (size_t i = 0; i < list.size(); ++i) {
      const Placement& p = list[i];
      ASSERT_EQ(p.corners, (int)i < T().triangleCount(s) ? 3 : 4);
      ASSERT_EQ(p.edges[0], s);
      ASSERT_TRUE(p.offset[0].isZero());
      ASSERT_EQ(p.offset[1], L().strutVector(s));
      const int n = p.corners;
      GVec3 sum{};
      for (int e = 0; e < n; ++e) {
        ASSERT_EQ(p.offset[(e + 1) % n] - p.offset[e], L().strutVector(p.edges[e])) << sid << " " << i;
        sum += L().strutVector(p.edges[e]);
      }
      ASSERT_TRUE(sum.isZero());
      ASSERT_EQ(p.normal, cross(p.offset[1] - p.offset[0], p.offset[2] - p.offset[1]));
      ASSERT_FALSE(p.normal.isZero());
      for (int e = 0; e < n; ++e) {
        const GVec3& a = L().strutVector(p.edges[e]);
        const GVec3& b = L().strutVector(p.edges[(e + 1) % n]);
        ASSERT_TRUE(leftTurn(a, b, p.normal)) << "strictly convex, corner " << e;
        ASSERT_TRUE(dot(p.normal, a).isZero()) << "planar";
        ASSERT_TRUE(P.contains(p.plane, p.edges[e].direction));
      }
      ASSERT_TRUE(parallel(P.plane(p.plane).normal, p.normal));
      ASSERT_EQ(T().classify(cornersOf(p)), p.panelClass);
      ASSERT_EQ(T().panelClass(p.panelClass).corners, n);
    }
  }
}

TEST(PanelTable, PlacementsAreUniqueAndOrdered) {
  for (int sid = 0; sid < kNumStruts; sid += 7) {
    const Strut s = Strut::fromId(sid);
    const auto& list = T().placements(s);
    std::set<std::vector<GVec3>> seen;
    for (size_t i = 0; i < list.size(); ++i) {
      EXPECT_TRUE(seen.insert(cornersOf(list[i])).second) << "duplicate placement " << i;
      if (i == 0 || list[i].corners != list[i - 1].corners) continue;
      const auto key = [](const Placement& p) { return std::make_pair(p.edges[1].id(), p.edges[2].id()); };
      EXPECT_LT(key(list[i - 1]), key(list[i]));
    }
  }
}

TEST(PanelTable, PlacementsEndingAtListEveryPlacementWithThatLastCorner) {
  // placementsEndingAt(s, d): exactly the placements of s whose last corner (the one joined to
  // the anchor) is at offset d, in increasing index order; none for an offset no panel ends at.
  long listed = 0;
  for (int sid = 0; sid < kNumStruts; ++sid) {
    const Strut s = Strut::fromId(sid);
    const auto& list = T().placements(s);
    std::map<std::vector<int64_t>, std::vector<int>> byLast;  // a linear scan, by coefficients
    for (int i = 0; i < (int)list.size(); ++i) {
      const auto c = list[i].offset[list[i].corners - 1].coefficients();
      byLast[std::vector<int64_t>(c.begin(), c.end())].push_back(i);
    }
    for (const auto& [key, want] : byLast) {
      std::array<int64_t, 6> c;
      std::copy(key.begin(), key.end(), c.begin());
      const PlacementRun run = T().placementsEndingAt(s, GVec3::fromCoefficients(c));
      EXPECT_EQ(std::vector<int>(run.begin(), run.end()), want) << "strut " << sid;
      listed += (long)run.size();
    }
    EXPECT_TRUE(T().placementsEndingAt(s, GVec3{}).empty()) << "no panel ends at its anchor";
    EXPECT_TRUE(T().placementsEndingAt(s, L().strutVector(s)).empty()) << "nor at its strut's end";
  }
  EXPECT_EQ(listed, T().totalTrianglePlacements() + T().totalQuadPlacements());
}

TEST(PanelTable, TrianglesLieInPlaneTypesOneTwoThreeFive) {
  const PlaneSet& P = PlaneSet::instance();
  std::array<long, 6> tri{}, quad{};
  for (int sid = 0; sid < kNumStruts; ++sid)
    for (const Placement& p : T().placements(Strut::fromId(sid)))
      ++(p.corners == 3 ? tri : quad)[P.plane(p.plane).type - 1];
  EXPECT_GT(tri[0], 0);
  EXPECT_GT(tri[1], 0);
  EXPECT_GT(tri[2], 0);
  EXPECT_EQ(tri[3], 0) << "type 4 holds no triangle";
  EXPECT_GT(tri[4], 0);
  EXPECT_EQ(tri[5], 0) << "type 6 holds no triangle";
  for (int t = 0; t < 6; ++t) EXPECT_GT(quad[t], 0) << "type " << t + 1;
}

TEST(PanelTable, MatchesBruteForceEnumeration) {
  // One strut of every kind (ids: direction * 3 + length), checked against a plane-free search.
  for (int d : {0, 30, 50})
    for (int l = 0; l < kNumLengths; ++l) {
      const Strut s{d, l};
      const auto [tri, quad] = bruteForceCounts(s);
      EXPECT_EQ(T().triangleCount(s), tri) << L().kind(s).name();
      EXPECT_EQ((int)T().placements(s).size() - T().triangleCount(s), quad) << L().kind(s).name();
    }
}

TEST(PanelTable, ClassifyIsInvariantUnderRelabelingAndTranslation) {
  const GVec3 shift{{3, -2}, {0, 5}, {-7, 1}};
  for (int sid : {0, 31, 95, 170}) {
    for (const Placement& p : T().placements(Strut::fromId(sid))) {
      std::vector<GVec3> c = cornersOf(p);
      for (GVec3& x : c) x += shift;
      std::rotate(c.begin(), c.begin() + 1, c.end());
      ASSERT_EQ(T().classify(c), p.panelClass);
      std::reverse(c.begin(), c.end());
      ASSERT_EQ(T().classify(c), p.panelClass);
    }
  }
}

TEST(PanelTable, ClassifyRejectsNonPanels) {
  const GVec3 b0 = L().strutVector(0, 0), b1 = L().strutVector(0, 1), b2 = L().strutVector(0, 2);
  EXPECT_EQ(T().classify({}), -1);
  EXPECT_EQ(T().classify({GVec3{}, b0}), -1);
  // A straight corner: b0 then b1 along +x (b0 + b1 = b2), closed by a triangle on b2.
  const Placement* onB2 = &T().placements(Strut{0, 2})[0];
  ASSERT_EQ(onB2->corners, 3);
  EXPECT_GE(T().classify({GVec3{}, b2, onB2->offset[2]}), 0);
  EXPECT_EQ(T().classify({GVec3{}, b0, b2, onB2->offset[2]}), -1);
  // A collapsed triangle and an edge that is not a strut.
  EXPECT_EQ(T().classify({GVec3{}, b0, b1}), -1);
  EXPECT_EQ(T().classify({GVec3{}, b0, GVec3{{1, 0}, {1, 0}, {1, 0}}}), -1);
  // Coordinates too large for exact arithmetic are reported, never wrapped silently.
  const GVec3 big{{int64_t(3) << 61, 0}, {0, 0}, {0, 0}};
  EXPECT_THROW(T().classify({big, -big, GVec3{}}), NumericError);
  // Five corners are not a panel of P.
  EXPECT_EQ(T().classify({GVec3{}, b0, b0 + b0, b0 + b0 + b0, b2}), -1);

  // Closed 4-loops of struts that are not panels: search exhaustively from one strut and check
  // that the non-planar, the folded and the reflex ones are all rejected.
  const GVec3& v = b0;
  int nonPlanar = 0, nonConvex = 0;
  for (int tid = 0; tid < kNumStruts && (nonPlanar < 20 || nonConvex < 20); ++tid) {
    const GVec3& vt = L().strutVector(Strut::fromId(tid));
    for (int uid = 0; uid < kNumStruts; ++uid) {
      const GVec3& vu = L().strutVector(Strut::fromId(uid));
      auto c = L().strutFor(-(v + vt + vu));
      if (!c || cross(v, vt).isZero()) continue;
      const std::vector<GVec3> quad = {GVec3{}, v, v + vt, v + vt + vu};
      const GVec3 n = cross(v, vt);
      const GVec3& vc = L().strutVector(*c);
      const bool planar = triple(v, vt, vu).isZero();
      const bool convex = leftTurn(vt, vu, n) && leftTurn(vu, vc, n) && leftTurn(vc, v, n);
      if (!planar) {
        ++nonPlanar;
        ASSERT_EQ(T().classify(quad), -1);
      } else if (!convex) {
        ++nonConvex;
        ASSERT_EQ(T().classify(quad), -1);
      } else {
        ASSERT_GE(T().classify(quad), 0);
      }
    }
  }
  EXPECT_GE(nonPlanar, 20);
  EXPECT_GE(nonConvex, 20);
}

TEST(PanelTable, ShapesAreCongruenceClasses) {
  ASSERT_EQ(T().shapeCount(), 225);
  std::vector<int> used(225, 0);
  int next = 0;
  for (const PanelClass& c : T().classes()) {
    EXPECT_EQ(c.firstShape, next) << c.name;
    next += c.shapes;
  }
  EXPECT_EQ(next, 225);
  for (int sid = 0; sid < kNumStruts; ++sid)
    for (const Placement& p : T().placements(Strut::fromId(sid))) {
      const PanelClass& c = T().panelClass(p.panelClass);
      ASSERT_GE(p.shape, c.firstShape);
      ASSERT_LT(p.shape, c.firstShape + c.shapes);
      used[p.shape] = 1;
    }
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), 225);
  // Symmetries of the system (a coordinate mirror, a cyclic coordinate permutation) and
  // relabeling keep the shape; same-class placements of different shape differ in a diagonal.
  for (int sid : {0, 1, 2, 40, 100}) {
    for (const Placement& p : T().placements(Strut::fromId(sid))) {
      std::vector<GVec3> c = cornersOf(p);
      ASSERT_EQ(T().shapeOf(c), p.shape);
      std::vector<GVec3> mirror = c, turned = c;
      for (GVec3& x : mirror) x.x = -x.x;
      for (GVec3& x : turned) x = GVec3{x.y, x.z, x.x};
      std::reverse(turned.begin(), turned.end());
      ASSERT_EQ(T().shapeOf(mirror), p.shape);
      ASSERT_EQ(T().shapeOf(turned), p.shape);
    }
  }
  const auto& list = T().placements(Strut{0, 0});
  for (const Placement& a : list)
    for (const Placement& b : list)
      if (a.corners == 4 && b.corners == 4 && a.panelClass == b.panelClass && a.shape != b.shape) {
        const Golden da = norm2(a.offset[2] - a.offset[0]), db = norm2(b.offset[2] - b.offset[0]);
        const Golden ea = norm2(a.offset[3] - a.offset[1]), eb = norm2(b.offset[3] - b.offset[1]);
        EXPECT_FALSE((da == db && ea == eb) || (da == eb && ea == db));
      }
  EXPECT_EQ(T().shapeOf({GVec3{}, L().strutVector(0, 0)}), -1);
}

TEST(PanelTable, CanonicalKindSequence) {
  EXPECT_EQ(canonicalKindSequence({2, 0, 1}), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(canonicalKindSequence({2, 1, 0}), (std::vector<int>{0, 1, 2}));  // reversal
  EXPECT_EQ(canonicalKindSequence({3, 1, 3, 0}), (std::vector<int>{0, 3, 1, 3}));
  EXPECT_EQ(canonicalKindSequence({5, 4, 5, 4}), (std::vector<int>{4, 5, 4, 5}));
  EXPECT_EQ(T().classOfKinds({}), -1);
  EXPECT_EQ(T().classOfKinds({{Color::Red, 2}, {Color::Red, 2}, {Color::Red, 2}}), -1);  // no such triangle
}

TEST(PanelTable, BuiltOnceSharedBetweenThreadsAndFast) {
  std::vector<const PanelTable*> seen(4, nullptr);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back([&seen, i] { seen[i] = &PanelTable::instance(); });
  for (auto& t : threads) t.join();
  for (const PanelTable* p : seen) EXPECT_EQ(p, &PanelTable::instance());
  // Release builds take ~0.2 s; the bound is loose for sanitizer and debug builds.
  EXPECT_LT(T().buildSeconds(), 5.0);
  EXPECT_GT(T().buildSeconds(), 0.0);
}
