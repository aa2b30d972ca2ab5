// OptFill's own decisions: the branch and bound against the exhaustive search on segments of
// real surfaces, and the parallel search against the sequential one.
#include <chrono>
#include <iostream>
#include <set>

#include <gtest/gtest.h>

#include "zome/grower.hpp"
#include "zome/io/model_json.hpp"
#include "zome/mesh_io.hpp"
#include "zome/optfill.hpp"
#include "zome/rationalize.hpp"
#include "zome/session.hpp"
#include "zome/surface.hpp"

using namespace zome;

namespace {

std::string mesh(const std::string& name) { return std::string(ZOME_MESHES) + "/" + name; }

std::set<std::vector<GVec3>> panelSet(const FillResult& r) {
  std::set<std::vector<GVec3>> s;
  for (const PlannedPanel& p : r.panels) s.insert(p.corners);
  return s;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Grows `steps` steps on a real surface at a coarse scale, then compares optFill with the
// exhaustive enumeration on every front segment of at most `maxInner` inner nodes.
void compareWithExhaustive(const std::string& name, double faces, int steps, int maxInner, int maxDepth,
                           int wantCompared) {
  const TriMesh input = readSurface(mesh(name));
  RationalizeOptions ro;
  ro.faces = faces;
  Session session(input, ro);
  GrowOptions o;
  o.b0World = session.b0World();
  o.start = session.startPoint();
  o.maxDepth = maxDepth;
  Grower g(session.surface(), o);
  for (int i = 0; i < steps; ++i) ASSERT_TRUE(g.step());
  CostOptions co;
  co.alpha = o.alpha;
  co.samplesPerEdge = o.costSamples;
  SurfaceCache cache(session.surface(), g.transform(), o.b0World, co);
  int compared = 0, found = 0;
  long bbCandidates = 0, allCandidates = 0;
  double bbSeconds = 0, allSeconds = 0;
  std::set<std::vector<int>> seen;
  for (int v : g.state().frontLoop()) {
    const std::vector<int> seg = g.segmentFor(v);
    if ((int)seg.size() - 2 > maxInner || !seen.insert(seg).second || compared >= wantCompared) continue;
    auto t0 = std::chrono::steady_clock::now();
    const FillResult bb = optFill(g.state(), seg, cache, o);
    bbSeconds += seconds(t0);
    t0 = std::chrono::steady_clock::now();
    GrowOptions capped = o;
    capped.fillBudget = 150000;  // the exhaustive search of a larger segment takes minutes
    const FillResult all = optFillExhaustive(g.state(), seg, cache, capped);
    allSeconds += seconds(t0);
    std::cout << "[ info ] segment at " << v << " (" << seg.size() - 2 << " inner): " << bb.candidates << " vs "
              << all.candidates << (all.budgetExhausted ? " (capped, skipped)" : "") << "\n";
    if (all.budgetExhausted) continue;
    ++compared;
    bbCandidates += bb.candidates;
    allCandidates += all.candidates;
    EXPECT_FALSE(bb.budgetExhausted || bb.branchingCut) << name << " segment at node " << v;
    ASSERT_EQ(bb.found, all.found) << name << " segment at node " << v;
    if (!all.found) continue;
    ++found;
    // The same panels summed in another order: equal up to rounding.
    EXPECT_NEAR(bb.cost, all.cost, 1e-12 * all.cost) << name << " segment at node " << v;
    EXPECT_EQ(panelSet(bb), panelSet(all)) << name << " segment at node " << v << ": another winner";
    EXPECT_LT(bb.candidates, all.candidates);
  }
  EXPECT_GE(compared, wantCompared) << name;
  EXPECT_GE(found, wantCompared - 1) << name;
  std::cout << "[ info ] " << name << ", depth " << maxDepth << ": " << compared << " segments (" << found
            << " fillable); branch and bound " << bbCandidates << " candidates, " << bbSeconds << " s; exhaustive "
            << allCandidates << " candidates, " << allSeconds << " s\n";
}

TEST(OptFillExact, BranchAndBoundFindsTheExhaustiveOptimumOnNefertiti) {
  compareWithExhaustive("nefertiti_disk.off", 60, 12, 2, 5, 3);
}

TEST(OptFillExact, BranchAndBoundFindsTheExhaustiveOptimumOnTheBunnyHead) {
  compareWithExhaustive("bunny_head_disk.obj", 60, 16, 2, 5, 3);
}

TEST(OptFillParallel, OneTryGivesTheSameModelFileWhateverTheThreadCount) {
  // The first level's subtrees run on two threads; the waves and their merge order are fixed.
  const TriMesh input = readSurface(mesh("lion_head_disk.off"));
  RationalizeOptions ro;
  ro.faces = 150;
  ro.tries = 1;
  ro.grow.threads = 1;
  const RationalizeResult one = rationalize(input, ro);
  ro.grow.threads = 2;
  const RationalizeResult two = rationalize(input, ro);
  EXPECT_EQ(io::modelToText(one.model), io::modelToText(two.model));
  EXPECT_EQ(one.stats.candidates, two.stats.candidates);
  EXPECT_EQ(one.stats.pruned, two.stats.pruned);
  EXPECT_EQ(one.stats.costEvaluations, two.stats.costEvaluations);
  EXPECT_EQ(one.stats.projections, two.stats.projections);
  EXPECT_GT(one.stats.fills, 50);
}

}  // namespace
