#include "zome/optfill.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include <Eigen/Geometry>

#include "zome/angles.hpp"
#include "zome/boundary_rule.hpp"
#include "zome/error.hpp"
#include "zome/front.hpp"
#include "zome/geometry.hpp"
#include "zome/grow_options.hpp"
#include "zome/intersect.hpp"
#include "zome/panels.hpp"
#include "zome/refused_struts.hpp"
#include "zome/surface_cache.hpp"
#include "zome/symmetry.hpp"
#include "wave_pool.hpp"

namespace zome {

double frontAngle(const Eigen::Vector3d& prev, const Eigen::Vector3d& v, const Eigen::Vector3d& next,
                  const Eigen::Vector3d& normal) {
  Eigen::Vector3d a = prev - v, b = next - v;
  a -= normal * normal.dot(a);
  b -= normal * normal.dot(b);
  double deg = frontAngleDegrees(std::atan2(normal.dot(a.cross(b)), a.dot(b)));
  if (deg < 0) deg += kFullTurnDeg;
  if (deg >= kFullTurnDeg) deg -= kFullTurnDeg;
  return deg;
}

// Convex polygons in 2D (CCW or CW, at most 4 corners): do their interiors overlap by more than
// `margin` along every edge normal of both? (Separating-axis test; touching is not overlapping.)
bool footprintsOverlap(const Footprint& a, int na, const Footprint& b, int nb, double margin) {
  auto separatedBy = [&](const Footprint& p, int np) {
    for (int i = 0; i < np; ++i) {
      const Eigen::Vector2d e = p[(i + 1) % np] - p[i];
      const Eigen::Vector2d axis(-e.y(), e.x());
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (int j = 0; j < na; ++j) {
        const double t = axis.dot(a[j]);
        amin = std::min(amin, t);
        amax = std::max(amax, t);
      }
      for (int j = 0; j < nb; ++j) {
        const double t = axis.dot(b[j]);
        bmin = std::min(bmin, t);
        bmax = std::max(bmax, t);
      }
      const double m = margin * axis.norm();
      if (amax <= bmin + m || bmax <= amin + m) return true;
    }
    return false;
  };
  return !separatedBy(a, na) && !separatedBy(b, nb);
}

namespace {

// Buckets of a uniform grid over lattice doubles, so the strut-through-node tests look only at
// nodes and struts near the new strut instead of the whole neighbourhood (it was 30 % of the run).
class CellGrid {
public:
  explicit CellGrid(double cell) : inv_(1.0 / cell) {}
  void insert(const Eigen::AlignedBox3d& box, int item) {
    const Eigen::Vector3i lo = cellOf(box.min()), hi = cellOf(box.max());
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) cells_[key(x, y, z)].push_back(item);
  }
  /// Whether f(item) holds for an item whose box may meet `box` (items may be tried twice). The
  /// box is widened by 1e-6 so that rounding cannot move a point on a cell face to the next cell.
  template <class F>
  bool any(const Eigen::AlignedBox3d& box, F&& f) const {
    const Eigen::Vector3i lo = cellOf(box.min().array() - 1e-6), hi = cellOf(box.max().array() + 1e-6);
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          auto it = cells_.find(key(x, y, z));
          if (it == cells_.end()) continue;
          for (int item : it->second)
            if (f(item)) return true;
        }
    return false;
  }

private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return {(int)std::floor(p.x() * inv_), (int)std::floor(p.y() * inv_), (int)std::floor(p.z() * inv_)};
  }
  static int64_t key(int x, int y, int z) {
    return ((int64_t)(x & 0x1FFFFF) << 42) | ((int64_t)(y & 0x1FFFFF) << 21) | (int64_t)(z & 0x1FFFFF);
  }
  double inv_;
  std::unordered_map<int64_t, std::vector<int>> cells_;
};

struct ChainNode {
  GVec3 p;
  int id = -1;         // Z node id, or -1 for a node created by this fill
  bool inner = false;  // an original inner node of the segment, still to be covered
  int seg = -1;        // index in the original segment u0 … u(n+1), -1 for a node of the fill
  Eigen::Vector3d world = Eigen::Vector3d::Zero();   // its world position ...
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // ... and the surface normal at π (front angles)
};

struct FillEdge {
  GVec3 a, b;
  int da, db;       // slot direction at a (towards b) and at b (towards a)
  long owner = -1;  // candidate id of the panel that made it (traces only)
};

// One panel the search may place on the active strut x → u (anchored at u, corner 1 is x).
struct Candidate {
  int placement = -1;              // index into PanelTable::placements(strut)
  int corners = 0;                 // 3 or 4
  int closure = 0;                 // last corners that are the next chain nodes (the closure tail):
                                   // the panel covers that many inner nodes (0: u stays uncovered)
  std::array<GVec3, 4> positions;  // lattice positions of the corners (CCW)
  double cost = 0;                 // Cost(p, S)
  double bound = 0;                // lower bound of the raw cost of every complete fill through it
  // The last corner before the closure tail: corners 2 … lastNew() become new nodes, and the
  // struts from corner 1 to corner lastNew() + 1 (mod corners) new struts.
  int lastNew() const { return corners - 1 - closure; }
};

Eigen::AlignedBox3d boxOf(const std::vector<GVec3>& pts) {
  Eigen::AlignedBox3d box;
  for (const GVec3& p : pts) box.extend(p.toDouble());
  return box;
}

// Conservative double prefilter for "p may lie on segment ab".
bool nearSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // Bounding box of the segment first (with the same 1e-4 slack as the distance test below).
  constexpr double s = 1e-4;
  if (p.x() < std::min(a.x(), b.x()) - s || p.x() > std::max(a.x(), b.x()) + s || p.y() < std::min(a.y(), b.y()) - s ||
      p.y() > std::max(a.y(), b.y()) + s || p.z() < std::min(a.z(), b.z()) - s || p.z() > std::max(a.z(), b.z()) + s)
    return false;
  const Eigen::Vector3d ab = b - a;
  const double t = (p - a).dot(ab) / ab.squaredNorm();
  if (t < -1e-9 || t > 1 + 1e-9) return false;
  return (a + t * ab - p).squaredNorm() < 1e-8;
}

// What every search of one segment shares, read-only once built: the segment, the part of Z a
// fill can reach, and the lower bounds of the branch and bound.
struct Context {
  Context(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache, const GrowOptions& opt,
          Observer* obs, long step, const GVec3* newEnd);

  bool exhaustive = false;          // optFillExhaustive: no bounds, no limits
  const RefusedStruts* refused = nullptr;  // struts a repair refused (may be empty)

