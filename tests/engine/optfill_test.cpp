// OptFill's own decisions: the branch and bound against the exhaustive search on segments of
// real surfaces, and the parallel search against the sequential one.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "zome/boundary_rule.hpp"
#include "zome/grower.hpp"
#include "zome/io/model_json.hpp"
#include "zome/mesh_io.hpp"
#include "zome/optfill.hpp"
#include "zome/panels.hpp"
#include "zome/surface_cache.hpp"
#include "zome/rationalize.hpp"
#include "zome/session.hpp"
#include "zome/surface.hpp"
#include "test_meshes.hpp"

using namespace zome;
using test::meshPath;

namespace {

std::set<std::vector<GVec3>> panelSet(const FillResult& r) {
  std::set<std::vector<GVec3>> s;
  for (const PlannedPanel& p : r.panels) s.insert(p.corners);
  return s;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The segments of the front of g, each once, in front order, with the front node that gave it.
std::vector<std::pair<int, std::vector<int>>> distinctSegments(Grower& g) {
  std::vector<std::pair<int, std::vector<int>>> out;
  std::set<std::vector<int>> seen;
  for (int v : g.state().frontLoop()) {
    std::vector<int> seg = g.segmentFor(v);
    if (seen.insert(seg).second) out.emplace_back(v, std::move(seg));
  }
  return out;
}

// Grows `steps` steps on a real surface at a coarse scale, then compares optFill with the
// exhaustive enumeration on every front segment of at most `maxInner` inner nodes.
void compareWithExhaustive(const std::string& name, double faces, int steps, int maxInner, int maxDepth,
                           int wantCompared, bool oneTiltBound = false) {
  const TriMesh input = readSurface(meshPath(name));
  RationalizeOptions ro;
  ro.faces = faces;
  ro.facesCalibration = 0;  // the law's b0: the scale whose front segments these comparisons were chosen at
  Session session(input, ro);
  GrowOptions o;
  o.b0World = session.b0World();
  o.start = session.startPoint();
  o.maxDepth = maxDepth;
  o.alpha = 0.5;  // the energy these fronts were chosen under, in both builds (the default until 2026-12-24)
  // One tilt bound everywhere (75° inside too until 2026-12-24) where 85° inside admits so many
  // panels per level that the exhaustive search of the front's segments passes its cap.
  if (oneTiltBound) o.maxTiltInteriorDeg = o.maxTiltDeg;
  Grower g(session.surface(), o);
  for (int i = 0; i < steps; ++i) ASSERT_TRUE(g.step());
  CostOptions co;
  co.alpha = o.alpha;
  co.samplesPerEdge = o.costSamples;
  SurfaceCache cache(session.surface(), g.transform(), o.b0World, co);
  int compared = 0, found = 0;
  long bbCandidates = 0, allCandidates = 0;
  double bbSeconds = 0, allSeconds = 0;
  for (const auto& [v, seg] : distinctSegments(g)) {
    if ((int)seg.size() - 2 > maxInner || compared >= wantCompared) continue;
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
    // Never more than the exhaustive search (a small tree may leave the bound nothing to cut).
    EXPECT_LE(bb.candidates, all.candidates) << name << " segment at node " << v;
  }
  EXPECT_LT(bbCandidates, allCandidates) << name;
  EXPECT_GE(compared, wantCompared) << name;
  EXPECT_GE(found, wantCompared - 1) << name;
  std::cout << "[ info ] " << name << ", depth " << maxDepth << ": " << compared << " segments (" << found
            << " fillable); branch and bound " << bbCandidates << " candidates, " << bbSeconds << " s; exhaustive "
            << allCandidates << " candidates, " << allSeconds << " s\n";
}

TEST(OptFillExact, BranchAndBoundFindsTheExhaustiveOptimumOnNefertiti) {
  compareWithExhaustive("nefertiti_disk.off", 60, 12, 2, 5, 3, /*oneTiltBound=*/true);
}

TEST(OptFillExact, BranchAndBoundFindsTheExhaustiveOptimumOnSuzanne) {
  compareWithExhaustive("suzanne_face_disk.obj", 60, 10, 2, 5, 5);
}

TEST(OptFillExact, BranchAndBoundFindsTheExhaustiveOptimumOnTheBunnyHead) {
  compareWithExhaustive("bunny_head_disk.obj", 60, 16, 2, 5, 3);
}

// firstFillBudget only limits a search that has found no fill yet: a search it does not stop is
// the search of the full budget (same fill, same count), and one it stops ends within a wave of
// the limit (a wave has at most 4 subtrees, each stops at it), counted as a budget hit. Checked
// on every front segment of a coarse growth.
TEST(OptFillBudget, TheFirstFillBudgetStopsOnlyASearchThatHasFoundNothing) {
  const TriMesh input = readSurface(meshPath("bunny_head_disk.obj"));
  RationalizeOptions ro;
  ro.faces = 300;
  Session session(input, ro);
  GrowOptions o;
  o.b0World = session.b0World();
  o.start = session.startPoint();
  Grower g(session.surface(), o);
  for (int i = 0; i < 120; ++i) ASSERT_TRUE(g.step());
  CostOptions co;
  co.alpha = o.alpha;
  co.samplesPerEdge = o.costSamples;
  SurfaceCache cache(session.surface(), g.transform(), o.b0World, co);
  GrowOptions full = o, tight = o;
  full.firstFillBudget = full.fillBudget;
  const long limit = 10;  // below the table's minimum, so that a coarse growth has such fills
  tight.firstFillBudget = limit;
  int same = 0, stopped = 0, lost = 0;
  for (const auto& [v, seg] : distinctSegments(g)) {
    const FillResult a = optFill(g.state(), seg, cache, full);
    const FillResult b = optFill(g.state(), seg, cache, tight);
    if (!b.budgetExhausted) {
      ++same;
      ASSERT_EQ(b.found, a.found) << "segment at node " << v;
      EXPECT_EQ(b.examined, a.examined) << "segment at node " << v;
      if (!a.found) continue;
      EXPECT_EQ(b.cost, a.cost) << "segment at node " << v;
      EXPECT_EQ(panelSet(b), panelSet(a)) << "segment at node " << v;
    } else {
      ++stopped;
      EXPECT_GT(b.examined, limit) << "segment at node " << v;
      EXPECT_LE(b.examined, 4 * (limit + 1)) << "segment at node " << v;
      EXPECT_LE(b.examined, a.examined) << "segment at node " << v;
      if (a.found && !b.found) ++lost;  // its first fill lies beyond the limit
    }
  }
  std::cout << "[ info ] " << same << " segments searched as with the full budget, " << stopped << " stopped ("
            << lost << " of them fillable with the full budget)\n";
  EXPECT_GE(same, 10);
  EXPECT_GE(stopped, 1);
}

TEST(OptFillParallel, OneTryGivesTheSameModelFileWhateverTheThreadCount) {
  // The first level's subtrees run on two threads; the waves and their merge order are fixed.
  const TriMesh input = readSurface(meshPath("nefertiti_disk.off"));
  RationalizeOptions ro;
  ro.faces = 80;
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
  EXPECT_GT(one.stats.fills, 30);
}

}  // namespace

namespace {

// Every complete fill an exhaustive search reaches, with its raw and penalised cost.
struct Completions : Observer {
  bool wantsCandidates() const override { return true; }
  void fillCompleted(const CompletedFillEvent& e) override { fills.push_back(e); }
  std::vector<CompletedFillEvent> fills;
};

// A curved patch (sphere radius 4 b0) grown for `steps` steps.
struct CapGrowth {
  zome::test::SphericalCap cap{4.0, 1.2};
  GrowOptions o = [] {
    GrowOptions x;
    x.b0World = 1.0;
    return x;
  }();
  Grower g{cap, o};
  SurfaceCache cache{cap, g.transform(), o.b0World, [&] {
                       CostOptions c;
                       c.alpha = o.alpha;
                       c.samplesPerEdge = o.costSamples;
                       return c;
                     }()};
  explicit CapGrowth(int steps) {
    for (int i = 0; i < steps; ++i) EXPECT_TRUE(g.step());
  }
};

}  // namespace

TEST(OptFillDecisions, TheLazyEdgeLowerBoundIsTheLeastCostOfEveryPanelOnTheEdge) {
  // edgeLowerBound() samples panels by increasing lower bound and stops at the least cost found
  // (surface_cache.cpp); it must equal, bit for bit, the minimum over every placement of the
  // edge's strut whose corners pass the boundary rule and whose samples are within
  // maxPanelDistance, computed here panel by panel in a second cache.
  CapGrowth c(10);
  SurfaceCache all{c.cap, c.g.transform(), c.o.b0World, [&] {
                     CostOptions co;
                     co.alpha = c.o.alpha;
                     co.samplesPerEdge = c.o.costSamples;
                     return co;
                   }()};
  const FrontMesh& Z = c.g.state();
  const std::vector<int> loop = Z.frontLoop();
  ASSERT_GE(loop.size(), 6u);
  int finite = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const GVec3 a = Z.position(loop[(i + 1) % loop.size()]), b = Z.position(loop[i]);
    const auto s = Lattice::instance().strutFor(b - a);
    ASSERT_TRUE(s.has_value());
    double least = std::numeric_limits<double>::infinity();
    const std::vector<Placement>& places = PanelTable::instance().placements(*s);
    for (int p = 0; p < (int)places.size(); ++p) {
      bool ok = true;
      for (int j = 2; j < places[p].corners && ok; ++j)
        ok = nodeVerdict(all.at(a + places[p].offset[j]), c.o) == PruneReason::None;
      if (!ok) continue;
      const PanelFit f = all.fit(a, s->id(), p);
      if (panelAdmissible(f, c.o)) least = std::min(least, f.cost);
    }
    const double lazy = c.cache.edgeLowerBound(a, s->id(), c.o);
    EXPECT_EQ(lazy, least) << "front edge " << i;
    finite += std::isfinite(least);
    EXPECT_LT(c.cache.costEvaluations(), all.costEvaluations()) << "the lazy bound sampled every panel";
  }
  EXPECT_GT(finite, 3);
}

