#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <random>
#include <thread>
#include <vector>

#include "zome/intersect.hpp"
#include "zome/panels.hpp"

#include "core/sat_reference.hpp"

using namespace zome;
using reference::satIntersect;

namespace {


const Golden kCut = Golden::phiPow(-8);  // ≈ 0.021: cuts a sliver far smaller than any panel feature

// b with its corner at index j cut off by a tiny chord (the corner point itself removed).
std::vector<GVec3> cutCorner(const std::vector<GVec3>& b, size_t j) {
  const size_t n = b.size();
  const GVec3& v = b[j];
  std::vector<GVec3> out;
  for (size_t k = 0; k < n; ++k) {
    if (k != j) {
      out.push_back(b[k]);
      continue;
    }
    out.push_back(v + kCut * (b[(j + n - 1) % n] - v));
    out.push_back(v + kCut * (b[(j + 1) % n] - v));
  }
  return out;
}

// b with a thin strip along its edge (j, j+1) removed: corner j moves towards j−1, corner j+1
// towards j+2, so no point of the edge's line remains.
std::vector<GVec3> cutEdge(const std::vector<GVec3>& b, size_t j) {
  const size_t n = b.size();
  std::vector<GVec3> out = b;
  const size_t j1 = (j + 1) % n;
  out[j] = b[j] + kCut * (b[(j + n - 1) % n] - b[j]);
  out[j1] = b[j1] + kCut * (b[(j1 + 1) % n] - b[j1]);
  return out;
}

// Brute force for panelsIntersect, from the definition: "any common point beyond one shared node
// or one shared full edge", decided by separating axes on shrunken copies.
bool bruteIntersect(const std::vector<GVec3>& a, const std::vector<GVec3>& b) {
  std::vector<std::pair<size_t, size_t>> shared;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j)
      if (a[i] == b[j]) shared.push_back({i, j});
  if (shared.empty()) return satIntersect(a, b);
  if (shared.size() == 1) return satIntersect(a, cutCorner(b, shared[0].second));
  if (shared.size() >= 3) return true;
  const size_t na = a.size(), nb = b.size();
  auto [i0, j0] = shared[0];
  auto [i1, j1] = shared[1];
  const bool edgeA = (i0 + 1) % na == i1 || (i1 + 1) % na == i0;
  const bool edgeB = (j0 + 1) % nb == j1 || (j1 + 1) % nb == j0;
  if (!edgeA || !edgeB) return true;  // a shared diagonal: segment uv is a common, forbidden set
  const size_t jStart = (j0 + 1) % nb == j1 ? j0 : j1;
  return satIntersect(a, cutEdge(b, jStart));
}

std::vector<GVec3> place(const Placement& p, const GVec3& at) {
  std::vector<GVec3> out;
  for (int k = 0; k < p.corners; ++k) out.push_back(at + p.offset[k]);
  return out;
}

std::vector<GVec3> reversed(std::vector<GVec3> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

Strut strutOf(const GVec3& v) {
  auto s = Lattice::instance().strutFor(v);
  EXPECT_TRUE(s.has_value());
  return *s;
}

GVec3 P(int x, int y, int z) { return GVec3{Golden::integer(x), Golden::integer(y), Golden::integer(z)}; }

}  // namespace

