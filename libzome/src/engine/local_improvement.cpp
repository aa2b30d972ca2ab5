#include "local_improvement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

#include "zome/geometry.hpp"
#include "zome/panels.hpp"
#include "zome/repair.hpp"
#include "zome/surface_cache.hpp"

namespace zome {

namespace {

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// The costliest panels visited per round, after the holes (each at least two longest struts
// from the places chosen before it).
constexpr int kCostlyPlacesPerRound = 16;
// Hole nodes (consecutive along the front) per place.
constexpr int kHoleNodesPerPlace = 4;

// The cached fit of live panel p (each panel the engine commits is a placement of the table).
PanelFit fitOf(const FrontMesh& Z, int p, SurfaceCache& cache) {
  PanelFit fit;
  if (!cache.fitOfPanel(Z.corners(p), fit))
    throw std::logic_error("local improvement: a panel of the model is no placement of the panel table");
  return fit;
}

struct Place {
  std::vector<GVec3> nodes;  // positions: node ids change when an earlier change is kept
};

}  // namespace

bool ModelScore::betterThan(const ModelScore& o) const {
  if (maxDistance > o.maxDistance) return false;
  if (holes != o.holes) return holes < o.holes && area >= o.area;
  return cost < o.cost && area >= (1 - kAreaSlack) * o.area;
}

ModelScore LocalImprovement::score(Grower& g) {
  ModelScore s;
  const FrontMesh& Z = g.Z_;
  for (int p = 0; p < Z.panelCount(); ++p) {
    if (!Z.panel(p).alive) continue;
    const PanelFit f = fitOf(Z, p, *g.cache_);
    s.cost += f.cost;
    s.maxDistance = std::max(s.maxDistance, f.maxDistance / g.options_.b0World);
    s.area += 0.5 * polygonNormal(Z.corners(p)).toDouble().norm();
  }
  s.holes = g.interiorFrontNodes();
  return s;
}

namespace {

// The worst places of a model: each run of hole nodes along its front loop (hole[i] tells
// whether loop[i] is one), then the costliest panels (`costly`: minus the cost, panel id; sorted),
// by their corners, spread apart.
std::vector<Place> worstPlaces(const FrontMesh& Z, const std::vector<int>& loop, const std::vector<char>& hole,
                               const std::vector<std::pair<double, int>>& costly) {
  std::vector<Place> out;
  const int n = (int)loop.size();
  int start = 0;  // a run must not be cut where the loop wraps
  while (start < n && hole[start]) ++start;
  if (start == n) start = 0;
  for (int k = 0; k < n;) {
    const int i = (start + k) % n;
    if (!hole[i]) {
      ++k;
      continue;
    }
    // A long run (a slit's two sides) is visited piece by piece: one deletion takes a bite of
    // kRepairPanelsPerLevel panels per radius unit, not a whole slit.
    Place p;
    while (k < n && hole[(start + k) % n]) {
      p.nodes.push_back(Z.position(loop[(start + k++) % n]));
      if ((int)p.nodes.size() == kHoleNodesPerPlace) {
        out.push_back(std::move(p));
        p = Place{};
      }
    }
    if (!p.nodes.empty()) out.push_back(std::move(p));
  }
  const double spread = 2.0 * Lattice::instance().longestStrut();
  int taken = 0;
  for (const auto& c : costly) {
    if (taken >= kCostlyPlacesPerRound) break;
    const std::vector<GVec3> q = Z.corners(c.second);
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (const GVec3& x : q) m += x.toDouble();
    m /= (double)q.size();
    bool near = false;
    for (const Place& p : out)
      for (const GVec3& x : p.nodes) near = near || (x.toDouble() - m).norm() < spread;
    if (near) continue;
    out.push_back({q});
    ++taken;
  }
  return out;
}

}  // namespace

// Everything an attempt changes in the grower, to go back to when it is not kept.
struct LocalImprovement::Snapshot {
  FrontMesh Z;
  GrowStats stats;
  std::vector<RepairRecord> repairs;
  std::vector<Grower::Tag> tags;
  RefusedStruts refused;
  std::vector<Grower::Entry> heap;
  std::vector<long> version;
  std::vector<char> finished;
  std::vector<int> attempts;

