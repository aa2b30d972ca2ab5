// The search trace (zome/trace.hpp): the records add up to the model, every candidate's parent
// exists one level up, the counts per reason agree with GrowStats::pruned, the keys are the fixed
// ones, the winner is the cheapest complete fill, and observing changes nothing.
#include <algorithm>
#include <iostream>
#include <memory>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "analytic_surfaces.hpp"
#include "repairing_growth.hpp"
#include "zome/grower.hpp"
#include "zome/io/model_json.hpp"
#include "zome/mesh_io.hpp"
#include "zome/optfill.hpp"
#include "zome/surface_cache.hpp"
#include "zome/rationalize.hpp"
#include "zome/trace.hpp"

using namespace zome;
using nlohmann::json;

namespace {

using Panel = std::vector<std::array<int64_t, 6>>;  // sorted corners: a panel as a corner set

Panel panelOf(const json& corners) {
  Panel p;
  for (const json& c : corners) p.push_back(cornerFromJson(c).coefficients());
  std::sort(p.begin(), p.end());
  return p;
}

std::multiset<Panel> modelPanels(const ZomeModel& m) {
  std::multiset<Panel> out;
  for (const auto& f : m.panels) {
    Panel p;
    for (int i : f) p.push_back(m.nodes[i].coefficients());
    std::sort(p.begin(), p.end());
    out.insert(p);
  }
  return out;
}

void expectKeys(const json& j, std::initializer_list<const char*> keys, const std::string& what) {
  for (const char* k : keys) EXPECT_TRUE(j.contains(k)) << what << " lacks \"" << k << "\"";
}

// Checks every property of a trace against the model and statistics it describes.
void checkTrace(const std::vector<json>& records, const ZomeModel& model, const GrowStats& stats) {
  ASSERT_FALSE(records.empty());
  std::multiset<Panel> panels;
  std::array<long, kNumPruneReasons> pruned{};
  std::map<std::string, int> reasonIndex;
  for (int i = 1; i < kNumPruneReasons; ++i) reasonIndex[pruneReasonName((PruneReason)i)] = i;
  long expectedIndex = 0;
  int initials = 0;
  long mergeRecords = 0, quadsMerged = 0;
  for (const json& r : records) {
    ASSERT_TRUE(r.contains("type"));
    const std::string type = r["type"];
    if (type == "initial") {
      ++initials;
      expectKeys(r, {"panels"}, "initial");
      for (const json& p : r["panels"]) panels.insert(panelOf(p));
    } else if (type == "repair") {
      expectKeys(r, {"level", "removed", "reopened"}, "repair");
      EXPECT_GE(r["level"].get<int>(), 1);
      for (const json& p : r["removed"]) {
        auto it = panels.find(panelOf(p));
        ASSERT_NE(it, panels.end()) << "a repair removes a panel that is not in the model";
        panels.erase(it);
      }
    } else if (type == "merge") {
      expectKeys(r, {"removed", "added"}, "merge");
      EXPECT_EQ(r["removed"].size(), 2 * r["added"].size());
      ++mergeRecords;
      quadsMerged += (long)r["added"].size();
      for (const json& p : r["removed"]) {
        auto it = panels.find(panelOf(p));
        ASSERT_NE(it, panels.end()) << "a merge removes a panel that is not in the model";
        EXPECT_EQ(p.size(), 3u);
        panels.erase(it);
      }
      for (const json& p : r["added"]) {
        EXPECT_EQ(p.size(), 4u);
        panels.insert(panelOf(p));
      }
    } else {
      ASSERT_EQ(type, "fill");
      expectKeys(r, {"index", "segment", "candidates", "cuts", "winner"}, "fill");
      EXPECT_EQ(r["index"].get<long>(), expectedIndex++) << "one fill record per step, in order";
      const json& seg = r["segment"];
      expectKeys(seg, {"nodes", "angles", "g", "rule"}, "segment");
      EXPECT_GE(seg["nodes"].size(), 3u);
      EXPECT_EQ(seg["angles"].size(), seg["nodes"].size());
      EXPECT_EQ(seg["g"].size(), seg["nodes"].size());
      const std::string rule = seg["rule"];
      EXPECT_TRUE(rule == "convex" || rule == "convex-beside-concave" || rule == "concave") << rule;
      // Candidates: unique ids in search order, parents accepted one level up.
      std::map<long, const json*> byId;
      long lastId = -1, listed = 0;
      for (const json& c : r["candidates"]) {
        expectKeys(c, {"id", "parent", "depth", "placement", "corners", "cost", "fillCost", "reason", "collidedWith"},
                   "candidate");
        const long id = c["id"];
        EXPECT_GT(id, lastId);
        lastId = id;
        byId[id] = &c;
        const long parent = c["parent"];
        const int depth = c["depth"];
        if (depth == 0) {
          EXPECT_EQ(parent, -1);
        } else {
          ASSERT_TRUE(byId.count(parent)) << "candidate " << id << " has no parent " << parent;
          EXPECT_EQ((*byId[parent])["depth"].get<int>(), depth - 1);
          EXPECT_EQ((*byId[parent])["reason"], "accepted");
        }
        const std::string reason = c["reason"];
        const size_t corners = c["corners"].size();
        EXPECT_TRUE(corners == 3 || corners == 4);
        if (reason != "accepted") {
          ASSERT_TRUE(reasonIndex.count(reason)) << reason;
          ++pruned[reasonIndex[reason]];
        }
        const bool collides = reason == "slot" || reason == "strut" || reason == "topology" || reason == "overlap" ||
                              reason == "intersection";
        EXPECT_EQ(!c["collidedWith"].is_null(), collides) << reason;
        if (collides) {
          const json& w = c["collidedWith"];
          expectKeys(w, {"kind", "ids", "corners"}, "collidedWith");
          const std::string kind = w["kind"];
          EXPECT_EQ(w["corners"].size(), kind == "node" ? 1u : kind == "strut" ? 2u : w["corners"].size());
          if (reason == "overlap" || reason == "intersection") {
            EXPECT_EQ(kind, "panel");
          }
          if (reason == "slot") {
            EXPECT_EQ(kind, "strut");
          }
        }
        ++listed;
      }
      long counted = listed;
      for (const json& f : r["filtered"]) {
        pruned[reasonIndex[f["reason"].get<std::string>()]] += f["count"].get<long>();
        counted += f["count"].get<long>();
        const long parent = f["parent"];
        if (parent >= 0) {
          ASSERT_TRUE(byId.count(parent));
          EXPECT_EQ((*byId[parent])["depth"].get<int>(), f["depth"].get<int>() - 1);
        }
      }
      const json& cuts = r["cuts"];
      for (const char* k : {"cost", "branching", "budget", "bound"}) ASSERT_TRUE(cuts.contains(k)) << k;
      pruned[(int)PruneReason::Cost] += cuts["cost"].get<long>();
      pruned[(int)PruneReason::Budget] += cuts["branching"].get<long>() + cuts["budget"].get<long>();
      pruned[(int)PruneReason::Bound] += cuts["bound"].get<long>();
      counted += cuts["cost"].get<long>() + cuts["branching"].get<long>() + cuts["budget"].get<long>() +
                 cuts["bound"].get<long>();
      EXPECT_EQ(counted, r["examined"].get<long>()) << "every examined candidate is listed, filtered or cut";
      // The winner: accepted candidates forming one parent chain; its cost is the least of the
      // complete fills the search reached.
      const json& win = r["winner"];
      expectKeys(win, {"candidates", "panels"}, "winner");
      EXPECT_EQ(win["candidates"].size(), win["panels"].size());
      long up = -1;
      for (const json& idj : win["candidates"]) {
        const long id = idj;
        ASSERT_TRUE(byId.count(id));
        EXPECT_EQ((*byId[id])["reason"], "accepted");
        EXPECT_EQ((*byId[id])["parent"].get<long>(), up);
        up = id;
      }
      if (r["found"].get<bool>()) {
        double least = INFINITY;
        json lastBest;
        for (const json& c : r["completed"]) {
          least = std::min(least, c["cost"].get<double>());
          if (c["newBest"].get<bool>()) lastBest = c["candidates"];
        }
        EXPECT_DOUBLE_EQ(win["cost"].get<double>(), least);
        EXPECT_EQ(lastBest, win["candidates"]);
      }
      for (const json& p : win["panels"]) panels.insert(panelOf(p));
    }
  }
  EXPECT_EQ(initials, 1);
  EXPECT_EQ(expectedIndex, stats.steps);
  EXPECT_EQ(mergeRecords, stats.trianglesMerged > 0 ? 1 : 0);  // one record, after the last step
  EXPECT_EQ(quadsMerged, stats.trianglesMerged);
  EXPECT_TRUE(panels == modelPanels(model)) << "initial + winners − removed is not the model's panel set";
  for (int i = 1; i < kNumPruneReasons; ++i)
    EXPECT_EQ(pruned[i], stats.pruned[i]) << "reason " << pruneReasonName((PruneReason)i);
}

TEST(Trace, AddsUpToTheModelOnARealSurface) {
  const TriMesh mesh = readSurface(std::string(ZOME_MESHES) + "/nefertiti_disk.off");
  RationalizeOptions opt;
  opt.faces = 40;
  opt.tries = 1;
  // One growth: a faces correction's second growth needs a recorder of its own
  // (onFacesCorrection, as in ObservingChangesNothing).
  opt.facesTolerance = 0;
  TraceRecorder trace;
  const RationalizeResult r = rationalize(mesh, opt, &trace);
  checkTrace(trace.records(), r.model, r.stats);
  EXPECT_EQ(trace.fillCount(), r.stats.steps);
  const json fill = trace.record(0);
  ASSERT_TRUE(fill.is_object());
  EXPECT_EQ(fill["index"], 0);
  EXPECT_TRUE(trace.record(r.stats.steps).is_null());
  // The stream gets the same lines as the records in memory.
  std::ostringstream file;
  {
    TraceRecorder streamed(&file, false);
    RationalizeResult again = rationalize(mesh, opt, &streamed);
    EXPECT_EQ(io::modelToText(again.model), io::modelToText(r.model)) << "observing changed the model";
  }
  std::istringstream lines(file.str());
  std::string line;
  const std::vector<json> kept = trace.records();
  size_t n = 0;
  for (; std::getline(lines, line); ++n) {
    ASSERT_LT(n, kept.size());
    EXPECT_EQ(json::parse(line), kept[n]) << "line " << n;
  }
  EXPECT_EQ(n, kept.size());
}

TEST(Trace, ObservingChangesNothing) {
  const TriMesh mesh = readSurface(std::string(ZOME_MESHES) + "/hemisphere_disk.obj");
  RationalizeOptions opt;
  opt.faces = 50;
  opt.tries = 2;
  const RationalizeResult plain = rationalize(mesh, opt);
  // One recorder per try and growth: a faces correction's second growth is traced on its own.
  std::vector<std::vector<std::unique_ptr<TraceRecorder>>> traces(1);
  auto newGrowth = [&] {
    for (int k = 0; k < 2; ++k) traces.back().push_back(std::make_unique<TraceRecorder>());
    return traces.back()[0].get();
  };
  Observer* first = newGrowth();
  opt.tryObserver = [&](int k) -> Observer* { return traces.back()[k].get(); };
  opt.onFacesCorrection = [&](const RationalizeOptions& growth) -> Observer* {
    EXPECT_EQ(growth.tries, 1) << "a later growth grows the winning orientation alone";
    traces.emplace_back();
    return newGrowth();
  };
  const RationalizeResult traced = rationalize(mesh, opt, first);
  EXPECT_EQ(io::modelToText(traced.model), io::modelToText(plain.model));
  EXPECT_EQ(traced.chosenTry, plain.chosenTry);
  EXPECT_EQ(traces.size(), plain.facesCorrection ? plain.facesCorrection->growths.size() : 1u);
  const size_t growth = traced.facesCorrection ? traced.facesCorrection->kept : 0;
  checkTrace(traces.at(growth)[traced.chosenTry]->records(), traced.model, traced.stats);
}

TEST(Trace, RepairsAreSubtractedOnAnAnalyticSurface) {
  // No distance bound, no rim rule and a narrow search: failed fills are deadlocks, repaired.
  zome::test::RepairingGrowth growth;
  std::unique_ptr<TraceRecorder> trace;
  zome::test::growWithRepairs(growth, [&] {
    trace = std::make_unique<TraceRecorder>();
    return trace.get();
  });
  const Grower& g = *growth.grower;
  const std::vector<json> records = trace->records();
  checkTrace(records, g.model(), g.stats());
  int repairs = 0, refused = 0, withRefill = 0;
  for (size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    if (r["type"] == "repair") {
      ++repairs;
      EXPECT_FALSE(r["removed"].empty());
      EXPECT_FALSE(r["reopened"].empty());
      EXPECT_TRUE(r["refilled"].is_boolean()) << "known once the run has finished";
      // The kind of the deadlock it repaired, as the grower's own record has it.
      const int number = r["repair"].get<int>();
      ASSERT_GE(number, 1);
      ASSERT_LE(number, (int)g.repairs().size());
      EXPECT_EQ(r.value("kind", std::string()), deadlockKindName(g.repairs()[number - 1].kind));
      // Its refill: panels that later fills placed (the Inspector's "after" picture).
      std::set<std::string> later;
      for (size_t j = i + 1; j < records.size(); ++j)
        if (records[j]["type"] == "fill" && records[j].contains("winner"))
          for (const json& p : records[j]["winner"]["panels"]) later.insert(p.dump());
      ASSERT_TRUE(r["refilledPanels"].is_array());
      for (const json& p : r["refilledPanels"]) EXPECT_TRUE(later.count(p.dump())) << "a refill panel placed after the repair";
      if (!r["refilledPanels"].empty()) ++withRefill;
    }
    if (r["type"] == "fill" && r.contains("refused")) ++refused;
  }
  EXPECT_GT(repairs, 0);
  EXPECT_GT(withRefill, 0) << "some repair's gap was grown again";
  EXPECT_EQ(repairs, g.stats().repairs);
  std::cout << "[ info ] disk: depth " << g.options().maxDepth << ", branching " << g.options().maxBranching << ": "
            << g.stats().steps << " steps, " << g.stats().deadlocks << " deadlocks, " << repairs << " repairs, "
            << refused << " refused\n";
}

TEST(Trace, TheWinnerIsTheCheapestFillOfAnExhaustiveSearch) {
  // A tiny segment searched without a branching limit: the cost bound is exact (costs >= 0,
  // penalty >= 1), so the winner must be the cheapest of every complete fill reached, and no
  // cheaper than the bounded search's.
  zome::test::PlaneDisk disk(6.0);
  GrowOptions o;
  o.b0World = 1.0;
  Grower g(disk, o);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(g.step());
  int v = -1;
  for (int x = 0; x < g.state().nodeCount() && v < 0; ++x)
    if (g.state().nodeAlive(x) && g.state().onFront(x)) v = x;
  ASSERT_GE(v, 0);
  const std::vector<int> seg = g.segmentFor(v);
  GrowOptions wide = o;
  wide.maxDepth = 3;
  wide.maxBranching = 1000;
  wide.fillBudget = 1000000;
  wide.validate();
  GrowOptions bounded = wide;
  bounded.maxBranching = 2;
  struct Completions : Observer {
    bool wantsCandidates() const override { return true; }
    void fillCompleted(const CompletedFillEvent& e) override { costs.push_back(e.cost); }
    std::vector<double> costs;
  } all;
  CostOptions co;
  co.alpha = o.alpha;
  co.samplesPerEdge = o.costSamples;
  SurfaceCache cache(disk, g.transform(), o.b0World, co);
  const FillResult exhaustive = optFill(g.state(), seg, cache, wide, &all);
  ASSERT_TRUE(exhaustive.found);
  ASSERT_FALSE(all.costs.empty());
  EXPECT_DOUBLE_EQ(exhaustive.cost, *std::min_element(all.costs.begin(), all.costs.end()));
  const FillResult narrow = optFill(g.state(), seg, cache, bounded, nullptr);
  if (narrow.found) {
    EXPECT_LE(exhaustive.cost, narrow.cost + 1e-12);
  }
  // Without an observer the search finds the same fill.
  const FillResult quiet = optFill(g.state(), seg, cache, wide, nullptr);
  EXPECT_EQ(quiet.cost, exhaustive.cost);
  EXPECT_EQ(quiet.pruned, exhaustive.pruned);
}

}  // namespace

TEST(Trace, PanelFromJsonInvertsPanelJson) {
  // The studio's overlays parse record corners back to exact lattice points (golden integers).
  const std::vector<GVec3> corners = {GVec3::fromCoefficients({1, 0, 0, 0, 0, 0}),
                                      GVec3::fromCoefficients({0, 1, 2, -1, 0, 0}),
                                      GVec3::fromCoefficients({-3, 2, 0, 0, 5, -4})};
  const std::vector<GVec3> back = panelFromJson(panelJson(corners));
  ASSERT_EQ(back.size(), corners.size());
  for (size_t i = 0; i < corners.size(); ++i) EXPECT_EQ(back[i].coefficients(), corners[i].coefficients()) << i;
  EXPECT_TRUE(panelFromJson(json::array()).empty());
  EXPECT_THROW(panelFromJson(json::object()), InputError);
  EXPECT_THROW(panelFromJson(json::array({json::array({1, 2, 3})})), InputError);
  EXPECT_THROW(panelFromJson(json::array({json::array({1, 2, 3, 4, 5, 0.5})})), InputError);
}
