#pragma once
/// @file grower.hpp
/// The harmonic advancing-front growing engine [Zimmer et al. 2014, §3]: an initial panel at the
/// start point, then, in order of arrival time G(π(v)) of the front nodes, one optimal segment fill
/// per step (§3.2: purely convex node → its convex segment; convex node with a concave neighbour →
/// the most concave neighbour's concave segment; concave node → its concave segment, grown both
/// ways while the angle sum stays below 360°). Segments without a valid fill are finished at the
/// boundary of S, or repaired by deleting the panels around them (§3.6).
///
/// The grower only sees a SurfaceQuery (analytic surfaces in tests, zome::Surface in the pipeline).
/// Every step leaves a valid model: step(), run() and cancellation never expose a half-made fill.
/// The result is deterministic: the same surface and options give the same model, whatever the
/// number of threads.
#include <atomic>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "zome/events.hpp"
#include "zome/front.hpp"
#include "zome/grow_options.hpp"
#include "zome/model.hpp"
#include "zome/refused_struts.hpp"
#include "zome/surface_query.hpp"

namespace zome {

class SurfaceCache;
class StepLog;
struct StepRecord;
enum class StepKind : int;

/// One deadlock repair, as recorded for reports and the GUI.
struct RepairRecord {
  long step = 0;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  ///< world centre
  double radius = 0;                               ///< world radius
  int level = 1;                                   ///< multiplier of the longest strut
  int panelsRemoved = 0;
  DeadlockKind kind = DeadlockKind::Exhausted;     ///< why the fill it repairs failed
  /// {"step", "where", "radius", "level", "panelsRemoved", "kind"}: the model's and the report's record.
  nlohmann::json toJson() const;
};

class Grower {
public:
  /// @throws OptionsError if `options` is invalid. The surface must outlive the grower.
  Grower(const SurfaceQuery& surface, const GrowOptions& options, Observer* observer = nullptr);
  ~Grower();
  Grower(const Grower&) = delete;
  Grower& operator=(const Grower&) = delete;

  /// One step: the initial panel (first call), then one segment fill attempt (fill, finish at the
  /// boundary, or repair). Returns false when there is nothing left to grow.
  /// @throws InputError if no initial panel fits the surface at the start point.
  bool step();
  /// Steps until done or a limit is reached; GrowStats::stopReason tells which.
  void run(const RunLimits& limits = {});
  bool done() const { return done_; }