TEST(OptFillDecisions, ThePointyPenaltyChangesTheWinnerOnACurvedPatch) {
  // Paper §3.3.1: Cost(F) ← Cost(F) · f(Amin) · f(Amax). The factor multiplies the summed panel
  // cost, so on a plane (flat panels cost 0) it never acts; on a curved patch it does: here some
  // segment's cheapest fill by raw cost has a pointy front (penalty > 1), and the search picks
  // another, cheaper once penalised.
  CapGrowth c(8);
  GrowOptions o = c.o;
  o.maxDepth = 3;
  int changed = 0, segments = 0;
  for (const auto& [v, seg] : distinctSegments(c.g)) {
    Completions all;
    const FillResult ex = optFillExhaustive(c.g.state(), seg, c.cache, o, &all);
    if (!ex.found || ex.budgetExhausted) continue;
    ++segments;
    const auto byRaw = std::min_element(all.fills.begin(), all.fills.end(),
                                        [](const auto& a, const auto& b) { return a.rawCost < b.rawCost; });
    const auto byCost = std::min_element(all.fills.begin(), all.fills.end(),
                                         [](const auto& a, const auto& b) { return a.cost < b.cost; });
    const FillResult bb = optFill(c.g.state(), seg, c.cache, o);
    ASSERT_TRUE(bb.found);
    EXPECT_NEAR(bb.cost, byCost->cost, 1e-12 * byCost->cost) << "the winner is the cheapest penalised fill";
    if (byRaw->rawCost < byCost->rawCost) {  // the penalty decided
      ++changed;
      EXPECT_GT(byRaw->penalty, 1.0);
      EXPECT_GT(byRaw->cost, byCost->cost);
      EXPECT_GT(bb.rawCost, byRaw->rawCost) << "the winner is not the cheapest by raw cost";
    }
  }
  EXPECT_GT(segments, 3);
  EXPECT_GT(changed, 0) << "no segment where the pointy penalty changed the winner";
  std::cout << "[ info ] " << segments << " segments, the penalty changed the winner on " << changed << "\n";
}

