#include "zome/surface_cache.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <shared_mutex>

#include "zome/angles.hpp"
#include "zome/error.hpp"
#include "zome/grow_options.hpp"
#include "zome/panels.hpp"
#include "zome/symmetry.hpp"
#include "wave_pool.hpp"

namespace zome {

// Locks for the concurrent phase: empty (no-op) locks while one thread uses the cache.
namespace {
std::shared_lock<std::shared_mutex> readLock(std::shared_mutex& m, bool on) {
  return on ? std::shared_lock<std::shared_mutex>(m) : std::shared_lock<std::shared_mutex>();
}
std::unique_lock<std::shared_mutex> writeLock(std::shared_mutex& m, bool on) {
  return on ? std::unique_lock<std::shared_mutex>(m) : std::unique_lock<std::shared_mutex>();
}

// Weights (scaled to integers summing to n²) of the regular grid with n steps per edge, as
// panelSamples() places them (cost.hpp), without the corners: a triangle's (i/n, j/n,
// 1 − i/n − j/n) becomes n·(i, j, n − i − j), a quad's bilinear ((1−s)(1−t), s(1−t), st, (1−s)t)
// with s = i/n, t = j/n becomes ((n−i)(n−j), i(n−j), ij, (n−i)j). With `skipEvery` > 0 also
// without the points of the grid with skipEvery steps per edge (n a multiple of it).
std::vector<std::array<int, 4>> gridWeights(int corners, int n, int skipEvery) {
  std::vector<std::array<int, 4>> out;
  auto onCoarse = [&](int i, int j) {
    return skipEvery > 0 && (i * skipEvery) % n == 0 && (j * skipEvery) % n == 0;
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      if (corners == 3 && i + j > n) continue;
      if (onCoarse(i, j)) continue;
      const std::array<int, 4> w = corners == 3 ? std::array<int, 4>{n * i, n * j, n * (n - i - j), 0}
                                                : std::array<int, 4>{(n - i) * (n - j), i * (n - j), i * j, (n - i) * j};
      if (std::max({w[0], w[1], w[2], w[3]}) < n * n) out.push_back(w);  // not a corner
    }
  return out;
}

// Per placement (of every strut), the farthest a point of the kPanelGridSamples grid lies from
// the nearest point of the k-per-edge cost grid (corners included), in lattice length: the
// Lipschitz bound of gridAdmissible(). Built once per k for the process; the gap depends on the
// panel's shape only (both grids are symmetric in the corners), so it is computed once per shape.
const std::vector<std::vector<float>>& placementGaps(int k) {
  static std::mutex mutex;
  static std::map<int, std::vector<std::vector<float>>> byK;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = byK.find(k);
  if (it != byK.end()) return it->second;
  const PanelTable& table = PanelTable::instance();
  const int n = kPanelGridSamples;
  std::vector<std::array<int, 4>> coarseWeights[5], fineWeights[5];
  for (int corners : {3, 4}) {
    coarseWeights[corners] = gridWeights(corners, k, 0);
    fineWeights[corners] = gridWeights(corners, n, n % k == 0 ? k : 0);
  }
  std::vector<float> byShape(table.shapeCount(), -1.0f);
  std::vector<std::vector<float>> gaps(kNumDirections * kNumLengths);
  for (int s = 0; s < (int)gaps.size(); ++s) {
    const std::vector<Placement>& places = table.placements(Strut::fromId(s));
    gaps[s].resize(places.size());
    for (size_t p = 0; p < places.size(); ++p) {
      const Placement& pl = places[p];
      float& known = byShape[pl.shape];
      if (known < 0) {
        auto point = [&](const std::array<int, 4>& w, int sum) {
          Eigen::Vector3d x = Eigen::Vector3d::Zero();
          for (int c = 0; c < pl.corners; ++c) x += (double)w[c] * pl.offset[c].toDouble();
          return Eigen::Vector3d(x / sum);
        };
        std::vector<Eigen::Vector3d> coarse;
        for (int c = 0; c < pl.corners; ++c) coarse.push_back(pl.offset[c].toDouble());
        for (const auto& w : coarseWeights[pl.corners]) coarse.push_back(point(w, k * k));
        double gap = 0;
        for (const auto& w : fineWeights[pl.corners]) {
          const Eigen::Vector3d x = point(w, n * n);
          double nearest = std::numeric_limits<double>::infinity();
          for (const Eigen::Vector3d& c : coarse) nearest = std::min(nearest, (x - c).norm());
          gap = std::max(gap, nearest);
        }
        known = (float)(gap * (1 + 1e-6));  // rounded up (also over congruent shapes): a bound
      }
      gaps[s][p] = known;
    }
  }
  return byK.emplace(k, std::move(gaps)).first->second;
}

}  // namespace

SurfaceCache::SurfaceCache(const SurfaceQuery& surface, const Transform& transform, double b0World,
                           const CostOptions& cost, double projectionLimit)
    : surface_(surface), transform_(transform), b0World_(b0World), projectionLimit_(projectionLimit),
      costOptions_(cost) {
  costOptions_.validate();
  // Sample weights of panelSamples() (cost.hpp), scaled by K = k² to integers (gridWeights). The
  // corners themselves (one weight K) are lattice nodes: they are looked up with at() instead.
  const int k = costOptions_.samplesPerEdge;
  sampleScale_ = k * k;
  triWeights_ = gridWeights(3, k, 0);
  quadWeights_ = gridWeights(4, k, 0);
  // The finer grid of the distance rule: only its points off the cost grid are projected (the
  // others are cost samples already).
  const int n = kPanelGridSamples;
  gridTriWeights_ = gridWeights(3, n, n % k == 0 ? k : 0);
  gridQuadWeights_ = gridWeights(4, n, n % k == 0 ? k : 0);
  gaps_ = &placementGaps(k);
}

bool SurfaceCache::gridAdmissible(const GVec3& anchor, int strut, int placement, const GrowOptions& opt) {
  const double limit = opt.maxPanelGridDistance * opt.b0World;
  const PanelFit f = fit(anchor, strut, placement);
  if (kPanelGridSamples % costOptions_.samplesPerEdge == 0 && f.maxDistance > limit) return false;  // cost samples are grid points
  if (f.maxDistance + (double)(*gaps_)[strut][placement] * transform_.scale <= limit) return true;
  const Key key{anchor, (filterSlice(opt) * kNumDirections * kNumLengths + strut) * 4096 + placement};
  {
    const auto lock = readLock(mutex_, concurrent_);
    if (const char* ok = gridVerdicts_.find(key)) return *ok;
  }
  // Per grid point the same bound with its own nearest cost samples: d(x) <= d(c) + |x − c| for
  // every cost sample c. Only the points whose bound exceeds the limit are projected.
  const Placement& pl = PanelTable::instance().placements(Strut::fromId(strut))[placement];
  std::vector<std::pair<Eigen::Vector3d, double>> coarse;  // world point, its distance to S
  for (int j = 0; j < pl.corners; ++j) {
    const GVec3 c = anchor + pl.offset[j];
    const Eigen::Vector3d x = world(c);
    coarse.emplace_back(x, (at(c).point - x).norm());
  }
  std::vector<GVec3> keys;
  sampleKeys(anchor, strut, placement, keys);
  {
    const double inv = 1.0 / sampleScale_;
    const auto lock = readLock(mutex_, concurrent_);
    for (const GVec3& k : keys) {
      const Eigen::Vector3d x = transform_.apply(Eigen::Vector3d(k.toDouble() * inv));
      coarse.emplace_back(x, (samples_.find(k)->point - x).norm());
    }
  }
  gridKeys(anchor, strut, placement, keys);
  const double inv = 1.0 / (kPanelGridSamples * kPanelGridSamples);
  std::vector<GVec3> doubtful;
  for (const GVec3& k : keys) {
    const Eigen::Vector3d x = transform_.apply(Eigen::Vector3d(k.toDouble() * inv));
    double bound = std::numeric_limits<double>::infinity();
    for (const auto& c : coarse) bound = std::min(bound, c.second + (x - c.first).norm());
    if (bound > limit) doubtful.push_back(k);
  }
  projectKeys(grid_, doubtful, kPanelGridSamples * kPanelGridSamples);
  const bool ok = gridDistance(doubtful) <= limit;
  const auto lock = writeLock(mutex_, concurrent_);
  gridVerdicts_.emplace(key, (char)ok);
  return ok;
}

void SurfaceCache::gridKeys(const GVec3& anchor, int strut, int placement, std::vector<GVec3>& keys) const {
  const Placement& pl = PanelTable::instance().placements(Strut::fromId(strut))[placement];
  weightedKeys(anchor, pl, pl.corners == 3 ? gridTriWeights_ : gridQuadWeights_, keys);
}

double SurfaceCache::gridDistance(const std::vector<GVec3>& keys) {
  const double inv = 1.0 / (kPanelGridSamples * kPanelGridSamples);
  double d = 0;
  const auto lock = readLock(mutex_, concurrent_);
  for (const GVec3& k : keys)
    d = std::max(d, (grid_.find(k)->point - transform_.apply(Eigen::Vector3d(k.toDouble() * inv))).norm());
  return d;
}


SurfacePoint SurfaceCache::project(const Eigen::Vector3d& x) const {
  return surface_.projectWithin(x, projectionLimit_);  // an infinite limit bounds nothing
}

const SurfacePoint& SurfaceCache::at(const GVec3& p) {
  {
    const auto lock = readLock(mutex_, concurrent_);
    if (const SurfacePoint* sp = points_.find(p)) return *sp;
  }
  const SurfacePoint sp = project(world(p));
  const auto lock = writeLock(mutex_, concurrent_);
  auto r = points_.emplace(p, sp);
  if (r.second) ++projections_;
  return *r.first;
}

void SurfaceCache::prefetch(const std::vector<GVec3>& points) {
  std::vector<GVec3> missing;
  {
    const auto lock = readLock(mutex_, concurrent_);
    for (const GVec3& p : points)
      if (!points_.contains(p)) missing.push_back(p);
  }
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  if (missing.empty()) return;
  std::vector<SurfacePoint> out(missing.size());
  const long n = (long)missing.size();
  detail::parallelFor(n, !concurrent_, [&](long i) { out[i] = project(world(missing[i])); });
  const auto lock = writeLock(mutex_, concurrent_);
  for (long i = 0; i < n; ++i)
    if (points_.emplace(missing[i], out[i]).second) ++projections_;
}

void SurfaceCache::weightedKeys(const GVec3& anchor, const Placement& pl, const std::vector<std::array<int, 4>>& weights,
                                std::vector<GVec3>& keys) {
  keys.clear();
  for (const auto& w : weights) {
    GVec3 k;
    for (int i = 0; i < pl.corners; ++i)
      if (w[i] != 0) k += Golden(w[i], 0) * (anchor + pl.offset[i]);
    keys.push_back(k);
  }
}

void SurfaceCache::sampleKeys(const GVec3& anchor, int strut, int placement, std::vector<GVec3>& keys) const {
  const Placement& pl = PanelTable::instance().placements(Strut::fromId(strut))[placement];
  weightedKeys(anchor, pl, pl.corners == 3 ? triWeights_ : quadWeights_, keys);
}

void SurfaceCache::projectKeys(StableHashMap<GVec3, SurfacePoint, std::hash<GVec3>>& into, const std::vector<GVec3>& keys,
                               int scale) {
  std::vector<GVec3> missing;
  {
    const auto lock = readLock(mutex_, concurrent_);
    for (const GVec3& k : keys)
      if (!into.contains(k)) missing.push_back(k);
  }
  if (missing.empty()) return;
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  std::vector<SurfacePoint> out(missing.size());
  const long n = (long)missing.size();
  const double inv = 1.0 / scale;
  detail::parallelFor(n, !concurrent_, [&](long i) {
    out[i] = project(transform_.apply(Eigen::Vector3d(missing[i].toDouble() * inv)));
  });
  const auto lock = writeLock(mutex_, concurrent_);
  for (long i = 0; i < n; ++i)
    if (into.emplace(missing[i], out[i]).second) ++projections_;
}

void SurfaceCache::projectSamples(const std::vector<GVec3>& keys) { projectKeys(samples_, keys, sampleScale_); }

PanelEnergy SurfaceCache::cornerTerms(const GVec3& anchor, const Placement& pl) {
  std::array<Eigen::Vector3d, 4> c;
  for (int i = 0; i < pl.corners; ++i) c[i] = world(anchor + pl.offset[i]);
  PanelEnergy energy(panelNormal(c.data(), pl.corners), b0World_, costOptions_.alpha);
  for (int i = 0; i < pl.corners; ++i) {
    const SurfacePoint& p = at(anchor + pl.offset[i]);
    energy.add(c[i], p.point, p.normal);
  }
  return energy;
}

PanelFit SurfaceCache::fitFromSamples(const GVec3& anchor, int strut, int placement, const std::vector<GVec3>& keys) {
  // The energy of panelCost() (cost.hpp, PanelEnergy) on the same samples, with cached
  // projections: the corners first (cornerTerms(), which edgeLowerBound() also reads), then the
  // other samples.
  const Placement& pl = PanelTable::instance().placements(Strut::fromId(strut))[placement];
  const double inv = 1.0 / sampleScale_;
  PanelEnergy energy = cornerTerms(anchor, pl);
  const auto lock = readLock(mutex_, concurrent_);
  for (const GVec3& k : keys) {
    const SurfacePoint& p = *samples_.find(k);
    energy.add(transform_.apply(Eigen::Vector3d(k.toDouble() * inv)), p.point, p.normal);
  }
  return {energy.value(), energy.maxDistance()};
}

bool SurfaceCache::fitOfPanel(const std::vector<GVec3>& corners, PanelFit& fit, PlacementRef* at) {
  const PlacementRef where = PanelTable::instance().findPlacement(corners);
  if (where.anchorCorner < 0) return false;
  fit = this->fit(corners[where.anchorCorner], where.strut, where.placement);
  if (at) *at = where;
  return true;
}

PanelFit SurfaceCache::fit(const GVec3& anchor, int strut, int placement) {
  const Key key{anchor, strut * 4096 + placement};
  {
    const auto lock = readLock(mutex_, concurrent_);
    if (const PanelFit* f = costs_.find(key)) return *f;
  }
  std::vector<GVec3> keys;
  sampleKeys(anchor, strut, placement, keys);
  projectSamples(keys);
  const PanelFit f = fitFromSamples(anchor, strut, placement, keys);
  const auto lock = writeLock(mutex_, concurrent_);
  if (costs_.emplace(key, f).second) ++costEvaluations_;
  return f;
}

void SurfaceCache::prefetchCosts(const std::vector<CostRequest>& requests) {
  std::vector<CostRequest> missing;
  {
    const auto lock = readLock(mutex_, concurrent_);
    for (const CostRequest& r : requests)
      if (!costs_.contains(Key{r.anchor, r.strut * 4096 + r.placement})) missing.push_back(r);
  }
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
  std::vector<PanelFit> fits(missing.size());
  for (size_t i = 0; i < missing.size(); ++i)
    fits[i] = fitFromSamples(missing[i].anchor, missing[i].strut, missing[i].placement, keys[i]);

  const auto lock = writeLock(mutex_, concurrent_);
  for (size_t i = 0; i < missing.size(); ++i)
    if (costs_.emplace(Key{missing[i].anchor, missing[i].strut * 4096 + missing[i].placement}, fits[i]).second)
      ++costEvaluations_;
}

int SurfaceCache::filterSlice(const GrowOptions& opt) {
  // The verdicts depend on the filter parameters too (callers may pass other options): one cache
  // slice per distinct (maxTiltDeg, maxTiltInteriorDeg, maxNodeDistance, rimOverhang,
  // maxPanelDistance, maxPanelGridDistance).
  const std::array<double, 6> filter{opt.maxTiltDeg,       opt.maxTiltInteriorDeg, opt.maxNodeDistance,
                                     opt.rimOverhang,      opt.maxPanelDistance,   opt.maxPanelGridDistance};
  {
    const auto lock = readLock(mutex_, concurrent_);
    const auto it = std::find(filters_.begin(), filters_.end(), filter);
    if (it != filters_.end()) return (int)(it - filters_.begin());
  }
  const auto lock = writeLock(mutex_, concurrent_);
  const auto it = std::find(filters_.begin(), filters_.end(), filter);
  if (it != filters_.end()) return (int)(it - filters_.begin());
  // A point projected as `far` is refused by every rule only below the cache's limit (checked
  // once per slice, not on every lookup).
  ZOME_ASSERT(projectionLimit(opt) <= projectionLimit_, "filter options beyond the projection limit of the cache");
  filters_.push_back(filter);
  return (int)filters_.size() - 1;
}

void SurfaceCache::prefetchPlacementCorners(const GVec3& anchor, const std::vector<Placement>& places,
                                            bool withAnchor) {
  std::vector<GVec3> pts;
  for (const Placement& pl : places)
    for (int j = 2; j < pl.corners; ++j) pts.push_back(anchor + pl.offset[j]);
  if (withAnchor) pts.push_back(anchor);
  prefetch(pts);
}

PruneReason SurfaceCache::cornerVerdict(const GVec3& p, const GrowOptions& opt) {
  if (halfSpace_ && mirrorSide(p) < 0) return PruneReason::Boundary;  // symmetry mode: the other half
  return nodeVerdict(at(p), opt);
}

PruneReason SurfaceCache::anchorVerdict(const GVec3& anchor, const Placement& pl, const Eigen::Vector3d& nu,
                                        double cosTilt, const GrowOptions& opt, std::array<double, 4>& fields) {
  PruneReason r = PruneReason::None;
  for (int j = 2; j < pl.corners && r == PruneReason::None; ++j) r = cornerVerdict(anchor + pl.offset[j], opt);
  if (r == PruneReason::None && transform_.applyDirection(pl.normal.toDouble()).normalized().dot(nu) < cosTilt)
    r = PruneReason::Orientation;
  fields = {0, 0, 0, 0};
  if (r == PruneReason::None)
    for (int j = 2; j < pl.corners; ++j) fields[j] = at(anchor + pl.offset[j]).field;
  return r;
}

PruneReason SurfaceCache::placementVerdict(const GVec3& anchor, int strut, int placement, const GrowOptions& opt,
                                           std::array<double, 4>& fields) {
  const Placement& pl = PanelTable::instance().placements(Strut::fromId(strut))[placement];
  const SurfacePoint& sp = at(anchor);
  return anchorVerdict(anchor, pl, sp.normal, std::cos(tiltBoundDeg(sp, opt) * kDegToRad), opt, fields);
}

const SurfaceCache::Admissible& SurfaceCache::admissible(const GVec3& anchor, int strut, const GrowOptions& opt) {
  const Key key{anchor, filterSlice(opt) * 1024 + strut};
  {
    const auto lock = readLock(mutex_, concurrent_);
    if (const Admissible* a = admissible_.find(key)) return *a;
  }
  const std::vector<Placement>& places = PanelTable::instance().placements(Strut::fromId(strut));
  prefetchPlacementCorners(anchor, places, /*withAnchor=*/true);
  const SurfacePoint& sp = at(anchor);
  const Eigen::Vector3d nu = sp.normal;
  const double cosTilt = std::cos(tiltBoundDeg(sp, opt) * kDegToRad);
  Admissible a;
  for (int i = 0; i < (int)places.size(); ++i) {
    std::array<double, 4> g;
    const PruneReason r = anchorVerdict(anchor, places[i], nu, cosTilt, opt, g);
    if (r == PruneReason::None) {
      a.placements.push_back(i);
      a.fields.push_back(g);
    } else {
      a.excluded.emplace_back(i, r);
      ++a.excludedByReason[(int)r];
    }
  }
  const auto lock = writeLock(mutex_, concurrent_);
  return *admissible_.emplace(key, std::move(a)).first;
}

double SurfaceCache::edgeLowerBound(const GVec3& anchor, int strut, const GrowOptions& opt) {
  const Key key{anchor, filterSlice(opt) * 1024 + strut};
  {
    const auto lock = readLock(mutex_, concurrent_);
    if (const double* b = edgeBounds_.find(key)) return *b;
  }
  // Every panel containing the edge is one of these placements (PanelTable lists each panel on
  // each of its edges). Filters that hold whatever anchor the fill uses: the boundary rule on
  // the corners off the edge (a corner that is a node passed it when it was made; the caller
  // checks that), and the half space in symmetry mode. No tilt filter: it is measured at the
  // anchor of the level that places the panel, which need not be this one.
  const std::vector<Placement>& places = PanelTable::instance().placements(Strut::fromId(strut));
  prefetchPlacementCorners(anchor, places, /*withAnchor=*/false);
  // The least cost, computed exactly but lazily: by increasing lower bound (the energy of the
  // corners alone over all of a panel's samples, PanelEnergy::valueOver, never above its cost bit
  // for bit), in batches of kBatch (their projections in parallel), until the next lower bound
  // reaches the least admissible cost found. The same value as the minimum over every placement;
  // most panels on the edge are never sampled (the search samples those it needs itself).
  std::vector<std::pair<double, int>> order;  // (lower bound of the cost, placement)
  for (int i = 0; i < (int)places.size(); ++i) {
    const Placement& pl = places[i];
    bool ok = true;
    for (int j = 2; j < pl.corners && ok; ++j) ok = cornerVerdict(anchor + pl.offset[j], opt) == PruneReason::None;
    if (ok) {
      const size_t samples = (pl.corners == 3 ? triWeights_ : quadWeights_).size();
      order.emplace_back(cornerTerms(anchor, pl).valueOver(pl.corners + (int)samples), i);
    }
  }
  std::sort(order.begin(), order.end());
  constexpr size_t kBatch = 16;
  double least = std::numeric_limits<double>::infinity();
  std::vector<CostRequest> req;
  for (size_t from = 0; from < order.size() && order[from].first < least; from += kBatch) {
    const size_t to = std::min(order.size(), from + kBatch);
    req.clear();
    for (size_t i = from; i < to; ++i) req.push_back({anchor, strut, order[i].second});
    prefetchCosts(req);
    for (size_t i = from; i < to && order[i].first < least; ++i) {
      const PanelFit f = fit(anchor, strut, order[i].second);
      if (panelAdmissible(f, opt)) least = std::min(least, f.cost);
    }
  }
  const auto lock = writeLock(mutex_, concurrent_);
  return *edgeBounds_.emplace(key, least).first;
}

}  // namespace zome
