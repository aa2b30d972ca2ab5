#include "zome/optfill.hpp"

#include <algorithm>
#include <cmath>

#include "zome/error.hpp"
#include "zome/geometry.hpp"
#include "zome/intersect.hpp"
#include "zome/panels.hpp"
#include "zome/symmetry.hpp"

namespace zome {

// ---------------------------------------------------------------------------------------------
// SurfaceCache

SurfaceCache::SurfaceCache(const SurfaceQuery& surface, const Transform& transform, double b0World,
                           const CostOptions& cost)
    : surface_(surface), transform_(transform), b0World_(b0World), costOptions_(cost) {
  costOptions_.validate();
  // Sample weights of panelSamples() (cost.hpp), scaled by K = k² to integers: a triangle's
  // (i/k, j/k, 1 − i/k − j/k) becomes k·(i, j, k − i − j), a quad's bilinear ((1−s)(1−t), s(1−t),
  // st, (1−s)t) with s = i/k, t = j/k becomes ((k−i)(k−j), i(k−j), ij, (k−i)j).
  const int k = costOptions_.samplesPerEdge;
  sampleScale_ = k * k;
  // The corners themselves (one weight K) are lattice nodes: they are looked up with at() instead.
  auto add = [&](std::vector<std::array<int, 4>>& to, const std::array<int, 4>& w) {
    if (std::max({w[0], w[1], w[2], w[3]}) < sampleScale_) to.push_back(w);
  };
  for (int i = 0; i <= k; ++i)
    for (int j = 0; i + j <= k; ++j) add(triWeights_, {k * i, k * j, k * (k - i - j), 0});
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j) add(quadWeights_, {(k - i) * (k - j), i * (k - j), i * j, (k - i) * j});
}

const SurfacePoint& SurfaceCache::at(const GVec3& p) {
  auto it = points_.find(p);
  if (it != points_.end()) return it->second;
  ++projections_;
  return points_.emplace(p, surface_.project(world(p))).first->second;
}

void SurfaceCache::prefetch(const std::vector<GVec3>& points) {
  std::vector<GVec3> missing;
  for (const GVec3& p : points)
    if (!points_.count(p)) missing.push_back(p);
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  if (missing.empty()) return;
  std::vector<SurfacePoint> out(missing.size());
  const long n = (long)missing.size();
#pragma omp parallel for schedule(dynamic, 4) if (n > 8)
  for (long i = 0; i < n; ++i) out[i] = surface_.project(world(missing[i]));
  for (long i = 0; i < n; ++i) points_.emplace(missing[i], out[i]);
  projections_ += n;
}

void SurfaceCache::sampleKeys(const GVec3& anchor, int strut, int placement, std::vector<GVec3>& keys) const {
  const Placement& pl = PanelTable::instance().placements(Strut::fromId(strut))[placement];
  const auto& weights = pl.corners == 3 ? triWeights_ : quadWeights_;
  keys.clear();
  for (const auto& w : weights) {
    GVec3 k;
    for (int i = 0; i < pl.corners; ++i)
      if (w[i] != 0) k += Golden(w[i], 0) * (anchor + pl.offset[i]);
    keys.push_back(k);
  }
}

void SurfaceCache::projectSamples(const std::vector<GVec3>& keys) {
  std::vector<GVec3> missing;
  for (const GVec3& k : keys)
    if (!samples_.count(k)) missing.push_back(k);
  if (missing.empty()) return;
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  std::vector<SurfacePoint> out(missing.size());
  const long n = (long)missing.size();
  const double inv = 1.0 / sampleScale_;
#pragma omp parallel for schedule(dynamic, 8) if (n > 16)
  for (long i = 0; i < n; ++i) out[i] = surface_.project(transform_.apply(Eigen::Vector3d(missing[i].toDouble() * inv)));
  for (long i = 0; i < n; ++i) samples_.emplace(missing[i], out[i]);
  projections_ += n;
}

