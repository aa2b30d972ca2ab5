// The grower's own decisions on real runs: a deadlock and its repair reached through the Grower
// (events, levels, the size of a repair, give-up), where a failed fill is the model's end, the
// seed landing the first node, and the same file whatever the number of threads.
#include <algorithm>
#include <array>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "model_checks.hpp"
#include "repairing_growth.hpp"
#include "zome/check.hpp"
#include "zome/io/model_json.hpp"
#include "zome/lattice.hpp"
#include "zome/mesh_io.hpp"
#include "zome/rationalize.hpp"
#include "zome/repair.hpp"
#include "test_meshes.hpp"

using namespace zome;
using test::readDisk;

namespace {

RationalizeOptions oneTry(long faces) {
  RationalizeOptions opt;
  opt.faces = faces;
  opt.tries = 1;
  return opt;
}

struct DecisionLog : Observer {
  std::vector<DeadlockEvent> deadlocks;
  std::vector<RepairEvent> repairs;
  std::vector<RepairRefusedEvent> refused;
  std::vector<FinishedEvent> finished;
  void deadlock(const DeadlockEvent& e) override { deadlocks.push_back(e); }
  void repaired(const RepairEvent& e) override { repairs.push_back(e); }
  void repairRefused(const RepairRefusedEvent& e) override { refused.push_back(e); }
  void nodeFinished(const FinishedEvent& e) override { finished.push_back(e); }
};

}  // namespace

TEST(GrowthDecisions, ADeadlockIsRepairedThroughTheGrowerAndEscalatesOnlyWhereItRecurs) {
  std::unique_ptr<DecisionLog> log;
  test::RepairingGrowth run;
  test::growWithRepairs(run, [&]() {
    log = std::make_unique<DecisionLog>();
    return log.get();
  });
  const Grower& g = *run.grower;
  ASSERT_GT(g.stats().repairs, 0) << "no setting of the list deadlocks";
  // Counted honestly: one RepairEvent and one RepairRecord per repair, each after a deadlock of
  // the same step, removing what the record says.
  ASSERT_EQ((int)log->repairs.size(), g.stats().repairs);
  ASSERT_EQ(g.repairs().size(), log->repairs.size());
  EXPECT_GE(g.stats().deadlocks, g.stats().repairs);
  int removed = 0;
  const double longest = Lattice::instance().longestStrut() * g.transform().scale;
  for (size_t i = 0; i < log->repairs.size(); ++i) {
    const RepairEvent& e = log->repairs[i];
    EXPECT_TRUE(std::any_of(log->deadlocks.begin(), log->deadlocks.end(),
                            [&](const DeadlockEvent& d) { return d.step == e.step; }))
        << "repair " << i << " without a deadlock at its step";
    EXPECT_EQ((int)e.removedPanels.size(), g.repairs()[i].panelsRemoved);
    // A small bite: never more than kRepairPanelsPerLevel panels per level.
    EXPECT_LE((int)e.removedPanels.size(), kRepairPanelsPerLevel * e.level);
    EXPECT_GE(e.level, 1);
    // Radius: level × the longest strut at the segment, never beyond level × the system's longest.
    EXPECT_LE(e.radius, e.level * longest + 1e-9);
    // Level L > 1 only where an earlier repair of level L − 1 was (a tagged place).
    if (e.level > 1) {
      bool tagged = false;
      for (size_t j = 0; j < i; ++j)
        tagged = tagged || (log->repairs[j].level == e.level - 1 && (log->repairs[j].where - e.where).norm() <= 4 * longest);
      EXPECT_TRUE(tagged) << "repair " << i << " escalated to level " << e.level << " at an untagged place";
    }
    removed += (int)e.removedPanels.size();
  }
  EXPECT_EQ(removed, g.stats().panelsRemoved);
  // Every deadlock has one kind; the counts add up, and each repair's record keeps the kind of
  // the deadlock it repaired.
  std::array<int, kNumDeadlockKinds> kinds{};
  for (const DeadlockEvent& d : log->deadlocks) ++kinds[(int)d.kind];
  EXPECT_EQ(kinds, g.stats().deadlockKinds);
  EXPECT_EQ(kinds[0] + kinds[1] + kinds[2], g.stats().deadlocks);
  for (size_t i = 0; i < g.repairs().size(); ++i) {
    const RepairRecord& rec = g.repairs()[i];
    const auto d = std::find_if(log->deadlocks.begin(), log->deadlocks.end(),
                                [&](const DeadlockEvent& x) { return x.step == rec.step; });
    ASSERT_NE(d, log->deadlocks.end());
    EXPECT_EQ(rec.kind, d->kind) << "repair " << i;
    EXPECT_EQ(log->repairs[i].kind, d->kind) << "repair event " << i;
    EXPECT_EQ(rec.toJson().at("kind"), deadlockKindName(d->kind));
  }
  // This run reaches the whole ladder: a place where the problem recurs is widened, and one
  // where it recurs past maxRepairLevel is given up.
  int maxLevel = 0;
  for (const RepairEvent& e : log->repairs) maxLevel = std::max(maxLevel, e.level);
  EXPECT_GE(maxLevel, 2);
  EXPECT_FALSE(log->refused.empty());
  // Give-up: a refused repair finishes the segment's inner nodes as given up (not as rim).
  for (const RepairRefusedEvent& r : log->refused) {
    EXPECT_TRUE(r.reason == "level limit" || r.reason == "repair limit" || r.reason == "nothing to remove") << r.reason;
    for (size_t k = 1; k + 1 < r.segment.size(); ++k) {
      const int v = r.segment[k];
      const bool givenUp = std::any_of(log->finished.begin(), log->finished.end(), [&](const FinishedEvent& f) {
        return f.node == v && !f.boundary;
      });
      const bool stillOpen = g.state().onFront(v);
      EXPECT_TRUE(givenUp || !stillOpen) << "node " << v << " of a refused repair neither given up nor covered";
    }
  }
  // Every given-up node away from the rim is a hole and is counted as one.
  int holes = 0;
  for (const FinishedEvent& f : log->finished) holes += f.interior;
  EXPECT_EQ(holes, g.stats().finishedInterior);
  EXPECT_TRUE(g.state().isDisk());
  EXPECT_TRUE(checkModel(g.model()).ok()) << checkModel(g.model()).toJson().dump();
}

