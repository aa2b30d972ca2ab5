#pragma once
/// @file rationalize.hpp
/// The whole pipeline behind `zome rationalize`: choose the scale, prepare the surface (working
/// copy, projection, harmonic field from the start point), grow the Zome model, and measure it
/// against the ORIGINAL input. Returns the model and a JSON report.
#include <atomic>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/checkpoint.hpp"
#include "zome/events.hpp"
#include "zome/faces_calibration.hpp"
#include "zome/faces_correction.hpp"
#include "zome/grow_options.hpp"
#include "zome/metrics.hpp"
#include "zome/model.hpp"
#include "zome/symmetry.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct RationalizeOptions {
  /// Approximate number of panels wanted (> 0), used when `scale` is 0: the world length of b0 is
  /// the law's √area · (facesScale / faces)^(1 / facesExponent), corrected by a calibration growth
  /// (facesCalibration). Default 500 (when neither faces nor scale is given).
  double faces = 0;
  /// World length of b0 (> 0). 0 = derive it from `faces`. Setting both is an error.
  double scale = 0;
  /// Real height (world Y extent of the input) of the built model in metres, > 0; 0 = not given.
  /// Sets b0 through the real b0 strut length (io::b0WorldForPhysicalSize).
  double heightMetres = 0;
  /// Real width (world X extent of the input) in metres, > 0; 0 = not given. At most one of faces,
  /// scale, heightMetres and widthMetres may be given.
  double widthMetres = 0;
  /// The measured panel count law of the engine: faces ≈ facesScale · (√area / b0)^facesExponent.
  /// The model is one sheet over S (the overlap rule), so the exponent is close to 2; it is a
  /// little less because the search finds larger quads where there is room (finer scales).
  /// Fitted on the shared disks at 200, 500 and 1500 faces with the default options (21 runs,
  /// counts within −17 % … +28 %, docs/engine.md). Defaults 1.9 and 1.85.
  double facesScale = 1.9;
  double facesExponent = 1.85;
  /// The law's shape term: on a smooth surface (M = ∫|H| dA / √area below 8; a hemisphere has
  /// 2.5) whose panels bend little (the mean |H| times the law's b0 below 0.2) the fills find
  /// larger quads, so the law expects 1 − facesSmoothness · ln(8 / M) of its count (at least
  /// half). 0 = off. 0..1, default 0.15 (docs/engine.md, "Panel count").
  double facesSmoothness = 0.15;
  /// `faces` only: share of the wanted panels grown first, at the law's b0 under two orientations
  /// in parallel, to correct b0 for this surface (faces_calibration.hpp; at least 40 panels).
  /// 0 = the law alone. 0..0.5, default 0: measured, 0.2 brings the 500-face rows closer but the
  /// 1500-face rows no closer, for about +28 % CPU (docs/engine.md, "Panel count").
  double facesCalibration = 0;
  /// `faces` only: when the grown model's count misses N by more than this share, grow again at a
  /// corrected b0 (first b0 · (faces / N)^(1 / facesExponent); at most 3 growths in all) and keep
  /// the model whose count is closest (faces_correction.hpp). 0 = off. 0..1, default 0.1: the
  /// issue's ±10 %.
  double facesTolerance = 0.1;
  /// Start at this vertex of the input (0-based), or ...
  std::optional<long> seedVertex;
  /// ... at the surface point closest to this world point; default: the harmonic centre.
  std::optional<Eigen::Vector3d> seedPoint;
  /// Engine parameters (alpha, maxDepth, threads, ...); b0World and start are filled in here.
  GrowOptions grow;
  /// Time limit (seconds, <= 0: none), step limit, cancel flag.
  RunLimits limits;
  /// Independent growths under different global node orientations (tryRotation), run in
  /// parallel; the best by bestTry() is returned. 1..16. Default 2 (what `zome rationalize`
  /// does: a second orientation often recovers what the first lost, on the second core). With
  /// more than one, the observer sees try 0 only (live views grow one try).
  int tries = 2;
  /// Node orientation of try 0: try k grows under tryRotation(orientation + k). 0..1000, default
  /// 0. The faces correction grows the orientation that won the first growth alone (its count
  /// is what the correction measures; two orientations at one b0 differ by up to 30 %).
  int orientation = 0;
  /// Observer of background try k >= 1 (asked once per try before it starts, from the try's
  /// thread; may return nullptr). Try 0 is observed by the run's own observer. A trace per try
  /// this way lets the caller keep the one of the try returned (RationalizeResult::chosenTry).
  std::function<Observer*(int k)> tryObserver;
  /// rationalize() only: called (from its thread) with the options of each further growth of a
  /// faces correction before it starts (one try: facesCorrectionOptions); returns the observer of
  /// that growth, so that a caller can keep a trace per growth (the CLI does). Not set: the run's
  /// observer sees every growth.
  std::function<Observer*(const RationalizeOptions& growth)> onFacesCorrection;
  /// Remesh a working copy where the input is coarse or irregular. Default true.
  bool allowRemesh = true;
  /// Symmetry mode (docs/symmetry.md): an exactly mirror-symmetric model about a given or fitted
  /// plane. The start is the point of S ∩ Σ closest to the harmonic centre (or to the seed); the
  /// tries differ in the rotation about Σ's normal. Default off.
  SymmetryOptions symmetry;
  /// Long runs (checkpoint.hpp, docs/robustness.md): save the growth state to a file, or continue
  /// from one to the same model as an uninterrupted run. Default: neither.
  CheckpointOptions checkpoint;
  /// Holes of the input that were filled for growing: per hole, the face indices of its patch in
  /// `input` (PreparedSurface's FilledHole::patch). After growing, the holes larger than a panel
  /// are left open where the model stays valid (open_holes.hpp; not in the symmetry mode), and the
  /// error is measured against the input without their patches. Default: none.
  std::vector<std::vector<int>> filledHoles;

  /// Throws OptionsError naming the field, the value and the allowed range (parameters.hpp).
  void validate() const;
  /// Is b0 chosen by the panel count (no scale, height or width given)?
  bool scaleFromFaces() const { return !(scale > 0 || heightMetres > 0 || widthMetres > 0); }
  /// The panel count asked for: `faces`, or 500 when it is not given.
  double targetFaces() const { return faces > 0 ? faces : 500.0; }
  /// The run-level parameters as written in reports and model files (beside grow.toJson()): the
  /// table's run parameters marked inJson, the seed and the real size when given.
  nlohmann::json toJson() const;
};

