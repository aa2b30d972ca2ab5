// The tilt bound of a fill's panels (boundary_rule.hpp's tiltBoundDeg; docs/engine.md, "The tilt
// bound inside"): maxTiltDeg within kInteriorRimDistance (2 b0) of the rim, where a failed fill is
// the model's end, and maxTiltInteriorDeg farther inside, where it is a deadlock. Checked on the
// rule itself and on the two places of the engine that apply it (SurfaceCache::admissible, the
// list a fill's level starts from, and SurfaceCache::placementVerdict), against the angle of
// every placement measured here.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "zome/angles.hpp"
#include "zome/boundary_rule.hpp"
#include "zome/cost.hpp"
#include "zome/grow_options.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"
#include "zome/surface_cache.hpp"

using namespace zome;

namespace {

SurfacePoint withRimDistance(double d) {
  SurfacePoint sp;
  sp.rimDistance = d;
  return sp;
}

}  // namespace

TEST(TiltBound, TheInteriorBoundHoldsOnlyOutsideTheRimBand) {
  GrowOptions o;
  o.b0World = 2.0;  // the band is 4 world units wide
  o.maxTiltDeg = 70;
  o.maxTiltInteriorDeg = 88;
  EXPECT_EQ(tiltBoundDeg(withRimDistance(0.0), o), 70);
  EXPECT_EQ(tiltBoundDeg(withRimDistance(kInteriorRimDistance * o.b0World), o), 70);  // the band is closed
  EXPECT_EQ(tiltBoundDeg(withRimDistance(std::nextafter(kInteriorRimDistance * o.b0World, 10.0)), o), 88);
  EXPECT_EQ(tiltBoundDeg(withRimDistance(100.0), o), 88);
  // A surface that cannot tell its rim distance: every failure there may be the end (as
  // Grower::atModelEnd takes it), so the rim's bound.
  EXPECT_EQ(tiltBoundDeg(withRimDistance(std::numeric_limits<double>::infinity()), o), 70);
  EXPECT_EQ(tiltBoundDeg(withRimDistance(std::numeric_limits<double>::quiet_NaN()), o), 70);
  // On ∂S (beside or past the rim) whatever distance the surface reports.
  SurfacePoint onRim = withRimDistance(100.0);
  onRim.onBoundary = true;
  EXPECT_TRUE(inRimBand(onRim, o));
  EXPECT_EQ(tiltBoundDeg(onRim, o), 70);
  EXPECT_FALSE(inRimBand(withRimDistance(100.0), o));
  // The defaults: steeper panels inside than at the rim.
  EXPECT_GT(GrowOptions{}.maxTiltInteriorDeg, GrowOptions{}.maxTiltDeg);
}

TEST(TiltBound, APanelTiltedBetweenTheTwoBoundsIsRefusedBesideTheRimAndAdmittedInside) {
  // Two plane disks with the anchor at the centre: 20 b0 from the rim (inside) and 1.5 b0 (in the
  // band). The distance rules are opened wide so that only the tilt decides.
  GrowOptions o;
  o.b0World = 1.0;
  o.maxNodeDistance = o.rimOverhang = 100;
  Transform t;
  t.scale = o.b0World / Lattice::b0Length();
  CostOptions co;
  const test::PlaneDisk inside(20.0), nearRim(1.5);
  SurfaceCache atInside(inside, t, o.b0World, co), atRim(nearRim, t, o.b0World, co);
  const PanelTable& T = PanelTable::instance();
  const GVec3 anchor{};
  long between = 0, refusedInside = 0, admittedAtRim = 0;
  for (int s = 0; s < kNumDirections * kNumLengths; ++s) {
    const std::vector<Placement>& places = T.placements(Strut::fromId(s));
    std::vector<bool> listedInside(places.size(), false), listedAtRim(places.size(), false);
    for (int p : atInside.admissible(anchor, s, o).placements) listedInside[p] = true;
    for (int p : atRim.admissible(anchor, s, o).placements) listedAtRim[p] = true;
    for (int p = 0; p < (int)places.size(); ++p) {
      const double cosTilt = t.applyDirection(places[p].normal.toDouble()).normalized().dot(Eigen::Vector3d::UnitZ());
      const double tilt = std::acos(std::max(-1.0, std::min(1.0, cosTilt))) / kDegToRad;
      if (std::abs(tilt - o.maxTiltDeg) < 1e-6 || std::abs(tilt - o.maxTiltInteriorDeg) < 1e-6) continue;
      std::array<double, 4> fields;
      const PruneReason in = atInside.placementVerdict(anchor, s, p, o, fields);
      const PruneReason rim = atRim.placementVerdict(anchor, s, p, o, fields);
      ASSERT_EQ(in == PruneReason::None, tilt < o.maxTiltInteriorDeg) << "strut " << s << " placement " << p;
      ASSERT_EQ(rim == PruneReason::None, tilt < o.maxTiltDeg) << "strut " << s << " placement " << p;
      if (in != PruneReason::None) {
        EXPECT_EQ(in, PruneReason::Orientation);
      }
      if (rim != PruneReason::None) {
        EXPECT_EQ(rim, PruneReason::Orientation);
      }
      // The level's list is the same rule.
      EXPECT_EQ(listedInside[p], in == PruneReason::None);
      EXPECT_EQ(listedAtRim[p], rim == PruneReason::None);
      between += tilt > o.maxTiltDeg && tilt < o.maxTiltInteriorDeg;
      refusedInside += in != PruneReason::None;
      admittedAtRim += rim == PruneReason::None;
    }
  }
  EXPECT_GT(between, 100);  // placements the interior bound admits and the rim's refuses
  EXPECT_GT(refusedInside, 100);
  EXPECT_GT(admittedAtRim, 1000);
}
