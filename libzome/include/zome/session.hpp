#pragma once
/// @file session.hpp
/// Preparing and driving a run, shared by the CLI (through rationalize()) and the studio.
///
/// A Session is made once per input surface and scale: it resolves the scale request (faces,
/// scale, real height or width) to b0, prepares the Surface (working copy, projection tree) and
/// the harmonic field of the seed. Choosing another seed recomputes only the field, never the
/// surface. Session::start() returns a Growth: the engine run, driven by step()/run()/finish(),
/// with a snapshot of the growing model that another thread may read at any time.
///
/// Threads: a Session and its Growths are driven from one thread (any one); snapshot(),
/// cancel() and the Session's read-only queries may be called from others. With tries > 1 the
/// observed try grows in the driving thread and the others in background threads.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/events.hpp"
#include "zome/grow_options.hpp"
#include "zome/model.hpp"
#include "zome/rationalize.hpp"
#include "zome/trimesh.hpp"

namespace zome {

class Grower;
class Surface;
class Growth;
struct PreparedInput;

/// The vertex of `mesh` nearest `p` (lowest index on ties), -1 for a non-finite point or an empty mesh.
long nearestVertex(const TriMesh& mesh, const Eigen::Vector3d& p);

/// The working surface's edge length, in b0, wherever a growth's surface is prepared (the
/// session and the faces calibration). b0/3 instead of b0/4 grew the 42 one-try benchmark runs
/// 20 % faster, with the goal counts of 84 runs within what chance moves them; b0/2.5 gave 17 %
/// more holes and fewer rows without any (docs/engine.md, "Speed", "A coarser working surface").
constexpr double kWorkingEdgePerB0 = 1.0 / 3;

/// How the start of the growth is chosen.
enum class SeedKind { Centre, Vertex, Point };

class Session {
public:
  /// Prepares `input` (copied) at the scale `options` asks for (faces | scale | heightMetres |
  /// widthMetres, facesScale, facesExponent, facesSmoothness, facesCalibration, allowRemesh, and
  /// grow.maxPanels for the size check; with faces also the engine parameters of the calibration
  /// growth),
  /// seeded as it says (seedVertex | seedPoint | the harmonic centre).
  /// An input that is not a disk (MeshReport::isDisk) is first repaired as `zome rationalize`
  /// repairs a file (prepareInput, zome/prepare_input.hpp, default repair options): holes filled,
  /// a closed surface cut open, ...; the surface, the scale, the metrics and the holes left open
  /// then refer to the repaired mesh, seeds and field() still to the ORIGINAL input.
  /// @throws InputError for an unusable surface, OptionsError for bad options or a scale that
  ///         would need more than grow.maxPanels panels.
  explicit Session(const TriMesh& input, const RationalizeOptions& options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const TriMesh& input() const;     ///< the ORIGINAL input (seed indices and field() refer to it)
  /// The repairs made to an input that was not a disk (steps, filled holes), nullptr for a disk.
  const PreparedInput* repairs() const;
  const Surface& surface() const;   ///< the prepared surface, the same object for every seed
  double b0World() const;           ///< world length of b0 at the requested scale
  /// How `faces` chose b0 (the law and its calibration growth), nullptr for another scale request
  /// or facesCalibration 0.
  const FacesCalibration* facesCalibration() const;
  double area() const;              ///< area of the input, world units²
  /// ∫|H| dA / √area of the surface grown on (totalMeanCurvature): 2.5 for a hemisphere.
  double surfaceCurvature() const;
  /// The panel count law's share of its count for that shape (RationalizeOptions::facesSmoothness),
  /// which `faces` chose b0 with; 1 where the law applies as fitted.
  double facesLawShare() const;
  double prepareSeconds() const;    ///< wall clock spent preparing the surface
  /// The options this session was prepared with (its scale fields are authoritative).
  const RationalizeOptions& options() const;
  /// True when `o` asks for the same scale and surface preparation as this session (with faces and
  /// a calibration: also the same engine parameters, which the calibration grew with).
  bool sameScale(const RationalizeOptions& o) const;

  /// Seed at vertex `i` of the ORIGINAL input (the index `zome rationalize --seed-vertex` takes),
  /// at the surface point nearest `p`, or at the harmonic centre (the default). Each recomputes
  /// the harmonic field only. @throws OptionsError for a bad index or point, or while a growth of
  /// this session is unfinished.
  void setSeedVertex(long i);
  void setSeedPoint(const Eigen::Vector3d& p);
  void setSeedCentre();
  SeedKind seedKind() const;
  long seedVertex() const;                          ///< -1 unless seeded at a vertex
  std::optional<Eigen::Vector3d> seedPoint() const; ///< set when seeded at a point
  /// World point where the first panel is placed: the seed projected onto S.
  Eigen::Vector3d startPoint() const;
  /// The harmonic centre (a working-mesh vertex position) and the ORIGINAL vertex nearest it.
  Eigen::Vector3d harmonicCentre() const;
  long harmonicCentreVertex() const;
  /// The ORIGINAL vertex nearest `p` (for a click on the surface), -1 for a non-finite point.
  long nearestVertex(const Eigen::Vector3d& p) const;
  /// G of the current seed at every ORIGINAL vertex (G at its projection on the working copy),
  /// 0 at the seed, 1 on the rim.
  std::vector<double> field() const;

  /// A prepared, empty growth from the current seed with the engine parameters, tries and limits
  /// of `options` (its scale fields must equal this session's, its seed fields are ignored). The
  /// observer (may be null) sees the started event now and then try 0. `liveSnapshot` false skips
  /// the snapshot copies (the CLI's path). The session must outlive the growth.
  /// @throws OptionsError for bad options or a scale other than this session's.
  std::unique_ptr<Growth> start(const RationalizeOptions& options, Observer* observer = nullptr,
                                bool liveSnapshot = true);

  /// `faces` only (faces_correction.hpp): the session of the next growth when the growths so far
  /// (this session's last, with `options`) miss N by more than options.facesTolerance — the same
  /// input, options and seed, its surface prepared at nextFacesB0() — or nullptr when none is
  /// due. The caller grows it with facesCorrectionOptions() and adds the run to `sofar`, which
  /// says which model to keep (rationalize() and the studio do).
  std::unique_ptr<Session> facesCorrection(const FacesCorrection& sofar, const RationalizeOptions& options) const;

  struct Impl;

private:
  Session(const Session& first, double b0);  // facesCorrection()
  std::unique_ptr<Impl> impl_;
};

/// What another thread may read of a growing model.
struct GrowthSnapshot {
  ZomeModel model;      ///< the observed try's model as of the last refresh (valid, checkModel-clean)
  GrowStats stats;      ///< its counters then
  std::vector<GVec3> front;  ///< the front loop's nodes in front order (lattice; model.transform maps them)
  long version = 0;     ///< increases with every refresh
  bool done = false;    ///< the observed try has nothing left to grow
  /// How far the observed try has got, for a progress bar: the model's panel area over the input's
  /// area (a model covers its surface with one sheet, so this ends near 1; never above 1).
  double progress = 0;
};

class Growth {
public:
  ~Growth();  ///< cancels and joins background tries
  Growth(const Growth&) = delete;
  Growth& operator=(const Growth&) = delete;

