#pragma once
/// @file grow_options.hpp
/// Parameters of the growing engine (GrowOptions), limits of one run (RunLimits) and the counters
/// a run produces (GrowStats). One name and one default per parameter (the in-class initializers
/// below); the parameter table (parameters.hpp) adds each one's range, unit and help, and the CLI
/// flags, the GUI toolbox and script slots read that table. See docs/engine.md for the reasoning
/// behind each default.
#include <array>
#include <atomic>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/cost.hpp"
#include "zome/events.hpp"

namespace zome {

/// Why a run stopped.
enum class StopReason { Running, Done, TimeLimit, StepLimit, Cancelled };
/// "" (running), "done", "time limit", "step limit", "cancelled": the report's and observers' words.
const char* stopReasonName(StopReason r);

struct GrowOptions {
  /// World length of a b0 strut (centre to centre). Required (> 0); no default scale is guessed.
  double b0World = 0.0;
  /// World point where the first panel is placed (its corner 0 is the lattice origin). Default 0.
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  /// Global node orientation (proper rotation, lattice → world). Default identity (vZome's).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// Weight of orientation vs closeness energy in the panel cost, [0, 1]. Default 0.3: over 42
  /// one-try runs (14 rows, 3 orientations) the mean distance 0.113 → 0.100 b0 against 0.5, holes
  /// and coverage the same within the chaos, quad:tri 2.05 → 1.88 (docs/engine.md, "How the defaults were chosen").
  double alpha = CostOptions{}.alpha;
  /// Cost sample density (regular grid steps per panel edge, >= 1). Default 2 (6 samples per
  /// triangle, 9 per quad: enough to rank panels; the projections dominate the run time).
  int costSamples = CostOptions{}.samplesPerEdge;
  /// Maximal number of panels in one segment fill (recursion depth of OptFill), 1..8. Default 5.
  int maxDepth = 5;
  /// Valid candidate panels recursed into per level of a fill, the most promising first (>= 1): a
  /// safety net only. The search is an exact branch and bound (docs/engine.md, "Exact fills");
  /// a level has fewer than 500 candidates, so the default 1000 never cuts; a lower value trades
  /// the optimum for time (fills it cut are counted in GrowStats::branchingCut).
  int maxBranching = 1000;
  /// Candidate panels examined per fill before the search settles for the best fill found, >= 100.
  /// Default 60000: a safety net for the worst case, reached by few fills (counted in
  /// GrowStats::budgetExhausted; docs/engine.md has the figures).
  long fillBudget = 60000;
  /// Candidate panels examined per fill while no complete fill has been found, >= 100: past it
  /// the search gives up (a deadlock of kind "budget"). Default 15000: where a fill exists the
  /// search finds a first one within a few candidates (median 3, 99th percentile 1000-2700 on
  /// the shared disks); the fills that exhaust it are nearly all segments without any fill,
  /// whose full 60000 were a third of the growth time on the slowest rows (docs/engine.md,
  /// "Safety nets"). At most fillBudget.
  long firstFillBudget = 15000;
  /// A panel whose normal is tilted more than this (degrees) against the surface normal at the
  /// active node is not tried. (0, 180]. Default 75 (50 halves the cost evaluations but loses
  /// coverage on steep parts, e.g. 77 % instead of 100 % on three_peaks_disk at 60 faces).
  double maxTiltDeg = 75.0;
  /// The tilt bound where the model may not end: at an active node farther than
  /// kInteriorRimDistance (2 b0) from the rim along S, where a failed fill is a deadlock, not the
  /// model's end (docs/engine.md, "The tilt bound inside"). (0, 180]. Default 85: against 75
  /// everywhere, holes -18 % over 84 one-try runs and -24 % over 56 two-try runs; 85 everywhere
  /// lost more coverage.
  double maxTiltInteriorDeg = 85.0;
  /// Boundary rule: a new node is admissible only if its distance to S is at most this (in b0).
  /// Default 0.6 (0.75 leaves the model rougher, 0.5 and less leave more holes on rough S).
  double maxNodeDistance = 0.6;
  /// Boundary rule for whole panels: every cost sample of a panel (corners, edge points and the
  /// inner grid, costSamples per edge) must lie within this distance of S (in b0), so panels do
  /// not bridge concavities or overhang the rim far between admissible nodes. Default 0.6 (as
  /// for nodes): the report measures 4 samples per edge against the original input, up to
  /// 0.18 b0 more than the 2 per edge tested here (cow head at 500 faces: 0.88 with 0.7).
  double maxPanelDistance = 0.6;
  /// Boundary rule for whole panels on a finer grid: every point of a panel's grid with
  /// kPanelGridSamples (4) steps per edge, the report's samples, within this distance of S (in
  /// b0). The cost samples alone let a panel bridge a groove or a rim notch between them (the
  /// report's largest distance reached 0.80–0.83 b0 with the 0.6 of maxPanelDistance). Default 0.75.
  double maxPanelGridDistance = 0.75;
  /// Boundary rule: a new node whose projection lies on ∂S (beside or past the rim) is admissible
  /// only if it is within this distance of S (in b0), i.e. the model may overhang the rim by this
  /// much. 0 forbids any node past the rim. Default 0.35.
  double rimOverhang = 0.35;
  /// The one-sheet rule: seen along the surface normal, a new panel may lap over or under a
  /// neighbouring panel by at most this depth (in b0) before it counts as a second sheet. The
  /// paper has no such rule (its fills may grow "underneath" neighbours); a small lap lets two
  /// fronts that meet close the gap between them. Default 0.2 (0.02 until 2026-12-24; with 0.2
  /// the holes fell by 16 % over 84 one-try runs: docs/engine.md, "One sheet over S"). 0..1.
  double overlapMargin = 0.2;
  /// Deadlock repairs allowed in one run, >= 0. Default 40.
  int maxRepairs = 40;
  /// Largest deletion radius multiplier (× the longest strut) at one place, >= 1. Default 3.
  int maxRepairLevel = 3;
  /// Times a front node may fail to be filled before it is finished for good, >= 1. Default 4.
  int maxAttemptsPerNode = 4;
  /// Local improvement after the growth (the paper's §7.1 future work; docs/engine.md, "Local
  /// improvement"): rounds over the worst places (holes, then the costliest panels), each place
  /// peeled and regrown, the change kept only where the model gets better. 0..16, default 0 (off).
  int improveRounds = 0;
  /// Deletion radii tried at one place, 1×, 2×, … this many × the longest strut there (the first
  /// that makes the model better is kept), 1..4. Default 3 (as maxRepairLevel).
  int improveLevels = 3;
  /// The growth's last step (docs/engine.md, "Merging triangles"): two triangles that share a
  /// strut and together form a quad of P are one quad, where the quad passes the panel rules and
  /// costs no more than the two. Default true.
  bool mergeTriangles = true;
  /// Safety bound on the model size, >= 1. Default 200000 panels.
  int maxPanels = 200000;
  /// OpenMP threads for candidate evaluation; 0 = the OpenMP default. The result never depends on it.
  int threads = 0;
  /// Symmetry mode (symmetry.hpp, docs/symmetry.md): grow the half x ≥ 0 of the lattice only, the
  /// mirror plane x = 0 through the first node; `rotation` must map the lattice x axis onto the
  /// normal of Σ and `start` lie on Σ. The half is mirrored by mirrorHalfModel(). Default false.
  bool symmetric = false;
  /// Minimal seconds between progress events. Default 0.25.
  double progressInterval = 0.25;

