// The engine projects with a limit (SurfaceQuery::projectWithin, boundary_rule.hpp's
// projectionLimit): points farther from S than every distance rule are only told far. That must
// change the speed, never the model.
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/surface_fixtures.hpp"
#include "zome/boundary_rule.hpp"
#include "zome/grow_options.hpp"
#include "zome/grower.hpp"
#include "zome/surface.hpp"

using namespace zome;

namespace {
// The same surface without the limit: projectWithin falls back to the full projection.
struct FullProjections : SurfaceQuery {
  explicit FullProjections(const Surface& s) : surface(s) {}
  SurfacePoint project(const Eigen::Vector3d& x) const override { return surface.project(x); }
  const Surface& surface;
};
}  // namespace

TEST(ProjectionLimit, LiesBeyondEveryDistanceRule) {
  GrowOptions o;
  o.b0World = 2.0;
  const double limit = projectionLimit(o);
  for (double rule : {o.maxNodeDistance, o.rimOverhang, o.maxPanelDistance, o.maxPanelGridDistance})
    EXPECT_GT(limit, rule * o.b0World);
  o.rimOverhang = 3.0;  // the largest rule sets it
  EXPECT_GT(projectionLimit(o), 3.0 * o.b0World);
}

TEST(ProjectionLimit, TheModelIsTheSameAsWithFullProjections) {
  // A wavy disk with a rim the growth reaches: far corners point every way, beside the rim too.
  SurfaceOptions so;
  so.targetEdgeLength = 0.08;
  so.cacheEntries = 0;
  Surface s(zome::testing::gridDisk(16, 3.0, [](double x, double y) { return 0.35 * std::sin(2 * x) * std::cos(1.5 * y); }), so);
  s.setStart(s.harmonicCentre());
  GrowOptions o;
  o.b0World = 0.45;
  o.start = s.harmonicCentre();
  o.threads = 1;
  Grower limited(s, o);
  limited.run();
  const FullProjections full(s);
  Grower reference(full, o);
  reference.run();
  const ZomeModel &a = limited.model(), &b = reference.model();
  ASSERT_GT(a.panels.size(), 40u);
  EXPECT_TRUE(a.nodes == b.nodes);
  EXPECT_TRUE(a.panels == b.panels);
  // Only the reasons of the refused corners may move: a far corner beside the rim is counted as
  // a distance prune, not a boundary prune; the two together are the same.
  const auto &pa = limited.stats().pruned, &pb = reference.stats().pruned;
  EXPECT_EQ(pa[(int)PruneReason::Boundary] + pa[(int)PruneReason::Distance],
            pb[(int)PruneReason::Boundary] + pb[(int)PruneReason::Distance]);
  EXPECT_LT(pa[(int)PruneReason::Boundary], pb[(int)PruneReason::Boundary]) << "far corners beside the rim were cut short";
  EXPECT_EQ(limited.stats().finishedBoundary, reference.stats().finishedBoundary);
  EXPECT_EQ(limited.stats().repairs, reference.stats().repairs);
}
