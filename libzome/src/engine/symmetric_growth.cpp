// Symmetry mode in the grower [Zimmer et al. 2014, §4]: the half model x ≥ 0 with the chain of
// symmetry nodes (x = 0) on its boundary, grown only at the chain's two outer ends.
#include "symmetric_growth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "zome/boundary_rule.hpp"
#include "zome/error.hpp"
#include "zome/geometry.hpp"
#include "zome/optfill.hpp"
#include "zome/panels.hpp"
#include "zome/surface_cache.hpp"
#include "zome/symmetry.hpp"

namespace zome {

namespace {

// The in-plane struts of the mirror plane x = 0: 2 blue, 2 yellow and 2 red axes, both senses,
// three lengths (36 struts).
const std::vector<int>& inPlaneStruts() {
  static const std::vector<int> ids = [] {
    std::vector<int> out;
    for (int s = 0; s < kNumStruts; ++s)
      if (onMirror(Lattice::instance().strutVector(Strut::fromId(s)))) out.push_back(s);
    return out;
  }();
  return ids;
}

// How well the strut a → b follows S ∩ Σ: mean squared distance (in b0²) of its ends and middle to
// S (the points are on Σ, so their closest points of a symmetric S lie on S ∩ Σ).
double strutFit(SurfaceCache& cache, const GVec3& a, const GVec3& b) {
  const double b0 = cache.b0World();
  const double da = cache.at(a).distance, db = cache.at(b).distance;
  const Eigen::Vector3d mid = 0.5 * (cache.world(a) + cache.world(b));
  const double dm = cache.surface().project(mid).distance;
  return (da * da + db * db + dm * dm) / (3.0 * b0 * b0);
}

Eigen::AlignedBox3d boxOf(const GVec3& a, const GVec3& b) {
  Eigen::AlignedBox3d box(a.toDouble(), a.toDouble());
  box.extend(b.toDouble());
  return box;
}

// May the strut s → t (t a free lattice point on the mirror plane) join Z? Its slot at s is free,
// no node lies strictly inside it, t lies strictly inside no strut, and it crosses no chain strut
// (Z meets the mirror plane only in the chain: every other node has x > 0).
bool strutFits(const FrontMesh& Z, int s, const GVec3& t, int direction) {
  if (Z.slotNeighbour(s, direction) >= 0 || Z.findNode(t) >= 0) return false;
  const GVec3& a = Z.position(s);
  for (int v : Z.nodesIn(boxOf(a, t)))
    if (strictlyInsideSegment(Z.position(v), a, t)) return false;
  for (const auto& e : Z.strutsNear(boxOf(a, t))) {
    const GVec3 &p = Z.position(e.first), &q = Z.position(e.second);
    if (strictlyInsideSegment(t, p, q)) return false;
    if (e.first == s || e.second == s || !onMirror(p) || !onMirror(q)) continue;
    if (segmentsIntersect(a, t, p, q)) return false;
  }
  return true;
}

}  // namespace

bool SymmetricGrowth::isChainEnd(const FrontMesh& Z, int v) {
  if (!Z.onFront(v) || !onMirror(Z.position(v))) return false;
  const bool p = onMirror(Z.position(Z.frontPrev(v))), n = onMirror(Z.position(Z.frontNext(v)));
  return p != n;
}

std::vector<int> SymmetricGrowth::chain(const FrontMesh& Z) {
  for (int v = 0; v < Z.nodeCount(); ++v) {
    // The end whose chain strut leaves it: the chain runs from it along the front.
    if (!isChainEnd(Z, v) || !onMirror(Z.position(Z.frontNext(v)))) continue;
    std::vector<int> out{v};
    for (int x = Z.frontNext(v); onMirror(Z.position(x)) && x != v; x = Z.frontNext(x)) out.push_back(x);
    return out;
  }
  return {};
}

void SymmetricGrowth::reportChain(Grower& g) {
  if (!g.observer_) return;
  SymmetryEvent e;
  e.step = g.stats_.steps;
  e.planePoint = g.transform_.translation;
  e.planeNormal = g.transform_.rotation.col(0);
  e.chain = chain(g.Z_);
  for (int v : e.chain) e.positions.push_back(g.Z_.position(v));
  g.observer_->symmetryChain(e);
}

void SymmetricGrowth::placeInitialPanel(Grower& g) {
  const Lattice& L = Lattice::instance();
  const PanelTable& T = PanelTable::instance();
  SurfaceCache& cache = *g.cache_;
  const GrowOptions& o = g.options_;
  const GVec3 origin{};
  const Eigen::Vector3d n0 = cache.at(origin).normal;
  // Every in-plane strut from the start with every placement on it whose other corners lie on the
  // x > 0 side: the panel cost plus the strut's fit to S ∩ Σ, the smallest wins (ties: strut id,
  // placement index).
  auto candidates = [&](double cosTilt) {
    std::vector<std::pair<int, int>> out;
    for (int s : inPlaneStruts()) {
      const auto& places = T.placements(Strut::fromId(s));
      for (int i = 0; i < (int)places.size(); ++i) {
        const Placement& pl = places[i];
        bool side = true;
        for (int j = 2; j < pl.corners; ++j) side = side && mirrorSide(pl.offset[j]) > 0;
        if (!side) continue;
        if (g.transform_.applyDirection(pl.normal.toDouble()).normalized().dot(n0) < cosTilt) continue;
        out.emplace_back(s, i);
      }
    }
    return out;
  };
  auto score = [&](int strut, int, double cost) {
    return cost + (1.0 - o.alpha) * strutFit(cache, origin, L.strutVector(Strut::fromId(strut)));
  };
  if (g.placeInitialFrom(candidates, score)) {
    reportChain(g);
    return;
  }
  throw InputError("no Zome panel on a strut in the symmetry plane fits the surface at the start point; the scale "
                   "may be too large for the surface, or the plane meets it only near its rim");
}

void SymmetricGrowth::growChainEnd(Grower& g, int e) {
  FrontMesh& Z = g.Z_;
  SurfaceCache& cache = *g.cache_;
  const GrowOptions& o = g.options_;
  const Lattice& L = Lattice::instance();
  if (!isChainEnd(Z, e)) return;  // only the two ends are queued; an inner chain node is never grown
  const long step = g.stats_.steps++;
  const int prev = Z.frontPrev(e), next = Z.frontNext(e);
  // The chain continues on the side of the off-plane neighbour: the new node t takes the place of
  // the chain neighbour in the segment (see optFillWithNewStrut).
  const bool newBefore = onMirror(Z.position(prev));
  const int other = newBefore ? next : prev;
  const GVec3& pe = Z.position(e);
  const double ge = cache.at(pe).field;
  struct Option {
    GVec3 t;
    double fit;
    int strut;
  };
  std::vector<Option> options;
  std::vector<GVec3> pts;
  for (int s : inPlaneStruts()) pts.push_back(pe + L.strutVector(Strut::fromId(s)));
  cache.prefetch(pts);
  for (int s : inPlaneStruts()) {
    const Strut st = Strut::fromId(s);
    const GVec3 t = pe + L.strutVector(st);
    const SurfacePoint& sp = cache.at(t);
    if (nodeVerdict(sp, o) != PruneReason::None || !(sp.field > ge)) continue;
    if (!strutFits(Z, e, t, st.direction)) continue;
    options.push_back({t, strutFit(cache, pe, t), s});
  }
  std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) { return a.fit < b.fit; });
  if (options.size() > 6) options.resize(6);  // the best-fitting struts; each costs one fill search

  FillResult best;
  double bestTotal = std::numeric_limits<double>::infinity();
  long candidates = 0;
  for (const Option& op : options) {
    const std::vector<int> seg = newBefore ? std::vector<int>{-1, e, other} : std::vector<int>{other, e, -1};
    FillResult r = optFillWithNewStrut(Z, seg, op.t, cache, o, g.observer_, step, &g.refused_);
    candidates += r.candidates;
    for (int i = 0; i < kNumPruneReasons; ++i) g.stats_.pruned[i] += r.pruned[i];
    if (!r.found) continue;
    const double total = r.cost + (1.0 - o.alpha) * op.fit;
    if (total < bestTotal) {
      bestTotal = total;
      best = std::move(r);
    }
  }
  g.stats_.candidates += candidates;
  if (!best.found) {
    g.finishNodes({e}, true);
    return;
  }
  FillEvent ev;
  ev.step = step;
  ev.cost = best.cost;
  ev.candidates = candidates;
  // Committed so that every panel is attached along an edge: a fan from e's off-plane neighbour
  // to the new strut (the fill was built the other way round when the new node comes first).
  if (newBefore) std::reverse(best.panels.begin(), best.panels.end());
  for (const PlannedPanel& p : best.panels) {
    std::vector<int> created;
    ev.panels.push_back(Z.addPanel(p.corners, p.panelClass, &created));
    ev.corners.push_back(p.corners);
    ev.newNodes.insert(ev.newNodes.end(), created.begin(), created.end());
  }
  ++g.stats_.fills;
  // e now lies between two chain struts (covered in its half-space); its neighbour may try again.
  if (other < (int)g.finished_.size() && g.finished_[other] && g.attempts_[other] < o.maxAttemptsPerNode)
    g.finished_[other] = 0;
  g.push(other);
  for (int v : ev.newNodes) g.push(v);
  if (g.observer_) g.observer_->fillCommitted(ev);
  reportChain(g);
}

bool SymmetricGrowth::repairMayTouchChain(const Grower& g, const std::vector<int>& segment) {
  const double reach = (g.options_.maxRepairLevel + 1) * Lattice::instance().longestStrut();
  for (int v : segment)
    if (std::abs(g.Z_.position(v).x.toDouble()) <= reach) return true;
  return false;
}

}  // namespace zome