  const FrontMesh& Z;
  SurfaceCache& cache;
  const GrowOptions& opt;
  Observer* obs;
  bool wantCandidates;
  long step;
  std::vector<ChainNode> chain;     // the segment u0 … u(n+1)
  std::vector<FillEdge> edges;      // struts of the fill before its first panel (symmetry: the new strut)
  std::vector<GVec3> fresh;         // nodes of the fill before its first panel (symmetry: the new node)
  int inner = 0;                    // n
  // rest[i] (i = 1 … n+1): a lower bound of the summed cost of the panels that must still
  // consume the front edges e_i … e_n, e_i = (u_i → u_(i+1)), once u_1 … u_(i−1) are covered.
  // Why it is a lower bound (docs/engine.md, "Exact fills"): the fill runs left to right, so the
  // edges right of the first uncovered node u_i are still Z's front edges; each must become an
  // edge of exactly one panel of the fill (u_i … u_n end covered), and only as the closure tail
  // of a panel anchored at the first uncovered node, at most 2 of them per panel (a quad's tail
  // has at most 2 corners). Every panel containing e_i reversed costs at least
  // edgeLowerBound(e_i), so a panel taking e_i and e_(i+1) costs at least the larger of the two;
  // rest is the cheapest split of e_i … e_n into runs of 1 or 2 (costs >= 0, the pointy penalty
  // >= 1, so the penalised cost of the fill is at least its raw cost).
  std::vector<double> rest;
  double minG = 0;
  GVec3 before, after;
  Eigen::Vector3d beforeWorld, afterWorld;
  double b0Lattice = 1;
  std::vector<int> nbPanelIds;
  std::vector<std::vector<GVec3>> nbPanels;
  std::vector<Eigen::AlignedBox3d> nbBoxes;
  std::vector<std::array<Eigen::Vector3d, 4>> nbPanelsD;
  std::vector<Eigen::Vector3d> nbSurfaceNormal;
  std::vector<int> nbNodeIds;
  std::vector<GVec3> nbNodes;
  std::vector<Eigen::Vector3d> nbNodesD;
  std::vector<std::array<int, 2>> nbStrutIds;
  std::vector<std::pair<GVec3, GVec3>> nbStruts;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> nbStrutsD;
  CellGrid nodeGrid{Lattice::instance().longestStrut()}, strutGrid{Lattice::instance().longestStrut()};
};

Context::Context(const FrontMesh& Z_, const std::vector<int>& segment, SurfaceCache& cache_, const GrowOptions& opt_,
                 Observer* obs_, long step_, const GVec3* newEnd)
    : Z(Z_), cache(cache_), opt(opt_), obs(obs_), wantCandidates(obs_ && obs_->wantsCandidates()), step(step_) {
  const Lattice& L = Lattice::instance();
  ZOME_ASSERT(segment.size() >= 3, "a segment has at least one inner node");
  auto posOf = [&](int v) { return v >= 0 ? Z.position(v) : *newEnd; };
  std::vector<GVec3> segPos;
  for (size_t i = 0; i < segment.size(); ++i) {
    const int v = segment[i];
    chain.push_back({posOf(v), v, i > 0 && i + 1 < segment.size(), (int)i, cache.world(posOf(v)), Eigen::Vector3d::UnitZ()});
    segPos.push_back(posOf(v));
  }
  inner = (int)segment.size() - 2;
  if (newEnd) {
    // The new strut (chain end → new node) is part of the fill from the start: its slots are
    // taken and the new node may only be the closure of the fill.
    const GVec3& s = segment.front() < 0 ? segPos[1] : segPos[segPos.size() - 2];
    const int d = L.strutFor(*newEnd - s)->direction;
    edges.push_back({s, *newEnd, d, L.direction(d).opposite});
    fresh.push_back(*newEnd);
  }
  cache.prefetch(segPos);
  for (ChainNode& c : chain) c.normal = cache.at(c.p).normal;
  minG = std::numeric_limits<double>::infinity();
  for (const GVec3& p : segPos) minG = std::min(minG, cache.at(p).field);
  // Beyond a new chain end comes the chain node it hangs from (the front after the fill).
  before = segment.front() >= 0 ? Z.position(Z.frontPrev(segment.front())) : segPos[1];
  after = segment.back() >= 0 ? Z.position(Z.frontNext(segment.back())) : segPos[segPos.size() - 2];
  cache.prefetch({before, after});
  beforeWorld = cache.world(before);
  afterWorld = cache.world(after);
  // The neighbourhood a fill can reach: new nodes lie within a quad diagonal (< 2 longest struts)
  // of a segment node.
  Eigen::AlignedBox3d region = boxOf(segPos);
  const double reach = 2.05 * L.longestStrut();
  region = Eigen::AlignedBox3d(region.min().array() - reach, region.max().array() + reach);
  for (int p : Z.panelsNear(region)) {
    nbPanelIds.push_back(p);
    nbPanels.push_back(Z.corners(p));
    nbBoxes.push_back(Z.panel(p).box);
  }
  // For the footprint test: each neighbour panel in lattice doubles, with the surface normal at
  // the projection of its first corner (a Z node, so the projection is cached).
  const Eigen::Matrix3d toLattice = cache.transform().rotation.transpose();
  for (const auto& corners : nbPanels) {
    std::array<Eigen::Vector3d, 4> q;
    for (size_t j = 0; j < corners.size(); ++j) q[j] = corners[j].toDouble();
    nbPanelsD.push_back(q);
    nbSurfaceNormal.push_back(toLattice * cache.at(corners[0]).normal);
  }
  b0Lattice = cache.b0World() / cache.transform().scale;
  bool nodesAdmissible = !newEnd;  // the new chain node of symmetry mode passed no boundary rule
  for (int v : Z.nodesIn(region)) {
    nbNodeIds.push_back(v);
    nbNodes.push_back(Z.position(v));
    nbNodesD.push_back(Z.position(v).toDouble());
    nodeGrid.insert(Eigen::AlignedBox3d(nbNodesD.back(), nbNodesD.back()), (int)nbNodes.size() - 1);
    if (nodeVerdict(cache.at(Z.position(v)), opt) != PruneReason::None) nodesAdmissible = false;
  }
  for (const auto& e : Z.strutsNear(region)) {
    nbStrutIds.push_back({{e.first, e.second}});
    nbStruts.push_back({Z.position(e.first), Z.position(e.second)});
    nbStrutsD.push_back({Z.position(e.first).toDouble(), Z.position(e.second).toDouble()});
    Eigen::AlignedBox3d sb(nbStrutsD.back().first, nbStrutsD.back().first);
    sb.extend(nbStrutsD.back().second);
    strutGrid.insert(sb, (int)nbStruts.size() - 1);
  }
  // The lower bounds. edgeLowerBound filters by the boundary rule on the corners off the edge,
  // which every corner of a placed panel satisfies if every node it may reuse does (new nodes
  // are tested when placed); otherwise (a node made under other rules) no bound is used.
  const int n = inner;
  rest.assign(n + 3, 0.0);
  if (nodesAdmissible) {
    std::vector<double> lb(n + 2, 0.0);
    for (int i = 1; i <= n; ++i) {
      const auto s = L.strutFor(chain[i].p - chain[i + 1].p);
      ZOME_ASSERT(s.has_value(), "front edge is not a strut");
      lb[i] = cache.edgeLowerBound(chain[i + 1].p, s->id(), opt);
    }
    for (int i = n; i >= 1; --i) {
      const double one = lb[i] + rest[i + 1];
      const double two = i < n ? std::max(lb[i], lb[i + 1]) + rest[i + 2] : one;
      rest[i] = std::min(one, two);
    }
    // Costs are sums of doubles in another order than the fill's: keep the bound a hair below.
    for (double& r : rest) r *= 1.0 - 1e-9;
  }
}