TEST(GrowthDecisions, TheRefillOfARepairNeverRebuildsTheDeadlockedSegment) {
  // Without the rule the deterministic refill of a peeled gap rebuilds the segment that
  // deadlocked and fails the same way at every level. Each repaired segment's front edges that
  // the repair removed must never come back, and the refills must have met them.
  struct EdgeLog : Observer {
    test::RepairingGrowth* run = nullptr;
    std::vector<std::pair<GVec3, GVec3>> lastSegment, removed;
    bool hasEdge(const GVec3& a, const GVec3& b) const {
      const FrontMesh& Z = run->grower->state();
      const int u = Z.findNode(a), w = Z.findNode(b);
      return u >= 0 && w >= 0 && Z.hasEdge(u, w);
    }
    void deadlock(const DeadlockEvent& e) override {
      lastSegment.clear();
      const FrontMesh& Z = run->grower->state();
      for (size_t i = 0; i + 1 < e.segment.size(); ++i)
        lastSegment.emplace_back(Z.position(e.segment[i]), Z.position(e.segment[i + 1]));
    }
    void repaired(const RepairEvent&) override {
      for (const auto& [a, b] : lastSegment)
        if (!hasEdge(a, b)) removed.emplace_back(a, b);
    }
  };
  std::unique_ptr<EdgeLog> log;
  test::RepairingGrowth run;
  test::growWithRepairs(run, [&]() {
    log = std::make_unique<EdgeLog>();
    log->run = &run;
    return log.get();
  });
  const Grower& g = *run.grower;
  ASSERT_GT(g.stats().repairs, 0);
  ASSERT_FALSE(log->removed.empty()) << "no repair removed an edge of its segment";
  for (const auto& [a, b] : log->removed) EXPECT_FALSE(log->hasEdge(a, b)) << "a refill rebuilt a repaired segment's edge";
  EXPECT_GT(g.stats().pruned[(int)PruneReason::Repeat], 0) << "no refill met a refused strut";
  EXPECT_TRUE(g.state().isDisk());
}

