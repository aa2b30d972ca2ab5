// Engine tests on analytic surfaces: front angles, the exact front state, OptFill on hand-made
// fronts, the segment rules, queue order, repair, determinism, cancellation, full growth.
#include <atomic>
#include <cmath>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "model_checks.hpp"
#include "zome/error.hpp"
#include "zome/grower.hpp"
#include "zome/optfill.hpp"
#include "zome/surface_cache.hpp"
#include "zome/parameters.hpp"
#include "zome/panels.hpp"
#include "zome/refused_struts.hpp"
#include "zome/repair.hpp"

using namespace zome;
using zome::test::PlaneDisk;
using zome::test::SphericalCap;

namespace {

GrowOptions planeOptions(double b0 = 1.0) {
  GrowOptions o;
  o.b0World = b0;
  return o;
}

double modelArea(const ZomeModel& m) {
  double a = 0;
  for (const auto& f : m.panels) {
    const Eigen::Vector3d p0 = m.worldPosition(f[0]);
    for (size_t i = 1; i + 1 < f.size(); ++i)
      a += 0.5 * (m.worldPosition(f[i]) - p0).cross(m.worldPosition(f[i + 1]) - p0).norm();
  }
  return a;
}

// The first triangle placement of b0 along +x whose normal is +z (a flat triangle in z = 0).
std::vector<GVec3> flatTriangle() {
  const Lattice& L = Lattice::instance();
  const int dx = *L.directionOf(L.strutVector(0, 0));
  for (const Placement& pl : PanelTable::instance().placements(Strut{dx, 0}))
    if (pl.corners == 3 && pl.normal.x.isZero() && pl.normal.y.isZero() && pl.normal.z.sign() > 0)
      return {pl.offset[0], pl.offset[1], pl.offset[2]};
  return {};
}

struct Recorder : Observer {
  int segments = 0, fills = 0, candidates = 0, progressEvents = 0, finishedNodes = 0;
  std::string reason;
  bool wantCand = false;
  int cancelAfterFills = -1;
  bool wantsCandidates() const override { return wantCand; }
  bool cancelRequested() override { return cancelAfterFills >= 0 && fills >= cancelAfterFills; }
  void segmentChosen(const SegmentEvent& e) override {
    ++segments;
    EXPECT_GE(e.nodes.size(), 3u);
    EXPECT_EQ(e.nodes.size(), e.angles.size());
  }
  void candidateTried(const CandidateEvent& e) override {
    ++candidates;
    EXPECT_TRUE(e.corners == 3 || e.corners == 4);
  }
  void fillCommitted(const FillEvent& e) override {
    ++fills;
    EXPECT_FALSE(e.panels.empty());
    EXPECT_EQ(e.panels.size(), e.corners.size());
  }
  void nodeFinished(const FinishedEvent& e) override {
    ++finishedNodes;
    EXPECT_TRUE(std::isfinite(e.rimDistance));  // the analytic surfaces know it
    EXPECT_GE(e.rimDistance, 0.0);
  }
  void progress(const ProgressEvent&) override { ++progressEvents; }
  void finished(const ProgressEvent&, const std::string& r) override { reason = r; }
};

}  // namespace

TEST(FrontAngle, MeasuredOnTheUncoveredSide) {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), v(0, 0, 0);
  // Front u → v → w with Z on the left: a disk traversed counter-clockwise is convex (> 180°).
  EXPECT_NEAR(frontAngle({-1, -1, 0}, v, {-1, 1, 0}, n), 270.0, 1e-9);
  EXPECT_NEAR(frontAngle({-1, 1, 0}, v, {-1, -1, 0}, n), 90.0, 1e-9);
  EXPECT_NEAR(frontAngle({-1, 0, 0}, v, {1, 0, 0}, n), 180.0, 1e-9);
  // Measured in the tangent plane: out-of-plane components do not matter.
  EXPECT_NEAR(frontAngle({-1, -1, 5}, v, {-1, 1, -3}, n), 270.0, 1e-9);
}

