#pragma once
/// @file surface_cache.hpp
/// SurfaceCache: the projections of lattice points onto S and the costs of placed panels (a
/// panel's cost depends only on its anchor node, strut and placement), shared by all fills of a
/// run (optfill.hpp) and by the grower's initial panel. It also caches, per anchor and strut, the
/// placements that pass the anchor-only filters and the least cost of a panel on an edge (the
/// lower bounds of the fill search).
#include <array>
#include <limits>
#include <shared_mutex>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "zome/boundary_rule.hpp"
#include "zome/cost.hpp"
#include "zome/gvec.hpp"
#include "zome/model.hpp"
#include "zome/stable_hash_map.hpp"
#include "zome/surface_query.hpp"

namespace zome {

struct PlacementRef;

struct GrowOptions;
struct Placement;

/// Projections of lattice points and costs of placed panels, cached for the whole run.
/// The prefetch* calls evaluate missing entries in parallel (OpenMP). While `setConcurrent(true)`
/// every call may come from several threads at once (the parallel search, optfill.cpp); the
/// values are functions of their keys, so the cache's content and its counters do not depend on
/// which thread asked first.
class SurfaceCache {
public:
  /// `projectionLimit` (world length): points are projected with SurfaceQuery::projectWithin
  /// and this limit (the grower passes zome::projectionLimit of its options); every filter
  /// option passed later must lie within it. +infinity: full projections.
  SurfaceCache(const SurfaceQuery& surface, const Transform& transform, double b0World, const CostOptions& cost,
               double projectionLimit = std::numeric_limits<double>::infinity());

  Eigen::Vector3d world(const GVec3& p) const { return transform_.apply(p); }
  const Transform& transform() const { return transform_; }
  double b0World() const { return b0World_; }
  const SurfaceQuery& surface() const { return surface_; }

  /// π of the world position of lattice point p.
  const SurfacePoint& at(const GVec3& p);
  void prefetch(const std::vector<GVec3>& points);

  /// Cost of placement `placement` of strut `strut` anchored (corner 0) at lattice point `anchor`.
  double cost(const GVec3& anchor, int strut, int placement) { return fit(anchor, strut, placement).cost; }
  /// Cost and largest sample distance of that placement (both from the same cached samples).
  PanelFit fit(const GVec3& anchor, int strut, int placement);
  /// The same for a panel given by its corners (in order, this winding): false if it is no
  /// placement of the table (PanelTable::findPlacement); `at` receives where it is.
  bool fitOfPanel(const std::vector<GVec3>& corners, PanelFit& fit, PlacementRef* at = nullptr);
  struct CostRequest {
    GVec3 anchor;
    int strut = -1;
    int placement = -1;
  };
  void prefetchCosts(const std::vector<CostRequest>& requests);

  /// The placements of `strut` anchored at `anchor` that pass the anchor-only filters: the tilt
  /// bound against the normal at π(anchor) and the boundary rule on every corner but the strut's
  /// two ends (existing nodes passed the same rule when they were made). Built once per
  /// (anchor, strut) and cached; `excluded` lists the others with their reason.
  struct Admissible {
    std::vector<int> placements;
    /// G(π) of each admitted placement's corners (corners 0 and 1, the strut's ends, are 0 here):
    /// the arrival test reads them without a hash lookup per candidate.
    std::vector<std::array<double, 4>> fields;
    std::vector<std::pair<int, PruneReason>> excluded;
    std::array<long, kNumPruneReasons> excludedByReason{};  ///< `excluded` counted per reason
  };
  const Admissible& admissible(const GVec3& anchor, int strut, const GrowOptions& options);
  /// The verdict of admissible() on one placement, without building or caching the whole set
  /// (optFill's last level judges only the few placements that can close the fill); `fields`
  /// receives its corners' G(π) as Admissible::fields would (0 where it fails).
  PruneReason placementVerdict(const GVec3& anchor, int strut, int placement, const GrowOptions& options,
                               std::array<double, 4>& fields);

  /// The least cost of any panel that contains the directed edge anchor → anchor + strut vector
  /// and satisfies the boundary rule on its corners other than that edge's ends and on its
  /// samples (maxPanelDistance): the placements
  /// of `strut` anchored at `anchor`, without the tilt filter (which depends on the anchor a fill
  /// places the panel from). +infinity when there is none. The branch and bound of optFill sums
  /// these over the front edges a fill must still consume (docs/engine.md, "Exact fills").
  double edgeLowerBound(const GVec3& anchor, int strut, const GrowOptions& options);

  /// The boundary rule on the panel's finer grid (kPanelGridSamples steps per edge, the report's
  /// samples): every point within maxPanelGridDistance·b0 of S. The distance to S is 1-Lipschitz,
  /// so no grid point is farther than the cost samples' largest distance plus its distance to the
  /// nearest cost sample: the grid is projected only where that bound exceeds the limit (cached).
  /// Checked lazily, when the search is about to recurse into a panel (optfill.cpp).
  bool gridAdmissible(const GVec3& anchor, int strut, int placement, const GrowOptions& options);

