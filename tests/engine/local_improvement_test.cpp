// The local improvement after the growth (GrowOptions::improveRounds; docs/engine.md, "Local
// improvement"): off by default, it keeps a change only where the model gets better by the
// grower's own figures (recomputed here independently with panelCost), a change it does not keep
// leaves the model exactly as it was, and the result does not depend on the number of threads.
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "model_checks.hpp"
#include "zome/checkpoint.hpp"
#include "zome/cost.hpp"
#include "zome/grower.hpp"
#include "zome/io/model_json.hpp"

using namespace zome;

namespace {

// Growths that leave holes and costly places: a spherical cap with a search of one branch per
// level (the depth-5 search is cut, fills fail, the front flows around them).
GrowOptions narrow() {
  GrowOptions o;
  o.b0World = 1.0;
  o.maxBranching = 1;
  o.alpha = 0.5;  // the fixtures below were chosen under this energy (the default was 0.5 until 2026-12-24)
  o.overlapMargin = 0.02;  // and this one-sheet rule (the default was 0.02 until 2026-12-24)
  o.maxTiltInteriorDeg = o.maxTiltDeg;  // and one tilt bound everywhere (75 inside until 2026-12-24)
  // The improvement's figures are its own (before the merge of triangle pairs that follows it),
  // and a stopped improvement leaves no merge: compare without it (triangle_merge_test.cpp).
  o.mergeTriangles = false;
  return o;
}

// Σ of the §3.3 energies of the model's panels, computed from their world corners.
double modelCost(const SurfaceQuery& s, const ZomeModel& m, const GrowOptions& o) {
  CostOptions co;
  co.alpha = o.alpha;
  co.samplesPerEdge = o.costSamples;
  double sum = 0;
  for (const auto& f : m.panels) {
    std::vector<Eigen::Vector3d> c;
    for (int v : f) c.push_back(m.transform.apply(m.nodes[v]));
    sum += panelCost(s, c, o.b0World, co);
  }
  return sum;
}

// The model's boundary nodes farther than kInteriorRimDistance · b0 from the rim along S.
int holes(const SurfaceQuery& s, const ZomeModel& m, const GrowOptions& o) {
  std::set<std::pair<int, int>> half;
  for (const auto& f : m.panels)
    for (size_t i = 0; i < f.size(); ++i) half.insert({f[i], f[(i + 1) % f.size()]});
  std::set<int> boundary;
  for (const auto& e : half)
    if (!half.count({e.second, e.first})) boundary.insert(e.first);
  int n = 0;
  for (int v : boundary)
    if (s.project(m.transform.apply(m.nodes[v])).rimDistance > kInteriorRimDistance * o.b0World) ++n;
  return n;
}

std::string geometry(const ZomeModel& m) {
  ZomeModel g = m;
  g.extra = nlohmann::json::object();  // the parameters differ (improveRounds); compare nodes and panels
  return io::modelToText(g);
}

}  // namespace

TEST(LocalImprovement, IsOffByDefault) {
  EXPECT_EQ(GrowOptions{}.improveRounds, 0);
  test::SphericalCap cap(4.0, 1.2);
  Grower g(cap, narrow());
  g.run();
  EXPECT_EQ(g.stats().improvement.attempts, 0);
  EXPECT_EQ(g.stats().improvement.kept, 0);
}

// On this cap the growth leaves 19 hole nodes; the improvement closes some and lowers the cost.
TEST(LocalImprovement, KeepsOnlyChangesThatMakeTheModelBetter) {
  test::SphericalCap cap(9.0, 0.8);
  GrowOptions o = narrow();
  Grower plain(cap, o);
  plain.run();
  o.improveRounds = 1;
  Grower improved(cap, o);
  improved.run();
  const GrowStats::Improvement& im = improved.stats().improvement;
  EXPECT_EQ(improved.stats().stopReason, StopReason::Done);
  EXPECT_GT(im.kept, 0);
  EXPECT_LT(im.kept, im.attempts);  // some attempts made it worse and were undone
  EXPECT_LT(im.holesAfter, im.holesBefore);
  EXPECT_LE(im.maxDistanceAfter, im.maxDistanceBefore);
  EXPECT_LT(im.costAfter, im.costBefore);
  // The figures before are those of the growth without improvement, the ones after those of the
  // model it returns, recomputed from the models (cost from the world corners, holes from the
  // boundary nodes' distance to the rim).
  EXPECT_NEAR(im.costBefore, modelCost(cap, plain.model(), o), 1e-9 * im.costBefore);
  EXPECT_NEAR(im.costAfter, modelCost(cap, improved.model(), o), 1e-9 * im.costAfter);
  EXPECT_EQ(im.holesBefore, holes(cap, plain.model(), o));
  EXPECT_EQ(im.holesAfter, holes(cap, improved.model(), o));
  EXPECT_EQ(test::validateModel(improved.model()), "");
  EXPECT_TRUE(improved.state().isDisk());
  // The model's hole count follows the holes the improvement closed.
  EXPECT_EQ(improved.stats().finishedInterior,
            plain.stats().finishedInterior - (im.holesBefore - im.holesAfter));
  // The open holes are the model's own (each front node away from the rim once), counted again
  // after the improvement; the finishes count a node again when it is finished again.
  EXPECT_EQ(plain.stats().openHoles, holes(cap, plain.model(), o));
  EXPECT_EQ(improved.stats().openHoles, holes(cap, improved.model(), o));
  EXPECT_GT(plain.stats().openHoles, 0);
  EXPECT_LE(plain.stats().openHoles, plain.stats().finishedInterior);
}