struct RationalizeResult {
  ZomeModel model;
  GrowStats stats;
  ErrorMetrics metrics;
  double b0World = 0;
  /// `faces` with facesCalibration > 0: how b0 was chosen (also the report's "facesCalibration").
  std::optional<FacesCalibration> facesCalibration;
  /// `faces` with a count outside facesTolerance: the growths made (also the report's "facesCorrection").
  std::optional<FacesCorrection> facesCorrection;
  int chosenTry = 0;  ///< the try whose model this is (0 = the observed one)
  /// faces, triangles, quads, quad:tri, struts per colour and length, %red/%blue/%yellow, fixes,
  /// time, parameters, error figures against the original input, stop reason.
  nlohmann::json report;
};

/// Runs the pipeline: a Session (session.hpp) prepared from `input` and `options`, one growth run
/// to the end, as `zome rationalize` does; with `faces`, further growths at a corrected b0 while the
/// count misses by more than facesTolerance (faces_correction.hpp; the observer sees each start
/// anew). A time limit or cancellation still returns a valid (partial) model.
/// @throws InputError if `input` is not a usable disk, OptionsError for bad options.
RationalizeResult rationalize(const TriMesh& input, const RationalizeOptions& options, Observer* observer = nullptr);

/// Rotation of try k (applied before GrowOptions::rotation): identity for k = 0.
Eigen::Matrix3d tryRotation(int k);
/// How a try is ranked: coverage − 0.25 · mean distance (in b0) − 0.05 · the share of its nodes
/// finished in the interior (holes: GrowStats::finishedInterior over the model's nodes).
double tryScore(const ErrorMetrics& metrics, double interiorShare = 0);

/// What the tries of one growth are chosen by.
struct TryRank {
  bool grown = true;      ///< false: the try failed (no panel fits at its start); never chosen
  bool onTarget = false;  ///< its count is within the faces tolerance (facesWithinTolerance)
  double score = 0;       ///< tryScore
};
/// Of a try on target, how much lower its score may be than the best try's (half a percent of
/// coverage, or 0.02 b0 of mean distance) and still be kept over it. Measured over the 56
/// two-try runs of the benchmark: the 10 tries on target kept over a better score were within
/// 0.004 of it; the next (lion head at 1500 faces) was 0.008 below, with 0.6 % less coverage.
constexpr double kOnTargetScoreSlack = 0.005;
/// The try to keep, or -1 when none grew: the best-scored of the tries on target whose score is
/// within kOnTargetScoreSlack of the best score, else the best-scored try (the earlier on a tie).
/// A try that misses the count is grown again at another b0, and the count, chaotic in b0, may
/// miss again; a try that covers visibly less is not worth the count. Without `faces` (or with
/// tolerance 0) no try is on target and the score alone decides.
int bestTry(const std::vector<TryRank>& tries);

}  // namespace zome