// Size of wave w of the first level's subtrees (see Search::run): fixed, so that the search, its
// counts and its result do not depend on the number of threads.
int waveSize(int w) { return w == 0 ? 1 : 4; }

class Search {
public:
  explicit Search(const Context& cx)
      : cx_(cx), Z_(cx.Z), cache_(cx.cache), opt_(cx.opt), obs_(cx.obs), wantCandidates_(cx.wantCandidates),
        step_(cx.step), chain_(cx.chain), fresh_(cx.fresh), fillEdges_(cx.edges) {
    freshOwner_.assign(fresh_.size(), -1);
    // One Level per depth, reused by every node of the tree at that depth (recursion at depth d
    // only touches levels_[d + 1 …], so a level's reference stays valid while its loop runs).
    levels_.resize((size_t)std::max(opt_.maxDepth, 1));
  }

  // The whole search. The first level's valid candidates are searched in waves (waveSize):
  // every subtree of a wave starts from the best fill of the waves before it and keeps its own
  // best; the waves' subtrees run in parallel (OpenMP) and are merged in candidate order, a tie
  // going to the earlier one. So the winner is the one a sequential search in that order finds
  // (the cheapest complete fill, the first in order among equals), and everything counted is the
  // same whatever the thread count. With a candidate observer the subtrees run one after the
  // other (the same searches), so the events arrive in a fixed order.
  FillResult run() {
    const int k = firstInner();
    ZOME_ASSERT(k > 0, "a segment has an inner node");
    if (opt_.maxDepth < 1) return std::move(result_);
    Level lv;
    prepare(0, k, lv);
    std::vector<std::pair<size_t, long>> wave;  // (candidate index, candidate id)
    size_t ci = 0;
    int waves = 0;
    bool rootCut = false;  // the bound cut part of the first level
    const int threads = detail::searchThreads();
    const bool parallel = !wantCandidates_ && threads > 1;
    while (ci < lv.kept.size() && !stop_) {
      wave.clear();
      // Not past a spent budget: the candidates after it are cut below, not examined.
      while (ci < lv.kept.size() && (int)wave.size() < waveSize(waves) && !stop_) {
        const Candidate& c = lv.kept[ci];
        if (branches_ >= opt_.maxBranching && !cx_.exhaustive) {
          result_.branchingCut = true;
          cut(CutReason::Branching, PruneReason::Budget, (long)(lv.kept.size() - ci));
          ci = lv.kept.size();
          break;
        }
        if (pointyCut(lv, c, k, 0)) {
          ++ci;
          continue;
        }
        if (!spend()) {
          ++ci;
          continue;
        }
        if (c.bound >= best_ && !cx_.exhaustive) {
          boundCut(lv, ci);
          rootCut = true;
          ci = lv.kept.size();
          break;
        }
        Collision hit;
        const PruneReason r = validateAll(c, lv, k, wantCandidates_ ? &hit : nullptr);
        if (r != PruneReason::None) {
          emit(0, lv.strut, c, c.cost, c.cost, r, hit.kind == Collision::Kind::None ? nullptr : &hit);
        } else {
          ++branches_;
          wave.push_back({ci, emit(0, lv.strut, c, c.cost, c.cost, PruneReason::None)});
        }
        ++ci;
      }
      if (wave.empty()) break;
      ++waves;
      std::vector<std::unique_ptr<Search>> subtrees;
      for (size_t i = 0; i < wave.size(); ++i) {
        subtrees.push_back(std::make_unique<Search>(cx_));
        Search& s = *subtrees.back();
        s.best_ = best_;
        s.expensive_ = expensive_;
        s.nextId_ = nextId_;
      }
      if (parallel && wave.size() > 1) {
        cache_.setConcurrent(true);
        try {
          detail::WavePool::instance().run((int)wave.size(), threads, [&](int i) {
            subtrees[i]->subtree(lv, lv.kept[wave[i].first], k, wave[i].second);
          });
        } catch (...) {
          cache_.setConcurrent(false);
          throw;
        }
        cache_.setConcurrent(false);
        const long spentBefore = expensive_;
        for (auto& s : subtrees) merge(*s, spentBefore);
      } else {
        // The same searches one after the other, each merged at once: a subtree's pruning bound
        // is still the wave's (best_ as copied above), only the events' newBest flags and ids
        // follow the running best. A wave of one subtree (the first) runs here too, with the
        // cache not in concurrent mode, so that its batches of projections use the other cores.
        const long spentBefore = expensive_;
        for (size_t i = 0; i < wave.size(); ++i) {
          subtrees[i]->nextId_ = nextId_;
          subtrees[i]->reportedBest_ = best_;
          subtrees[i]->subtree(lv, lv.kept[wave[i].first], k, wave[i].second);
          nextId_ = subtrees[i]->nextId_;
          merge(*subtrees[i], spentBefore);
        }
      }
    }
    if (stop_ && ci < lv.kept.size()) cut(CutReason::Budget, PruneReason::Budget, (long)(lv.kept.size() - ci));
    // Nothing could start the fill: no first-level candidate was valid, and none was left
    // unexamined because the rest of the fill could not fit in maxDepth (that is an exhausted search).
    result_.noFirstPanel = !result_.found && branches_ == 0 && !rootCut;
    result_.examined = expensive_;
    return std::move(result_);
  }

private:
  // The candidates of one level, on the active strut into chain node k.
  struct Level {
    int strut = -1;
    const std::vector<Placement>* places = nullptr;  // PanelTable::placements(strut)
    std::vector<Candidate> kept;                      // by increasing bound, then placement
    Eigen::Vector3d anchorNormal = Eigen::Vector3d::UnitZ();  // at π(anchor), lattice axes
    double angleLo = 180, angleHi = 180;  // least / largest of 180° and the final front angles (pointyFloor)
    const Placement& place(int i) const { return (*places)[i]; }
  };

  int firstInner() const {
    for (int i = 0; i < (int)chain_.size(); ++i)
      if (chain_[i].inner) return i;
    return -1;
  }

  // One subtree of the first level: candidate c (already validated, id `id`) and what follows.
  void subtree(const Level& lv, const Candidate& c, int k, long id) {
    if (wantCandidates_) pathIds_.push_back(id);
    apply(c, lv.place(c.placement), k, lv.strut, id);
  }

