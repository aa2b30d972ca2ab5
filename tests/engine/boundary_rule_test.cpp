// The boundary rule (zome/boundary_rule.hpp), stated once and called by the fills, their lower
// bounds, both initial panels and symmetry mode's chain ends: its limits, inclusive, per case.
#include "zome/boundary_rule.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "zome/cost.hpp"
#include "zome/error.hpp"
#include "zome/grow_options.hpp"

namespace zome {
namespace {

GrowOptions rule() {
  GrowOptions o;
  o.b0World = 2.0;
  o.maxNodeDistance = 0.6;   // 1.2 world
  o.rimOverhang = 0.35;      // 0.7 world
  o.maxPanelDistance = 0.5;  // 1.0 world
  return o;
}

SurfacePoint at(double distance, bool onBoundary) {
  SurfacePoint sp;
  sp.distance = distance;
  sp.onBoundary = onBoundary;
  return sp;
}

TEST(BoundaryRule, InsideTheRimNodesMayLieUpToMaxNodeDistance) {
  const GrowOptions o = rule();
  EXPECT_EQ(nodeVerdict(at(0.0, false), o), PruneReason::None);
  EXPECT_EQ(nodeVerdict(at(1.2, false), o), PruneReason::None);  // the limit itself is admissible
  EXPECT_EQ(nodeVerdict(at(1.2000001, false), o), PruneReason::Distance);
  // Away from the rim, the initial panel's stricter rule changes nothing.
  EXPECT_EQ(nodeVerdict(at(1.2, false), o, /*rimAllowed=*/false), PruneReason::None);
  EXPECT_EQ(nodeVerdict(at(1.3, false), o, /*rimAllowed=*/false), PruneReason::Distance);
}

TEST(BoundaryRule, BesideTheRimNodesMayOverhangByRimOverhangOnly) {
  const GrowOptions o = rule();
  EXPECT_EQ(nodeVerdict(at(0.7, true), o), PruneReason::None);
  EXPECT_EQ(nodeVerdict(at(0.7000001, true), o), PruneReason::Boundary);
  // Within maxNodeDistance but past the overhang: a boundary prune, not a distance prune.
  EXPECT_EQ(nodeVerdict(at(1.0, true), o), PruneReason::Boundary);
  // The initial panel starts away from the rim: no corner on it at all.
  EXPECT_EQ(nodeVerdict(at(0.0, true), o, /*rimAllowed=*/false), PruneReason::Boundary);
}

TEST(BoundaryRule, PanelsKeepEverySampleWithinMaxPanelDistance) {
  const GrowOptions o = rule();
  EXPECT_TRUE(panelAdmissible(PanelFit{5.0, 0.0}, o));  // the cost plays no part
  EXPECT_TRUE(panelAdmissible(PanelFit{0.0, 1.0}, o));
  EXPECT_FALSE(panelAdmissible(PanelFit{0.0, 1.0000001}, o));
}

TEST(PanelNormal, TheArrayFormIsTheVectorForm) {
  // The engine's cached costs use the array form; panelCost the vector form: the same bits.
  const std::vector<Eigen::Vector3d> quad = {{0.1, 0.2, 0.3}, {1.7, 0.1, 0.4}, {1.9, 1.3, 0.9}, {0.2, 1.1, 0.7}};
  for (int n : {3, 4}) {
    const std::vector<Eigen::Vector3d> c(quad.begin(), quad.begin() + n);
    const Eigen::Vector3d a = panelNormal(c), b = panelNormal(c.data(), n);
    EXPECT_EQ(a.x(), b.x());
    EXPECT_EQ(a.y(), b.y());
    EXPECT_EQ(a.z(), b.z());
    EXPECT_NEAR(a.norm(), 1.0, 1e-15);
  }
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_THROW(panelNormal(line.data(), 3), InputError);
}

}  // namespace
}  // namespace zome