double SurfaceCache::costFromSamples(const GVec3& anchor, int strut, int placement,
                                     const std::vector<GVec3>& keys) {
  // The same energy as panelCost() (cost.hpp) on the same samples, with cached projections.
  const Placement& pl = PanelTable::instance().placements(Strut::fromId(strut))[placement];
  std::array<Eigen::Vector3d, 4> c;
  for (int i = 0; i < pl.corners; ++i) c[i] = world(anchor + pl.offset[i]);
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = 0; i < pl.corners; ++i) n += c[i].cross(c[(i + 1) % pl.corners]);
  const double len = n.norm();
  if (!(len > 0) || !std::isfinite(len)) throw InputError("panel is degenerate (zero area or non-finite corners)");
  n /= len;
  const double inv = 1.0 / sampleScale_;
  double close = 0, orient = 0;
  for (int i = 0; i < pl.corners; ++i) {
    const SurfacePoint& p = at(anchor + pl.offset[i]);
    close += (p.point - c[i]).squaredNorm();
    orient += (p.normal - n).squaredNorm();
  }
  for (const GVec3& k : keys) {
    const SurfacePoint& p = samples_.at(k);
    const Eigen::Vector3d x = transform_.apply(Eigen::Vector3d(k.toDouble() * inv));
    close += (p.point - x).squaredNorm();
    orient += (p.normal - n).squaredNorm();
  }
  const double count = (double)(keys.size() + pl.corners);
  const double eClose = close / (count * b0World_ * b0World_);
  const double eOrient = orient / (4.0 * count);
  return (1.0 - costOptions_.alpha) * eClose + costOptions_.alpha * eOrient;
}

double SurfaceCache::cost(const GVec3& anchor, int strut, int placement) {
  const Key key{anchor, strut * 4096 + placement};
  auto it = costs_.find(key);
  if (it != costs_.end()) return it->second;
  ++costEvaluations_;
  std::vector<GVec3> keys;
  sampleKeys(anchor, strut, placement, keys);
  projectSamples(keys);
  const double c = costFromSamples(anchor, strut, placement, keys);
  costs_.emplace(key, c);
  return c;
}

void SurfaceCache::prefetchCosts(const std::vector<CostRequest>& requests) {
  std::vector<CostRequest> missing;
  for (const CostRequest& r : requests)
    if (!costs_.count(Key{r.anchor, r.strut * 4096 + r.placement})) missing.push_back(r);
  if (missing.empty()) return;
  // Keys first (sequential), then the missing projections in parallel, then the costs in order.
  std::vector<std::vector<GVec3>> keys(missing.size());
  std::vector<GVec3> all, corners;
  for (size_t i = 0; i < missing.size(); ++i) {
    sampleKeys(missing[i].anchor, missing[i].strut, missing[i].placement, keys[i]);
    all.insert(all.end(), keys[i].begin(), keys[i].end());
    const Placement& pl = PanelTable::instance().placements(Strut::fromId(missing[i].strut))[missing[i].placement];
    for (int j = 0; j < pl.corners; ++j) corners.push_back(missing[i].anchor + pl.offset[j]);
  }
  prefetch(corners);
  projectSamples(all);
  for (size_t i = 0; i < missing.size(); ++i)
    costs_.emplace(Key{missing[i].anchor, missing[i].strut * 4096 + missing[i].placement},
                   costFromSamples(missing[i].anchor, missing[i].strut, missing[i].placement, keys[i]));
  costEvaluations_ += (long)missing.size();
}

const SurfaceCache::Admissible& SurfaceCache::admissible(const GVec3& anchor, int strut, const GrowOptions& opt) {
  // The verdicts depend on the filter parameters too (callers may pass other options): one cache
  // slice per distinct (maxTiltDeg, maxNodeDistance, rimOverhang).
  const std::array<double, 3> filter{opt.maxTiltDeg, opt.maxNodeDistance, opt.rimOverhang};
  int slice = (int)(std::find(filters_.begin(), filters_.end(), filter) - filters_.begin());
  if (slice == (int)filters_.size()) filters_.push_back(filter);
  const Key key{anchor, slice * 1024 + strut};
  auto it = admissible_.find(key);
  if (it != admissible_.end()) return it->second;
  const std::vector<Placement>& places = PanelTable::instance().placements(Strut::fromId(strut));
  std::vector<GVec3> pts;
  for (const Placement& pl : places)
    for (int j = 2; j < pl.corners; ++j) pts.push_back(anchor + pl.offset[j]);
  pts.push_back(anchor);
  prefetch(pts);
  const Eigen::Vector3d nu = at(anchor).normal;
  const double cosTilt = std::cos(opt.maxTiltDeg * M_PI / 180.0);
  Admissible a;
  for (int i = 0; i < (int)places.size(); ++i) {
    const Placement& pl = places[i];
    PruneReason r = PruneReason::None;
    for (int j = 2; j < pl.corners && r == PruneReason::None; ++j) {
      if (halfSpace_ && mirrorSide(anchor + pl.offset[j]) < 0) {  // symmetry mode: the other half
        r = PruneReason::Boundary;
        break;
      }
      const SurfacePoint& sp = at(anchor + pl.offset[j]);
      if (sp.onBoundary ? !(sp.distance <= opt.rimOverhang * b0World_) : !(sp.distance <= opt.maxNodeDistance * b0World_))
        r = sp.onBoundary ? PruneReason::Boundary : PruneReason::Distance;
    }
    if (r == PruneReason::None && transform_.applyDirection(pl.normal.toDouble()).normalized().dot(nu) < cosTilt)
      r = PruneReason::Orientation;
    if (r == PruneReason::None) {
      a.placements.push_back(i);
      std::array<double, 4> g{0, 0, 0, 0};
      for (int j = 2; j < pl.corners; ++j) g[j] = at(anchor + pl.offset[j]).field;
      a.fields.push_back(g);
    } else {
      a.excluded.emplace_back(i, r);
    }
  }
  return admissible_.emplace(key, std::move(a)).first->second;
}