  // Takes a finished subtree's counts and best fill (called in candidate order).
  void merge(const Search& s, long spentBefore) {
    result_.candidates += s.result_.candidates;
    for (int i = 0; i < kNumPruneReasons; ++i) result_.pruned[i] += s.result_.pruned[i];
    for (int i = 0; i < kNumCutReasons; ++i) result_.cuts[i] += s.result_.cuts[i];
    result_.budgetExhausted = result_.budgetExhausted || s.result_.budgetExhausted;
    result_.branchingCut = result_.branchingCut || s.result_.branchingCut;
    expensive_ += s.expensive_ - spentBefore;
    if (s.stop_) stop_ = true;
    if (s.result_.found && s.result_.cost < best_) {
      best_ = s.result_.cost;
      result_.found = true;
      result_.cost = s.result_.cost;
      result_.rawCost = s.result_.rawCost;
      result_.panels = s.result_.panels;
      result_.winner = s.result_.winner;
    }
  }

  // One more candidate examined in full: false (and counted) once the budget is spent. Safety
  // nets, not a search strategy: fillBudget for the whole search, firstFillBudget (at most
  // fillBudget) while no complete fill is known; the exhaustive reference search counts
  // fillBudget only.
  bool spend() {
    ++expensive_;
    const long limit = best_ < kInf || cx_.exhaustive ? opt_.fillBudget
                                                      : std::min(opt_.firstFillBudget, opt_.fillBudget);
    if (expensive_ > limit) {
      stop_ = true;
      result_.budgetExhausted = true;
      cut(CutReason::Budget, PruneReason::Budget, 1);
      return false;
    }
    return true;
  }

  // Candidate ci of the level reached the bound; the level is sorted by bound, so the rest too.
  void boundCut(const Level& lv, size_t ci) {
    const Candidate& c = lv.kept[ci];
    const double partial = sum_ + c.cost;
    emit((int)fill_.size(), lv.strut, c, c.cost, partial, partial >= best_ ? PruneReason::Cost : PruneReason::Bound);
    cut(CutReason::Bound, PruneReason::Bound, (long)(lv.kept.size() - ci - 1));
  }

  // A candidate whose raw bound is below the best fill but whose bound times the least pointy
  // penalty is not: skipped alone (the level is sorted by the raw bound, so later ones may still
  // pass), before it is examined in full. The raw bound cut (boundCut) is left as it was. The
  // penalty's floor is computed only here, for the candidates the loop reaches with a best fill.
  bool pointyCut(const Level& lv, const Candidate& c, int k, int depth) {
    if (cx_.exhaustive || !(best_ < kInf) || c.bound >= best_) return false;
    if (c.bound * pointyFloor(c, k, lv.angleLo, lv.angleHi) < best_) return false;
    emit(depth, lv.strut, c, c.cost, sum_ + c.cost, PruneReason::Bound);
    return true;
  }

  // Reports one candidate (with a candidate observer) and returns its id (-1 without one).
  long emit(int depth, int strut, const Candidate& c, double cost, double fillCost, PruneReason r,
            Collision* collision = nullptr) {
    if (r != PruneReason::None) ++result_.pruned[(int)r];
    if (!wantCandidates_) return -1;
    CandidateEvent e;
    e.step = step_;
    e.id = nextId_++;
    e.parent = pathIds_.empty() ? -1 : pathIds_.back();
    e.depth = depth;
    e.strut = strut;
    e.placement = c.placement;
    e.corners = c.corners;
    e.positions = c.positions;
    e.cost = cost;
    e.fillCost = fillCost;
    e.reason = r;
    if (collision) e.collidedWith = std::move(*collision);
    obs_->candidateTried(e);
    return e.id;
  }

  // `n` candidates counted under `reason` without being examined one by one.
  void cut(CutReason why, PruneReason reason, long n) {
    result_.pruned[(int)reason] += n;
    result_.cuts[(int)why] += n;
  }

  // What a prune collided with, for the traces (only built with a candidate observer).
  Collision nodeHit(const GVec3& p, int id) const {
    Collision c;
    c.kind = Collision::Kind::Node;
    c.ids = {{id, -1}};
    c.corners = {p};
    if (id < 0)
      for (size_t i = 0; i < fresh_.size(); ++i)
        if (fresh_[i] == p) c.candidate = freshOwner_[i];
    return c;
  }
  Collision strutHit(const GVec3& a, int ida, const GVec3& b, int idb, long owner) const {
    Collision c;
    c.kind = Collision::Kind::Strut;
    c.ids = {{ida, idb}};
    c.corners = {a, b};
    c.candidate = owner;
    return c;
  }
  Collision fillEdgeHit(const FillEdge& e) const {
    return strutHit(e.a, Z_.findNode(e.a), e.b, Z_.findNode(e.b), e.owner);
  }
  // Panel i of the neighbourhood (i < nbPanels.size()) or fill panel i − nbPanels.size().
  Collision panelHit(size_t i) const {
    Collision c;
    c.kind = Collision::Kind::Panel;
    if (i < cx_.nbPanels.size()) {
      c.ids = {{cx_.nbPanelIds[i], -1}};
      c.corners = cx_.nbPanels[i];
    } else {
      const size_t f = i - cx_.nbPanels.size();
      c.corners = fill_[f].corners;
      if (f < pathIds_.size()) c.candidate = pathIds_[f];
    }
    return c;
  }
  // The strut that uses slot d of node p (of Z with id `id`, or of the fill).
  Collision slotHit(const GVec3& p, int id, int d) const {
    if (id >= 0) {
      const int nb = Z_.slotNeighbour(id, d);
      if (nb >= 0) return strutHit(p, id, Z_.position(nb), nb, -1);
    }
    for (const FillEdge& e : fillEdges_)
      if ((e.a == p && e.da == d) || (e.b == p && e.db == d)) return fillEdgeHit(e);
    return {};
  }

  bool isFillNode(const GVec3& p) const { return std::find(fresh_.begin(), fresh_.end(), p) != fresh_.end(); }

  // Slot direction `d` of pre-existing node p (a Z node with id, or a node of this fill) in use?
  bool slotUsed(const GVec3& p, int id, int d) const {
    if (id >= 0 && Z_.slotNeighbour(id, d) >= 0) return true;
    for (const FillEdge& e : fillEdges_)
      if ((e.a == p && e.da == d) || (e.b == p && e.db == d)) return true;
    return false;
  }

  bool edgeExists(const GVec3& a, int ida, const GVec3& b, int idb) const {
    if (ida >= 0 && idb >= 0 && Z_.hasEdge(ida, idb)) return true;
    for (const FillEdge& e : fillEdges_)
      if ((e.a == a && e.b == b) || (e.a == b && e.b == a)) return true;
    return false;
  }

  // The front angle chain node i will have at the fill's end, given its next neighbour (its
  // previous one is final: the node before it in the chain, or the front node before the segment).
  double finalAngle(int i, const Eigen::Vector3d& next) const {
    const Eigen::Vector3d& prev = i == 0 ? cx_.beforeWorld : chain_[i - 1].world;
    return frontAngle(prev, chain_[i].world, next, chain_[i].normal);
  }

