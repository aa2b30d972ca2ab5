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
/// The projections and panel costs the search reads come from a SurfaceCache (surface_cache.hpp),
/// the boundary rule from boundary_rule.hpp.
#include <array>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "zome/events.hpp"
#include "zome/gvec.hpp"

namespace zome {

class FrontMesh;
class RefusedStruts;
class SurfaceCache;
struct GrowOptions;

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
  long examined = 0;  ///< candidates examined in full (what fillBudget and firstFillBudget count)
  std::array<long, kNumPruneReasons> pruned{};
  /// Candidates counted in `pruned` (as cost or budget) without being examined one by one.
  std::array<long, kNumCutReasons> cuts{};
  /// Candidate ids (CandidateEvent::id) of the best fill's panels; only with a candidate observer.
  std::vector<long> winner;
  bool budgetExhausted = false;  ///< fillBudget reached: the result may not be the optimum
  bool noFirstPanel = false;     ///< not found, and no first-level candidate was valid
  bool branchingCut = false;     ///< maxBranching cut a level: the result may not be the optimum
};

/// Computes the optimal fill of `segment` (node ids u0 … u(n+1), n >= 1) of Z.
/// @param observer receives candidateTried and fillCompleted events when it wants them (may be
///   nullptr). The result is the same with and without an observer.
/// @param refused struts no new strut of the fill may be (PruneReason::Repeat); nullptr: none.
FillResult optFill(const FrontMesh& Z, const std::vector<int>& segment, SurfaceCache& cache,
                   const GrowOptions& options, Observer* observer = nullptr, long step = 0,
                   const RefusedStruts* refused = nullptr);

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
                               long step = 0, const RefusedStruts* refused = nullptr);

}  // namespace zome