TEST(NodeIntersectionTable, FullBuildTimeAndThreadSafety) {
  const NodeIntersectionTable& T = NodeIntersectionTable::instance();
  const auto t0 = std::chrono::steady_clock::now();
  std::thread a([&] { T.buildAll(); }), b([&] { T.buildAll(); });
  a.join();
  b.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(T.rowsBuilt(), kNumDirections * (kNumDirections + 1) / 2);
  std::cout << "node intersection table: 62^4 entries built in " << s << " s (" << T.representativeRows()
            << " rows computed, the others permuted)\n";
  // The 24 signed-permutation symmetries of the lattice (Th) leave about 1953 / 24 orbits of rows.
  EXPECT_GT(T.representativeRows(), kNumDirections * (kNumDirections + 1) / 2 / 48);
  EXPECT_LT(T.representativeRows(), kNumDirections * (kNumDirections + 1) / 2 / 12);
  // Built from the same decision as angleSpansOverlap (checked here on two rows after the
  // concurrent build); the brute-force test below checks it independently.
  const Lattice& L = Lattice::instance();
  for (int d2 = 0; d2 < kNumDirections; ++d2)
    for (int d3 = 0; d3 < kNumDirections; ++d3)
      if (!parallel(L.direction(d2).vector0, L.direction(d3).vector0)) {
        for (int d1 : {40, 55})
          ASSERT_EQ(T.intersects(3, d1, d2, d3), angleSpansOverlap(L.direction(3).vector0, L.direction(d1).vector0,
                                                                   L.direction(d2).vector0, L.direction(d3).vector0));
      }
}

TEST(NodeIntersectionTable, PermutedRowsAgreeWithTheExactTestEntryByEntry) {
  // Whole rows, most of them permutations of their orbit's representative, against the exact
  // test on the directions' vectors.
  const Lattice& L = Lattice::instance();
  const NodeIntersectionTable& T = NodeIntersectionTable::instance();
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> dir(0, kNumDirections - 1);
  int rows = 0;
  while (rows < 12) {
    const int d0 = dir(rng), d1 = dir(rng);
    const GVec3 &u1 = L.direction(d0).vector0, &u2 = L.direction(d1).vector0;
    if (parallel(u1, u2)) continue;
    for (int d2 = 0; d2 < kNumDirections; ++d2)
      for (int d3 = 0; d3 < kNumDirections; ++d3) {
        const GVec3 &v1 = L.direction(d2).vector0, &v2 = L.direction(d3).vector0;
        const bool expected = parallel(v1, v2) || angleSpansOverlap(u1, u2, v1, v2);
        ASSERT_EQ(T.intersects(d0, d1, d2, d3), expected) << d0 << " " << d1 << " " << d2 << " " << d3;
      }
    ++rows;
  }
}

TEST(NodeIntersectionTable, AgreesWithSegmentTriangleBruteForce) {
  // Independent test of the closed angle spans at v = 0: span (u1, u2) scaled far out as a triangle,
  // and the chord [v1, v2] of the other span, which every ray of that span crosses.
  const Lattice& L = Lattice::instance();
  const NodeIntersectionTable& T = NodeIntersectionTable::instance();
  const Golden big = Golden::phiPow(10);  // ≈ 123
  std::mt19937 rng(4242);
  std::uniform_int_distribution<int> dir(0, kNumDirections - 1);
  int checked = 0, hits = 0;
  for (int it = 0; it < 30000; ++it) {
    const int d0 = dir(rng), d1 = dir(rng), d2 = dir(rng), d3 = dir(rng);
    const GVec3 &u1 = L.direction(d0).vector0, &u2 = L.direction(d1).vector0;
    const GVec3 &v1 = L.direction(d2).vector0, &v2 = L.direction(d3).vector0;
    if (parallel(u1, u2) || parallel(v1, v2)) {
      EXPECT_TRUE(T.intersects(d0, d1, d2, d3));
      continue;
    }
    const bool ref = segmentTriangle(v1, v2, GVec3{}, big * u1, big * u2) != SegmentTriangle::Disjoint;
    ASSERT_EQ(T.intersects(d0, d1, d2, d3), ref) << d0 << " " << d1 << " " << d2 << " " << d3;
    EXPECT_EQ(T.intersects(d2, d3, d0, d1), ref);  // symmetric
    EXPECT_EQ(T.intersects(d1, d0, d3, d2), ref);  // edge order does not matter
    ++checked;
    hits += ref;
  }
  EXPECT_GT(checked, 25000);
  EXPECT_GT(hits, 1000);
  EXPECT_GT(checked - hits, 1000);
  EXPECT_THROW(T.intersects(0, 1, 2, 62), Error);
}

