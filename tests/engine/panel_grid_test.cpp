// The boundary rule on a panel's finer grid (SurfaceCache::gridAdmissible; docs/engine.md, "Where
// the surface ends"): every point of the 4-per-edge grid, the report's samples, within
// maxPanelGridDistance of S. Checked against brute force (every grid point projected) on a plane
// with a slot, where panels bridge the slot with their cost samples on both sides, and on a whole
// growth there.
#include <algorithm>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "zome/boundary_rule.hpp"
#include "zome/cost.hpp"
#include "zome/grow_options.hpp"
#include "zome/grower.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"
#include "zome/surface_cache.hpp"

using namespace zome;

namespace {

// The largest distance to S of the panel's 4-per-edge grid, every point projected.
double gridDistance(const SurfaceQuery& s, const std::vector<Eigen::Vector3d>& corners) {
  double d = 0;
  for (const Eigen::Vector3d& x : panelSamples(corners, kPanelGridSamples))
    d = std::max(d, (s.project(x).point - x).norm());
  return d;
}

}  // namespace

TEST(PanelGrid, GridAdmissibleIsTheBruteForceRuleOnTheFourPerEdgeGrid) {
  const test::SlottedPlane slot(6.0, 1.0, 1.6);  // 0.8 b0 from S on its centre line
  GrowOptions o;
  o.b0World = 1.0;
  Transform t;
  t.scale = o.b0World / Lattice::b0Length();
  CostOptions co;
  co.alpha = o.alpha;
  co.samplesPerEdge = o.costSamples;
  SurfaceCache cache(slot, t, o.b0World, co);
  const Lattice& L = Lattice::instance();
  const PanelTable& T = PanelTable::instance();
  const double limit = o.maxPanelGridDistance * o.b0World;
  long accepted = 0, refused = 0, refusedOnlyByTheGrid = 0;
  const std::vector<GVec3> anchors = {GVec3{}, L.strutVector(0, 0), L.strutVector(7, 1)};
  for (const GVec3& anchor : anchors)
    for (int s = 0; s < kNumDirections * kNumLengths; ++s) {
      const std::vector<Placement>& places = T.placements(Strut::fromId(s));
      for (int p = 0; p < (int)places.size(); ++p) {
        std::vector<Eigen::Vector3d> corners;
        for (int j = 0; j < places[p].corners; ++j) corners.push_back(t.apply(anchor + places[p].offset[j]));
        const double d = gridDistance(slot, corners);
        if (std::abs(d - limit) < 1e-9) continue;  // rounding may decide either way
        const bool ok = cache.gridAdmissible(anchor, s, p, o);
        ASSERT_EQ(ok, d <= limit) << "anchor " << anchor.toDouble().transpose() << " strut " << s << " placement " << p
                                  << ": grid distance " << d;
        if (ok) ++accepted;
        else {
          ++refused;
          if (panelAdmissible(cache.fit(anchor, s, p), o)) ++refusedOnlyByTheGrid;
        }
      }
    }
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(refused, 1000);
  EXPECT_GT(refusedOnlyByTheGrid, 10);  // panels whose cost samples pass but whose grid does not
}

// Where the slot is, the growth without the grid rule leaves a panel 0.795 b0 from S; with it
// every grid point is within the limit.
TEST(PanelGrid, AGrowthKeepsEveryGridPointWithinTheLimit) {
  const test::SlottedPlane slot(5.0, 1.2, 1.6);
  double worst[2] = {0, 0};
  for (int rule = 0; rule < 2; ++rule) {
    GrowOptions o;
    o.b0World = 1.0;
    if (rule == 0) o.maxPanelGridDistance = 100;  // off
    Grower g(slot, o);
    g.run();
    const ZomeModel m = g.model();
    ASSERT_GT(m.panels.size(), 50u);
    for (const auto& f : m.panels) {
      std::vector<Eigen::Vector3d> corners;
      for (int v : f) corners.push_back(m.transform.apply(m.nodes[v]));
      worst[rule] = std::max(worst[rule], gridDistance(slot, corners));
    }
  }
  EXPECT_GT(worst[0], 0.75);
  EXPECT_LE(worst[1], GrowOptions{}.maxPanelGridDistance + 1e-9);
}
