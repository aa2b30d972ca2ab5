#pragma once
/// @file faces_correction.hpp
/// `--faces N`: more growths when the grown model's count misses N by more than
/// `facesTolerance` (docs/engine.md, "Panel count").
///
/// The count is not a smooth function of b0 (one fill decides whether the front passes a
/// feature), and no estimate made before or early in the growth brings every surface within
/// ±10 % (the law and the calibration growth scatter by ±12 % and more). The grown model's own
/// count does: the model is grown again at a corrected b0, at most kMaxFacesGrowths growths in
/// all, until a count is within the tolerance, and the model whose count is closest to N is kept
/// (the earlier on a tie; never one that did not finish). The later growths are one try under the
/// orientation that won the first (its count is what was measured); of the first growth's tries,
/// one on target is preferred (bestTry, rationalize.hpp). Each model is the one `--scale b0
/// --tries 1 --orientation K` grows, K its orientation; all are deterministic, so the choice
/// does not depend on `--threads`.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace zome {

struct RationalizeOptions;
struct RationalizeResult;

/// At most this many growths in all (the first and two corrections). The second misses too on
/// one benchmark row (the cow head at 500 faces, one try: 442, then 575); a third, aimed by the
/// two counts, lands it (537).
constexpr int kMaxFacesGrowths = 3;

/// The checkpoint of growth k >= 1 is the first's file name with this appended (".growth1", …).
std::string facesGrowthCheckpointSuffix(int k);

/// One growth of a faces correction.
struct FacesGrowth {
  double b0 = 0;          ///< world units
  long faces = 0;         ///< its panels
  bool finished = false;  ///< grew to its end (no time limit, step limit or cancel stopped it)
  long steps = 0;         ///< fills attempted by its winning try (GrowStats::steps)
  double seconds = 0;     ///< wall clock of the whole run (report only)
  std::string error;      ///< why it could not grow at all (e.g. no panel fits at its start); empty: it grew
};

/// How the growths went (the report's and the model file's "facesCorrection").
struct FacesCorrection {
  double targetFaces = 0;  ///< N
  double tolerance = 0;    ///< RationalizeOptions::facesTolerance
  std::vector<FacesGrowth> growths;  ///< in the order grown; [0] is the first
  /// The node orientation (RationalizeOptions::orientation) of the first growth's winning try:
  /// the later growths grow it alone, since its count is what the correction measures.
  int orientation = 0;
  int kept = 0;            ///< index into growths of the model kept

  const FacesGrowth& first() const { return growths.front(); }
  const FacesGrowth& last() const { return growths.back(); }
  /// A growth was stopped before its end (time limit, step limit, cancel): the run is resumable
  /// (the CLI exits 5). A growth that could not grow at all is no stop.
  bool stopped() const;
  /// Adds the run of the next growth; returns true when its model is now the one kept.
  bool add(const RationalizeResult& next);
  /// Adds a growth at `b0` that could not grow (`what`: its one-line error). It is never kept: the
  /// whole models before it stay (a larger b0 may leave no panel room at the start of a narrow
  /// surface, where the first growth had some).
  void addFailure(double b0, const std::string& what);
  /// The growths in one line, as the CLI's "faces:" line and the studio's figures line give them:
  /// "442 faces of 500 at first (-11.6 %, b0 0.02031), grown again at b0 0.019: 575 faces
  /// (+15.0 %), then at b0 0.01968: 537 faces (+7.4 %); kept the third".
  std::string summary() const;
  /// The figures above; the seconds only when `withTime` (model files carry no timings). The
  /// keys of the first two growths (firstB0, firstFaces, b0, faces, secondFinished) stay as they
  /// were before the third growth; "growths" lists them all, "kept" names one ("first", …).
  nlohmann::json toJson(bool withTime) const;
};

/// True when a model of `faces` panels is on target: the scale is chosen by `faces` (N), the
/// tolerance is on, and |faces − N| <= facesTolerance · N. A growth with such a model is not
/// grown again, and of the tries of one growth those on target are preferred (session.hpp).
bool facesWithinTolerance(const RationalizeOptions& options, long faces);

/// The record of a run's first growth (`first`, a run with `options`).
FacesCorrection startFacesCorrection(const RationalizeOptions& options, const RationalizeResult& first);

/// The b0 to grow again with, or nothing when no further growth is due: the scale was not chosen
/// by `faces`, facesTolerance is 0, the kept count is within it, the last growth stopped before
/// its end (time limit, step limit, cancel), or kMaxFacesGrowths growths were made. After one
/// growth: b0 · (faces / N)^(1 / facesExponent). After two: along the line through both counts in
/// log b0 / log faces, its slope held within [1, 4] (measured local slopes: 1.1 to 4; a steeper
/// or rising line is chaos, not a trend). One step changes b0 by at most a factor 2 either way
/// (a count far off is a growth stopped at a feature, not a wrong scale).
std::optional<double> nextFacesB0(const RationalizeOptions& options, const FacesCorrection& sofar);

/// The options of the next growth, at b0 `b0` (its session's): those of the first, one try under
/// the first growth's winning orientation (sofar.orientation), with what is
/// left of a time limit and a checkpoint of its own (the first's path +
/// facesGrowthCheckpointSuffix(k), its identity naming b0; a resume continues that file when it
/// exists). Nothing when the time limit is already spent.
std::optional<RationalizeOptions> facesCorrectionOptions(const RationalizeOptions& options,
                                                         const FacesCorrection& sofar, double b0);

/// A run that writes a checkpoint FILE afresh (no resume) removes FILE.growth1, … left by an
/// earlier run: they cannot be this run's, and a later resume would continue them.
void removeStaleGrowthCheckpoints(const RationalizeOptions& options);

/// Writes the record into a result: `facesCorrection`, the report (and its "seconds": all runs
/// together) and the model's extra.
void addFacesCorrection(RationalizeResult& result, const FacesCorrection& c);

}  // namespace zome
