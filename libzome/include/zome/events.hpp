#pragma once
/// @file events.hpp
/// What the growing engine reports while it works: an Observer with no-op virtuals. The CLI's
/// progress line, the GUI's live view, the step-through debugger and the deadlock inspector are
/// all observers; none of them re-implements engine logic. Every event carries exact lattice
/// coordinates (and node/panel ids of the engine's working state, stable for the whole run) so an
/// observer never needs to query the engine to draw what happened.
///
/// Candidate-level events (candidateTried) can number millions per run: they are delivered only
/// when wantsCandidates() returns true, so observers that do not ask pay nothing.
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
  Distance,      ///< a new node is farther than GrowOptions::maxNodeDistance from S (inside the rim)
};
const char* pruneReasonName(PruneReason r);  ///< "cost", "arrival", ...
constexpr int kNumPruneReasons = 12;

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
};

/// One candidate panel examined by OptFill (opt-in, see Observer::wantsCandidates).
struct CandidateEvent {
  long step = 0;
  int depth = 0;                    ///< recursion level (0 = first panel of the fill)
  int strut = -1;                   ///< Strut::id() of the active strut the panel is placed on
  int placement = -1;               ///< index into PanelTable::placements(strut)
  int corners = 0;                  ///< 3 or 4
  std::array<GVec3, 4> positions;   ///< lattice positions of the corners (CCW)
  double cost = 0;                  ///< panel cost (NaN when not evaluated)
  double fillCost = 0;              ///< cost of the partial fill including this panel
  PruneReason reason = PruneReason::None;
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

/// A segment without a valid fill where the surface continues (paper §3.6).
struct DeadlockEvent {
  long step = 0;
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
  std::vector<int> removedPanels;      ///< ids of the deleted panels
  std::vector<std::vector<GVec3>> removedCorners;  ///< their corners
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
};
/// Boundary finishes farther than this (in b0) from ∂S count as interior (GrowStats::finishedInterior).
constexpr double kInteriorRimDistance = 2.0;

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
  virtual void fillCommitted(const FillEvent&) {}
  virtual void deadlock(const DeadlockEvent&) {}
  virtual void repaired(const RepairEvent&) {}
  virtual void nodeFinished(const FinishedEvent&) {}
  virtual void progress(const ProgressEvent&) {}
  /// The run ended; `reason` is "done", "time limit", "step limit" or "cancelled".
  virtual void finished(const ProgressEvent&, const std::string& /*reason*/) {}
};

}  // namespace zome