TEST(FrontMesh, OnePanelIsADiskWithAFrontLoop) {
  const auto tri = flatTriangle();
  ASSERT_EQ(tri.size(), 3u);
  FrontMesh Z;
  std::vector<int> created;
  Z.addPanel(tri, -1, &created);
  EXPECT_EQ(created.size(), 3u);
  EXPECT_TRUE(Z.isDisk());
  const auto loop = Z.frontLoop(created[0]);
  ASSERT_EQ(loop.size(), 3u);
  // Z on the left: the front runs in the panel's own (CCW) order.
  EXPECT_EQ(Z.frontNext(created[0]), created[1]);
  EXPECT_EQ(Z.frontPrev(created[0]), created[2]);
  EXPECT_FALSE(Z.peelable(0));  // the last panel is never removed
  // Slots: node 0 uses the +x blue slot towards node 1.
  const int d = Lattice::instance().strutFor(tri[1] - tri[0])->direction;
  EXPECT_EQ(Z.slotNeighbour(created[0], d), created[1]);
}

// One flat triangle on a large plane disk: the smallest front OptFill can work on.
struct OneTriangleOnAPlane {
  PlaneDisk plane{20.0};
  GrowOptions o = planeOptions();
  Transform t = [&] {
    Transform x;
    x.scale = o.b0World / Lattice::b0Length();
    return x;
  }();
  SurfaceCache cache{plane, t, o.b0World, CostOptions{}};
  FrontMesh Z;
  std::vector<int> v;
  OneTriangleOnAPlane() { Z.addPanel(flatTriangle(), -1, &v); }
};

TEST(OptFill, CoversAConvexNodeOfOneTriangleOnAPlane) {
  OneTriangleOnAPlane f;
  FrontMesh& Z = f.Z;
  const std::vector<int>& v = f.v;
  const GrowOptions& o = f.o;
  // Convex segment around v[1]: u0 = v[0] → v[1] → v[2].
  Recorder rec;
  rec.wantCand = true;
  const FillResult r = optFill(Z, {v[0], v[1], v[2]}, f.cache, o, &rec);
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.panels.size(), 1u);
  EXPECT_LE((int)r.panels.size(), o.maxDepth);
  EXPECT_GT(rec.candidates, 0);
  EXPECT_GT(r.pruned[(int)PruneReason::Arrival] + r.pruned[(int)PruneReason::Orientation], 0);
  // Committing the fill covers v[1] and keeps a disk.
  for (const auto& p : r.panels) {
    EXPECT_GE(PanelTable::instance().classify(p.corners), 0);
    Z.addPanel(p.corners, p.panelClass);
  }
  EXPECT_TRUE(Z.isDisk());
  EXPECT_FALSE(Z.onFront(v[1]));
  EXPECT_TRUE(Z.onFront(v[0]));
  EXPECT_TRUE(Z.onFront(v[2]));
  // Flat panels on a plane cost nothing.
  EXPECT_NEAR(r.rawCost, 0.0, 1e-12);
}

TEST(OptFill, ARefusedStrutIsNeverBuiltAndIsCountedAsARepeat) {
  OneTriangleOnAPlane f;
  const std::vector<int> seg{f.v[0], f.v[1], f.v[2]};
  const FillResult free = optFill(f.Z, seg, f.cache, f.o);
  ASSERT_TRUE(free.found);
  // An empty set refuses nothing: the same fill as none.
  const RefusedStruts none;
  const FillResult same = optFill(f.Z, seg, f.cache, f.o, nullptr, 0, &none);
  ASSERT_EQ(same.panels.size(), free.panels.size());
  for (size_t i = 0; i < free.panels.size(); ++i) EXPECT_EQ(same.panels[i].corners, free.panels[i].corners);
  EXPECT_EQ(same.pruned[(int)PruneReason::Repeat], 0);
  // Refuse the winner's first new strut (corner 1 → corner 2 of its first panel: from the front
  // node x to a new node), given the other way round.
  const std::vector<GVec3>& first = free.panels.front().corners;
  RefusedStruts refused;
  refused.add(first[2], first[1]);
  EXPECT_TRUE(refused.contains(first[1], first[2]));
  struct Repeats : Recorder {
    int repeats = 0;
    void candidateTried(const CandidateEvent& e) override {
      Recorder::candidateTried(e);
      repeats += e.reason == PruneReason::Repeat;
    }
  } seen;
  seen.wantCand = true;
  const FillResult other = optFill(f.Z, seg, f.cache, f.o, &seen, 0, &refused);
  ASSERT_TRUE(other.found) << "a plane offers other fills";
  for (const PlannedPanel& p : other.panels)
    for (size_t i = 0; i < p.corners.size(); ++i)
      EXPECT_FALSE(refused.contains(p.corners[i], p.corners[(i + 1) % p.corners.size()]))
          << "the fill builds the refused strut";
  EXPECT_GT(other.pruned[(int)PruneReason::Repeat], 0);
  EXPECT_EQ(seen.repeats, other.pruned[(int)PruneReason::Repeat]) << "every repeat prune is a listed candidate";
  EXPECT_GE(other.cost, free.cost);
}