  // The pointy penalty f(Amin)·f(Amax) of every complete fill through candidate c (chain node
  // k the first uncovered) is at least f(lo)·f(hi), with lo (hi) the least (largest) of 180° and
  // the front angles that are final once c is placed. Those are the angles of chain nodes
  // 0 … k−2 (given as lo, hi: later panels are placed after them), of x = chain node k−1 and
  // of c's new nodes except the last, whose next neighbours c fixes, and, when c covers the last
  // inner node, of the rest of the chain. (f is 1 on [90°, 270°], falls towards 180° and
  // f(360° − A) = f(A), so f(Amin) >= f(lo) because Amin <= lo <= 180°; likewise f(Amax) >= f(hi).)
  double pointyFloor(const Candidate& c, int k, double lo, double hi) {
    const int last = c.lastNew();
    auto take = [&](double a) {
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    };
    // The nodes after x in the chain once c is placed: its new nodes, then chain node k + b on.
    Eigen::Vector3d prev = k - 1 == 0 ? cx_.beforeWorld : chain_[k - 2].world;
    Eigen::Vector3d at = chain_[k - 1].world, normal = chain_[k - 1].normal;
    const bool completes = !chain_[k + c.closure].inner;
    for (int j = 2; j <= last + 1; ++j) {
      const bool newNext = j <= last;
      if (!newNext && !completes) break;  // the last new node's next neighbour may still change
      const Eigen::Vector3d next = newNext ? cache_.world(c.positions[j]) : chain_[k + c.closure].world;
      take(frontAngle(prev, at, next, normal));
      if (!newNext) break;
      prev = at;
      at = next;
      normal = cache_.at(c.positions[j]).normal;
    }
    if (completes) {  // the chain's end (chain node k + b, the last) and its front neighbour after
      const int end = k + c.closure;
      ZOME_ASSERT(end + 1 == (int)chain_.size(), "a fill ends at the segment's last node");
      const Eigen::Vector3d& before = last >= 2 ? cache_.world(c.positions[last]) : chain_[k - 1].world;
      take(frontAngle(before, chain_[end].world, cx_.afterWorld, chain_[end].normal));
    }
    return anglePenalty(lo) * anglePenalty(hi);
  }

  void complete() {
    const double total0 = sum_;
    // Front angles of the new front nodes (the chain), each in the tangent plane at its projection.
    double amin = kFullTurnDeg, amax = 0;
    const int n = (int)chain_.size();
    for (int i = 0; i < n; ++i) {
      const double a = finalAngle(i, i == n - 1 ? cx_.afterWorld : chain_[i + 1].world);
      amin = std::min(amin, a);
      amax = std::max(amax, a);
    }
    const double penalty = anglePenalty(amin) * anglePenalty(amax);
    const double total = total0 * penalty;
    const bool better = total < best_;
    const bool reported = total < reportedBest_;  // cheaper than every fill reached before (traces)
    if (reported) reportedBest_ = total;
    if (better) {
      best_ = total;
      result_.found = true;
      result_.cost = total;
      result_.rawCost = total0;
      result_.panels = fill_;
      if (wantCandidates_) result_.winner = pathIds_;
    }
    if (wantCandidates_) {
      CompletedFillEvent e;
      e.step = step_;
      e.candidates = pathIds_;
      e.rawCost = total0;
      e.minAngle = amin;
      e.maxAngle = amax;
      e.penalty = penalty;
      e.cost = total;
      e.newBest = reported;
      obs_->fillCompleted(e);
    }
  }

  // Placement i of a level anchored at `anchor`, as a candidate (its closure not yet known).
  static Candidate placed(const std::vector<Placement>& places, int i, const GVec3& anchor) {
    Candidate c;
    c.placement = i;
    c.corners = places[i].corners;
    for (int j = 0; j < c.corners; ++j) c.positions[j] = anchor + places[i].offset[j];
    return c;
  }

  // The inner nodes from chain node `first` on (0 when it is not inner).
  int innerFrom(int first) const {
    int n = 0;
    while (chain_[first + n].inner) ++n;
    return n;
  }

  // The placements of strut s anchored at chain node `first` that complete the fill: they take
  // the r <= 2 inner nodes left from `first` on as their closure tail, so their last corner is
  // chain node first + 1 and, for r = 2, their corner 2 the segment's end (PanelTable lists
  // placements by their last corner). f(i) for each, in placement order, until one returns true;
  // returns whether one did.
  template <class F>
  bool forEachCompleting(Strut s, int first, F&& f) const {
    const int left = innerFrom(first);
    if (left < 1 || left > 2) return false;
    const GVec3& anchor = chain_[first].p;
    const std::vector<Placement>& places = PanelTable::instance().placements(s);
    for (int i : PanelTable::instance().placementsEndingAt(s, chain_[first + 1].p - anchor)) {
      const Placement& pl = places[i];
      if (left == 2 && !(pl.corners == 4 && anchor + pl.offset[2] == chain_[first + 2].p)) continue;
      if (f(i)) return true;
    }
    return false;
  }

  // The last level (depth maxDepth − 1) keeps only the panels that complete the fill: every
  // other candidate's bound is +inf (the depth rule), so it could only end the level. Only they
  // are judged (anchor filters, then `consider`); the rest are a cut of the bound, counted
  // without being built or listed (docs/engine.md, "Exact fills").
  template <class Consider>
  void prepareLast(int depth, int k, const Level& lv, Consider&& consider) {
    const std::vector<Placement>& places = *lv.places;
    const GVec3& u = chain_[k].p;
    long count = 0;
    forEachCompleting(Strut::fromId(lv.strut), k, [&](int i) {
      ++count;
      std::array<double, 4> g;
      const PruneReason r = cache_.placementVerdict(u, lv.strut, i, opt_, g);
      if (r == PruneReason::None) {
        consider(i, g);
      } else {
        ++result_.candidates;
        emit(depth, lv.strut, placed(places, i, u), NAN, NAN, r);
      }
      return false;
    });
    const long rest = (long)places.size() - count;
    result_.candidates += rest;
    cut(CutReason::Bound, PruneReason::Bound, rest);
  }

  // Whether, after candidate c of the level before the last (which does not complete the fill),
  // one more panel can complete it: some panel of P must close the r <= 2 inner nodes c leaves,
  // on the strut from c's last new corner into the first of them (forEachCompleting). Exact:
  // when no such panel exists, no fill through c completes within maxDepth.
  bool lastPanelCanFollow(const Candidate& c, int k) const {
    const int first = k + c.closure;  // the first chain node c leaves uncovered
    if (!chain_[first].inner) return true;  // c completes the fill
    if (innerFrom(first) > 2) return true;  // the depth rule (a bound of +inf) ends the level
    const auto s = Lattice::instance().strutFor(c.positions[c.lastNew()] - chain_[first].p);
    ZOME_ASSERT(s.has_value(), "a candidate's edge is not a strut");
    return forEachCompleting(*s, first, [](int) { return true; });
  }