TEST(GrowthDecisions, NoBoundaryFinishAwayFromTheRim) {
  // With the ordinary boundary rule on a real surface, a fill that fails is finished as the
  // model's end only within kInteriorRimDistance · b0 of ∂S; the rest are deadlocks.
  const TriMesh input = readDisk("hemisphere_disk.obj");
  const RationalizeOptions opt = oneTry(150);
  DecisionLog log;
  const RationalizeResult r = rationalize(input, opt, &log);
  ASSERT_GT(r.model.panels.size(), 50u);
  int boundary = 0;
  for (const FinishedEvent& f : log.finished)
    if (f.boundary) {
      ++boundary;
      EXPECT_LE(f.rimDistance, kInteriorRimDistance * r.b0World + 1e-9) << "node " << f.node;
      EXPECT_FALSE(f.interior);
    }
  EXPECT_GT(boundary, 0);  // the rim is reached
  EXPECT_GE(r.metrics.coverage, 0.98);
}

TEST(GrowthDecisions, TheSeedVertexIsWhereTheFirstNodeLands) {
  const TriMesh input = readDisk("nefertiti_disk.off");
  for (long seed : {10L, (long)input.n_vertices() / 2}) {
    RationalizeOptions opt;
    opt.faces = 60;
    opt.tries = 1;
    opt.seedVertex = seed;
    opt.limits.maxSteps = 1;  // the initial panel only
    const RationalizeResult r = rationalize(input, opt);
    ASSERT_FALSE(r.model.nodes.empty());
    const auto p = input.point(TriMesh::VertexHandle((int)seed));
    const Eigen::Vector3d s(p[0], p[1], p[2]);
    // The first node (the lattice origin, node 0) is the start, π(seed) on the working surface:
    // exactly, and within the remeshing's tolerance (its edges are b0/3) of the seed vertex.
    const auto& st = r.report["start"];
    const Eigen::Vector3d start(st[0].get<double>(), st[1].get<double>(), st[2].get<double>());
    EXPECT_TRUE(r.model.nodes[0] == GVec3{});
    const Eigen::Vector3d first = r.model.transform.apply(r.model.nodes[0]);
    EXPECT_LT((first - start).norm(), 1e-9 * std::max(1.0, r.b0World)) << "seed " << seed;
    EXPECT_LT((start - s).norm(), 0.25 * r.b0World) << "seed " << seed;
    EXPECT_EQ(r.report["parameters"]["seedVertex"].get<long>(), seed);
  }
}

TEST(GrowthDecisions, OneTryGivesTheSameFileOnOneAndTwoThreads) {
  const TriMesh input = readDisk("suzanne_face_disk.obj");
  std::string text[2];
  for (int t = 1; t <= 2; ++t) {
    RationalizeOptions opt;
    opt.faces = 120;
    opt.tries = 1;
    opt.grow.threads = t;
    text[t - 1] = io::modelToText(rationalize(input, opt).model);
  }
  EXPECT_GT(text[0].size(), 1000u);
  EXPECT_TRUE(text[0] == text[1]) << "the model depends on the number of threads";
}

namespace {

// Every segment the grower chose on a real run, with the finished nodes known at that moment.
struct SegmentLog : Observer {
  struct Chosen {
    SegmentEvent e;
    std::vector<bool> endFinished;  // per node of e.nodes: finished when it was chosen
  };
  std::vector<Chosen> segments;
  std::vector<bool> finished;
  bool isFinished(int v) const { return v >= 0 && size_t(v) < finished.size() && finished[size_t(v)]; }
  void segmentChosen(const SegmentEvent& e) override {
    Chosen c{e, {}};
    for (int v : e.nodes) c.endFinished.push_back(isFinished(v));
    segments.push_back(std::move(c));
  }
  void nodeFinished(const FinishedEvent& e) override {
    if (size_t(e.node) >= finished.size()) finished.resize(size_t(e.node) + 1, false);
    finished[size_t(e.node)] = true;
  }
  void repaired(const RepairEvent& e) override {
    for (int v : e.reopened)
      if (size_t(v) < finished.size()) finished[size_t(v)] = false;
  }
};

}  // namespace