TEST(OptFillDecisions, TheLeastPointyPenaltySkipsCandidatesAndKeepsTheOptimum) {
  // The bound of a candidate times the least pointy penalty of any fill through it (the front
  // angles already final: docs/engine.md, "Exact fills") skips single candidates whose raw bound
  // is still below the best fill. A skipped candidate is reported as a bound prune with more of
  // its level after it (the raw bound cut reports one and ends the level). The winner stays the
  // exhaustive search's.
  struct Recorder : Observer {
    bool wantsCandidates() const override { return true; }
    void candidateTried(const CandidateEvent& e) override { tried.push_back(e); }
    std::vector<CandidateEvent> tried;
  };
  CapGrowth c(8);
  GrowOptions o = c.o;
  o.maxDepth = 3;  // the exhaustive search of depth 4 exceeds its budget on most segments here
  int segments = 0, skipped = 0;
  for (const auto& [v, seg] : distinctSegments(c.g)) {
    const FillResult ex = optFillExhaustive(c.g.state(), seg, c.cache, o);
    if (ex.budgetExhausted) continue;
    Recorder rec;
    const FillResult bb = optFill(c.g.state(), seg, c.cache, o, &rec);
    ++segments;
    ASSERT_EQ(bb.found, ex.found) << "segment at node " << v;
    if (ex.found) {
      EXPECT_NEAR(bb.cost, ex.cost, 1e-12 * ex.cost) << "segment at node " << v;
      EXPECT_EQ(panelSet(bb), panelSet(ex)) << "segment at node " << v << ": another winner";
    }
    for (size_t i = 0; i < rec.tried.size(); ++i) {
      const CandidateEvent& e = rec.tried[i];
      // The last-panel rules report their bound prunes unevaluated (a NaN cost): not this rule.
      if (e.reason != PruneReason::Bound || std::isnan(e.cost)) continue;
      for (size_t j = i + 1; j < rec.tried.size(); ++j)
        if (rec.tried[j].parent == e.parent && rec.tried[j].depth == e.depth) {
          ++skipped;
          break;
        }
    }
  }
  EXPECT_GT(segments, 3);
  EXPECT_GT(skipped, 0) << "the least pointy penalty never skipped a candidate";
  std::cout << "[ info ] " << segments << " segments, " << skipped << " candidates skipped by the least pointy penalty\n";
}