  // The candidates of the level at `depth` on the active strut into chain node k, with the
  // anchor-only filters, topology and arrival applied (and counted), by increasing bound, into lv.
  void prepare(int depth, int k, Level& lv) {
    const Lattice& L = Lattice::instance();
    const PanelTable& T = PanelTable::instance();
    const ChainNode x = chain_[k - 1], u = chain_[k];
    const auto s = L.strutFor(x.p - u.p);
    ZOME_ASSERT(s.has_value(), "front edge is not a strut");
    lv.kept.clear();
    lv.strut = s->id();
    lv.places = &T.placements(*s);
    const std::vector<Placement>& places = *lv.places;

    // Topology (exact hash lookups) and arrival time of the new nodes, for placement i whose
    // corners passed the anchor-only filters (g: their G(π)).
    std::vector<SurfaceCache::CostRequest>& requests = requests_;
    requests.clear();
    const bool beforeLast = !cx_.exhaustive && depth >= 1 && depth + 2 == opt_.maxDepth;
    auto consider = [&](int i, const std::array<double, 4>& g) {
      Candidate c = placed(places, i, u.p);
      const int m = c.corners;
      int b = 0;
      while (b + 1 <= m - 2 && k + b + 1 < (int)chain_.size() && chain_[k + b].inner &&
             c.positions[m - 1 - b] == chain_[k + b + 1].p)
        ++b;
      c.closure = b;
      const int last = c.lastNew();
      ++result_.candidates;
      PruneReason r = PruneReason::None;
      Collision hit;
      for (int j = 2; j <= last && r == PruneReason::None; ++j) {
        const int existing = Z_.findNode(c.positions[j]);
        if (existing >= 0 || isFillNode(c.positions[j])) {
          r = PruneReason::Topology;
          if (wantCandidates_) hit = nodeHit(c.positions[j], existing);
        }
      }
      if (cache_.halfSpace()) {
        // Symmetry mode: new nodes lie strictly off the mirror plane, and no new strut joins two
        // symmetry nodes (only the chain ends grow the chain, optFillWithNewStrut).
        for (int j = 2; j <= last && r == PruneReason::None; ++j)
          if (onMirror(c.positions[j])) r = PruneReason::Boundary;
        for (int j = 1; j <= last && r == PruneReason::None; ++j)
          if (onMirror(c.positions[j]) && onMirror(c.positions[(j + 1) % m])) r = PruneReason::Boundary;
      }
      if (r == PruneReason::None && last == 1) {  // a single new strut between two existing nodes
        const ChainNode& end = chain_[k + b];
        if (edgeExists(x.p, x.id, end.p, end.id)) {
          r = PruneReason::Topology;
          if (wantCandidates_) hit = strutHit(x.p, x.id, end.p, end.id, -1);
        }
      }
      if (cx_.refused && !cx_.refused->empty())  // the refill of a repaired gap takes another configuration
        for (int j = 1; j <= last && r == PruneReason::None; ++j)
          if (cx_.refused->contains(c.positions[j], c.positions[(j + 1) % m])) r = PruneReason::Repeat;
      for (int j = 2; j <= last && r == PruneReason::None; ++j)
        if (!(g[j] > cx_.minG)) r = PruneReason::Arrival;
      if (r == PruneReason::None && beforeLast && !lastPanelCanFollow(c, k)) r = PruneReason::Bound;
      if (r != PruneReason::None) {
        emit(depth, lv.strut, c, NAN, NAN, r, hit.kind == Collision::Kind::None ? nullptr : &hit);
        return;
      }
      lv.kept.push_back(c);
      requests.push_back({u.p, lv.strut, i});
    };

    if (!cx_.exhaustive && depth >= 1 && depth + 1 == opt_.maxDepth) {
      prepareLast(depth, k, lv, consider);
    } else {
      // Anchor-only filters (tilt, boundary rule) come cached per (anchor, strut).
      const SurfaceCache::Admissible& adm = cache_.admissible(u.p, lv.strut, opt_);
      result_.candidates += (long)adm.excluded.size();
      if (wantCandidates_) {
        for (const auto& ex : adm.excluded) emit(depth, lv.strut, placed(places, ex.first, u.p), NAN, NAN, ex.second);
      } else {
        for (int r = 0; r < kNumPruneReasons; ++r) result_.pruned[r] += adm.excludedByReason[r];
      }
      for (size_t t = 0; t < adm.placements.size(); ++t) consider(adm.placements[t], adm.fields[t]);
    }
    cache_.prefetchCosts(requests);
    // Bounds: this panel, plus the least the panels that must follow can cost (Context::rest),
    // or +inf when they cannot fit in the depth left (each takes at most 2 front edges).
    const int pendingFrom = u.seg;  // original index of u: edges e_(u.seg + closure) … e_n stay
    // The front angles of chain nodes 0 … k−2 are final (pointyFloor).
    lv.angleLo = lv.angleHi = kHalfTurnDeg;
    for (int i = 0; i + 1 < k; ++i) {
      const double a = finalAngle(i, chain_[i + 1].world);
      lv.angleLo = std::min(lv.angleLo, a);
      lv.angleHi = std::max(lv.angleHi, a);
    }
    size_t admitted = 0;
    for (Candidate& c : lv.kept) {
      const PanelFit fit = cache_.fit(u.p, lv.strut, c.placement);
      if (!panelAdmissible(fit, opt_)) {  // a sample of the panel too far from S
        emit(depth, lv.strut, c, fit.cost, sum_ + fit.cost, PruneReason::Distance);
        continue;
      }
      c.cost = fit.cost;
      const int next = pendingFrom + c.closure;
      const int pending = cx_.inner + 1 - next;
      if (cx_.exhaustive)
        c.bound = sum_ + c.cost;
      else if (pending > 0 && depth + 1 + (pending + 1) / 2 > opt_.maxDepth)
        c.bound = kInf;
      else
        c.bound = sum_ + c.cost + cx_.rest[next];
      lv.kept[admitted++] = c;
    }
    lv.kept.resize(admitted);
    std::sort(lv.kept.begin(), lv.kept.end(), [](const Candidate& a, const Candidate& b) {
      return a.bound != b.bound ? a.bound < b.bound : a.placement < b.placement;
    });
    lv.anchorNormal = cache_.transform().rotation.transpose() * cache_.at(u.p).normal;
  }