  /// Whether calls may come from several threads (see the class comment). Set by optFill only.
  void setConcurrent(bool on) { concurrent_ = on; }

  /// Symmetry mode (symmetry.hpp): new corners must lie in the half x ≥ 0 of the lattice (off
  /// the mirror plane x = 0, except the chain that optFillWithNewStrut grows). Default false.
  void setHalfSpace(bool on) { halfSpace_ = on; }
  bool halfSpace() const { return halfSpace_; }

  long projections() const { return projections_; }
  long costEvaluations() const { return costEvaluations_; }

private:
  struct Key {
    GVec3 anchor;
    int code;
    bool operator==(const Key& o) const { return code == o.code && anchor == o.anchor; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const noexcept { return std::hash<GVec3>()(k.anchor) * 31 + (size_t)k.code; }
  };
  int filterSlice(const GrowOptions& opt);
  // The rule for a corner of a placement that would become a new node: in symmetry mode not on
  // the other half (Boundary), then nodeVerdict on its projection. admissible() and
  // edgeLowerBound() both filter with it.
  PruneReason cornerVerdict(const GVec3& p, const GrowOptions& opt);
  // admissible()'s filters on one placement: cornerVerdict on its corners off the strut, then the
  // tilt of its normal against nu (the normal at π(anchor)); the corners' fields when it passes.
  PruneReason anchorVerdict(const GVec3& anchor, const Placement& pl, const Eigen::Vector3d& nu, double cosTilt,
                            const GrowOptions& opt, std::array<double, 4>& fields);
  // Projects, in one batch, the corners off the strut of every placement of `strut` at `anchor`
  // (the corners admissible() and edgeLowerBound() judge), and `anchor` itself when asked.
  void prefetchPlacementCorners(const GVec3& anchor, const std::vector<Placement>& places, bool withAnchor);
  // A panel's cost samples are exact lattice combinations of its corners: with k samples per
  // edge and K = k², sample x has the key K·x = Σ w_i c_i (integer weights summing to K), so a
  // sample shared by several panels (an edge point) is projected once. The corners are lattice
  // nodes and use at(); `keys` holds the other samples.
  void sampleKeys(const GVec3& anchor, int strut, int placement, std::vector<GVec3>& keys) const;
  PanelFit fitFromSamples(const GVec3& anchor, int strut, int placement, const std::vector<GVec3>& keys);
  // The finer grid of gridAdmissible(): the keys G·x (G = kPanelGridSamples²) of a placement's
  // grid points that are not cost samples, and the largest distance of projected ones.
  void gridKeys(const GVec3& anchor, int strut, int placement, std::vector<GVec3>& keys) const;
  double gridDistance(const std::vector<GVec3>& keys);
  // The panel's energy terms of its corners (lattice nodes, projected with at()), as
  // fitFromSamples() adds them first.
  PanelEnergy cornerTerms(const GVec3& anchor, const Placement& pl);
  void projectSamples(const std::vector<GVec3>& keys);
  // The keys Σ w_i c_i of a placement's corners c_i under each weight row.
  static void weightedKeys(const GVec3& anchor, const Placement& pl, const std::vector<std::array<int, 4>>& weights,
                           std::vector<GVec3>& keys);
  SurfacePoint project(const Eigen::Vector3d& x) const;  // with the projection limit
  // Projects the keys (points key / scale) missing from `into` in parallel and stores them.
  void projectKeys(StableHashMap<GVec3, SurfacePoint, std::hash<GVec3>>& into, const std::vector<GVec3>& keys,
                   int scale);

  const SurfaceQuery& surface_;
  Transform transform_;
  double b0World_;
  double projectionLimit_;
  CostOptions costOptions_;
  StableHashMap<GVec3, SurfacePoint, std::hash<GVec3>> points_;
  StableHashMap<GVec3, SurfacePoint, std::hash<GVec3>> samples_;  // by key K·x
  std::vector<std::array<int, 4>> triWeights_, quadWeights_;
  int sampleScale_ = 1;  // K
  StableHashMap<GVec3, SurfacePoint, std::hash<GVec3>> grid_;     // by key G·x
  StableHashMap<Key, char, KeyHash> gridVerdicts_;                 // gridAdmissible() per slice and placed panel
  std::vector<std::array<int, 4>> gridTriWeights_, gridQuadWeights_;  // grid points off the cost grid
  const std::vector<std::vector<float>>* gaps_ = nullptr;          // [strut][placement], lattice length
  StableHashMap<Key, PanelFit, KeyHash> costs_;
  StableHashMap<Key, Admissible, KeyHash> admissible_;
  StableHashMap<Key, double, KeyHash> edgeBounds_;
  std::vector<std::array<double, 6>> filters_;  // filter parameters of each admissible_ slice
  long projections_ = 0, costEvaluations_ = 0;
  bool halfSpace_ = false;
  // Guards the maps and counters while concurrent_ (both kinds of map keep references to their
  // elements valid across inserts, so a returned reference stays usable after the lock).
  mutable std::shared_mutex mutex_;
  bool concurrent_ = false;
};

}  // namespace zome