// §3.2's segment rules, checked on every segment of a real growth from the event's own node list
// and front angles (not by calling the rule's code): rule 1 (convex node, convex neighbours) gives
// (prev, v, next); rule 2 (a convex node beside a concave one) gives a concave segment that has
// the popped node at an end and its concave neighbour inside; rule 3 (a concave node) a concave
// segment with the popped node inside. A concave segment's inner nodes are concave, their angles
// sum below 360°, and it is maximal: each end is convex, finished, or would bring the sum to 360°.
TEST(GrowthDecisions, SegmentRulesHoldOnEveryFrontOfARealGrowth) {
  SegmentLog log;
  rationalize(readDisk("nefertiti_disk.off"), oneTry(200), &log);
  ASSERT_GT(log.segments.size(), 50u);
  int convex = 0, beside = 0, concave = 0, multiInner = 0, boundedBy360 = 0;
  for (const SegmentLog::Chosen& c : log.segments) {
    const SegmentEvent& e = c.e;
    const size_t n = e.nodes.size();
    ASSERT_GE(n, 3u);
    ASSERT_EQ(e.angles.size(), n);
    const auto pos = std::find(e.nodes.begin(), e.nodes.end(), e.poppedNode) - e.nodes.begin();
    ASSERT_LT(size_t(pos), n) << "step " << e.step << ": the popped node is in its segment";
    if (e.rule == SegmentRule::Convex) {
      ++convex;
      EXPECT_EQ(e.kind, SegmentKind::Convex);
      ASSERT_EQ(n, 3u);
      EXPECT_EQ(pos, 1);
      EXPECT_GE(e.angles[1], 180.0);
      for (size_t i : {size_t(0), size_t(2)})
        EXPECT_TRUE(e.angles[i] >= 180.0 || c.endFinished[i]) << "step " << e.step << ": a neighbour is concave";
      continue;
    }
    EXPECT_EQ(e.kind, SegmentKind::Concave) << "step " << e.step;
    double sum = 0;
    for (size_t i = 1; i + 1 < n; ++i) {
      EXPECT_LT(e.angles[i], 180.0) << "step " << e.step << ": inner node " << i << " is concave";
      sum += e.angles[i];
    }
    EXPECT_LT(sum, 360.0) << "step " << e.step;
    if (e.rule == SegmentRule::ConvexBesideConcave) {
      ++beside;
      EXPECT_GE(e.angles[size_t(pos)], 180.0) << "step " << e.step << ": rule 2 pops a convex node";
      EXPECT_TRUE(pos == 0 || size_t(pos) == n - 1) << "step " << e.step << ": at an end of the concave segment";
      EXPECT_LT(e.angles[pos == 0 ? 1 : n - 2], 180.0) << "step " << e.step << ": beside a concave node";
    } else {
      ++concave;
      EXPECT_EQ(e.rule, SegmentRule::Concave);
      EXPECT_TRUE(pos > 0 && size_t(pos) < n - 1) << "step " << e.step << ": rule 3's node is inside";
    }
    if (n - 2 >= 2) ++multiInner;
    for (size_t end : {size_t(0), n - 1}) {
      const bool stops = e.angles[end] >= 180.0 || c.endFinished[end] || sum + e.angles[end] >= 360.0 ||
                         e.nodes[0] == e.nodes[n - 1];  // the segment went round the whole front
      EXPECT_TRUE(stops) << "step " << e.step << ": the segment could have grown over end " << end;
      if (e.angles[end] < 180.0 && !c.endFinished[end] && sum + e.angles[end] >= 360.0) ++boundedBy360;
    }
  }
  std::printf("segments: %d convex, %d convex beside concave, %d concave; %d with several inner nodes, "
              "%d ends stopped by the 360 degree bound\n",
              convex, beside, concave, multiInner, boundedBy360);
  EXPECT_GT(convex, 0);
  EXPECT_GT(beside, 0) << "rule 2 fired";
  EXPECT_GT(concave, 0) << "rule 3 fired";
  EXPECT_GT(multiInner, 0) << "a notched front gave a multi-node concave segment";
  EXPECT_GT(boundedBy360, 0) << "the 360 degree bound stopped a segment";
}