  explicit Snapshot(const Grower& g)
      : Z(g.Z_), stats(g.stats_), repairs(g.repairs_), tags(g.tags_), refused(g.refused_), heap(g.heap_), version(g.version_),
        finished(g.finished_), attempts(g.attempts_) {}
  // The work done since stays counted (time, projections, costs, the improvement's own counts).
  void restore(Grower& g) const {
    GrowStats now = g.stats_;
    g.Z_ = Z;
    g.stats_ = stats;
    g.stats_.seconds = now.seconds;
    g.stats_.projections = now.projections;
    g.stats_.costEvaluations = now.costEvaluations;
    g.stats_.improvement = now.improvement;
    g.repairs_ = repairs;
    g.tags_ = tags;
    g.refused_ = refused;
    g.heap_ = heap;
    g.version_ = version;
    g.finished_ = finished;
    g.attempts_ = attempts;
    g.done_ = true;
  }
};

bool LocalImprovement::attempt(Grower& g, const std::vector<GVec3>& centres, double radius, int maxPanels,
                               const std::function<StopReason()>& interruption, StopReason& stopped) {
  const std::vector<RemovedPanel> removed = peelAround(g.Z_, centres, radius, maxPanels);
  if (removed.empty()) return false;
  auto reopen = [&](const GVec3& x) {
    const int v = g.Z_.findNode(x);
    if (v < 0 || !g.Z_.onFront(v)) return;
    if (v < (int)g.finished_.size()) {
      g.finished_[v] = 0;
      g.attempts_[v] = 0;
    }
    g.push(v);
  };
  for (const RemovedPanel& r : removed)
    for (const GVec3& x : r.corners) reopen(x);
  for (const GVec3& x : centres) reopen(x);
  // And the hole nodes around (e.g. the other side of a slit): given up before, they may now
  // advance into the gap, in arrival order with the rest.
  const double reach = radius + Lattice::instance().longestStrut();
  for (int v : g.Z_.frontLoop()) {
    const Eigen::Vector3d x = g.Z_.position(v).toDouble();
    bool near = false;
    for (const GVec3& c : centres) near = near || (x - c.toDouble()).norm() <= reach;
    if (near && !g.atModelEnd({v})) reopen(g.Z_.position(v));
  }
  g.done_ = false;
  // The regrowth ends by itself (bounded attempts and repairs); the step bound is a safety net.
  const long maxSteps = 50 + 20 * (long)removed.size();
  for (long s = 0; s < maxSteps; ++s) {
    if (!g.step()) return true;
    if ((stopped = interruption()) != StopReason::Running) return false;
  }
  return false;
}

StopReason LocalImprovement::run(Grower& g, const RunLimits& limits, double t0) {
  GrowStats::Improvement& im = g.stats_.improvement;
  const double started = now();
  ModelScore current = score(g);
  im.holesBefore = im.holesAfter = current.holes;
  im.costBefore = im.costAfter = current.cost;
  im.maxDistanceBefore = im.maxDistanceAfter = current.maxDistance;
  // An attempt runs silently and unrecorded: observers see only what is kept (the final model),
  // and a checkpoint holds the growth, which a resume replays before improving again. The
  // observer may still cancel.
  Observer* const observer = g.observer_;
  StepLog* const log = g.log_;
  const std::function<StopReason()> interruption = [&] { return Grower::interruption(limits, observer, t0); };
  StopReason stopped = StopReason::Running;
  // The worst places of the current model. A change not kept restores the model exactly, so
  // they are recomputed only after a kept one (ids and costs move).
  auto placesNow = [&] {
    std::vector<std::pair<double, int>> costly;
    for (int p = 0; p < g.Z_.panelCount(); ++p)
      if (g.Z_.panel(p).alive) costly.emplace_back(-fitOf(g.Z_, p, *g.cache_).cost, p);
    std::sort(costly.begin(), costly.end());
    const std::vector<int> loop = g.Z_.frontLoop();
    std::vector<char> hole(loop.size());
    for (size_t i = 0; i < loop.size(); ++i) hole[i] = !g.atModelEnd({loop[i]});
    return worstPlaces(g.Z_, loop, hole, costly);
  };
  for (int round = 0; round < g.options_.improveRounds && stopped == StopReason::Running; ++round) {
    std::set<std::vector<GVec3>> tried;
    int keptThisRound = 0;
    std::vector<Place> places = placesNow();
    while (stopped == StopReason::Running) {
      const Place* place = nullptr;
      for (const Place& p : places)
        if (!tried.count(p.nodes)) {
          place = &p;
          break;
        }
      if (!place) break;
      tried.insert(place->nodes);
      std::vector<int> ids;
      for (const GVec3& x : place->nodes)
        if (int v = g.Z_.findNode(x); v >= 0) ids.push_back(v);
      double around = g.longestStrutAt(ids);
      if (!(around > 0)) around = Lattice::instance().longestStrut();
      // The ladder of §3.6's repair: 1×, 2×, … the longest strut, a bite of
      // kRepairPanelsPerLevel panels per level; the first level that makes the model better stays.
      bool kept = false;
      for (int level = 1; level <= g.options_.improveLevels && !kept; ++level) {
        if ((stopped = interruption()) != StopReason::Running) break;
        const Snapshot before(g);
        ++im.attempts;
        g.observer_ = nullptr;
        g.log_ = nullptr;
        const bool complete =
            attempt(g, place->nodes, level * around, kRepairPanelsPerLevel * level, interruption, stopped);
        g.observer_ = observer;
        g.log_ = log;
        const ModelScore after = complete ? score(g) : current;
        if (complete && after.betterThan(current)) {
          ++im.kept;
          g.stats_.finishedInterior = std::max(0, before.stats.finishedInterior + after.holes - current.holes);
          current = after;
          ++keptThisRound;
          kept = true;
        } else {
          before.restore(g);
          if (stopped != StopReason::Running) break;
        }
      }
      if (kept) places = placesNow();
    }
    if (keptThisRound == 0) break;  // the regrowth is deterministic: another round would repeat this one
  }
  im.holesAfter = current.holes;
  im.costAfter = current.cost;
  im.maxDistanceAfter = current.maxDistance;
  im.seconds += now() - started;
  return stopped;
}

}  // namespace zome