TEST(OptFill, DepthOneCannotCoverA300DegreeNode) {
  OneTriangleOnAPlane f;
  f.o.maxDepth = 1;
  // A single panel cannot close the 1-ring around a node with a 300° uncovered angle.
  const FillResult r = optFill(f.Z, {f.v[0], f.v[1], f.v[2]}, f.cache, f.o);
  EXPECT_FALSE(r.found);
  // Panels could start the fill; none completes it within one panel: an exhausted search.
  EXPECT_FALSE(r.noFirstPanel);
}

TEST(OptFill, AFillThatNothingCanStartSaysSo) {
  // The triangle floats 1 b0 above the plane S; new corners must lie within 0.3 b0 of S and
  // panels within 5° of its tangent plane, so every corner a panel on the active strut could
  // add stays at least 1 − 5 b0 · sin 5° ≈ 0.56 b0 above S: nothing can start the fill.
  OneTriangleOnAPlane f;
  f.o.maxNodeDistance = 0.3;
  f.o.maxTiltDeg = 5;
  Transform lifted = f.t;
  lifted.translation.z() = f.o.b0World;
  SurfaceCache cache{f.plane, lifted, f.o.b0World, CostOptions{}};
  const FillResult r = optFill(f.Z, {f.v[0], f.v[1], f.v[2]}, cache, f.o);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.noFirstPanel);
  EXPECT_GT(r.pruned[(int)PruneReason::Distance] + r.pruned[(int)PruneReason::Orientation], 0);
}

TEST(Grower, SegmentRulesOnTheInitialPanel) {
  PlaneDisk plane(10.0);
  Grower g(plane, planeOptions());
  ASSERT_TRUE(g.step());  // the initial panel
  const auto loop = g.state().frontLoop();
  ASSERT_GE(loop.size(), 3u);
  for (int v : loop) {
    EXPECT_GT(g.angle(v), 180.0);  // every node of a lone convex panel is convex
    SegmentKind kind;
    const auto seg = g.segmentFor(v, &kind);
    EXPECT_EQ(kind, SegmentKind::Convex);
    ASSERT_EQ(seg.size(), 3u);
    EXPECT_EQ(seg[1], v);
    EXPECT_EQ(seg[0], g.state().frontPrev(v));
    EXPECT_EQ(seg[2], g.state().frontNext(v));
  }
}

TEST(Grower, QueuePopsTheEarliestArrivalFirst) {
  PlaneDisk plane(10.0);
  struct FirstSegment : Observer {
    std::vector<int> popped;
    void segmentChosen(const SegmentEvent& e) override { popped.push_back(e.poppedNode); }
  } obs;
  Grower g(plane, planeOptions(), &obs);
  ASSERT_TRUE(g.step());
  const auto loop = g.state().frontLoop();
  int earliest = loop[0];
  for (int v : loop)
    if (g.state().position(v).toDouble().head<2>().norm() < g.state().position(earliest).toDouble().head<2>().norm())
      earliest = v;
  ASSERT_TRUE(g.step());
  ASSERT_EQ(obs.popped.size(), 1u);
  EXPECT_EQ(obs.popped[0], earliest);  // G = r / R: the node nearest the start
}

TEST(Grower, GrowsAValidDiskOnAPlane) {
  PlaneDisk plane(4.0);
  Recorder rec;
  Grower g(plane, planeOptions(), &rec);
  g.run();
  EXPECT_EQ(g.stats().stopReason, StopReason::Done);
  EXPECT_EQ(rec.reason, "done");
  const ZomeModel m = g.model();
  EXPECT_EQ(test::validateModel(m), "");
  EXPECT_GT(m.panels.size(), 20u);
  EXPECT_EQ(g.stats().repairs, 0);
  // The front stops at the rim only: no node is finished as an interior hole.
  EXPECT_GT(g.stats().finishedBoundary, 0);
  EXPECT_EQ(g.stats().finishedInterior, 0);
  EXPECT_GT(modelArea(m) / plane.area(), 0.80);
  // Interior panels are flat (flat panels cost nothing); only the rim may tilt within the boundary rule.
  int flat = 0;
  for (const auto& n : m.nodes) {
    const double z = std::abs(m.transform.apply(n).z());
    flat += z < 1e-9;
    EXPECT_LE(z, planeOptions().maxNodeDistance + 1e-9);
  }
  EXPECT_GT(flat, (int)m.nodes.size() * 3 / 4);
}