TEST(OptFillDecisions, TheLastPanelRulesPruneOnlyCandidatesNoCompleteFillPassesThrough) {
  // The last level judges only the panels that complete the fill (the others are a cut of the
  // bound, never listed), and the level before it drops a candidate after which no panel of P
  // closes the inner nodes left, reported as an unevaluated bound prune (NaN cost; docs/engine.md,
  // "Exact fills"). Checked against the exhaustive search, which enumerates every valid complete
  // fill: none of them passes through a dropped candidate (the same corner positions along the
  // same path), and the winner is the same. At the last level only a few placements of the ~400
  // on its strut are listed.
  struct Recorder : Observer {
    struct Pruned {
      long parent;
      int depth;
      std::array<GVec3, 4> positions;
    };
    bool wantsCandidates() const override { return true; }
    void candidateTried(const CandidateEvent& e) override {
      if (e.reason == PruneReason::None) accepted[e.id] = {e.parent, e.positions};
      else if (e.reason == PruneReason::Bound && std::isnan(e.cost)) pruned.push_back({e.parent, e.depth, e.positions});
      if (e.depth == lastDepth) ++listedAtLast;
      if (e.depth == lastDepth - 1 && e.reason == PruneReason::None) ++lastLevels;
    }
    void fillCompleted(const CompletedFillEvent& e) override { completed.push_back(e.candidates); }
    // The corner positions of accepted candidate `id` and of its ancestors, depth 0 first.
    std::vector<std::array<GVec3, 4>> path(long id) const {
      std::vector<std::array<GVec3, 4>> out;
      for (long at = id; at >= 0; at = accepted.at(at).first) out.insert(out.begin(), accepted.at(at).second);
      return out;
    }
    std::map<long, std::pair<long, std::array<GVec3, 4>>> accepted;  // id -> (parent, corners)
    std::vector<Pruned> pruned;
    std::vector<std::vector<long>> completed;
    int lastDepth = -1;
    long listedAtLast = 0, lastLevels = 0;  // candidates listed at the last level; last levels entered
  };
  CapGrowth c(8);
  GrowOptions o = c.o;
  o.maxDepth = 3;  // the exhaustive search of depth 4 exceeds its budget on most segments here
  int segments = 0;
  long beforeLast = 0, listedAtLast = 0, lastLevels = 0, boundCut = 0;
  for (const auto& [v, seg] : distinctSegments(c.g)) {
    Recorder all;
    const FillResult ex = optFillExhaustive(c.g.state(), seg, c.cache, o, &all);
    if (ex.budgetExhausted) continue;
    std::set<std::vector<std::array<GVec3, 4>>> prefixes;  // every prefix of every complete fill
    for (const auto& fill : all.completed) {
      std::vector<std::array<GVec3, 4>> p = all.path(fill.back());
      for (; !p.empty(); p.pop_back()) prefixes.insert(p);
    }
    Recorder rec;
    rec.lastDepth = o.maxDepth - 1;
    const FillResult bb = optFill(c.g.state(), seg, c.cache, o, &rec);
    ++segments;
    ASSERT_EQ(bb.found, ex.found) << "segment at node " << v;
    if (ex.found) {
      EXPECT_EQ(panelSet(bb), panelSet(ex)) << "segment at node " << v << ": another winner";
    }
    listedAtLast += rec.listedAtLast;
    lastLevels += rec.lastLevels;
    boundCut += bb.cuts[(int)CutReason::Bound];
    for (const Recorder::Pruned& e : rec.pruned) {
      std::vector<std::array<GVec3, 4>> p = e.parent >= 0 ? rec.path(e.parent) : std::vector<std::array<GVec3, 4>>{};
      p.push_back(e.positions);
      EXPECT_EQ(prefixes.count(p), 0u) << "segment at node " << v << ": a complete fill passes through a candidate "
                                       << "pruned at depth " << e.depth;
      EXPECT_EQ(e.depth, o.maxDepth - 2) << "only the level before the last drops candidates unevaluated";
      ++beforeLast;
    }
  }
  EXPECT_GT(segments, 3);
  EXPECT_GT(beforeLast, 0) << "the level before the last never dropped a candidate";
  ASSERT_GT(lastLevels, 0) << "no search reached its last level";
  EXPECT_LT(listedAtLast, 10 * lastLevels) << "the last level lists more than the panels that can complete the fill";
  EXPECT_GT(boundCut, 0);
  std::cout << "[ info ] " << segments << " segments; dropped before the last level " << beforeLast << "; "
            << lastLevels << " last levels listing " << listedAtLast << " candidates\n";
}

