#pragma once
/// @file rationalize.hpp
/// The whole pipeline behind `zome rationalize`: choose the scale, prepare the surface (working
/// copy, projection, harmonic field from the start point), grow the Zome model, and measure it
/// against the ORIGINAL input. Returns the model and a JSON report.
#include <atomic>
#include <optional>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/events.hpp"
#include "zome/grow_options.hpp"
#include "zome/metrics.hpp"
#include "zome/model.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct RationalizeOptions {
  /// Approximate number of panels wanted (> 0), used when `scale` is 0: the world length of b0 is
  /// √area · (facesScale / faces)^(1 / facesExponent). Default 500 (when neither faces nor scale
  /// is given).
  double faces = 0;
  /// World length of b0 (> 0). 0 = derive it from `faces`. Setting both is an error.
  double scale = 0;
  /// The measured panel count law of the engine: faces ≈ facesScale · (√area / b0)^facesExponent.
  /// The model is one sheet over S (GrowOptions' overlap rule), so a panel covers a roughly fixed
  /// share of the surface: the exponent is 2 and a panel covers ≈ b0² / 1.36 ≈ 0.73 b0² of S.
  /// Fitted on the shared disks at 60..500 faces (docs/engine.md). Defaults 1.36 and 2.
  double facesScale = 1.36;
  double facesExponent = 2.0;
  /// Start at this vertex of the input (0-based), or ...
  std::optional<long> seedVertex;
  /// ... at the surface point closest to this world point; default: the harmonic centre.
  std::optional<Eigen::Vector3d> seedPoint;
  /// Engine parameters (alpha, maxDepth, threads, ...); b0World and start are filled in here.
  GrowOptions grow;
  /// Time limit (seconds, <= 0: none), step limit, cancel flag.
  RunLimits limits;
  /// Remesh a working copy where the input is coarse or irregular. Default true.
  bool allowRemesh = true;

  /// Throws OptionsError naming the field, the value and the allowed range.
  void validate() const;
};

struct RationalizeResult {
  ZomeModel model;
  GrowStats stats;
  ErrorMetrics metrics;
  double b0World = 0;
  /// faces, triangles, quads, quad:tri, struts per colour and length, %red/%blue/%yellow, fixes,
  /// time, parameters, error figures against the original input, stop reason.
  nlohmann::json report;
};

/// Runs the pipeline. A time limit or cancellation still returns a valid (partial) model.
/// @throws InputError if `input` is not a usable disk, OptionsError for bad options.
RationalizeResult rationalize(const TriMesh& input, const RationalizeOptions& options, Observer* observer = nullptr);

/// Sum of triangle areas of a mesh (world units²).
double meshArea(const TriMesh& mesh);

}  // namespace zome
