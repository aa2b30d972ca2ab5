#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "zome/geometry.hpp"
#include "zome/lattice.hpp"

#include "core/sat_reference.hpp"

using namespace zome;
using reference::satIntersect;

namespace {

GVec3 P(int x, int y, int z) { return GVec3{Golden::integer(x), Golden::integer(y), Golden::integer(z)}; }


GVec3 randomPoint(std::mt19937& rng, int range, bool golden) {
  std::uniform_int_distribution<int> d(-range, range);
  auto g = [&] { return Golden(d(rng), golden ? d(rng) : 0); };
  return {g(), g(), g()};
}

}  // namespace

TEST(Geometry, OrientationAndCollinearity) {
  EXPECT_EQ(orient3d(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0, 0, 1)), 1);
  EXPECT_EQ(orient3d(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0, 0, -1)), -1);
  EXPECT_EQ(orient3d(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(5, 7, 0)), 0);
  EXPECT_TRUE(collinear(P(0, 0, 0), P(1, 2, 3), P(-2, -4, -6)));
  EXPECT_FALSE(collinear(P(0, 0, 0), P(1, 2, 3), P(-2, -4, -5)));
  // A golden-ratio point that is off the line by about 8e-3 (89 − 55φ), decided exactly.
  const GVec3 a{}, b{Golden(55, 0), Golden(0, 0), Golden(0, 0)};
  const GVec3 p{Golden(0, 55), Golden(89, -55), Golden(0, 0)};
  EXPECT_FALSE(collinear(a, b, p));
  EXPECT_TRUE(coplanar({P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0)}));
  EXPECT_FALSE(coplanar({P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 1)}));
  EXPECT_TRUE(coplanar({P(0, 0, 0), P(0, 0, 0), P(1, 1, 1), P(2, 2, 2), P(0, 1, 5)}));
}

TEST(Geometry, StrictConvexity) {
  EXPECT_TRUE(strictlyConvexPlanar({P(0, 0, 0), P(2, 0, 0), P(0, 2, 0)}));
  EXPECT_TRUE(strictlyConvexPlanar({P(0, 0, 0), P(2, 0, 0), P(2, 2, 0), P(0, 2, 0)}));
  EXPECT_TRUE(strictlyConvexPlanar({P(0, 2, 0), P(2, 2, 0), P(2, 0, 0), P(0, 0, 0)}));  // clockwise too
  EXPECT_FALSE(strictlyConvexPlanar({P(0, 0, 0), P(2, 0, 0), P(1, 1, 0), P(2, 2, 0)}));  // reflex
  EXPECT_FALSE(strictlyConvexPlanar({P(0, 0, 0), P(2, 0, 0), P(0, 2, 0), P(2, 2, 0)}));  // bow-tie
  EXPECT_FALSE(strictlyConvexPlanar({P(0, 0, 0), P(1, 0, 0), P(2, 0, 0), P(0, 2, 0)}));  // straight corner
  EXPECT_FALSE(strictlyConvexPlanar({P(0, 0, 0), P(2, 0, 0), P(2, 2, 1), P(0, 2, 0)}));  // not planar
  EXPECT_FALSE(strictlyConvexPlanar({P(0, 0, 0), P(2, 0, 0), P(2, 0, 0), P(0, 2, 0)}));  // repeated corner
  EXPECT_FALSE(strictlyConvexPlanar({P(0, 0, 0), P(2, 0, 0), P(4, 0, 0)}));              // degenerate
  // Pentagram: every corner turns the same way, yet the boundary winds twice.
  EXPECT_FALSE(strictlyConvexPlanar({P(0, 10, 0), P(6, -8, 0), P(-9, 3, 0), P(9, 3, 0), P(-6, -8, 0)}));
  EXPECT_TRUE(strictlyConvexPlanar({P(0, 10, 0), P(9, 3, 0), P(6, -8, 0), P(-6, -8, 0), P(-9, 3, 0)}));
}

TEST(Geometry, NodeInsideLongStrut) {
  // b2 = b0 + b1: the end of a b0 laid along a b2 from the same node is strictly inside the b2.
  const Lattice& L = Lattice::instance();
  for (int d = 0; d < kNumDirections; ++d) {
    const GVec3 o = P(3, -1, 2);
    const GVec3 end2 = o + L.strutVector(d, 2);
    EXPECT_TRUE(strictlyInsideSegment(o + L.strutVector(d, 0), o, end2));
    EXPECT_TRUE(strictlyInsideSegment(o + L.strutVector(d, 1), o, end2));
    EXPECT_FALSE(strictlyInsideSegment(o, o, end2));
    EXPECT_FALSE(strictlyInsideSegment(end2, o, end2));
    EXPECT_FALSE(strictlyInsideSegment(o - L.strutVector(d, 0), o, end2));
    EXPECT_FALSE(strictlyInsideSegment(o + L.strutVector(d, 0) + L.strutVector((d + 1) % kNumDirections, 0), o, end2));
  }
}