TEST(OptFillDecisions, ThePenaltyNeverActsOnAPlane) {
  // The same factor on a plane: every flat fill costs 0, so 0 · f = 0 and the winner is the first
  // zero-cost fill in search order, pointy or not.
  zome::test::PlaneDisk plane(20.0);
  GrowOptions o;
  o.b0World = 1.0;
  Grower g(plane, o);
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(g.step());
  SurfaceCache cache(plane, g.transform(), o.b0World, CostOptions{});
  int found = 0;
  for (int v : g.state().frontLoop()) {
    const FillResult r = optFill(g.state(), g.segmentFor(v), cache, o);
    if (!r.found) continue;
    ++found;
    EXPECT_EQ(r.cost, 0.0);
    EXPECT_EQ(r.rawCost, 0.0);
  }
  EXPECT_GT(found, 3);
}

TEST(OptFillDecisions, ConcaveMultiNodeSegmentsAndClosuresOnACurvedPatch) {
  // Grown on the cap, every fill of a concave segment with several inner nodes covers all of
  // them (committed, each inner node leaves the front and Z stays a disk), and some winners close
  // two notches with one quad (a closure covering two inner nodes).
  CapGrowth c(0);
  GrowOptions o = c.o;
  int multi = 0, twoNotchQuads = 0, multiClosures = 0;
  for (int step = 0; step < 120 && c.g.step(); ++step) {
    for (int v : c.g.state().frontLoop()) {
      SegmentKind kind;
      const std::vector<int> seg = c.g.segmentFor(v, &kind);
      const int inner = (int)seg.size() - 2;
      if (kind != SegmentKind::Concave || inner < 2) continue;
      const FillResult r = optFill(c.g.state(), seg, c.cache, o);
      if (!r.found) continue;
      ++multi;
      // Commit to a copy: every inner node leaves the front, the segment ends stay, a disk.
      FrontMesh Z = c.g.state();
      for (const PlannedPanel& p : r.panels) Z.addPanel(p.corners, p.panelClass);
      EXPECT_TRUE(Z.isDisk());
      for (int i = 1; i <= inner; ++i) EXPECT_FALSE(Z.onFront(seg[i])) << "inner node " << i << " not covered";
      EXPECT_TRUE(Z.onFront(seg.front()));
      EXPECT_TRUE(Z.onFront(seg.back()));
      // A closure over two notches: a panel with the consecutive segment nodes u_j, u_(j+1),
      // u_(j+2), u_j and u_(j+1) inner. Any corner that is a node of Z is the anchor, corner 1 or
      // the closure tail (else the topology rule prunes it), so this is a tail of two corners: the
      // panel covers u_j and u_(j+1) at once, and it is a quad (a triangle's tail has one corner).
      for (const PlannedPanel& p : r.panels) {
        auto has = [&](int i) {
          return std::find(p.corners.begin(), p.corners.end(), c.g.state().position(seg[i])) != p.corners.end();
        };
        for (int j = 1; j + 1 <= inner; ++j)
          if (has(j) && has(j + 1) && has(j + 2)) {
            ++multiClosures;
            EXPECT_EQ(p.corners.size(), 4u);
            if (p.corners.size() == 4) ++twoNotchQuads;
          }
      }
    }
  }
  EXPECT_GT(multi, 5);
  EXPECT_GT(multiClosures, 0);
  EXPECT_GT(twoNotchQuads, 0);
  std::cout << "[ info ] " << multi << " multi-node concave fills, " << twoNotchQuads
            << " quads closing two notches\n";
}
