#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/cost.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/surface_fixtures.hpp"
#include "zome/error.hpp"
#include "zome/parameters.hpp"
#include "zome/surface.hpp"

namespace zome {
namespace {

using V = Eigen::Vector3d;

/// The plane z = 0 with normal +z, as an analytic SurfaceQuery.
class Plane final : public SurfaceQuery {
public:
  SurfacePoint project(const V& x) const override {
    SurfacePoint p;
    p.point = {x.x(), x.y(), 0.0};
    p.normal = V::UnitZ();
    p.distance = std::abs(x.z());
    return p;
  }
};

/// The unit square in the plane z = h, rotated about the x axis by `tiltDeg` (CCW seen from +z).
std::vector<V> square(double tiltDeg, double h = 0.0) {
  const double t = tiltDeg * M_PI / 180.0;
  const V ey(0, std::cos(t), std::sin(t));
  const V o(-0.5, 0, h);
  return {o, o + V::UnitX(), o + V::UnitX() + ey, o + ey};
}

TEST(PanelSamples, CountsCornersAndInside) {
  const std::vector<V> tri = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)};
  for (int k : {1, 2, 3, 5}) {
    const auto s = panelSamples(tri, k);
    EXPECT_EQ(s.size(), size_t((k + 1) * (k + 2) / 2));
    for (const V& x : s) {
      EXPECT_GE(x.x(), -1e-15);
      EXPECT_GE(x.y(), -1e-15);
      EXPECT_LE(x.x() + x.y(), 1 + 1e-15);
    }
    for (const V& c : tri)
      EXPECT_TRUE(std::any_of(s.begin(), s.end(), [&](const V& x) { return (x - c).norm() < 1e-15; }));
  }
  const std::vector<V> quad = square(0);
  const auto q = panelSamples(quad, 3);
  EXPECT_EQ(q.size(), 16u);
  for (const V& c : quad)
    EXPECT_TRUE(std::any_of(q.begin(), q.end(), [&](const V& x) { return (x - c).norm() < 1e-15; }));
  // Edge midpoints of a k = 2 grid lie on the edges.
  const auto q2 = panelSamples(quad, 2);
  EXPECT_TRUE(std::any_of(q2.begin(), q2.end(), [&](const V& x) { return (x - V(0, 0, 0)).norm() < 1e-15; }));
}

TEST(PanelSamples, IndependentOfTheCornerListing) {
  // A convex, non-parallelogram quad.
  const std::vector<V> quad = {V(0, 0, 0), V(2, 0, 0), V(1.6, 1.1, 0), V(0.3, 0.9, 0)};
  const auto base = panelSamples(quad, 3);
  for (int shift = 0; shift < 4; ++shift)
    for (bool reverse : {false, true}) {
      std::vector<V> c;
      for (int i = 0; i < 4; ++i) c.push_back(quad[reverse ? (shift - i + 8) % 4 : (shift + i) % 4]);
      const auto s = panelSamples(c, 3);
      ASSERT_EQ(s.size(), base.size());
      for (const V& x : base)
        EXPECT_TRUE(std::any_of(s.begin(), s.end(), [&](const V& y) { return (x - y).norm() < 1e-14; }))
            << "shift " << shift << " reverse " << reverse;
    }
}

TEST(PanelSamples, RejectsBadPanels) {
  EXPECT_THROW(panelSamples({V(0, 0, 0), V(1, 0, 0)}, 3), InputError);
  EXPECT_THROW(panelSamples({V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 1, 0), V(0, 0.5, 0)}, 3), InputError);
  EXPECT_THROW(panelSamples(square(0), 0), OptionsError);
}

TEST(PanelCost, InThePlaneCostsNothing) {
  const Plane plane;
  EXPECT_EQ(panelCost(plane, square(0), 1.0), 0.0);
  EXPECT_EQ(panelCost(plane, {V(0, 0, 0), V(1, 0, 0), V(0.5, 0.8, 0)}, 1.0), 0.0);
}

TEST(PanelCost, TiltCostsMoreAndMonotonically) {
  const Plane plane;
  double prev = 0;
  for (double tilt = 5; tilt <= 85; tilt += 10) {
    const double c = panelCost(plane, square(tilt), 1.0);
    EXPECT_GT(c, prev) << tilt;
    prev = c;
  }
}

TEST(PanelCost, AlphaSelectsTheTwoEnergies) {
  const Plane plane;
  const double b0 = 2.0;
  // Lifted parallel: only closeness, E_close = h²/b0².
  CostOptions close;
  close.alpha = 0.0;
  CostOptions orient;
  orient.alpha = 1.0;
  EXPECT_NEAR(panelCost(plane, square(0, 0.5), b0, close), 0.25 / 4.0, 1e-15);
  EXPECT_EQ(panelCost(plane, square(0, 0.5), b0, orient), 0.0);
  // Tilted by θ: every sample has |n_S − n|² = 2 − 2 cos θ, so E_orient = (1 − cos θ)/2.
  const double theta = 30.0;
  EXPECT_NEAR(panelCost(plane, square(theta), b0, orient), (1 - std::cos(theta * M_PI / 180)) / 2, 1e-14);
  // Tilted about the edge y = 0: heights sin θ · j/k on the k + 1 grid rows; E_close is their mean square.
  const int k = CostOptions{}.samplesPerEdge;
  double mean2 = 0;
  for (int j = 0; j <= k; ++j) mean2 += std::pow(std::sin(theta * M_PI / 180) * j / k, 2);
  mean2 /= (k + 1);
  EXPECT_NEAR(panelCost(plane, square(theta), b0, close), mean2 / (b0 * b0), 1e-14);
  // The default α (the engine's, 0.3) mixes them linearly.
  const double a = CostOptions{}.alpha;
  EXPECT_EQ(a, 0.3);
  const double mixed = panelCost(plane, square(theta, 0.1), b0);
  const double c0 = panelCost(plane, square(theta, 0.1), b0, close), c1 = panelCost(plane, square(theta, 0.1), b0, orient);
  EXPECT_NEAR(mixed, (1 - a) * c0 + a * c1, 1e-15);
}