TEST(PanelsIntersect, HandMadeCases) {
  // Lattice squares and triangles on b0 = (2+2φ)·unit struts, z = 0 plane unless stated.
  const Golden b{2, 2};
  auto Q = [&](int x, int y, int z) { return GVec3{(int64_t)x * b, (int64_t)y * b, (int64_t)z * b}; };
  const std::vector<GVec3> sq = {Q(0, 0, 0), Q(1, 0, 0), Q(1, 1, 0), Q(0, 1, 0)};
  // Shared edge, coplanar, opposite sides: a proper mesh.
  EXPECT_FALSE(panelsIntersect(sq, {Q(1, 0, 0), Q(0, 0, 0), Q(0, -1, 0), Q(1, -1, 0)}));
  // Shared edge, coplanar, same side (fold-over).
  EXPECT_TRUE(panelsIntersect(sq, {Q(0, 0, 0), Q(1, 0, 0), Q(1, 2, 0), Q(0, 2, 0)}));
  // Shared edge, different planes (a hinge): fine whichever way it folds.
  EXPECT_FALSE(panelsIntersect(sq, {Q(1, 0, 0), Q(0, 0, 0), Q(0, 0, 1), Q(1, 0, 1)}));
  EXPECT_FALSE(panelsIntersect(sq, {Q(1, 0, 0), Q(0, 0, 0), Q(0, 1, 1), Q(1, 1, 1)}));
  // Shared diagonal of the square, other panel not coplanar: they cross along the diagonal.
  EXPECT_TRUE(panelsIntersect(sq, {Q(0, 0, 0), Q(1, 1, 0), Q(0, 0, 1)}));
  // One shared node, coplanar, disjoint spans / overlapping spans.
  EXPECT_FALSE(panelsIntersect(sq, {Q(0, 0, 0), Q(-1, 0, 0), Q(-1, -1, 0), Q(0, -1, 0)}));
  EXPECT_TRUE(panelsIntersect(sq, {Q(0, 0, 0), Q(1, -1, 0), Q(2, 1, 0)}));
  // One shared node, edges along the same ray with different lengths: a T-junction.
  EXPECT_TRUE(panelsIntersect(sq, {Q(0, 0, 0), Q(2, 0, 0), Q(2, -1, 0)}));
  // One shared node, different planes: pierces / only touches at the node.
  EXPECT_TRUE(panelsIntersect(sq, {Q(0, 0, 0), Q(1, 1, 1), Q(1, 1, -1)}));
  EXPECT_FALSE(panelsIntersect(sq, {Q(0, 0, 0), Q(-1, 0, 1), Q(0, -1, 1)}));
  // No shared node: coplanar overlap, crossing, corner on an edge, apart.
  const GVec3 h{Golden(1, 1), Golden(1, 1), Golden(0, 0)};  // the square's centre
  EXPECT_TRUE(panelsIntersect(sq, {h, h + Q(2, 0, 0), h + Q(0, 2, 0)}));
  EXPECT_TRUE(panelsIntersect(sq, {h - Q(0, 0, 1), h + Q(0, 0, 1), h + Q(3, 0, 0)}));
  EXPECT_TRUE(panelsIntersect(sq, {Q(1, 0, 0) + GVec3{Golden(), Golden(1, 1), Golden()}, Q(2, 0, 0), Q(2, 1, 0)}));
  EXPECT_FALSE(panelsIntersect(sq, {Q(2, 0, 0), Q(3, 0, 0), Q(3, 1, 0)}));
  EXPECT_FALSE(panelsIntersect(sq, {Q(0, 0, 1), Q(1, 0, 1), Q(1, 1, 1)}));
  // Identical panels and reversed duplicates.
  EXPECT_TRUE(panelsIntersect(sq, sq));
  EXPECT_TRUE(panelsIntersect(sq, reversed(sq)));
  EXPECT_THROW(panelsIntersect(sq, {Q(0, 0, 0), Q(1, 0, 0)}), Error);
}

