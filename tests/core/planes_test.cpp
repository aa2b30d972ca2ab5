#include <gtest/gtest.h>

#include <set>

#include "zome/planes.hpp"

using namespace zome;

namespace {

// The plane types by their in-plane axes (blue, yellow, red), in the documented numbering 1..6.
struct TypeSpec {
  int blue, yellow, red;
  int normalColor;  // -1: normal to no slot
  int count;
};
const TypeSpec kTypes[6] = {
    {2, 2, 2, (int)Color::Blue, 15},  {5, 0, 0, (int)Color::Red, 6},  {3, 0, 0, (int)Color::Yellow, 10},
    {1, 1, 0, -1, 30},                {1, 2, 0, -1, 30},              {1, 0, 1, -1, 30},
};

}  // namespace

TEST(PlaneSet, HundredTwentyOnePlanesInSixTypes) {
  const PlaneSet& P = PlaneSet::instance();
  EXPECT_EQ(P.planes().size(), 121u);
  const std::array<int, 6> expected = {15, 6, 10, 30, 30, 30};
  EXPECT_EQ(P.countsPerType(), expected);
}

TEST(PlaneSet, TypesMatchTheirSlotSets) {
  const PlaneSet& P = PlaneSet::instance();
  const Lattice& L = Lattice::instance();
  int lastType = 0;
  for (const Plane& p : P.planes()) {
    ASSERT_GE(p.type, 1);
    ASSERT_LE(p.type, 6);
    EXPECT_GE(p.type, lastType) << "planes are ordered by type";
    lastType = p.type;
    const TypeSpec& t = kTypes[p.type - 1];
    EXPECT_EQ(p.blueAxes, t.blue) << p.index;
    EXPECT_EQ(p.yellowAxes, t.yellow) << p.index;
    EXPECT_EQ(p.redAxes, t.red) << p.index;
    // directions = exactly the slots perpendicular to the normal, both signs, ascending.
    std::vector<int> inPlane;
    for (const Direction& d : L.directions())
      if (dot(d.vector0, p.normal).isZero()) inPlane.push_back(d.index);
    EXPECT_EQ(p.directions, inPlane);
    EXPECT_EQ((int)p.directions.size(), 2 * (t.blue + t.yellow + t.red));
    EXPECT_GE(p.directions.size(), 4u) << "node symmetry: at least four slots per plane";
    for (int d : p.directions) EXPECT_TRUE(P.contains(p.index, d));
    // Types 1-3 are normal to a slot of the stated colour, types 4-6 to none.
    if (t.normalColor < 0) {
      EXPECT_EQ(p.normalDirection, -1);
      for (const Direction& d : L.directions()) EXPECT_FALSE(parallel(d.vector0, p.normal));
    } else {
      ASSERT_GE(p.normalDirection, 0);
      const Direction& n = L.direction(p.normalDirection);
      EXPECT_EQ((int)n.color, t.normalColor);
      EXPECT_TRUE(parallel(n.vector0, p.normal));
      EXPECT_GT(dot(n.vector0, p.normal).sign(), 0);
    }
  }
}

TEST(PlaneSet, NormalsAreCanonicalAndDistinct) {
  const PlaneSet& P = PlaneSet::instance();
  for (const Plane& p : P.planes()) {
    EXPECT_EQ(P.plane(p.index).index, p.index);
    ASSERT_FALSE(p.normal.isZero());
    int firstSign = 0;
    for (int i = 0; i < 3 && firstSign == 0; ++i) firstSign = p.normal[i].sign();
    EXPECT_EQ(firstSign, 1) << "first non-zero coordinate is positive: " << p.normal.toString();
    for (const Plane& q : P.planes()) {
      if (q.index == p.index) continue;
      EXPECT_FALSE(parallel(p.normal, q.normal)) << p.index << " " << q.index;
    }
  }
  // The type-1 plane normal to the x axis has the normal (1, 0, 0).
  const int px = P.planeOfNormal(GVec3{{1, 0}, {0, 0}, {0, 0}});
  ASSERT_GE(px, 0);
  EXPECT_EQ(P.plane(px).type, 1);
  EXPECT_EQ(P.plane(px).normal, (GVec3{{1, 0}, {0, 0}, {0, 0}}));
}

TEST(PlaneSet, PlaneOfDirectionPairs) {
  const PlaneSet& P = PlaneSet::instance();
  const Lattice& L = Lattice::instance();
  std::set<int> seen;
  for (int d0 = 0; d0 < kNumDirections; ++d0) {
    EXPECT_EQ(P.planeOf(d0, d0), -1);
    EXPECT_EQ(P.planeOf(d0, L.direction(d0).opposite), -1);
    for (int d1 = 0; d1 < kNumDirections; ++d1) {
      const int p = P.planeOf(d0, d1);
      const bool par = parallel(L.direction(d0).vector0, L.direction(d1).vector0);
      if (par) {
        EXPECT_EQ(p, -1);
        continue;
      }
      ASSERT_GE(p, 0);
      seen.insert(p);
      EXPECT_EQ(P.planeOf(d1, d0), p);
      EXPECT_TRUE(P.contains(p, d0));
      EXPECT_TRUE(P.contains(p, d1));
      EXPECT_EQ(P.planeOfVectors(L.direction(d0).vector0, L.strutVector(d1, 2)), p);
    }
  }
  EXPECT_EQ(seen.size(), 121u) << "every plane is spanned by some pair";
}

TEST(PlaneSet, PlaneOfNormalIsScaleInvariantAndRejectsOthers) {
  const PlaneSet& P = PlaneSet::instance();
  for (const Plane& p : P.planes()) {
    EXPECT_EQ(P.planeOfNormal(p.normal), p.index);
    EXPECT_EQ(P.planeOfNormal(-p.normal), p.index);
    EXPECT_EQ(P.planeOfNormal(Golden{2, 3} * p.normal), p.index);
  }
  EXPECT_EQ(P.planeOfNormal(GVec3{}), -1);
  EXPECT_EQ(P.planeOfNormal(GVec3{{1, 0}, {2, 0}, {3, 0}}), -1);
  EXPECT_EQ(P.planeOfNormal(GVec3{{1, 0}, {0, 0}, {0, 2}}), -1);
  const Lattice& L = Lattice::instance();
  EXPECT_EQ(P.planeOfVectors(L.strutVector(0, 0), L.strutVector(0, 1)), -1);  // parallel
  EXPECT_EQ(P.planeOfVectors(GVec3{{1, 0}, {0, 0}, {0, 0}}, GVec3{{0, 0}, {2, 0}, {3, 0}}), -1);
}

TEST(PlaneSet, PlanesThroughEachSlot) {
  // By symmetry every slot of one colour lies in the same planes per type:
  //   blue   2 of each type (12 planes),
  //   yellow 3 of type 1, 3 of type 4, 6 of type 5 (12),
  //   red    5 of type 1, 5 of type 6 (10).
  const std::array<std::array<int, 6>, 3> expected = {{{2, 2, 2, 2, 2, 2}, {3, 0, 0, 3, 6, 0}, {5, 0, 0, 0, 0, 5}}};
  const PlaneSet& P = PlaneSet::instance();
  const Lattice& L = Lattice::instance();
  for (const Direction& d : L.directions()) {
    std::array<int, 6> n{};
    for (const Plane& p : P.planes()) n[p.type - 1] += P.contains(p.index, d.index);
    EXPECT_EQ(n, expected[(int)d.color]) << "slot " << d.index;
  }
}