  /// Throws OptionsError naming the field, its value and the allowed range (from the parameter table).
  void validate() const;
  /// b0World, start and every table parameter that changes the model (not threads, progressInterval).
  nlohmann::json toJson() const;
  /// Sets the numeric parameter named as in the parameter table (e.g. "maxNodeDistance") — the one
  /// entry point for `zome rationalize --set`, GUI fields and script slots. Throws OptionsError for
  /// an unknown name, a non-integer value of an integer field or a value out of range.
  void set(const std::string& name, double value);
  /// Names accepted by set(), in table order.
  static const std::vector<std::string>& settableNames();
};

/// When a run stops (each limit <= 0 / nullptr means "no limit").
struct RunLimits {
  double timeLimitSeconds = 0;               ///< wall clock limit of run()
  long maxSteps = 0;                         ///< grow steps (segment fills attempted)
  const std::atomic<bool>* cancel = nullptr; ///< set to true from anywhere (e.g. a SIGINT handler) to stop
};

/// Counters of a run (cumulative over step()/run() calls).
struct GrowStats {
  long steps = 0;                 ///< segments attempted
  long fills = 0;                 ///< fills committed (the initial panel counts as one)
  long candidates = 0;            ///< candidate panels examined
  std::array<long, kNumPruneReasons> pruned{};  ///< candidates pruned per reason
  long budgetExhausted = 0;       ///< fills whose search hit GrowOptions::fillBudget (maybe not optimal)
  long branchingCut = 0;          ///< fills whose search GrowOptions::maxBranching cut (maybe not optimal)
  int deadlocks = 0;              ///< segments without a valid fill away from the boundary
  std::array<int, kNumDeadlockKinds> deadlockKinds{};  ///< ... per DeadlockKind (they sum to deadlocks)
  int repairs = 0;                ///< deletions performed (the "fixes" of the paper's Table 1)
  int panelsRemoved = 0;          ///< panels deleted by repairs
  int finishedBoundary = 0;       ///< front nodes finished by the boundary rule
  int finishedInterior = 0;       ///< ... of which farther than kInteriorRimDistance (2 b0) from ∂S along S (holes)
  int finishedGivenUp = 0;        ///< front nodes given up after retries / exhausted repairs
  /// Front nodes of the grown model where it does not end (farther than kInteriorRimDistance from
  /// ∂S): the holes the model has, each node once. finishedInterior counts finishes, up to
  /// maxAttemptsPerNode per node and also of nodes a later fill covers. Set when the growth is done.
  int openHoles = 0;
  /// The local improvement (improveRounds > 0): places tried and changes kept, and the model's
  /// own figures before and after it (holes: front nodes where the model does not end; cost: the
  /// sum of the panels' §3.3 energies; largest cost-sample distance to S, in b0).
  struct Improvement {
    int attempts = 0;
    int kept = 0;
    int holesBefore = 0, holesAfter = 0;
    double costBefore = 0, costAfter = 0;
    double maxDistanceBefore = 0, maxDistanceAfter = 0;
    double seconds = 0;
    nlohmann::json toJson() const;
  } improvement;
  int trianglesMerged = 0;        ///< pairs of triangles made one quad when the growth was done (mergeTriangles;
                                  ///< in symmetry mode those of the half, so the model has twice as many)
  int trianglesMergedAcrossPlane = 0;  ///< symmetry mode: triangles made one quad with their mirror image
  long costEvaluations = 0;       ///< panel costs computed (cache misses)
  long projections = 0;           ///< node projections computed (cache misses)
  double seconds = 0;             ///< wall clock spent in step()
  StopReason stopReason = StopReason::Running;  ///< why run() stopped (Running while it runs or before)
  nlohmann::json toJson() const;
};

}  // namespace zome
