#pragma once
/// @file metrics.hpp
/// How well a Zome model approximates the ORIGINAL input surface (the figures of the report and
/// of `zome check --surface`). Distances are measured from the model to the surface, sampled on
/// the panels; coverage from the surface to the model. docs/surface.md gives the definitions.
#include <vector>

#include <nlohmann/json.hpp>

#include "zome/model.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct MetricsOptions {
  int samplesPerEdge = 4;        ///< panel sampling (panelSamples grid), 1..64. Default 4.
  double coverageRadius = 0.5;   ///< a surface point is covered within this distance of the model, units of b0. Default 0.5.
  /// Sample spacing on the surface for coverage, units of b0 (faces are subdivided until their
  /// longest edge is at most this). Default 1/8.
  double surfaceSpacing = 0.125;
  /// Cap on the number of surface samples (the spacing is widened to stay below it; every face
  /// keeps at least one sample). Default 200000.
  int maxSurfaceSamples = 200000;
  void validate() const;  ///< throws OptionsError naming the field
};

struct ErrorMetrics {
  /// Model → surface distance |x − π_S(x)| over samples x of the panels, area-weighted
  /// (each panel's samples share its area equally), in units of b0. Default 0.
  double meanDistance = 0, rmsDistance = 0, maxDistance = 0;
  /// Angle between a panel's normal (its CCW winding) and the surface normal at π_S(x) (vertex
  /// normals interpolated), area-weighted mean and maximum over the same samples, degrees.
  double meanNormalDeviationDeg = 0, maxNormalDeviationDeg = 0;
  /// Share of the ORIGINAL input's area within coverageRadius·b0 of the model, in [0, 1].
  double coverage = 0;
  double modelArea = 0;    ///< total panel area, world units²
  /// Panel area projected onto S (each sample's area × cos of its normal deviation), world units².
  double projectedArea = 0;
  /// Sheets of the model over the covered part of S: projectedArea / (coverage × surfaceArea).
  /// About 1 for a model that is one sheet over S; 2 where it lies over S twice (a model that
  /// grew over or under itself without intersecting). 0 for an empty model.
  double sheets = 0;
  double surfaceArea = 0;  ///< area of the original input, world units²
  int panelSamples = 0;    ///< samples taken on the panels
  int surfaceSamples = 0;  ///< samples taken on the surface (coverage)
  /// The figures as a JSON object; keys are the field names above.
  nlohmann::json toJson() const;
};

/// Error figures of `model` (panels in world coordinates via model.transform) against `original`.
/// Quads are split into two triangles for the coverage test. An empty model has coverage 0.
/// @param b0World world length of a b0 strut: model.transform.scale × Lattice::b0Length().
/// @throws InputError if a panel has other than 3 or 4 corners or refers to a missing node, or
///         the surface has no usable face; OptionsError for b0World <= 0 or invalid options.
ErrorMetrics measureModel(const ZomeModel& model, const TriMesh& original, double b0World,
                          const MetricsOptions& options = {});

/// World area of one panel (node indices of `model`; planar and convex: half the norm of its
/// fan's summed cross products), and of all of them (measureModel's modelArea, without a surface).
double panelArea(const ZomeModel& model, const std::vector<int>& panel);
double panelArea(const ZomeModel& model);

/// Distance (world units) from every vertex of `original` to the nearest point of the model's
/// panels (quads split in two triangles): the studio's distance-to-model colour map. Every entry
/// is +inf for a model without panels.
/// @throws InputError if a panel has other than 3 or 4 corners or refers to a missing node.
std::vector<double> surfaceToModelDistances(const TriMesh& original, const ZomeModel& model);

}  // namespace zome
