#pragma once
/// @file cost.hpp
/// Approximation energy of one panel w.r.t. S (paper §3.3):
///   Cost(p) = (1 − α)·E_close + α·E_orient over regular samples x_i of p,
///   E_close = Σ |π(x_i) − x_i|² / (N c²)  with c = b0 (world length),
///   E_orient = Σ |n_π(x_i) − n|² / (4N)  with n the panel's unit normal (its CCW winding),
/// and the pointy-angle penalty f(A) of §3.3.1 (1 on [90°, 270°], growing outside, f(55°) ≈ 1.2).
#include <vector>

#include <Eigen/Core>

#include "zome/surface_query.hpp"

namespace zome {

struct CostOptions {
  /// Weight of orientation vs closeness (range: parameter `alpha`). Default 0.3: the engine's default (GrowOptions::alpha
  /// reads it, so there is one); 0.5 and the paper's 2/3 were measured farther from S (docs/engine.md).
  double alpha = 0.3;
  /// Sample density: samples on a regular grid with this many steps per edge (range: parameter
  /// `costSamples`). Default 2, the
  /// engine's (GrowOptions::costSamples reads it).
  int samplesPerEdge = 2;
  /// Throws OptionsError naming the field; the ranges are those of the engine parameters `alpha` and
  /// `costSamples` (zome/parameters.hpp). validate() and panelCost() are compiled in zome_engine
  /// (src/engine/cost.cpp) for that reason; the rest of this header is zome_mesh's.
  void validate() const;
};

/// The §3.3 energy of one panel, accumulated sample by sample: the one definition that
/// panelCost() and the engine's cached costs (SurfaceCache, surface_cache.hpp) both use.
class PanelEnergy {
public:
  /// @param normal the panel's unit normal (CCW winding); b0World the normalisation c; alpha as CostOptions.
  PanelEnergy(const Eigen::Vector3d& normal, double b0World, double alpha)
      : n_(normal), b0_(b0World), alpha_(alpha) {}
  /// Sample x of the panel with its projection π(x) (point) and the normal there.
  void add(const Eigen::Vector3d& x, const Eigen::Vector3d& projected, const Eigen::Vector3d& surfaceNormal) {
    const double d2 = (projected - x).squaredNorm();
    close_ += d2;
    orient_ += (surfaceNormal - n_).squaredNorm();
    if (d2 > max2_) max2_ = d2;
    ++count_;
  }
  /// (1 − α)·E_close + α·E_orient over the samples added (0 for none).
  double value() const { return valueOver(count_); }
  /// value() as if `count` samples had been added, the ones not added contributing 0. With the
  /// first samples of a panel added in the order value() adds them, this is never above the
  /// panel's value() (IEEE sums of non-negative terms only grow): a lower bound, bit for bit.
  double valueOver(int count) const {
    if (count == 0) return 0;
    return (1.0 - alpha_) * (close_ / (count * b0_ * b0_)) + alpha_ * (orient_ / (4.0 * count));
  }
  /// The largest |π(x) − x| over the samples added (world length).
  double maxDistance() const;

private:
  Eigen::Vector3d n_;
  double b0_, alpha_;
  double close_ = 0, orient_ = 0, max2_ = 0;
  int count_ = 0;
};

/// Cost of a planar convex panel given by its world-space corners (CCW seen from its normal side).
/// The panel normal n is Newell's normal of the corner loop; one surface.project() per sample.
/// @param b0World world length of a b0 strut (the normalisation c).
/// @throws InputError for a degenerate panel or a corner count other than 3 or 4,
///         OptionsError for b0World <= 0 or invalid options.
double panelCost(const SurfaceQuery& surface, const std::vector<Eigen::Vector3d>& corners, double b0World,
                 const CostOptions& options = {});

/// Unit normal of the CCW corner loop (Newell's method: exact for planar polygons, symmetric in the
/// corners). @throws InputError for a degenerate loop (zero area or non-finite corners).
Eigen::Vector3d panelNormal(const std::vector<Eigen::Vector3d>& corners);
/// The same for the `count` corners at `corners`, without a vector (the engine's cached costs).
Eigen::Vector3d panelNormal(const Eigen::Vector3d* corners, int count);

/// The regular sample points of a panel (the same ones panelCost uses), k = samplesPerEdge:
/// a triangle gives the barycentric grid (i/k, j/k, 1 − i/k − j/k), i + j <= k, i.e. (k+1)(k+2)/2
/// points; a quad the bilinear grid of its corners, s, t in {0, 1/k, ..., 1}, i.e. (k+1)² points.
/// Both contain the corners and k − 1 points per edge and do not depend on which corner is listed
/// first or on the direction of the listing.
/// @throws InputError unless there are 3 or 4 corners; OptionsError if samplesPerEdge < 1.
std::vector<Eigen::Vector3d> panelSamples(const std::vector<Eigen::Vector3d>& corners, int samplesPerEdge);

/// Pointy-angle penalty f(A), A in degrees in [0, 360] (clamped): 1 on [90, 270], else
/// 1 + ((90 − A')/w)² with A' = min(A, 360 − A) and w = 35/√0.2 ≈ 78.26°, so f(55°) = f(305°) = 1.2,
/// f(0°) ≈ 2.32; C¹ at 90° and 270°. @throws NumericError for a non-finite angle.
double anglePenalty(double angleDeg);

}  // namespace zome