// On this cap no attempt makes the model better: every one is undone, to the last node.
TEST(LocalImprovement, AnAttemptNotKeptLeavesTheModelAsItWas) {
  test::SphericalCap cap(4.0, 1.2);
  GrowOptions o = narrow();
  o.maxDepth = 4;
  Grower plain(cap, o);
  plain.run();
  o.improveRounds = 1;
  Grower improved(cap, o);
  improved.run();
  EXPECT_GT(improved.stats().improvement.attempts, 0);
  EXPECT_EQ(improved.stats().improvement.kept, 0);
  EXPECT_EQ(geometry(improved.model()), geometry(plain.model()));
  EXPECT_EQ(improved.stats().fills, plain.stats().fills);
  EXPECT_EQ(improved.stats().repairs, plain.stats().repairs);
  EXPECT_EQ(improved.stats().finishedInterior, plain.stats().finishedInterior);
}

TEST(LocalImprovement, GivesTheSameModelOnOneAndTwoThreads) {
  test::SphericalCap cap(9.0, 0.8);
  std::string text[2];
  for (int t = 1; t <= 2; ++t) {
    GrowOptions o = narrow();
    o.improveRounds = 1;
    o.threads = t;
    Grower g(cap, o);
    g.run();
    EXPECT_GT(g.stats().improvement.kept, 0);
    text[t - 1] = io::modelToText(g.model());
  }
  EXPECT_TRUE(text[0] == text[1]) << "the improved model depends on the number of threads";
}

// A checkpoint holds the growth, not the attempts: a resumed run replays the growth and improves
// again, to the same model as the run that was not interrupted.
TEST(LocalImprovement, AResumedRunImprovesToTheSameModel) {
  test::SphericalCap cap(9.0, 0.8);
  GrowOptions o = narrow();
  o.improveRounds = 1;
  StepLog log;
  Grower whole(cap, o);
  whole.recordSteps(&log);
  whole.run();
  ASSERT_GT(whole.stats().improvement.kept, 0);
  Grower resumed(cap, o);
  resumed.replay(log.copy());
  resumed.run();
  EXPECT_EQ(io::modelToText(resumed.model()), io::modelToText(whole.model()));
}

namespace {
// Asks to cancel from its `after`-th question on (counting every cancelRequested() call).
struct CancelAfter : Observer {
  long asked = 0, after = -1;
  bool cancelRequested() override { return after >= 0 && ++asked > after; }
};
}  // namespace

// A cancel during an attempt stops the run there: the attempt is undone (the growth's model
// stays, as the last kept state) and the run says why it stopped.
TEST(LocalImprovement, ACancelDuringAnAttemptUndoesItAndStops) {
  test::SphericalCap cap(9.0, 0.8);
  GrowOptions o = narrow();
  CancelAfter counting;  // never cancels: counts the questions of the growth alone
  counting.after = std::numeric_limits<long>::max();
  Grower plain(cap, o, &counting);
  plain.run();
  o.improveRounds = 1;
  CancelAfter cancel;
  // The growth's questions, the first attempt's level check and its first step pass; the
  // question after its second step cancels (an observer that is silenced during the attempts
  // would be asked only at the next level's check, after the whole attempt).
  cancel.after = counting.asked + 2;
  Grower improved(cap, o, &cancel);
  improved.run();
  EXPECT_EQ(improved.stats().stopReason, StopReason::Cancelled);
  EXPECT_EQ(cancel.asked, counting.asked + 3);
  EXPECT_EQ(improved.stats().improvement.attempts, 1);
  EXPECT_EQ(improved.stats().improvement.kept, 0);
  EXPECT_EQ(geometry(improved.model()), geometry(plain.model()));
}