TEST(Geometry, SegmentSegment) {
  EXPECT_TRUE(segmentsIntersect(P(0, 0, 0), P(2, 2, 0), P(0, 2, 0), P(2, 0, 0)));   // crossing
  EXPECT_TRUE(segmentsIntersect(P(0, 0, 0), P(2, 0, 0), P(2, 0, 0), P(2, 5, 0)));   // shared end
  EXPECT_TRUE(segmentsIntersect(P(0, 0, 0), P(2, 0, 0), P(1, 0, 0), P(1, 5, 0)));   // T
  EXPECT_TRUE(segmentsIntersect(P(0, 0, 0), P(4, 0, 0), P(3, 0, 0), P(7, 0, 0)));   // collinear overlap
  EXPECT_FALSE(segmentsIntersect(P(0, 0, 0), P(2, 0, 0), P(3, 0, 0), P(7, 0, 0)));  // collinear apart
  EXPECT_FALSE(segmentsIntersect(P(0, 0, 0), P(2, 0, 0), P(0, 1, 0), P(2, 1, 0)));  // parallel
  EXPECT_FALSE(segmentsIntersect(P(0, 0, 0), P(2, 2, 0), P(0, 2, 1), P(2, 0, 1)));  // skew
  EXPECT_FALSE(segmentsIntersect(P(0, 0, 0), P(2, 0, 0), P(3, -1, 0), P(3, 1, 0)));  // coplanar miss
}

TEST(Geometry, SegmentTriangle) {
  const GVec3 a = P(0, 0, 0), b = P(4, 0, 0), c = P(0, 4, 0);
  EXPECT_EQ(segmentTriangle(P(1, 1, -1), P(1, 1, 1), a, b, c), SegmentTriangle::Crossing);
  EXPECT_EQ(segmentTriangle(P(1, 1, 0), P(1, 1, 1), a, b, c), SegmentTriangle::Crossing);   // endpoint on face
  EXPECT_EQ(segmentTriangle(P(2, 2, -1), P(2, 2, 1), a, b, c), SegmentTriangle::Crossing);  // through an edge
  EXPECT_EQ(segmentTriangle(P(4, 0, -1), P(4, 0, 1), a, b, c), SegmentTriangle::Crossing);  // through a corner
  EXPECT_EQ(segmentTriangle(P(3, 3, -1), P(3, 3, 1), a, b, c), SegmentTriangle::Disjoint);
  EXPECT_EQ(segmentTriangle(P(1, 1, 1), P(1, 1, 3), a, b, c), SegmentTriangle::Disjoint);
  EXPECT_EQ(segmentTriangle(P(1, 1, 0), P(2, 1, 0), a, b, c), SegmentTriangle::CoplanarOverlap);  // inside
  EXPECT_EQ(segmentTriangle(P(-1, 1, 0), P(5, 1, 0), a, b, c), SegmentTriangle::CoplanarOverlap);  // across
  EXPECT_EQ(segmentTriangle(P(-1, 5, 0), P(5, 5, 0), a, b, c), SegmentTriangle::Disjoint);
  EXPECT_THROW(segmentTriangle(a, b, a, b, P(8, 0, 0)), Error);
}

TEST(Geometry, TriangleTriangleCases) {
  const GVec3 a = P(0, 0, 0), b = P(4, 0, 0), c = P(0, 4, 0);
  EXPECT_EQ(triangleTriangle(a, b, c, P(1, 1, -1), P(1, 1, 1), P(5, 5, 1)), TriangleTriangle::Crossing);
  EXPECT_EQ(triangleTriangle(a, b, c, P(1, 1, 1), P(2, 1, 1), P(1, 2, 1)), TriangleTriangle::Disjoint);
  EXPECT_EQ(triangleTriangle(a, b, c, P(1, 1, 0), P(2, 1, 0), P(1, 2, 0)), TriangleTriangle::CoplanarOverlap);
  EXPECT_EQ(triangleTriangle(a, b, c, P(4, 4, 0), P(8, 4, 0), P(4, 8, 0)), TriangleTriangle::Disjoint);
  EXPECT_EQ(triangleTriangle(a, b, c, b, P(8, 0, 0), P(4, 4, 0)), TriangleTriangle::CoplanarOverlap);  // touch
  EXPECT_EQ(triangleTriangle(a, b, c, a, b, P(0, 0, 4)), TriangleTriangle::Crossing);  // shared edge
}

