#pragma once
/// @file optfill.hpp
/// The optimal segment filling of [Zimmer et al. 2014, §3.2.1, Algorithm 1] on the exact state Z.
///
/// A segment is a run of front nodes u0 … u(n+1) (Z on the left of u0 → u1 → …); the inner nodes
/// u1 … un must be covered. The fill is built left to right: each level attaches one panel of
/// Panels(s) outside Z on the active strut s = (x → u), the front strut that points to the first
/// uncovered inner node u; the panel contains the reversed strut (u → x). Its other corners are new
/// nodes, except for a tail that runs back along the front (… u(k+2) → u(k+1) → u): that is the
/// closure, and it covers u (and every inner node the tail passes). Any other coincidence with an
/// existing node is a topology change and is pruned. See docs/engine.md for the pruning rules.
///
/// SurfaceCache holds the projections of nodes and the costs of placed panels (a panel's cost
/// depends only on its anchor node, strut and placement), shared by all fills of a run.
#include <array>
#include <atomic>
#include <limits>
#include <shared_mutex>
#include <unordered_map>
#include <vector>

#include "zome/cost.hpp"
#include "zome/events.hpp"
#include "zome/front.hpp"
#include "zome/grow_options.hpp"
#include "zome/model.hpp"
#include "zome/surface_query.hpp"

namespace zome {

/// The boundary rule (docs/engine.md, "Where the surface ends") for one lattice point that would
/// become a node, given its projection: PruneReason::None if admissible; Boundary if π lies on ∂S
/// (the point is beside or past the rim) farther than rimOverhang·b0, or at all when
/// `rimAllowed` is false (the initial panel starts away from the rim); Distance if π lies inside
/// the rim farther than maxNodeDistance·b0. The one predicate of the rule: the fills, the
/// lower bounds of the search and the initial panels all call it.
PruneReason nodeVerdict(const SurfacePoint& sp, const GrowOptions& options, bool rimAllowed = true);

/// How a placed panel fits S: its §3.3 cost and the largest distance of its cost samples to S.
struct PanelFit {
  double cost = 0;
  double maxDistance = 0;  ///< world length
};

/// The boundary rule for a whole panel: every cost sample within maxPanelDistance·b0 of S.
bool panelAdmissible(const PanelFit& fit, const GrowOptions& options);

/// Projections of lattice points and costs of placed panels, cached for the whole run.
/// The prefetch* calls evaluate missing entries in parallel (OpenMP). While `setConcurrent(true)`
/// every call may come from several threads at once (the parallel search, optfill.cpp); the
/// values are functions of their keys, so the cache's content and its counters do not depend on
/// which thread asked first.
class SurfaceCache {
public:
  SurfaceCache(const SurfaceQuery& surface, const Transform& transform, double b0World, const CostOptions& cost);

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
  };
  const Admissible& admissible(const GVec3& anchor, int strut, const GrowOptions& options);

  /// The least cost of any panel that contains the directed edge anchor → anchor + strut vector
  /// and satisfies the boundary rule on its corners other than that edge's ends and on its
  /// samples (maxPanelDistance): the placements
  /// of `strut` anchored at `anchor`, without the tilt filter (which depends on the anchor a fill
  /// places the panel from). +infinity when there is none. The branch and bound of optFill sums
  /// these over the front edges a fill must still consume (docs/engine.md, "Exact fills").
  double edgeLowerBound(const GVec3& anchor, int strut, const GrowOptions& options);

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
  // A panel's cost samples are exact lattice combinations of its corners: with k samples per
  // edge and K = k², sample x has the key K·x = Σ w_i c_i (integer weights summing to K), so a
  // sample shared by several panels (an edge point) is projected once. The corners are lattice
  // nodes and use at(); `keys` holds the other samples.
  void sampleKeys(const GVec3& anchor, int strut, int placement, std::vector<GVec3>& keys) const;
  PanelFit fitFromSamples(const GVec3& anchor, int strut, int placement, const std::vector<GVec3>& keys);
  void projectSamples(const std::vector<GVec3>& keys);