  void recurse(int depth) {
    const int k = firstInner();
    if (k < 0) {
      complete();
      return;
    }
    if (depth >= opt_.maxDepth || stop_) return;
    Level& lv = levels_[depth];
    prepare(depth, k, lv);
    // By increasing bound: exact validity, recursion. maxBranching (a safety net) caps the valid
    // candidates recursed into per level.
    int branches = 0;
    for (size_t ci = 0; ci < lv.kept.size(); ++ci) {
      const Candidate& c = lv.kept[ci];
      const Placement& pl = lv.place(c.placement);
      if (stop_ || (branches >= opt_.maxBranching && !cx_.exhaustive)) {
        if (!stop_) result_.branchingCut = true;
        cut(stop_ ? CutReason::Budget : CutReason::Branching, PruneReason::Budget, (long)(lv.kept.size() - ci));
        return;
      }
      if (pointyCut(lv, c, k, depth)) continue;
      if (!spend()) continue;
      if (c.bound >= best_ && !cx_.exhaustive) {
        boundCut(lv, ci);
        return;
      }
      const double partial = sum_ + c.cost;
      Collision hit;
      const PruneReason r = validateAll(c, lv, k, wantCandidates_ ? &hit : nullptr);
      if (r != PruneReason::None) {
        emit(depth, lv.strut, c, c.cost, partial, r, hit.kind == Collision::Kind::None ? nullptr : &hit);
        continue;
      }
      const long id = emit(depth, lv.strut, c, c.cost, partial, PruneReason::None);
      ++branches;
      if (wantCandidates_) pathIds_.push_back(id);
      apply(c, pl, k, lv.strut, id);
      if (wantCandidates_) pathIds_.pop_back();
    }
  }

  // The checks before recursing into a candidate: the exact ones of validate(), then the panel's
  // finer distance grid (SurfaceCache::gridAdmissible: projections, so only for the candidates
  // the branch and bound reaches).
  PruneReason validateAll(const Candidate& c, const Level& lv, int k, Collision* hit) {
    const PruneReason r = validate(c, lv.place(c.placement), k, lv.anchorNormal, hit);
    if (r != PruneReason::None) return r;
    return cache_.gridAdmissible(c.positions[0], lv.strut, c.placement, opt_) ? PruneReason::None
                                                                              : PruneReason::Distance;
  }

  // anchorNormal: the surface normal at π(anchor) in lattice axes (the same for the whole level).
  // `hit` (may be nullptr) receives what the candidate collided with.
  PruneReason validate(const Candidate& c, const Placement& pl, int k, const Eigen::Vector3d& anchorNormal,
                       Collision* hit) const {
    const int m = c.corners, b = c.closure, last = c.lastNew();
    const auto& pos = c.positions;
    auto idOf = [&](int j) -> int {  // Z id of corner j if it is a chain node, -1 otherwise
      if (j == 0) return chain_[k].id;
      if (j == 1) return chain_[k - 1].id;
      if (j >= m - b) return chain_[k + (m - j)].id;
      return -1;
    };
    auto preExisting = [&](int j) { return j <= 1 || j >= m - b; };
    // New struts: corner j → j+1 for j = 1 .. last (indices mod m).
    for (int j = 1; j <= last; ++j) {
      const int j1 = (j + 1) % m;
      const int d = pl.edges[j].direction;
      const int o = Lattice::instance().direction(d).opposite;
      if (preExisting(j) && slotUsed(pos[j], idOf(j), d)) {
        if (hit) *hit = slotHit(pos[j], idOf(j), d);
        return PruneReason::Slot;
      }
      if (preExisting(j1) && slotUsed(pos[j1], idOf(j1), o)) {
        if (hit) *hit = slotHit(pos[j1], idOf(j1), o);
        return PruneReason::Slot;
      }
    }
    // Struts through nodes and nodes inside struts.
    for (int j = 1; j <= last; ++j) {
      const GVec3& a = pos[j];
      const GVec3& e = pos[(j + 1) % m];
      const Eigen::Vector3d ad = a.toDouble(), ed = e.toDouble();
      Eigen::AlignedBox3d sb(ad, ad);
      sb.extend(ed);
      int node = -1;
      if (cx_.nodeGrid.any(sb, [&](int i) {
            node = i;
            return nearSegment(cx_.nbNodesD[i], ad, ed) && strictlyInsideSegment(cx_.nbNodes[i], a, e);
          })) {
        if (hit) *hit = nodeHit(cx_.nbNodes[node], cx_.nbNodeIds[node]);
        return PruneReason::Strut;
      }
      for (const GVec3& f : fresh_)  // the exact test only where the double prefilter allows it
        if (nearSegment(f.toDouble(), ad, ed) && strictlyInsideSegment(f, a, e)) {
          if (hit) *hit = nodeHit(f, -1);
          return PruneReason::Strut;
        }
    }
    for (int j = 2; j <= last; ++j) {
      const Eigen::Vector3d qd = pos[j].toDouble();
      int strut = -1;
      if (cx_.strutGrid.any(Eigen::AlignedBox3d(qd, qd), [&](int i) {
            strut = i;
            return nearSegment(qd, cx_.nbStrutsD[i].first, cx_.nbStrutsD[i].second) &&
                   strictlyInsideSegment(pos[j], cx_.nbStruts[i].first, cx_.nbStruts[i].second);
          })) {
        if (hit)
          *hit = strutHit(cx_.nbStruts[strut].first, cx_.nbStrutIds[strut][0], cx_.nbStruts[strut].second,
                          cx_.nbStrutIds[strut][1], -1);
        return PruneReason::Strut;
      }
      for (const FillEdge& e : fillEdges_)
        if (nearSegment(qd, e.a.toDouble(), e.b.toDouble()) && strictlyInsideSegment(pos[j], e.a, e.b)) {
          if (hit) *hit = fillEdgeHit(e);
          return PruneReason::Strut;
        }
    }
    const int under = overlappedPanel(c, anchorNormal);
    if (under >= 0) {
      if (hit) *hit = panelHit((size_t)under);
      return PruneReason::Overlap;
    }
    // Intersections with the neighbourhood and with the fill itself (exact).
    std::vector<GVec3>& poly = poly_;
    poly.assign(pos.begin(), pos.begin() + m);
    Eigen::AlignedBox3d box = boxOf(poly);
    box = Eigen::AlignedBox3d(box.min().array() - 1e-6, box.max().array() + 1e-6);
    for (size_t i = 0; i < cx_.nbPanels.size(); ++i)
      if (cx_.nbBoxes[i].intersects(box) && panelsIntersect(poly, cx_.nbPanels[i])) {
        if (hit) *hit = panelHit(i);
        return PruneReason::Intersection;
      }
    for (size_t i = 0; i < fill_.size(); ++i)
      if (fillBoxes_[i].intersects(box) && panelsIntersect(poly, fill_[i].corners)) {
        if (hit) *hit = panelHit(cx_.nbPanels.size() + i);
        return PruneReason::Intersection;
      }
    return PruneReason::None;
  }