// ---------------------------------------------------------------------------------------------

double frontAngle(const Eigen::Vector3d& prev, const Eigen::Vector3d& v, const Eigen::Vector3d& next,
                  const Eigen::Vector3d& normal) {
  Eigen::Vector3d a = prev - v, b = next - v;
  a -= normal * normal.dot(a);
  b -= normal * normal.dot(b);
  double deg = std::atan2(normal.dot(a.cross(b)), a.dot(b)) * 180.0 / M_PI;
  if (deg < 0) deg += 360.0;
  if (deg >= 360.0) deg -= 360.0;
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
  Eigen::Vector3d world = Eigen::Vector3d::Zero();   // its world position ...
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // ... and the surface normal at π (front angles)
};

struct FillEdge {
  GVec3 a, b;
  int da, db;       // slot direction at a (towards b) and at b (towards a)
  long owner = -1;  // candidate id of the panel that made it (traces only)
};

struct Candidate {
  int index;
  int m;
  int b;  // length of the closure tail
  std::array<GVec3, 4> q;
  double cost = 0;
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

class Search {
public:
  // newEnd: symmetry mode's new chain node, standing for the segment end given as -1 (see
  // optFillWithNewStrut); nullptr otherwise.
  Search(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache, const GrowOptions& opt,
         Observer* obs, long step, const GVec3* newEnd = nullptr)
      : Z_(Z), cache_(cache), opt_(opt), obs_(obs), wantCandidates_(obs && obs->wantsCandidates()), step_(step) {
    const Lattice& L = Lattice::instance();
    ZOME_ASSERT(segment.size() >= 3, "a segment has at least one inner node");
    auto posOf = [&](int v) { return v >= 0 ? Z.position(v) : *newEnd; };
    std::vector<GVec3> segPos;
    for (size_t i = 0; i < segment.size(); ++i) {
      const int v = segment[i];
      chain_.push_back({posOf(v), v, i > 0 && i + 1 < segment.size(), cache_.world(posOf(v)), {}});
      segPos.push_back(posOf(v));
    }
    if (newEnd) {
      // The new strut (chain end → new node) is part of the fill from the start: its slots are
      // taken and the new node may only be the closure of the fill.
      const GVec3& s = segment.front() < 0 ? segPos[1] : segPos[segPos.size() - 2];
      const int d = L.strutFor(*newEnd - s)->direction;
      fillEdges_.push_back({s, *newEnd, d, L.direction(d).opposite});
      fresh_.push_back(*newEnd);
    }
    cache_.prefetch(segPos);
    for (ChainNode& c : chain_) c.normal = cache_.at(c.p).normal;
    minG_ = std::numeric_limits<double>::infinity();
    for (const GVec3& p : segPos) minG_ = std::min(minG_, cache_.at(p).field);
    // Beyond a new chain end comes the chain node it hangs from (the front after the fill).
    before_ = segment.front() >= 0 ? Z.position(Z.frontPrev(segment.front())) : segPos[1];
    after_ = segment.back() >= 0 ? Z.position(Z.frontNext(segment.back())) : segPos[segPos.size() - 2];
    cache_.prefetch({before_, after_});
    beforeWorld_ = cache_.world(before_);
    afterWorld_ = cache_.world(after_);
    cosTilt_ = std::cos(opt.maxTiltDeg * M_PI / 180.0);
    // The neighbourhood a fill can reach: new nodes lie within a quad diagonal (< 2 longest struts)
    // of a segment node.
    Eigen::AlignedBox3d region = boxOf(segPos);
    const double reach = 2.05 * L.longestStrut();
    region = Eigen::AlignedBox3d(region.min().array() - reach, region.max().array() + reach);
    for (int p : Z.panelsNear(region)) {
      nbPanelIds_.push_back(p);
      nbPanels_.push_back(Z.corners(p));
      nbBoxes_.push_back(Z.panel(p).box);
    }
    // For the footprint test: each neighbour panel in lattice doubles, with the surface normal at
    // the projection of its first corner (a Z node, so the projection is cached).
    const Eigen::Matrix3d toLattice = cache_.transform().rotation.transpose();
    for (const auto& corners : nbPanels_) {
      std::array<Eigen::Vector3d, 4> q;
      for (size_t j = 0; j < corners.size(); ++j) q[j] = corners[j].toDouble();
      nbPanelsD_.push_back(q);
      nbSurfaceNormal_.push_back(toLattice * cache_.at(corners[0]).normal);
    }
    b0Lattice_ = cache_.b0World() / cache_.transform().scale;
    for (int v : Z.nodesIn(region)) {
      nbNodeIds_.push_back(v);
      nbNodes_.push_back(Z.position(v));
      nbNodesD_.push_back(Z.position(v).toDouble());
      nodeGrid_.insert(Eigen::AlignedBox3d(nbNodesD_.back(), nbNodesD_.back()), (int)nbNodes_.size() - 1);
    }
    for (const auto& e : Z.strutsNear(region)) {
      nbStrutIds_.push_back({{e.first, e.second}});
      nbStruts_.push_back({Z.position(e.first), Z.position(e.second)});
      nbStrutsD_.push_back({Z.position(e.first).toDouble(), Z.position(e.second).toDouble()});
      Eigen::AlignedBox3d sb(nbStrutsD_.back().first, nbStrutsD_.back().first);
      sb.extend(nbStrutsD_.back().second);
      strutGrid_.insert(sb, (int)nbStruts_.size() - 1);
    }
    hardLimit_ = 4 * opt.fillBudget;
  }

