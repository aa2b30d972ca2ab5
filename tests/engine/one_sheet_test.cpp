// The one-sheet rule's lap (GrowOptions::overlapMargin; docs/engine.md, "One sheet over S"): a
// candidate is refused as `overlap` only where, seen along the surface normal at π(anchor), it
// laps a panel deeper than overlapMargin · b0, and a wider margin accepts laps that a narrower one
// refused. The depth is measured here independently of footprintsOverlap: the least penetration
// of the two footprints over the edge normals of both (the separating-axis theorem).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "zome/grower.hpp"
#include "zome/trace.hpp"

using namespace zome;
using nlohmann::json;

namespace {

// Penetration depth of two convex polygons in the plane ⟂ n (0 or less: they do not overlap).
double lapDepth(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, const Eigen::Vector3d& n) {
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  auto flat = [&](const std::vector<Eigen::Vector3d>& p) {
    std::vector<Eigen::Vector2d> f;
    for (const auto& x : p) f.emplace_back(e1.dot(x), e2.dot(x));
    return f;
  };
  const std::vector<Eigen::Vector2d> fa = flat(a), fb = flat(b);
  double depth = std::numeric_limits<double>::infinity();
  for (const auto* poly : {&fa, &fb})
    for (size_t i = 0; i < poly->size(); ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Eigen::Vector2d axis = Eigen::Vector2d(-e.y(), e.x()).normalized();
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const auto& x : fa) amin = std::min(amin, axis.dot(x)), amax = std::max(amax, axis.dot(x));
      for (const auto& x : fb) bmin = std::min(bmin, axis.dot(x)), bmax = std::max(bmax, axis.dot(x));
      depth = std::min(depth, std::min(amax - bmin, bmax - amin));
    }
  return depth;
}

std::vector<Eigen::Vector3d> latticeCorners(const json& corners) {
  std::vector<Eigen::Vector3d> out;
  for (const json& c : corners) out.push_back(cornerFromJson(c).toDouble());
  return out;
}

struct Laps {
  std::vector<double> refused;  // lap depth (in b0) of every overlap prune against its panel
  long overlapPrunes = 0;
};

Laps grow(const SurfaceQuery& s, double margin) {
  GrowOptions o;
  o.b0World = 1.0;
  o.overlapMargin = margin;
  TraceRecorder trace;
  Grower g(s, o, &trace);
  g.run();
  const ZomeModel m = g.model();
  const double b0Lattice = o.b0World / m.transform.scale;
  Laps laps;
  laps.overlapPrunes = g.stats().pruned[(int)PruneReason::Overlap];
  for (const json& r : trace.records()) {
    if (r["type"] != "fill") continue;
    for (const json& c : r["candidates"]) {
      if (c["reason"] != "overlap") continue;
      const std::vector<Eigen::Vector3d> mine = latticeCorners(c["corners"]);
      // corner 0 is the anchor: the rule looks along the surface normal at its projection
      const Eigen::Vector3d n =
          m.transform.rotation.transpose() * s.project(m.transform.apply(mine[0])).normal;
      laps.refused.push_back(lapDepth(mine, latticeCorners(c["collidedWith"]["corners"]), n) / b0Lattice);
    }
  }
  return laps;
}

}  // namespace

TEST(OneSheet, OnlyALapDeeperThanTheMarginIsRefusedAndAWiderMarginAcceptsShallowerOnes) {
  test::SphericalCap cap(6.0, 0.9);
  const double narrow = 0.02, wide = GrowOptions{}.overlapMargin;
  ASSERT_GT(wide, 2 * narrow);
  const Laps a = grow(cap, narrow), b = grow(cap, wide);
  ASSERT_FALSE(a.refused.empty()) << "the cap's fronts never lap: choose another surface";
  ASSERT_FALSE(b.refused.empty());
  // Every listed overlap prune laps its panel deeper than its margin (1e-9: the rule's rounding).
  for (double d : a.refused) EXPECT_GT(d, narrow - 1e-9);
  for (double d : b.refused) EXPECT_GT(d, wide - 1e-9);
  // The narrow margin refused laps the wide one would accept: the margin is what decides them.
  const long shallow = std::count_if(a.refused.begin(), a.refused.end(), [&](double d) { return d <= wide; });
  EXPECT_GT(shallow, 0);
  // And the wide margin refuses fewer candidates as a second sheet.
  EXPECT_LT(b.overlapPrunes, a.overlapPrunes);
  std::cout << "[ info ] cap: margin " << narrow << ": " << a.overlapPrunes << " overlap prunes, " << a.refused.size()
            << " listed, " << shallow << " within " << wide << " b0; margin " << wide << ": " << b.overlapPrunes
            << " overlap prunes\n";
}