  // The model must stay one sheet over S: seen along the surface normal n at π(anchor), the new
  // panel must not lie over or under a nearby panel of Z or of the fill (the paper's fillings that
  // grow "underneath" neighbouring parts of Z without intersecting them, §3.6). Neighbours farther
  // than the band the boundary rule allows (2 · maxNodeDistance) along n, or whose surface normal
  // faces away from n (the other side of a thin part of S), are a different part of S and are
  // skipped. This is a test against the surface, in doubles, like the cost. A lap no deeper than
  // overlapMargin · b0 is not a second sheet: panels that share an edge or a node touch, and two
  // fronts that meet may close the gap between them. Returns the first panel overlapped (index
  // into nbPanels, or nbPanels.size() + index into fill_), -1 for none.
  int overlappedPanel(const Candidate& c, const Eigen::Vector3d& n) const {
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::array<Eigen::Vector3d, 4> q;
    Footprint a;
    Eigen::AlignedBox3d box;
    for (int j = 0; j < c.corners; ++j) {
      q[j] = c.positions[j].toDouble();
      a[j] = {e1.dot(q[j]), e2.dot(q[j])};
      box.extend(q[j]);
    }
    const double reach = 2 * opt_.maxNodeDistance * cx_.b0Lattice;
    const Eigen::AlignedBox3d near(box.min().array() - reach, box.max().array() + reach);
    const double margin = opt_.overlapMargin * cx_.b0Lattice;
    const Eigen::Vector3d centre = box.center();
    auto test = [&](const std::array<Eigen::Vector3d, 4>& p, int np) {
      Footprint b;
      double height = 0;
      for (int j = 0; j < np; ++j) {
        b[j] = {e1.dot(p[j]), e2.dot(p[j])};
        height += n.dot(p[j] - centre) / np;
      }
      if (std::abs(height) > reach) return false;
      return footprintsOverlap(a, c.corners, b, np, margin);
    };
    for (size_t i = 0; i < cx_.nbPanelsD.size(); ++i) {
      if (!cx_.nbBoxes[i].intersects(near) || cx_.nbSurfaceNormal[i].dot(n) <= 0) continue;
      if (test(cx_.nbPanelsD[i], (int)cx_.nbPanels[i].size())) return (int)i;
    }
    for (size_t i = 0; i < fill_.size(); ++i) {
      const PlannedPanel& f = fill_[i];
      std::array<Eigen::Vector3d, 4> p;
      for (size_t j = 0; j < f.corners.size(); ++j) p[j] = f.corners[j].toDouble();
      if (test(p, (int)f.corners.size())) return (int)(cx_.nbPanels.size() + i);
    }
    return -1;
  }

  // Adds candidate `id` (-1 without traces) to the fill, searches on, and takes it back.
  void apply(const Candidate& c, const Placement& pl, int k, int strut, long id) {
    const int depth = (int)fill_.size();
    const int m = c.corners, b = c.closure, last = c.lastNew();
    std::vector<GVec3> poly(c.positions.begin(), c.positions.begin() + m);
    const size_t freshSize = fresh_.size(), edgeSize = fillEdges_.size();
    // New nodes, struts, chain: the chain nodes k … k+b−1 (the closure tail) give way to the new
    // nodes, in place; `covered` keeps them for the way back.
    std::array<ChainNode, 4> covered;
    std::copy(chain_.begin() + k, chain_.begin() + k + b, covered.begin());
    chain_.erase(chain_.begin() + k, chain_.begin() + k + b);
    for (int j = 2; j <= last; ++j) {
      fresh_.push_back(c.positions[j]);
      freshOwner_.push_back(id);
      chain_.insert(chain_.begin() + k + (j - 2),
                    ChainNode{c.positions[j], -1, false, -1, cache_.world(c.positions[j]), cache_.at(c.positions[j]).normal});
    }
    for (int j = 1; j <= last; ++j) {
      const int d = pl.edges[j].direction;
      fillEdges_.push_back({c.positions[j], c.positions[(j + 1) % m], d, Lattice::instance().direction(d).opposite, id});
    }
    Eigen::AlignedBox3d box = boxOf(poly);
    PlannedPanel pp;
    pp.corners = std::move(poly);
    pp.panelClass = pl.panelClass;
    pp.strut = strut;
    pp.placement = c.placement;
    pp.cost = c.cost;
    fill_.push_back(std::move(pp));
    fillBoxes_.push_back(Eigen::AlignedBox3d(box.min().array() - 1e-6, box.max().array() + 1e-6));
    sum_ += c.cost;

    recurse(depth + 1);

    sum_ -= c.cost;
    fill_.pop_back();
    fillBoxes_.pop_back();
    chain_.erase(chain_.begin() + k, chain_.begin() + k + (last - 1));
    chain_.insert(chain_.begin() + k, covered.begin(), covered.begin() + b);
    fresh_.resize(freshSize);
    freshOwner_.resize(freshSize);
    fillEdges_.resize(edgeSize);
  }

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  const Context& cx_;
  const FrontMesh& Z_;
  SurfaceCache& cache_;
  const GrowOptions& opt_;
  Observer* obs_;
  bool wantCandidates_;
  long step_;
  std::vector<ChainNode> chain_;
  std::vector<Level> levels_;                        // scratch per depth (recurse)
  std::vector<SurfaceCache::CostRequest> requests_;  // scratch of prepare()
  mutable std::vector<GVec3> poly_;                  // scratch of validate()
  std::vector<PlannedPanel> fill_;
  std::vector<Eigen::AlignedBox3d> fillBoxes_;
  std::vector<GVec3> fresh_;
  std::vector<long> freshOwner_;  // candidate id that made each fresh_ node (traces only)
  std::vector<FillEdge> fillEdges_;
  long nextId_ = 0;
  std::vector<long> pathIds_;  // ids of the accepted candidates on the current path (traces only)
  double sum_ = 0;
  double best_ = kInf;  // cost of the best complete fill known to this search (pruning bound)
  double reportedBest_ = kInf;  // with a candidate observer: the best of every fill reached so far
  long expensive_ = 0;
  int branches_ = 0;    // valid first-level candidates (run)
  bool stop_ = false;
  FillResult result_;
};

}  // namespace

FillResult optFill(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache,
                   const GrowOptions& options, Observer* observer, long step, const RefusedStruts* refused) {
  Context cx(Z, segment, cache, options, observer, step, nullptr);
  cx.refused = refused;
  return Search(cx).run();
}

FillResult optFillExhaustive(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache,
                             const GrowOptions& options, Observer* observer) {
  Context cx(Z, segment, cache, options, observer, 0, nullptr);
  cx.exhaustive = true;
  return Search(cx).run();
}

FillResult optFillWithNewStrut(const FrontMesh& Z, const std::vector<int>& segment, const GVec3& newEnd,
                               SurfaceCache& cache, const GrowOptions& options, Observer* observer, long step,
                               const RefusedStruts* refused) {
  ZOME_ASSERT(segment.size() == 3 && (segment.front() < 0) != (segment.back() < 0),
              "a chain-end fill is (new, end, neighbour) or (neighbour, end, new)");
  Context cx(Z, segment, cache, options, observer, step, &newEnd);
  cx.refused = refused;
  return Search(cx).run();
}

}  // namespace zome