  /// One step of the observed try (the initial panel, then one segment fill attempt). Returns
  /// false when it has nothing left to grow (or it failed while other tries remain).
  /// @throws InputError if no panel fits at the start (with tries == 1).
  bool step();
  /// Up to n steps; returns how many were made.
  long step(long n);
  /// Grows the observed try until done or a limit (or cancel()) stops it; stats().stopReason says which.
  void run(const RunLimits& limits = {});
  /// Grows the observed try to its end under the options' limits (unless a run already stopped
  /// on a time limit or a cancel), waits for the other tries, keeps the best (bestTry: the
  /// score, with a count on target first) and builds the report. Idempotent. @throws the first
  /// error if every try failed.
  const RationalizeResult& finish();
  bool done() const;            ///< the observed try has nothing left to grow (or failed)
  bool finished() const;        ///< finish() has run
  void cancel();                ///< thread-safe: stops run()/finish() and the background tries at their next step
  /// Thread-safe: run() and finish() wait between two steps of the observed try until resume()
  /// or cancel() (the background tries go on; paused time counts towards a time limit).
  void pause();
  void resume();
  bool paused() const;
  /// Thread-safe: while paused, let n more steps of the observed try through (the studio's Step).
  void allowSteps(long n);

  /// Thread-safe copy of the observed try's model, refreshed after committed fills and repairs
  /// (at most every snapshotInterval seconds while growing) and at the end of every call.
  GrowthSnapshot snapshot() const;
  long snapshotVersion() const;  ///< thread-safe, cheap
  double snapshotInterval = 0.02;

  /// The observed try (driving thread only).
  const Grower& grower() const;
  const GrowStats& stats() const;
  const StartEvent& startEvent() const;
  int tries() const;
  /// After finish(): the try that won (0 = the observed one), the result and its report (the
  /// JSON `zome rationalize --report` writes, metrics against the ORIGINAL input).
  int chosenTry() const;
  const RationalizeResult& result() const;
  const nlohmann::json& report() const;
  /// After finish(): writes the record of a faces correction into the result (the studio keeps
  /// the growth whose model FacesCorrection::kept names, as rationalize() does).
  void addFacesCorrection(const FacesCorrection& c);

  struct Impl;

private:
  friend class Session;
  explicit Growth(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace zome