TEST(PanelCost, FlippedPanelHasFullOrientationEnergy) {
  const Plane plane;
  std::vector<V> cw = square(0);
  std::reverse(cw.begin(), cw.end());
  CostOptions orient;
  orient.alpha = 1.0;
  EXPECT_NEAR(panelCost(plane, cw, 1.0, orient), 1.0, 1e-15);
}

TEST(PanelCost, OnARealSurface) {
  // The same panel against a meshed plane (a Surface): lying in it costs (almost) nothing.
  SurfaceOptions o;
  o.targetEdgeLength = 0.25;
  const Surface s(testing::gridDisk(12, 3.0), o);
  EXPECT_NEAR(panelCost(s, square(0), 1.0), 0.0, 1e-20);
  EXPECT_GT(panelCost(s, square(20), 1.0), panelCost(s, square(10), 1.0));
}

TEST(PanelCost, RejectsBadArguments) {
  const Plane plane;
  EXPECT_THROW(panelCost(plane, square(0), 0.0), OptionsError);
  EXPECT_THROW(panelCost(plane, square(0), -1.0), OptionsError);
  CostOptions bad;
  bad.alpha = 1.5;
  EXPECT_THROW(panelCost(plane, square(0), 1.0, bad), OptionsError);
  bad = {};
  bad.samplesPerEdge = 0;
  EXPECT_THROW(bad.validate(), OptionsError);
  EXPECT_THROW(panelCost(plane, {V(0, 0, 0), V(1, 0, 0), V(2, 0, 0)}, 1.0), InputError);  // degenerate
  EXPECT_THROW(panelCost(plane, {V(0, 0, 0), V(1, 0, 0)}, 1.0), InputError);
}

// The cost options' ranges are the parameter table's (one range per parameter, stated once).
TEST(PanelCost, OptionRangesAreTheParameterTables) {
  const Parameter& alpha = parameter("alpha");
  for (double a : {-0.5, -1e-9, 0.0, 0.25, 0.5, 1.0, 1.0 + 1e-9, 2.0}) {
    CostOptions o;
    o.alpha = a;
    if (alpha.accepts(a, false)) EXPECT_NO_THROW(o.validate()) << a;
    else EXPECT_THROW(o.validate(), OptionsError) << a;
  }
  const Parameter& samples = parameter("costSamples");
  for (int k : {-1, 0, 1, 2, 16, 17, 64}) {
    CostOptions o;
    o.samplesPerEdge = k;
    if (samples.accepts(k, false)) EXPECT_NO_THROW(o.validate()) << k;
    else EXPECT_THROW(o.validate(), OptionsError) << k;
  }
  CostOptions o;
  o.alpha = 1.5;
  try {
    o.validate();
    FAIL() << "alpha 1.5 accepted";
  } catch (const OptionsError& e) {
    EXPECT_EQ(std::string(e.what()), "cost option alpha = 1.5 is out of range (" + alpha.rangeText() + ")");
  }
}

TEST(AnglePenalty, ShapeOfThePenalty) {
  for (double a : {90.0, 120.0, 180.0, 240.0, 270.0}) EXPECT_EQ(anglePenalty(a), 1.0) << a;
  EXPECT_NEAR(anglePenalty(55.0), 1.2, 1e-12);
  EXPECT_NEAR(anglePenalty(305.0), 1.2, 1e-12);
  for (double a = 0; a <= 90; a += 2.5) EXPECT_NEAR(anglePenalty(a), anglePenalty(360 - a), 1e-12) << a;
  // Increasing away from [90, 270], continuous and flat at the ends of that range.
  for (double a = 0; a < 89; a += 1) EXPECT_GT(anglePenalty(a), anglePenalty(a + 1)) << a;
  EXPECT_NEAR(anglePenalty(89.999), 1.0, 1e-8);
  EXPECT_NEAR((anglePenalty(89.0) - 1.0) / 1.0, 0.0, 2e-4);  // zero slope at 90°
  EXPECT_GT(anglePenalty(20.0), 1.5);
  // Clamped outside [0, 360].
  EXPECT_EQ(anglePenalty(-5.0), anglePenalty(0.0));
  EXPECT_EQ(anglePenalty(365.0), anglePenalty(360.0));
  EXPECT_THROW(anglePenalty(NAN), NumericError);
}

}  // namespace
}  // namespace zome
