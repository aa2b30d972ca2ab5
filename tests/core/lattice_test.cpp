#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "zome/lattice.hpp"

using namespace zome;

TEST(Golden, FieldAxiomsAndPhi) {
  const Golden phi = Golden::phi();
  EXPECT_EQ(phi * phi, phi + Golden::integer(1));  // φ² = φ + 1
  EXPECT_EQ(Golden::phiPow(-1) * phi, Golden::integer(1));
  EXPECT_EQ(Golden::phiPow(5), (Golden{3, 5}));  // φ⁵ = 3 + 5φ
  for (int a = -7; a <= 7; ++a)
    for (int b = -7; b <= 7; ++b) {
      Golden g{a, b};
      const double d = a + b * 1.6180339887498949;
      EXPECT_EQ(g.sign(), (d > 1e-12) - (d < -1e-12)) << a << " " << b;
      EXPECT_EQ(g * g.conjugate(), Golden::integer(g.norm()));
    }
  // Close to zero but not zero (Fibonacci ratios alternate around φ), decided exactly.
  EXPECT_EQ((Golden{89, -55}).sign(), 1);      // 89 − 55φ ≈ +0.0081
  EXPECT_EQ((Golden{144, -89}).sign(), -1);    // 144 − 89φ ≈ −0.0050
  EXPECT_EQ((Golden{832040, -514229}).sign(), -1);  // ≈ −8.7e-7
  EXPECT_EQ((Golden{1346269, -832040}).sign(), 1);  // ≈ +5.4e-7
}

TEST(Golden, OverflowIsDetected) {
  Golden big{int64_t(1) << 62, 0};
  EXPECT_THROW(big + big, NumericError);
  EXPECT_THROW(big * big, NumericError);
}

TEST(Lattice, SixtyTwoDirections) {
  const Lattice& L = Lattice::instance();
  EXPECT_EQ(L.count(Color::Blue), 30);
  EXPECT_EQ(L.count(Color::Yellow), 20);
  EXPECT_EQ(L.count(Color::Red), 12);
  std::set<GVec3> seen;
  for (const Direction& d : L.directions()) {
    EXPECT_TRUE(seen.insert(d.vector0).second);
    EXPECT_EQ(L.direction(d.opposite).vector0, -d.vector0);
    EXPECT_EQ(L.direction(d.opposite).axis, d.axis);
    EXPECT_EQ(L.direction(d.opposite).color, d.color);
  }
}

TEST(Lattice, VZomeScaleAndLengths) {
  const Lattice& L = Lattice::instance();
  const double b0 = Lattice::b0Length();
  EXPECT_NEAR(b0, 2 + 2 * 1.6180339887498949, 1e-12);
  auto b0x = L.strutFor(GVec3{{2, 2}, {0, 0}, {0, 0}});
  ASSERT_TRUE(b0x);
  EXPECT_EQ(b0x->length, 0);
  EXPECT_EQ(L.direction(b0x->direction).color, Color::Blue);
  auto b1x = L.strutFor(GVec3{{2, 4}, {0, 0}, {0, 0}});
  ASSERT_TRUE(b1x);
  EXPECT_EQ(b1x->length, 1);
  // b2 = b0 + b1
  auto b2x = L.strutFor(GVec3{{4, 6}, {0, 0}, {0, 0}});
  ASSERT_TRUE(b2x);
  EXPECT_EQ(b2x->length, 2);
  EXPECT_TRUE(L.strutFor(GVec3{{1, 1}, {1, 1}, {1, 1}}));      // y0 = φ²(1,1,1)
  EXPECT_TRUE(L.strutFor(GVec3{{0, 0}, {1, 2}, {1, 1}}));      // r0 = φ²(0,φ,1) = (0, 1+2φ, 1+φ)
  const double phi = 1.6180339887498949;
  for (const Direction& d : L.directions()) {
    const double len = L.strutLength({d.index, 0});
    const double expect = d.color == Color::Blue ? b0 : d.color == Color::Yellow ? std::sqrt(3.0) / 2 * b0
                                                                                 : std::sqrt(2 + phi) / 2 * b0;
    EXPECT_NEAR(len, expect, 1e-9) << d.index;
    EXPECT_NEAR(L.strutLength({d.index, 2}), len * phi * phi, 1e-9);
    EXPECT_EQ(L.strutVector(d.index, 2), L.strutVector(d.index, 0) + L.strutVector(d.index, 1));
  }
}