  /// The current model (live nodes in creation order, i.e. arrival order; live panels in
  /// creation order), with the lattice → world transform and the run's parameters in `extra`.
  ZomeModel model() const;
  const GrowStats& stats() const { return stats_; }
  const GrowOptions& options() const { return options_; }
  const Transform& transform() const { return transform_; }
  const std::vector<RepairRecord>& repairs() const { return repairs_; }
  /// Checkpoints (checkpoint.hpp): every later step() appends what it decided to `log` (may be
  /// null: no recording). The log must outlive the grower.
  void recordSteps(StepLog* log) { log_ = log; }
  /// Resume: makes one step() per record, on a grower that has not stepped yet, using each
  /// record's search outcome instead of searching, silently (no observer events). Afterwards the
  /// grower is where the run that wrote the log was. @throws InputError if a step does not match
  /// its record (another input, options or engine version).
  void replay(const std::vector<StepRecord>& steps);
  /// Several tries in parallel (Session): each step reads its thread count from `source` instead
  /// of GrowOptions::threads, so a try left alone takes the cores the finished ones freed. The
  /// result never depends on it. The source must outlive the growth; nullptr = options().threads.
  void followThreads(const std::atomic<int>* source) { threadSource_ = source; }
  /// Symmetry mode: the triangles of model() (panel indices) that the growth's merge makes one
  /// quad with their mirror image across the plane (mirrorHalfModel's `acrossPlane`).
  std::vector<int> mergedAcrossPlane() const;
  /// The exact working state (for viewers and tests; read only).
  const FrontMesh& state() const { return Z_; }
  /// Front angle A(v) in degrees of front node v (see frontAngle).
  double angle(int v);
  /// The segment (node ids u0 … u(n+1)) that the rules of §3.2 choose for popped front node v,
  /// its kind and the rule that chose it.
  std::vector<int> segmentFor(int v, SegmentKind* kind = nullptr, SegmentRule* rule = nullptr);

private:
  friend class SymmetricGrowth;   // symmetry mode (src/engine/symmetric_growth.cpp)
  friend class LocalImprovement;  // after the growth (src/engine/local_improvement.cpp)
  friend class TriangleMerge;     // the growth's last step (src/engine/triangle_merge.cpp)
  void placeInitialPanel();
  /// (strut id, placement index) of the placements anchored at the start point (the lattice
  /// origin) that pass a tilt bound given as its cosine.
  using InitialCandidates = std::function<std::vector<std::pair<int, int>>(double cosTilt)>;
  /// The score of a candidate (strut id, placement index, panel cost); the least is placed.
  using InitialScore = std::function<double(int strut, int placement, double cost)>;
  /// The initial panel, in the plain and in symmetry mode: under a tilt bound of 30°, else of
  /// maxTiltDeg, of the candidates whose corners other than the start pass the boundary rule away
  /// from the rim (nodeVerdict, rimAllowed false) and whose samples pass it (panelAdmissible),
  /// the one with the least score is committed (ties: the first listed). False if there is none.
  bool placeInitialFrom(const InitialCandidates& candidates, const InitialScore& score);
  void push(int v);
  int pop();
  void emitProgress(bool force);
  void finishNodes(const std::vector<int>& nodes, bool boundary);
  bool repair(const std::vector<int>& segment, DeadlockKind kind);
  /// The longest strut (lattice length) of the panels at `nodes` along their edges at those
  /// nodes: the scale of a deletion around them (0 if they have no panel).
  double longestStrutAt(const std::vector<int>& nodes) const;
  /// Is one of `inner` where the model may end: within kInteriorRimDistance · b0 of ∂S (or of
  /// the mirror plane in symmetry mode)?
  bool atModelEnd(const std::vector<int>& inner);
  /// Front nodes where the model does not end (the model's holes as it is): GrowStats::openHoles
  /// when the growth is done, and the local improvement's hole figure.
  int interiorFrontNodes();
  /// Cancelled or TimeLimit when `limits` or `observer` ask a run (begun at `t0`, now()'s clock)
  /// to stop, else Running: run()'s test, and the local improvement's while it silences observer_.
  static StopReason interruption(const RunLimits& limits, Observer* observer, double t0);
  const StepRecord* replayed(StepKind kind, int node);
  void logStep(StepKind kind, int node);

  const SurfaceQuery& surface_;
  GrowOptions options_;
  Observer* observer_;
  Transform transform_;
  std::unique_ptr<SurfaceCache> cache_;
  FrontMesh Z_;
  GrowStats stats_;
  std::vector<RepairRecord> repairs_;
  struct Tag {
    GVec3 where;
    int level;
  };
  std::vector<Tag> tags_;
  RefusedStruts refused_;  // the front edges of the repaired deadlocks: no refill builds them again
  struct Entry {
    double g;
    int node;
    long version;
    bool operator>(const Entry& o) const { return g != o.g ? g > o.g : node > o.node; }
  };
  std::vector<Entry> heap_;
  std::vector<long> version_;
  std::vector<char> finished_;
  std::vector<int> attempts_;
  bool started_ = false;
  bool done_ = false;
  bool improved_ = false;  // the local improvement ran (it runs once, when the growth is done)
  bool merged_ = false;    // the triangles were merged (once, after the improvement)
  std::vector<int> acrossPlane_;  // symmetry mode: panel ids of Z merged with their mirror image
  double lastProgress_ = -1;
  double runStart_ = 0;
  StepLog* log_ = nullptr;                           // checkpoint recording (not owned)
  const std::atomic<int>* threadSource_ = nullptr;   // followThreads() (not owned)
  const std::vector<StepRecord>* replay_ = nullptr;  // resume: the records being replayed
  size_t replayAt_ = 0;
};

}  // namespace zome