  FillResult run() {
    recurse(0);
    return std::move(result_);
  }

private:
  // Reports one candidate (with a candidate observer) and returns its id (-1 without one).
  long emit(int depth, int strut, int index, const Candidate& c, double cost, double fillCost, PruneReason r,
            Collision* collision = nullptr) {
    if (r != PruneReason::None) ++result_.pruned[(int)r];
    if (!wantCandidates_) return -1;
    CandidateEvent e;
    e.step = step_;
    e.id = nextId_++;
    e.parent = pathIds_.empty() ? -1 : pathIds_.back();
    e.depth = depth;
    e.strut = strut;
    e.placement = index;
    e.corners = c.m;
    e.positions = c.q;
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
  // Panel i of the neighbourhood (i < nbPanels_.size()) or fill panel i − nbPanels_.size().
  Collision panelHit(size_t i) const {
    Collision c;
    c.kind = Collision::Kind::Panel;
    if (i < nbPanels_.size()) {
      c.ids = {{nbPanelIds_[i], -1}};
      c.corners = nbPanels_[i];
    } else {
      const size_t f = i - nbPanels_.size();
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

  void complete() {
    const double total0 = sum_;
    const bool newBest = !result_.found;
    // Front angles of the new front nodes (the chain), each in the tangent plane at its projection.
    double amin = 360, amax = 0;
    const int n = (int)chain_.size();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& prev = i == 0 ? beforeWorld_ : chain_[i - 1].world;
      const Eigen::Vector3d& next = i == n - 1 ? afterWorld_ : chain_[i + 1].world;
      const double a = frontAngle(prev, chain_[i].world, next, chain_[i].normal);
      amin = std::min(amin, a);
      amax = std::max(amax, a);
    }
    const double penalty = anglePenalty(amin) * anglePenalty(amax);
    const double total = total0 * penalty;
    const bool better = newBest || total < result_.cost;
    if (better) {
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
      e.newBest = better;
      obs_->fillCompleted(e);
    }
  }

  void recurse(int depth) {
    int k = -1;
    for (int i = 0; i < (int)chain_.size(); ++i)
      if (chain_[i].inner) {
        k = i;
        break;
      }
    if (k < 0) {
      complete();
      return;
    }
    if (depth >= opt_.maxDepth || stop_) return;
    const Lattice& L = Lattice::instance();
    const PanelTable& T = PanelTable::instance();
    const ChainNode x = chain_[k - 1], u = chain_[k];
    const auto s = L.strutFor(x.p - u.p);
    ZOME_ASSERT(s.has_value(), "front edge is not a strut");
    const int strut = s->id();
    const std::vector<Placement>& places = T.placements(*s);

    // Anchor-only filters (tilt, boundary rule) come cached per (anchor, strut).
    const SurfaceCache::Admissible& adm = cache_.admissible(u.p, strut, opt_);
    result_.candidates += (long)adm.excluded.size();
    for (const auto& ex : adm.excluded) {
      ++result_.pruned[(int)ex.second];
      if (wantCandidates_) {
        Candidate c;
        c.index = ex.first;
        c.m = places[ex.first].corners;
        c.b = 0;
        for (int j = 0; j < c.m; ++j) c.q[j] = u.p + places[ex.first].offset[j];
        --result_.pruned[(int)ex.second];
        emit(depth, strut, ex.first, c, NAN, NAN, ex.second);
      }
    }
    // Topology (exact hash lookups) and arrival time of the new nodes.
    std::vector<Candidate> kept;
    std::vector<SurfaceCache::CostRequest> requests;
    for (size_t t = 0; t < adm.placements.size(); ++t) {
      const int i = adm.placements[t];
      const Placement& pl = places[i];
      Candidate c;
      c.index = i;
      c.m = pl.corners;
      for (int j = 0; j < c.m; ++j) c.q[j] = u.p + pl.offset[j];
      int b = 0;
      while (b + 1 <= c.m - 2 && k + b + 1 < (int)chain_.size() && chain_[k + b].inner &&
             c.q[c.m - 1 - b] == chain_[k + b + 1].p)
        ++b;
      c.b = b;
      ++result_.candidates;
      PruneReason r = PruneReason::None;
      Collision hit;
      for (int j = 2; j <= c.m - 1 - b && r == PruneReason::None; ++j) {
        const int existing = Z_.findNode(c.q[j]);
        if (existing >= 0 || isFillNode(c.q[j])) {
          r = PruneReason::Topology;
          if (wantCandidates_) hit = nodeHit(c.q[j], existing);
        }
      }
      if (cache_.halfSpace()) {
        // Symmetry mode: new nodes lie strictly off the mirror plane, and no new strut joins two
        // symmetry nodes (only the chain ends grow the chain, optFillWithNewStrut).
        for (int j = 2; j <= c.m - 1 - b && r == PruneReason::None; ++j)
          if (onMirror(c.q[j])) r = PruneReason::Boundary;
        for (int j = 1; j <= c.m - 1 - b && r == PruneReason::None; ++j)
          if (onMirror(c.q[j]) && onMirror(c.q[(j + 1) % c.m])) r = PruneReason::Boundary;
      }
      if (r == PruneReason::None && c.m - 1 - b == 1) {  // a single new strut between two existing nodes
        const ChainNode& end = chain_[k + b];
        if (edgeExists(x.p, x.id, end.p, end.id)) {
          r = PruneReason::Topology;
          if (wantCandidates_) hit = strutHit(x.p, x.id, end.p, end.id, -1);
        }
      }
      for (int j = 2; j <= c.m - 1 - b && r == PruneReason::None; ++j)
        if (!(adm.fields[t][j] > minG_)) r = PruneReason::Arrival;
      if (r != PruneReason::None) {
        emit(depth, strut, i, c, NAN, NAN, r, hit.kind == Collision::Kind::None ? nullptr : &hit);
        continue;
      }
      kept.push_back(c);
      requests.push_back({u.p, strut, i});
    }
    cache_.prefetchCosts(requests);
    for (Candidate& c : kept) c.cost = cache_.cost(u.p, strut, c.index);
    std::sort(kept.begin(), kept.end(), [](const Candidate& a, const Candidate& b) {
      return a.cost != b.cost ? a.cost < b.cost : a.index < b.index;
    });

    const Eigen::Vector3d anchorNormal = cache_.transform().rotation.transpose() * cache_.at(u.p).normal;
    // Pass 3: by increasing cost; bound, exact validity, recursion into at most maxBranching
    // valid candidates per level (the cheapest ones).
    int branches = 0;
    for (size_t ci = 0; ci < kept.size(); ++ci) {
      const Candidate& c = kept[ci];
      const Placement& pl = places[c.index];
      if (stop_ || branches >= opt_.maxBranching) {
        cut(stop_ ? CutReason::Budget : CutReason::Branching, PruneReason::Budget, (long)(kept.size() - ci));
        return;
      }
      ++expensive_;
      if (expensive_ > hardLimit_ || (expensive_ > opt_.fillBudget && result_.found)) {
        stop_ = true;
        result_.budgetExhausted = true;
        cut(CutReason::Budget, PruneReason::Budget, 1);
        continue;
      }
      const double partial = sum_ + c.cost;
      if (result_.found && partial >= result_.cost) {
        emit(depth, strut, c.index, c, c.cost, partial, PruneReason::Cost);
        cut(CutReason::Cost, PruneReason::Cost, (long)(kept.size() - ci - 1));
        return;  // sorted: every later candidate costs at least as much
      }
      Collision hit;
      const PruneReason r = validate(c, pl, k, anchorNormal, wantCandidates_ ? &hit : nullptr);
      if (r != PruneReason::None) {
        emit(depth, strut, c.index, c, c.cost, partial, r, hit.kind == Collision::Kind::None ? nullptr : &hit);
        continue;
      }
      const long id = emit(depth, strut, c.index, c, c.cost, partial, PruneReason::None);
      ++branches;
      if (wantCandidates_) pathIds_.push_back(id);
      apply(c, pl, k, strut, id);
      if (wantCandidates_) pathIds_.pop_back();
    }
  }

  // anchorNormal: the surface normal at π(anchor) in lattice axes (the same for the whole level).
  // `hit` (may be nullptr) receives what the candidate collided with.
  PruneReason validate(const Candidate& c, const Placement& pl, int k, const Eigen::Vector3d& anchorNormal,
                       Collision* hit) const {
    const int m = c.m, b = c.b;
    auto idOf = [&](int j) -> int {  // Z id of corner j if it is a chain node, -1 otherwise
      if (j == 0) return chain_[k].id;
      if (j == 1) return chain_[k - 1].id;
      if (j >= m - b) return chain_[k + (m - j)].id;
      return -1;
    };
    auto preExisting = [&](int j) { return j <= 1 || j >= m - b; };
    // New struts: corner j → j+1 for j = 1 .. m-1-b (indices mod m).
    for (int j = 1; j <= m - 1 - b; ++j) {
      const int j1 = (j + 1) % m;
      const int d = pl.edges[j].direction;
      const int o = Lattice::instance().direction(d).opposite;
      if (preExisting(j) && slotUsed(c.q[j], idOf(j), d)) {
        if (hit) *hit = slotHit(c.q[j], idOf(j), d);
        return PruneReason::Slot;
      }
      if (preExisting(j1) && slotUsed(c.q[j1], idOf(j1), o)) {
        if (hit) *hit = slotHit(c.q[j1], idOf(j1), o);
        return PruneReason::Slot;
      }
    }
    // Struts through nodes and nodes inside struts.
    for (int j = 1; j <= m - 1 - b; ++j) {
      const GVec3& a = c.q[j];
      const GVec3& e = c.q[(j + 1) % m];
      const Eigen::Vector3d ad = a.toDouble(), ed = e.toDouble();
      Eigen::AlignedBox3d sb(ad, ad);
      sb.extend(ed);
      int node = -1;
      if (nodeGrid_.any(sb, [&](int i) {
            node = i;
            return nearSegment(nbNodesD_[i], ad, ed) && strictlyInsideSegment(nbNodes_[i], a, e);
          })) {
        if (hit) *hit = nodeHit(nbNodes_[node], nbNodeIds_[node]);
        return PruneReason::Strut;
      }
      for (const GVec3& f : fresh_)
        if (strictlyInsideSegment(f, a, e)) {
          if (hit) *hit = nodeHit(f, -1);
          return PruneReason::Strut;
        }
    }
    for (int j = 2; j <= m - 1 - b; ++j) {
      const Eigen::Vector3d qd = c.q[j].toDouble();
      int strut = -1;
      if (strutGrid_.any(Eigen::AlignedBox3d(qd, qd), [&](int i) {
            strut = i;
            return nearSegment(qd, nbStrutsD_[i].first, nbStrutsD_[i].second) &&
                   strictlyInsideSegment(c.q[j], nbStruts_[i].first, nbStruts_[i].second);
          })) {
        if (hit)
          *hit = strutHit(nbStruts_[strut].first, nbStrutIds_[strut][0], nbStruts_[strut].second,
                          nbStrutIds_[strut][1], -1);
        return PruneReason::Strut;
      }
      for (const FillEdge& e : fillEdges_)
        if (strictlyInsideSegment(c.q[j], e.a, e.b)) {
          if (hit) *hit = fillEdgeHit(e);
          return PruneReason::Strut;
        }
    }
    const std::vector<GVec3> poly(c.q.begin(), c.q.begin() + m);
    const int under = overlappedPanel(c, anchorNormal);
    if (under >= 0) {
      if (hit) *hit = panelHit((size_t)under);
      return PruneReason::Overlap;
    }
    // Intersections with the neighbourhood and with the fill itself (exact).
    Eigen::AlignedBox3d box = boxOf(poly);
    box = Eigen::AlignedBox3d(box.min().array() - 1e-6, box.max().array() + 1e-6);
    for (size_t i = 0; i < nbPanels_.size(); ++i)
      if (nbBoxes_[i].intersects(box) && panelsIntersect(poly, nbPanels_[i])) {
        if (hit) *hit = panelHit(i);
        return PruneReason::Intersection;
      }
    for (size_t i = 0; i < fill_.size(); ++i)
      if (fillBoxes_[i].intersects(box) && panelsIntersect(poly, fill_[i].corners)) {
        if (hit) *hit = panelHit(nbPanels_.size() + i);
        return PruneReason::Intersection;
      }
    return PruneReason::None;
  }

  // The model must stay one sheet over S: seen along the surface normal n at π(anchor), the new
  // panel must not lie over or under a nearby panel of Z or of the fill (the paper's fillings that
  // grow "underneath" neighbouring parts of Z without intersecting them, §3.6). Neighbours farther
  // than the band the boundary rule allows (2 · maxNodeDistance) along n, or whose surface normal
  // faces away from n (the other side of a thin part of S), are a different part of S and are
  // skipped. This is a test against the surface, in doubles, like the cost; a margin of b0/50
  // lets panels that share an edge or a node touch. Returns the first panel overlapped (index
  // into nbPanels_, or nbPanels_.size() + index into fill_), -1 for none.
  int overlappedPanel(const Candidate& c, const Eigen::Vector3d& n) const {
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::array<Eigen::Vector3d, 4> q;
    Footprint a;
    Eigen::AlignedBox3d box;
    for (int j = 0; j < c.m; ++j) {
      q[j] = c.q[j].toDouble();
      a[j] = {e1.dot(q[j]), e2.dot(q[j])};
      box.extend(q[j]);
    }
    const double reach = 2 * opt_.maxNodeDistance * b0Lattice_;
    const Eigen::AlignedBox3d near(box.min().array() - reach, box.max().array() + reach);
    const double margin = 0.02 * b0Lattice_;
    const Eigen::Vector3d centre = box.center();
    auto test = [&](const std::array<Eigen::Vector3d, 4>& p, int np) {
      Footprint b;
      double height = 0;
      for (int j = 0; j < np; ++j) {
        b[j] = {e1.dot(p[j]), e2.dot(p[j])};
        height += n.dot(p[j] - centre) / np;
      }
      if (std::abs(height) > reach) return false;
      return footprintsOverlap(a, c.m, b, np, margin);
    };
    for (size_t i = 0; i < nbPanelsD_.size(); ++i) {
      if (!nbBoxes_[i].intersects(near) || nbSurfaceNormal_[i].dot(n) <= 0) continue;
      if (test(nbPanelsD_[i], (int)nbPanels_[i].size())) return (int)i;
    }
    for (size_t i = 0; i < fill_.size(); ++i) {
      const PlannedPanel& f = fill_[i];
      std::array<Eigen::Vector3d, 4> p;
      for (size_t j = 0; j < f.corners.size(); ++j) p[j] = f.corners[j].toDouble();
      if (test(p, (int)f.corners.size())) return (int)(nbPanels_.size() + i);
    }
    return -1;
  }

  // Adds candidate `id` (-1 without traces) to the fill, searches on, and takes it back.
  void apply(const Candidate& c, const Placement& pl, int k, int strut, long id) {
    const int depth = (int)fill_.size();
    const int m = c.m, b = c.b;
    const std::vector<GVec3> poly(c.q.begin(), c.q.begin() + m);
    // Save state.
    const std::vector<ChainNode> savedChain = chain_;
    const size_t freshSize = fresh_.size(), edgeSize = fillEdges_.size();
    // New nodes, struts, chain.
    std::vector<ChainNode> mid;
    for (int j = 2; j <= m - 1 - b; ++j) {
      fresh_.push_back(c.q[j]);
      freshOwner_.push_back(id);
      mid.push_back({c.q[j], -1, false, cache_.world(c.q[j]), cache_.at(c.q[j]).normal});
    }
    for (int j = 1; j <= m - 1 - b; ++j) {
      const int d = pl.edges[j].direction;
      fillEdges_.push_back({c.q[j], c.q[(j + 1) % m], d, Lattice::instance().direction(d).opposite, id});
    }
    std::vector<ChainNode> next(chain_.begin(), chain_.begin() + k);
    next.insert(next.end(), mid.begin(), mid.end());
    next.insert(next.end(), chain_.begin() + k + b, chain_.end());
    chain_ = std::move(next);
    PlannedPanel pp;
    pp.corners = poly;
    pp.panelClass = pl.panelClass;
    pp.strut = strut;
    pp.placement = c.index;
    pp.cost = c.cost;
    fill_.push_back(pp);
    Eigen::AlignedBox3d box = boxOf(poly);
    fillBoxes_.push_back(Eigen::AlignedBox3d(box.min().array() - 1e-6, box.max().array() + 1e-6));
    sum_ += c.cost;

    recurse(depth + 1);

    sum_ -= c.cost;
    fill_.pop_back();
    fillBoxes_.pop_back();
    chain_ = savedChain;
    fresh_.resize(freshSize);
    freshOwner_.resize(freshSize);
    fillEdges_.resize(edgeSize);
  }

  const FrontMesh& Z_;
  SurfaceCache& cache_;
  const GrowOptions& opt_;
  Observer* obs_;
  bool wantCandidates_;
  long step_;
  double minG_ = 0, cosTilt_ = 0;
  GVec3 before_, after_;
  Eigen::Vector3d beforeWorld_, afterWorld_;
  std::vector<int> nbPanelIds_;
  std::vector<std::vector<GVec3>> nbPanels_;
  std::vector<Eigen::AlignedBox3d> nbBoxes_;
  std::vector<std::array<Eigen::Vector3d, 4>> nbPanelsD_;
  std::vector<Eigen::Vector3d> nbSurfaceNormal_;
  double b0Lattice_ = 1;
  std::vector<int> nbNodeIds_;
  std::vector<GVec3> nbNodes_;
  std::vector<Eigen::Vector3d> nbNodesD_;
  std::vector<std::array<int, 2>> nbStrutIds_;
  std::vector<std::pair<GVec3, GVec3>> nbStruts_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> nbStrutsD_;
  CellGrid nodeGrid_{Lattice::instance().longestStrut()}, strutGrid_{Lattice::instance().longestStrut()};
  std::vector<ChainNode> chain_;
  std::vector<PlannedPanel> fill_;
  std::vector<Eigen::AlignedBox3d> fillBoxes_;
  std::vector<GVec3> fresh_;
  std::vector<long> freshOwner_;  // candidate id that made each fresh_ node (traces only)
  std::vector<FillEdge> fillEdges_;
  long nextId_ = 0;
  std::vector<long> pathIds_;  // ids of the accepted candidates on the current path (traces only)
  double sum_ = 0;
  long expensive_ = 0, hardLimit_ = 0;
  bool stop_ = false;
  FillResult result_;
};

}  // namespace

FillResult optFill(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache,
                   const GrowOptions& options, Observer* observer, long step) {
  Search search(Z, segment, cache, options, observer, step);
  return search.run();
}

FillResult optFillWithNewStrut(const FrontMesh& Z, const std::vector<int>& segment, const GVec3& newEnd,
                               SurfaceCache& cache, const GrowOptions& options, Observer* observer, long step) {
  ZOME_ASSERT(segment.size() == 3 && (segment.front() < 0) != (segment.back() < 0),
              "a chain-end fill is (new, end, neighbour) or (neighbour, end, new)");
  Search search(Z, segment, cache, options, observer, step, &newEnd);
  return search.run();
}

}  // namespace zome
