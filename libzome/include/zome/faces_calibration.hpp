#pragma once
/// @file faces_calibration.hpp
/// `--faces N`: b0 from the panel count law, corrected for the surface at hand by growing the
/// first part of the model (docs/engine.md, "Panel count").
///
/// The law faces ≈ facesScale · (√area / b0)^facesExponent is fitted over several surfaces; one
/// surface may need 25 % fewer or more panels than it says (smooth parts take large quads). The
/// calibration grows, at the law's b0 and from the harmonic centre, the first
/// ⌈facesCalibration · N⌉ panels (at least kMinCalibrationPanels) under kCalibrationOrientations
/// orientations in parallel, estimates the whole model's count from their mean panel area, and
/// scales b0 by (estimatedFaces / N)^(1 / facesExponent). The growths are deterministic (any
/// thread count gives the same figures), so `--faces N` grows the same model as `--scale b0` with
/// the b0 it reports.
#include <atomic>
#include <vector>

#include <nlohmann/json.hpp>

#include "zome/grow_options.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct RationalizeOptions;

/// Fewest panels a calibration growth grows (fewer give a noisy mean panel area).
constexpr long kMinCalibrationPanels = 40;
/// Calibration growths, under the node orientations of tries 0, 1, ... (tryRotation), in
/// parallel (one after the other with grow.threads 1): the count of one orientation at one b0
/// scatters by ±10 % and more (chaotic growth); the mean of two is steadier.
constexpr int kCalibrationOrientations = 2;
/// Panel area of a whole model per surface area, as measured on the shared disks (docs/engine.md,
/// "Panel count"): coverage below 1 and tilted panels (sheets) roughly cancel; the factor also
/// absorbs that the first panels, near the harmonic centre, are a little larger than the average.
constexpr double kModelAreaPerSurfaceArea = 0.98;

/// One calibration growth (one orientation).
struct FacesCalibrationGrowth {
  long panels = 0;            ///< panels grown
  double panelArea = 0;       ///< their total area (world units²)
  double estimatedFaces = 0;  ///< panels of a whole model at lawB0, from their mean area (0: no panel fitted)
  bool wholeSurface = false;  ///< it grew the whole model (N small): estimatedFaces is its count
};

struct FacesCalibration {
  double targetFaces = 0;     ///< N
  double share = 0;           ///< RationalizeOptions::facesCalibration: each growth grows ⌈share · N⌉ panels (at least 40)
  double lawB0 = 0;           ///< b0 of the law alone (world units): the one the calibration grows at
  double b0 = 0;              ///< the corrected b0 (world units): the one the run grows with
  std::vector<FacesCalibrationGrowth> growths;  ///< one per orientation
  double estimatedFaces = 0;  ///< geometric mean of the growths' estimates
  double seconds = 0;         ///< wall clock of the calibration (surface preparation and growths)
  /// The figures above; `seconds` only when `withTime` (model files carry no timings).
  nlohmann::json toJson(bool withTime) const;
};

/// Grows the calibration on `mesh` (a disk, area `area`) at `lawB0` with the engine parameters of
/// `options.grow` (threads included; no symmetry, start at the harmonic centre) and returns the
/// corrected b0. Stops early, keeping lawB0, if `cancel` becomes true or no panel fits.
FacesCalibration calibrateFaces(const TriMesh& mesh, double area, const RationalizeOptions& options, double lawB0,
                                const std::atomic<bool>* cancel = nullptr);

}  // namespace zome