TEST(Geometry, TriangleTriangleAgreesWithSeparatingAxes) {
  std::mt19937 rng(12345);
  int hits = 0, coplanarHits = 0;
  for (int it = 0; it < 20000; ++it) {
    const bool golden = it % 2 == 1;
    const int range = golden ? 2 : 3;
    std::vector<GVec3> t1, t2;
    for (int k = 0; k < 3; ++k) t1.push_back(randomPoint(rng, range, golden));
    for (int k = 0; k < 3; ++k) t2.push_back(randomPoint(rng, range, golden));
    // Force many coplanar and touching configurations: flatten z on a third of the cases.
    if (it % 3 == 0)
      for (auto* t : {&t1, &t2})
        for (auto& p : *t) p.z = Golden();
    if (collinear(t1[0], t1[1], t1[2]) || collinear(t2[0], t2[1], t2[2])) continue;
    const auto r = triangleTriangle(t1[0], t1[1], t1[2], t2[0], t2[1], t2[2]);
    const bool ref = satIntersect(t1, t2);
    ASSERT_EQ(r != TriangleTriangle::Disjoint, ref) << "case " << it;
    EXPECT_EQ(triangleTriangle(t2[2], t2[0], t2[1], t1[1], t1[0], t1[2]) != TriangleTriangle::Disjoint, ref);
    hits += ref;
    coplanarHits += r == TriangleTriangle::CoplanarOverlap;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(coplanarHits, 300);
}

TEST(Geometry, SegmentsAgreeWithSeparatingAxes) {
  std::mt19937 rng(777);
  int hits = 0;
  for (int it = 0; it < 20000; ++it) {
    std::vector<GVec3> s1 = {randomPoint(rng, 2, it % 2), randomPoint(rng, 2, it % 2)};
    std::vector<GVec3> s2 = {randomPoint(rng, 2, it % 2), randomPoint(rng, 2, it % 2)};
    if (it % 2 == 0)
      for (auto* s : {&s1, &s2})
        for (auto& p : *s) p.z = Golden();
    if (s1[0] == s1[1] || s2[0] == s2[1]) continue;
    const bool r = segmentsIntersect(s1[0], s1[1], s2[0], s2[1]);
    ASSERT_EQ(r, satIntersect(s1, s2)) << "case " << it;
    hits += r;
  }
  EXPECT_GT(hits, 500);
}

TEST(Geometry, AngleSpans) {
  const GVec3 x = P(1, 0, 0), y = P(0, 1, 0), z = P(0, 0, 1);
  EXPECT_TRUE(inAngleSpan(P(1, 1, 0), x, y));
  EXPECT_TRUE(inAngleSpan(x, x, y));
  EXPECT_FALSE(inAngleSpan(P(-1, 1, 0), x, y));
  EXPECT_FALSE(inAngleSpan(P(-1, -1, 0), x, y));
  // Coplanar spans.
  EXPECT_TRUE(angleSpansOverlap(x, y, P(1, 1, 0), P(-1, 1, 0)));
  EXPECT_TRUE(angleSpansOverlap(x, y, y, P(-1, 0, 0)));          // share a boundary ray
  EXPECT_FALSE(angleSpansOverlap(x, y, P(-1, 1, 0), P(-1, -1, 0)));
  EXPECT_TRUE(angleSpansOverlap(x, y, P(2, 1, 0), P(1, 2, 0)));  // one inside the other
  // Different planes: the axis (here ±x) in both spans or not.
  EXPECT_TRUE(angleSpansOverlap(P(1, -1, 0), P(1, 1, 0), P(1, 0, -1), P(1, 0, 1)));
  EXPECT_FALSE(angleSpansOverlap(P(1, -1, 0), P(1, 1, 0), P(-1, 0, -1), P(-1, 0, 1)));
  EXPECT_FALSE(angleSpansOverlap(x, y, z, P(-1, -1, 1)));        // touch only at the apex
  EXPECT_TRUE(angleSpansOverlap(x, y, x, z));                    // share the edge ray x
}