TEST(Grower, GrowsAValidModelOnASphericalCap) {
  const double R = 6.0, tmax = 0.9;
  SphericalCap cap(R, tmax);
  GrowOptions o;
  o.b0World = 1.0;
  Grower g(cap, o);
  g.run();
  const ZomeModel m = g.model();
  EXPECT_EQ(test::validateModel(m), "");
  EXPECT_GT(modelArea(m) / cap.area(), 0.8);
  // Nodes stay close to the sphere.
  double worst = 0;
  for (const auto& n : m.nodes) worst = std::max(worst, cap.project(m.transform.apply(n)).distance);
  EXPECT_LT(worst, o.maxNodeDistance * o.b0World + 1e-9);
  // The single-sheet rule: seen from the sphere's centre, the panels cover the cap's solid angle
  // about once (before the rule the front grew over itself, 1.6 times on the shared hemisphere).
  const Eigen::Vector3d c(0, 0, -R);
  auto solid = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& d) {
    const double la = a.norm(), lb = b.norm(), ld = d.norm();
    return 2 * std::atan2(a.dot(b.cross(d)), la * lb * ld + a.dot(b) * ld + a.dot(d) * lb + b.dot(d) * la);
  };
  double omega = 0;
  for (const auto& f : m.panels)
    for (size_t i = 1; i + 1 < f.size(); ++i)
      omega += solid(m.worldPosition(f[0]) - c, m.worldPosition(f[i]) - c, m.worldPosition(f[i + 1]) - c);
  const double capOmega = 2 * M_PI * (1 - std::cos(tmax));
  EXPECT_GT(omega / capOmega, 0.8);
  EXPECT_LT(omega / capOmega, 1.1);
  EXPECT_GT(g.stats().pruned[(int)PruneReason::Overlap], 0);
}

TEST(Grower, DeterministicWhateverTheThreadCount) {
  SphericalCap cap(5.0, 0.8);
  ZomeModel models[2];
  for (int t = 0; t < 2; ++t) {
    GrowOptions o;
    o.b0World = 1.0;
    o.threads = t + 1;
    Grower g(cap, o);
    g.run();
    models[t] = g.model();
  }
  ASSERT_EQ(models[0].nodes.size(), models[1].nodes.size());
  EXPECT_TRUE(models[0].nodes == models[1].nodes);
  EXPECT_TRUE(models[0].panels == models[1].panels);
  EXPECT_EQ(models[0].extra.dump(), models[1].extra.dump());
}

// Several tries (Session): a try follows a shared thread count that rises when another try ends.
// Changing it between steps changes nothing but the time.
TEST(Grower, AThreadCountThatChangesDuringTheGrowthGivesTheSameModel) {
  SphericalCap cap(5.0, 0.8);
  GrowOptions o;
  o.b0World = 1.0;
  o.threads = 1;
  Grower plain(cap, o);
  plain.run();
  std::atomic<int> threads{1};
  Grower followed(cap, o);
  followed.followThreads(&threads);
  for (int i = 0; i < 20 && followed.step(); ++i) {
  }
  threads.store(2);  // the other try ended
  followed.run();
  EXPECT_TRUE(plain.model().nodes == followed.model().nodes);
  EXPECT_TRUE(plain.model().panels == followed.model().panels);
  EXPECT_EQ(plain.model().extra.dump(), followed.model().extra.dump());
}

TEST(Grower, CancellationLeavesAValidPartialModel) {
  PlaneDisk plane(6.0);
  Recorder rec;
  rec.cancelAfterFills = 4;
  Grower g(plane, planeOptions(), &rec);
  g.run();
  EXPECT_EQ(g.stats().stopReason, StopReason::Cancelled);
  EXPECT_EQ(rec.reason, "cancelled");
  const ZomeModel m = g.model();
  EXPECT_EQ(test::validateModel(m), "");
  EXPECT_FALSE(g.done());
  // The cancel flag and step limit stop too.
  std::atomic<bool> cancel{true};
  Grower g2(plane, planeOptions());
  g2.run(RunLimits{0, 0, &cancel});
  EXPECT_EQ(g2.stats().stopReason, StopReason::Cancelled);
  EXPECT_TRUE(g2.model().panels.empty());
  Grower g3(plane, planeOptions());
  g3.run(RunLimits{0, 3, nullptr});
  EXPECT_EQ(g3.stats().stopReason, StopReason::StepLimit);
  EXPECT_EQ(test::validateModel(g3.model()), "");
}

