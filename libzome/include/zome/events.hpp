#pragma once
/// @file events.hpp
/// What the growing engine reports while it works: an Observer with no-op virtuals. The CLI's
/// progress line, the GUI's live view, the step-through debugger and the deadlock inspector are
/// all observers; none of them re-implements engine logic. Every event carries exact lattice
/// coordinates (and node/panel ids of the engine's working state, stable for the whole run) so an
/// observer never needs to query the engine to draw what happened.
///
/// Candidate-level events (candidateTried, fillCompleted) can number millions per run: they are
/// delivered only when wantsCandidates() returns true, so observers that do not ask pay nothing.
/// Per step the order is: segmentChosen, candidateTried/fillCompleted…, fillSearched, then
/// fillCommitted, or deadlock + repaired / repairRefused, and nodeFinished for finished nodes.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zome/gvec.hpp"
#include "zome/model.hpp"

namespace zome {

/// Kind of front segment being filled (paper §3.2).
enum class SegmentKind { Convex, Concave };
const char* segmentKindName(SegmentKind k);  ///< "convex", "concave"

/// Which rule of §3.2 chose the segment for the popped node v.
enum class SegmentRule {
  Convex,               ///< v and both neighbours convex: the convex segment (prev, v, next)
  ConvexBesideConcave,  ///< v convex beside a concave neighbour: that neighbour's concave segment
  Concave,              ///< v concave: its concave segment, grown both ways while Σ A < 360°
};
const char* segmentRuleName(SegmentRule r);  ///< "convex", "convex-beside-concave", "concave"

/// Why a candidate panel was not extended into a fill.
enum class PruneReason {
  None,          ///< not pruned: the candidate was accepted (recursed into / completed a fill)
  Cost,          ///< partial cost already at least the best complete fill
  Arrival,       ///< a new node's arrival time G is not later than the segment's minimum
  Orientation,   ///< the panel is tilted beyond GrowOptions::maxTiltDeg against the surface
  Intersection,  ///< overlaps a panel of the model or of the fill (exact test)
  Slot,          ///< a new strut would share a node slot with another strut
  Strut,         ///< a new strut passes through a node, or a new node lies inside a strut
  Topology,      ///< a new node coincides with an existing one (not the allowed closure), or an edge repeats
  Boundary,      ///< a new node lies beside or past the rim ∂S farther than GrowOptions::rimOverhang
  Budget,        ///< the search budget of the fill was exhausted
  Overlap,       ///< seen along the surface normal, lies over or under a nearby panel (a second sheet)
  Distance,      ///< a new node (or a panel sample) is farther from S than the boundary rule allows
  Bound,         ///< the lower bound of every fill through it (its cost plus the cheapest completion) reaches the best fill
  Repeat,        ///< a new strut rebuilds a front edge of a fill that deadlocked and was repaired (refused_struts.hpp)
};
const char* pruneReasonName(PruneReason r);  ///< "cost", "arrival", ...
constexpr int kNumPruneReasons = 14;

/// A growth is about to place its first panel (sent by zome::Growth, before any other event), so
/// an observer can set up its view: scale, lattice → world map, where the model starts.
struct StartEvent {
  int tryIndex = 0;        ///< the try this observer sees (0 unless told otherwise)
  int tries = 1;           ///< how many tries the run grows (the others in the background)
  double b0World = 0;      ///< world length of a b0 strut
  Transform transform;     ///< lattice → world of this try (node 0 of the first panel is its origin)
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< world start point (on the surface)
  long seedVertex = -1;    ///< seed vertex of the ORIGINAL input mesh, or -1 (a point or the harmonic centre)
};

/// A front segment chosen for filling: front nodes u0 … u(n+1); u1 … un are to be covered.
struct SegmentEvent {
  long step = 0;                 ///< index of the grow step (0-based)
  int poppedNode = -1;           ///< node taken from the priority queue
  SegmentKind kind = SegmentKind::Convex;
  std::vector<int> nodes;        ///< node ids u0 … u(n+1) in front order
  std::vector<GVec3> positions;  ///< their exact lattice positions
  std::vector<double> angles;    ///< front angle A (degrees) of each node
  std::vector<double> g;         ///< harmonic field G(π(node)) of each node
  SegmentRule rule = SegmentRule::Convex;
};

/// What a pruned candidate collided with (slot, strut, topology, overlap, intersection prunes).
struct Collision {
  enum class Kind { None, Panel, Node, Strut };
  Kind kind = Kind::None;
  /// Panel: {panel id, -1}; node: {node id, -1}; strut: its two node ids. -1 stands for an
  /// element of the fill being built (not yet in the model).
  std::array<int, 2> ids{{-1, -1}};
  std::vector<GVec3> corners;  ///< the panel's corners, the node, or the strut's two ends
  long candidate = -1;         ///< for an element of the fill being built: the candidate that placed it
};
const char* collisionKindName(Collision::Kind k);  ///< "none", "panel", "node", "strut"

/// One candidate panel examined by OptFill (opt-in, see Observer::wantsCandidates).
struct CandidateEvent {
  long step = 0;
  long id = 0;                      ///< unique within the fill, in search order (0, 1, ...)
  long parent = -1;                 ///< id of the accepted candidate one level up (-1 at depth 0)
  int depth = 0;                    ///< recursion level (0 = first panel of the fill)
  int strut = -1;                   ///< Strut::id() of the active strut the panel is placed on
  int placement = -1;               ///< index into PanelTable::placements(strut)
  int corners = 0;                  ///< 3 or 4
  std::array<GVec3, 4> positions;   ///< lattice positions of the corners (CCW)
  double cost = 0;                  ///< panel cost (NaN when not evaluated)
  double fillCost = 0;              ///< cost of the partial fill including this panel
  PruneReason reason = PruneReason::None;
  Collision collidedWith;           ///< for slot/strut/topology/overlap/intersection prunes
};

/// A complete fill reached by the search (opt-in with the candidates).
struct CompletedFillEvent {
  long step = 0;
  std::vector<long> candidates;  ///< ids of its panels' candidates, depth 0 first
  double rawCost = 0;            ///< Σ panel cost
  double minAngle = 0, maxAngle = 0;  ///< smallest / largest front angle of the new chain (degrees)
  double penalty = 1;            ///< f(A_min) · f(A_max), the pointy-angle penalty
  double cost = 0;               ///< rawCost · penalty
  bool newBest = false;          ///< cheaper than every complete fill before it
};

/// Why candidates of a fill were counted without being examined one by one ("cut groups").
enum class CutReason {
  Cost,       ///< the rest of a level once the (sorted) cost bound was reached
  Branching,  ///< the rest of a level after maxBranching valid candidates (GrowStats: "budget")
  Budget,     ///< the search budget (fillBudget) was exhausted
  Bound,      ///< the rest of a level once the (sorted) lower bound reached the best fill
};
const char* cutReasonName(CutReason r);  ///< "cost", "branching", "budget", "bound"
constexpr int kNumCutReasons = 4;

/// The search of one segment ended (every step, before fillCommitted / deadlock).
struct SearchEvent {
  long step = 0;
  bool found = false;
  double cost = 0, rawCost = 0;              ///< of the best fill (when found)
  long candidates = 0;                       ///< candidates examined
  std::array<long, kNumPruneReasons> pruned{};  ///< as added to GrowStats::pruned
  std::array<long, kNumCutReasons> cuts{};   ///< counted in `pruned` but not reported one by one
  std::vector<long> winner;                  ///< candidate ids of the best fill (opt-in with the candidates)
  bool budgetExhausted = false;
};

/// A fill was committed to the model.
struct FillEvent {
  long step = 0;
  std::vector<int> panels;                    ///< ids of the new panels
  std::vector<std::vector<GVec3>> corners;    ///< their corners (CCW, lattice)
  std::vector<int> newNodes;                  ///< ids of the nodes created
  std::vector<int> coveredNodes;              ///< segment nodes that left the front
  double cost = 0;                            ///< penalised cost of the fill
  long candidates = 0;                        ///< candidate panels examined
  bool initial = false;                       ///< the initial panel
};

/// Why a segment has no valid fill (docs/engine.md, "What the failed fills are"): nothing can
/// start it (every panel on the active strut is refused: the anchor's filters, or the parts of the
/// model around it), the whole depth-limited search found no fill, or the search reached its
/// safety budget (GrowOptions::fillBudget) first.
enum class DeadlockKind { NoFirstPanel, Exhausted, Budget };
const char* deadlockKindName(DeadlockKind k);  ///< "no first panel", "exhausted", "budget"
constexpr int kNumDeadlockKinds = 3;

/// A segment without a valid fill where the surface continues (paper §3.6).
struct DeadlockEvent {
  long step = 0;
  DeadlockKind kind = DeadlockKind::Exhausted;
  std::vector<int> segment;            ///< node ids u0 … u(n+1)
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< world position (centroid of the segment)
  std::array<long, kNumPruneReasons> pruned{};      ///< candidates pruned per reason
};

/// Panels deleted around a deadlock to let the growth re-fill the gap (paper §3.6).
struct RepairEvent {
  long step = 0;
  int repair = 0;                      ///< 1-based number of this repair in the run
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< world centre
  double radius = 0;                   ///< world radius of the deletion
  int level = 1;                       ///< radius multiplier (1×, 2×, … the longest strut)
  DeadlockKind kind = DeadlockKind::Exhausted;  ///< why the fill it repairs failed
  std::vector<int> removedPanels;      ///< ids of the deleted panels
  std::vector<std::vector<GVec3>> removedCorners;  ///< their corners
  std::vector<int> reopened;           ///< front nodes put back into the queue
  std::vector<GVec3> reopenedPositions;
};

/// A deadlock whose repair was refused (the segment's nodes are then given up).
struct RepairRefusedEvent {
  long step = 0;
  std::vector<int> segment;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< world centre of the segment
  int level = 1;                       ///< the level the repair would have had
  std::string reason;                  ///< "repair limit", "level limit" or "nothing to remove"
};

/// The growth's last step (GrowOptions::mergeTriangles): pairs of triangles that share a strut
/// and together form a quad of P, each replaced by that quad. One event for all of them.
struct MergeEvent {
  long step = 0;                                   ///< the steps of the growth (the merge follows the last)
  std::vector<std::array<int, 2>> removedPanels;   ///< ids of each pair's two triangles
  std::vector<std::vector<GVec3>> removedCorners;  ///< their corners, two triangles per pair (CCW, lattice)
  std::vector<int> panels;                         ///< ids of the quads, one per pair
  std::vector<std::vector<GVec3>> corners;         ///< their corners (CCW, lattice)
};

/// A front node that cannot be advanced further (the boundary rule or exhausted retries).
struct FinishedEvent {
  long step = 0;
  int node = -1;
  GVec3 position;
  bool boundary = true;  ///< true: stopped by the boundary rule; false: given up after retries/repairs
  /// Distance from π(node) to ∂S along S, world units (+inf if the surface does not know it).
  /// Boundary finishes farther than kInteriorRimDistance · b0 inside are holes, not the rim.
  double rimDistance = 0;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< world position of the node
  /// A hole left in the model: given up, or stopped farther than kInteriorRimDistance · b0 from ∂S.
  bool interior = false;
};
/// Boundary finishes farther than this (in b0) from ∂S count as interior (GrowStats::finishedInterior).
constexpr double kInteriorRimDistance = 2.0;

/// Symmetry mode (symmetry.hpp): the mirror plane and the chain of symmetry nodes of the half
/// model, after the first panel and after every change of the chain.
struct SymmetryEvent {
  long step = 0;
  Eigen::Vector3d planePoint = Eigen::Vector3d::Zero();   ///< world point of Σ (the lattice origin)
  Eigen::Vector3d planeNormal = Eigen::Vector3d::UnitX(); ///< world unit normal of Σ (the half grows on its side)
  std::vector<int> chain;          ///< node ids of the chain, in front order
  std::vector<GVec3> positions;    ///< their exact lattice positions (x = 0)
};

/// Periodic progress (at most every GrowOptions::progressInterval seconds, and at the end).
struct ProgressEvent {
  long step = 0;
  int faces = 0;
  int frontSize = 0;
  int queueSize = 0;
  int fixes = 0;
  double elapsed = 0;  ///< seconds since the run started
};

class Observer {
public:
  virtual ~Observer() = default;
  /// Return true to receive candidateTried (expensive; default false).
  virtual bool wantsCandidates() const { return false; }
  /// Polled at consistent states; returning true stops the run there (the model stays valid).
  virtual bool cancelRequested() { return false; }

  virtual void started(const StartEvent&) {}
  virtual void segmentChosen(const SegmentEvent&) {}
  virtual void candidateTried(const CandidateEvent&) {}
  /// A complete fill reached by the search (only with wantsCandidates()).
  virtual void fillCompleted(const CompletedFillEvent&) {}
  /// The search of the step's segment ended (every step).
  virtual void fillSearched(const SearchEvent&) {}
  virtual void fillCommitted(const FillEvent&) {}
  virtual void deadlock(const DeadlockEvent&) {}
  virtual void repaired(const RepairEvent&) {}
  virtual void repairRefused(const RepairRefusedEvent&) {}
  virtual void trianglesMerged(const MergeEvent&) {}
  virtual void nodeFinished(const FinishedEvent&) {}
  virtual void symmetryChain(const SymmetryEvent&) {}
  virtual void progress(const ProgressEvent&) {}
  /// The run ended; `reason` is "done", "time limit", "step limit" or "cancelled".
  virtual void finished(const ProgressEvent&, const std::string& /*reason*/) {}
};

}  // namespace zome
