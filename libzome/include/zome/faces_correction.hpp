#pragma once
/// @file faces_correction.hpp
/// `--faces N`: a second growth when the grown model's count misses N by more than
/// `facesTolerance` (docs/engine.md, "Panel count").
///
/// The count is not a smooth function of b0 (one fill decides whether the front passes a
/// feature), and no estimate made before or early in the growth brings every surface within
/// ±10 % (the law and the calibration growth scatter by ±12 % and more). The grown model's own
/// count does: b0 · (faces / N)^(1 / facesExponent) is grown once more and the model whose count
/// is closer to N is kept (the first on a tie or when the second did not finish). The second
/// model is the one `--scale b0` grows at the corrected b0; both are deterministic, so the
/// choice does not depend on `--threads`.
#include <optional>

#include <nlohmann/json.hpp>

namespace zome {

struct RationalizeOptions;
struct RationalizeResult;

/// The second growth's checkpoint is the first's file name with this appended.
constexpr const char* kSecondGrowthCheckpointSuffix = ".growth1";

/// How the second growth went (the report's and the model file's "facesCorrection").
struct FacesCorrection {
  double targetFaces = 0;  ///< N
  double tolerance = 0;    ///< RationalizeOptions::facesTolerance
  double firstB0 = 0;      ///< b0 of the first growth (world units)
  long firstFaces = 0;     ///< its panels
  double b0 = 0;           ///< the corrected b0 of the second growth
  long faces = 0;          ///< its panels
  bool secondFinished = false;  ///< the second growth grew to its end (no time limit or cancel stopped it)
  int kept = 0;            ///< 0: the first model, 1: the second
  double firstSeconds = 0, secondSeconds = 0;  ///< wall clock of each whole run (report only)
  /// The figures above; the seconds only when `withTime` (model files carry no timings).
  nlohmann::json toJson(bool withTime) const;
};

/// The b0 to grow again with, or nothing when no second growth is due: the scale was not chosen by
/// `faces`, facesTolerance is 0, the count is within it, the run stopped before its end (time
/// limit, step limit, cancel). `first` is the finished run at `b0`.
std::optional<double> facesCorrectionB0(const RationalizeOptions& options, const RationalizeResult& first, double b0);

/// The options of the second growth, at the corrected b0 `b0` (the second session's): those of
/// the first, with what is left of a time limit and a checkpoint of its own (the first's path +
/// kSecondGrowthCheckpointSuffix, its identity naming b0; a resume continues that file when it
/// exists). Nothing when the time limit is already spent.
std::optional<RationalizeOptions> facesCorrectionOptions(const RationalizeOptions& options,
                                                         const RationalizeResult& first, double b0);

/// Which of the two runs to keep, and the record of both.
FacesCorrection chooseFacesCorrection(const RationalizeOptions& options, const RationalizeResult& first,
                                      const RationalizeResult& second);

/// Writes the record into a result: `facesCorrection`, the report (and its "seconds": the two
/// runs together) and the model's extra.
void addFacesCorrection(RationalizeResult& result, const FacesCorrection& c);

}  // namespace zome