TEST(Repair, PeelingKeepsADisk) {
  PlaneDisk plane(4.0);
  Grower g(plane, planeOptions());
  g.run();
  FrontMesh Z = g.state();
  const int before = Z.livePanels();
  ASSERT_GT(before, 10);
  // Delete around a front node and around the centre: each removal keeps a disk.
  const int rim = Z.frontLoop()[0];
  auto removed = peelAround(Z, {Z.position(rim)}, Lattice::instance().longestStrut());
  EXPECT_FALSE(removed.empty());
  EXPECT_TRUE(Z.isDisk());
  removed = peelAround(Z, {GVec3{}}, 2 * Lattice::instance().longestStrut());
  EXPECT_TRUE(Z.isDisk());
  EXPECT_GE(Z.livePanels(), 1);
  EXPECT_LT(Z.livePanels(), before);
}

TEST(GrowOptions, ValidateNamesTheField) {
  GrowOptions o;
  EXPECT_THROW(o.validate(), OptionsError);  // b0World missing
  o.b0World = 1;
  EXPECT_NO_THROW(o.validate());
  o.alpha = 2;
  try {
    o.validate();
    FAIL();
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos);
  }
  o.alpha = 0.5;
  o.maxDepth = 0;
  EXPECT_THROW(o.validate(), OptionsError);
  o.maxDepth = 5;
  o.b0World = NAN;
  EXPECT_THROW(o.validate(), OptionsError);
}

TEST(Grower, NoPanelFitsWhenTheStartIsFarFromTheSurface) {
  PlaneDisk plane(4.0);
  GrowOptions o = planeOptions();
  o.start = Eigen::Vector3d(0, 0, 50);
  Grower g(plane, o);
  EXPECT_THROW(g.step(), InputError);
}

TEST(Footprints, OverlapOnlyWhenInteriorsOverlap) {
  const Footprint unit{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)};
  auto shifted = [&](double dx, double dy) {
    Footprint f = unit;
    for (auto& p : f) p += Eigen::Vector2d(dx, dy);
    return f;
  };
  EXPECT_TRUE(footprintsOverlap(unit, 4, shifted(0.5, 0.5), 4, 0.01));
  EXPECT_FALSE(footprintsOverlap(unit, 4, shifted(1.0, 0.0), 4, 0.01));   // a shared edge
  EXPECT_FALSE(footprintsOverlap(unit, 4, shifted(1.0, 1.0), 4, 0.01));   // a shared corner
  EXPECT_FALSE(footprintsOverlap(unit, 4, shifted(0.995, 0.0), 4, 0.01)); // within the margin
  EXPECT_TRUE(footprintsOverlap(unit, 4, shifted(0.9, 0.0), 4, 0.01));
  // A triangle across the square's diagonal corner, wound clockwise: windings do not matter.
  const Footprint tri{Eigen::Vector2d(0.8, 0.8), Eigen::Vector2d(2, 0.8), Eigen::Vector2d(0.8, 2), {}};
  EXPECT_TRUE(footprintsOverlap(unit, 4, tri, 3, 0.01));
  const Footprint far{Eigen::Vector2d(1.2, 1.2), Eigen::Vector2d(1.2, 2), Eigen::Vector2d(2, 1.2), {}};
  EXPECT_FALSE(footprintsOverlap(unit, 4, far, 3, 0.01));
}

TEST(GrowOptions, SetByNameChecksNamesAndIntegers) {
  GrowOptions o;
  o.set("maxNodeDistance", 0.5);
  o.set("maxBranching", 6);
  o.set("fillBudget", 1000);
  EXPECT_EQ(o.maxNodeDistance, 0.5);
  EXPECT_EQ(o.maxBranching, 6);
  EXPECT_EQ(o.fillBudget, 1000);
  EXPECT_THROW(o.set("maxBranching", 2.5), OptionsError);
  try {
    o.set("maxNodeDistanse", 1);
    FAIL();
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("maxNodeDistance"), std::string::npos);  // the known names are listed
  }
  // Every settable name that changes the model is in toJson (threads and progressInterval do not).
  for (const std::string& name : GrowOptions::settableNames())
    EXPECT_EQ(o.toJson().contains(name), parameter(name).inJson) << name;
}