  const SurfaceQuery& surface_;
  Transform transform_;
  double b0World_;
  CostOptions costOptions_;
  std::unordered_map<GVec3, SurfacePoint> points_;
  std::unordered_map<GVec3, SurfacePoint> samples_;  // by key K·x
  std::vector<std::array<int, 4>> triWeights_, quadWeights_;
  int sampleScale_ = 1;  // K
  std::unordered_map<Key, PanelFit, KeyHash> costs_;
  std::unordered_map<Key, Admissible, KeyHash> admissible_;
  std::unordered_map<Key, double, KeyHash> edgeBounds_;
  std::vector<std::array<double, 4>> filters_;  // filter parameters of each admissible_ slice
  long projections_ = 0, costEvaluations_ = 0;
  bool halfSpace_ = false;
  // Guards the maps and counters while concurrent_ (unordered_map keeps references to its
  // elements valid across inserts, so a returned reference stays usable after the lock).
  mutable std::shared_mutex mutex_;
  bool concurrent_ = false;
};

/// Front angle A(v) in degrees, [0, 360): the angle at v on the uncovered side between the front
/// struts v→prev and v→next, measured counter-clockwise about the surface normal at π(v), in the
/// tangent plane there. A > 180 means convex (the front bulges out).
double frontAngle(const Eigen::Vector3d& prev, const Eigen::Vector3d& v, const Eigen::Vector3d& next,
                  const Eigen::Vector3d& normal);

/// A convex polygon in 2D with 3 or 4 corners (the rest unused), in either winding.
using Footprint = std::array<Eigen::Vector2d, 4>;
/// Do the interiors of convex polygons a (na corners) and b (nb corners) overlap by more than
/// `margin` along every edge normal of both (separating axes)? Touching along an edge or at a
/// corner is not overlapping. Used for the single-sheet rule (PruneReason::Overlap).
bool footprintsOverlap(const Footprint& a, int na, const Footprint& b, int nb, double margin);

/// One panel of a fill, as it will be committed.
struct PlannedPanel {
  std::vector<GVec3> corners;  ///< CCW; corners[0] is the active strut's end node (the anchor)
  int panelClass = -1;
  int strut = -1;              ///< Strut::id() of the active strut reversed (edge 0 of the placement)
  int placement = -1;          ///< index into PanelTable::placements(strut)
  double cost = 0;
};

struct FillResult {
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();  ///< penalised: Σ cost · f(Amin) · f(Amax)
  double rawCost = 0;                                     ///< Σ cost
  std::vector<PlannedPanel> panels;
  long candidates = 0;                                    ///< candidates examined
  std::array<long, kNumPruneReasons> pruned{};
  /// Candidates counted in `pruned` (as cost or budget) without being examined one by one.
  std::array<long, kNumCutReasons> cuts{};
  /// Candidate ids (CandidateEvent::id) of the best fill's panels; only with a candidate observer.
  std::vector<long> winner;
  bool budgetExhausted = false;  ///< fillBudget reached: the result may not be the optimum
  bool branchingCut = false;     ///< maxBranching cut a level: the result may not be the optimum
};

/// Computes the optimal fill of `segment` (node ids u0 … u(n+1), n >= 1) of Z.
/// @param observer receives candidateTried and fillCompleted events when it wants them (may be
///   nullptr). The result is the same with and without an observer.
FillResult optFill(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache,
                   const GrowOptions& options, Observer* observer = nullptr, long step = 0);

/// The reference optFill must agree with (tests): every valid fill of at most maxDepth panels
/// enumerated without any bound, depth rule or maxBranching; the cheapest wins (the first in the
/// search order among equals). Exponential: fillBudget caps the candidates examined in full, and
/// a search that reaches it says so (budgetExhausted) and proves nothing.
FillResult optFillExhaustive(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache,
                             const GrowOptions& options, Observer* observer = nullptr);

/// Symmetry mode: the fill around a chain end e = segment[1] that also adds the new in-plane strut
/// e → newEnd (a free lattice point on the mirror plane). segment is (−1, e, next) when newEnd goes
/// before e in front order, (prev, e, −1) when it goes after; −1 stands for newEnd. The fill covers
/// e in the half-space (it stays on the front, between two chain struts). The caller checks the
/// strut itself against Z (free slot, no node or strut in the way).
FillResult optFillWithNewStrut(const FrontMesh& Z, const std::vector<int>& segment, const GVec3& newEnd,
                               SurfaceCache& cache, const GrowOptions& options, Observer* observer = nullptr,
                               long step = 0);

}  // namespace zome