TEST(PanelsIntersect, RealPanelsAgreeWithBruteForce) {
  const Lattice& L = Lattice::instance();
  const PanelTable& T = PanelTable::instance();
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> strutDist(0, kNumStruts - 1);
  auto randomPlacement = [&](Strut s) -> const Placement& {
    const auto& list = T.placements(s);
    std::uniform_int_distribution<size_t> d(0, list.size() - 1);
    return list[d(rng)];
  };
  int counts[4] = {0, 0, 0, 0}, hitsBy[4] = {0, 0, 0, 0};
  for (int it = 0; it < 6000; ++it) {
    const Strut sa = Strut::fromId(strutDist(rng));
    const std::vector<GVec3> a = place(randomPlacement(sa), GVec3{});
    std::uniform_int_distribution<size_t> corner(0, a.size() - 1);
    std::vector<GVec3> b;
    const int mode = it % 3;
    if (mode == 0) {
      // On one of a's edges, either way round: two shared nodes (or more by coincidence).
      const size_t i = corner(rng);
      const GVec3 &p = a[i], &q = a[(i + 1) % a.size()];
      b = (rng() & 1) ? place(randomPlacement(strutOf(q - p)), p) : place(randomPlacement(strutOf(p - q)), q);
    } else if (mode == 1) {
      // From one of a's corners along any strut: usually one shared node.
      b = place(randomPlacement(Strut::fromId(strutDist(rng))), a[corner(rng)]);
    } else {
      // From a node one strut away from a corner: usually nothing shared, often close.
      const GVec3 start = a[corner(rng)] + L.strutVector(Strut::fromId(strutDist(rng)));
      b = place(randomPlacement(Strut::fromId(strutDist(rng))), start);
    }
    const bool ref = bruteIntersect(a, b);
    const bool got = panelsIntersect(a, b);
    int shared = 0;
    for (const auto& p : a) shared += std::count(b.begin(), b.end(), p) > 0;
    ASSERT_EQ(got, ref) << "iteration " << it << ", shared nodes " << shared;
    EXPECT_EQ(panelsIntersect(b, a), ref);
    EXPECT_EQ(panelsIntersect(reversed(a), b), ref);
    ++counts[std::min(shared, 3)];
    hitsBy[std::min(shared, 3)] += ref;
  }
  // Every kind of contact occurs, with both answers.
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(counts[k], 300) << k;
    EXPECT_GT(hitsBy[k], 30) << k;
    EXPECT_GT(counts[k] - hitsBy[k], 30) << k;
  }
}

TEST(PanelsIntersect, StrutsAndSlots) {
  const Lattice& L = Lattice::instance();
  const GVec3 o = P(1, 2, 3);
  for (int d = 0; d < kNumDirections; ++d) {
    const GVec3 b0 = o + L.strutVector(d, 0), b2 = o + L.strutVector(d, 2);
    EXPECT_TRUE(strutThroughNode(o, b2, b0));
    EXPECT_FALSE(strutThroughNode(o, b0, b2));
    EXPECT_TRUE(slotConflict(o, b0, b2));
    EXPECT_FALSE(slotConflict(o, b0, b0));
    EXPECT_FALSE(slotConflict(o, b0, o + L.strutVector(L.direction(d).opposite, 0)));
    EXPECT_EQ(slotOf(o, b2), d);
    EXPECT_EQ(slotOf(o, o + L.strutVector(d, 0) + L.strutVector(d, 2)), d);  // not a strut, still a slot
  }
  EXPECT_EQ(slotOf(o, o + P(1, 2, 3)), -1);
}
