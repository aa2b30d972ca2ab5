#pragma once
/// @file physical.hpp
/// Real-world size of a Zome model built from Zometool parts: lengths with units, the physical
/// ball-centre to ball-centre length of every strut, a model's real dimensions, and the world
/// length b0 must have for a surface to come out at a requested physical size.
///
/// Source of the constants (see docs/export.md): vZome's Exporter3d gives the ball's diameter
/// across opposite blue holes as 1.7673 cm (0.6958 in: nominal 0.700 in times 0.994 moulding
/// shrinkage) for a vZome ball of "blue diameter" 2 lattice units. So one lattice unit is
/// 8.8365 mm and b0 = 2φ² lattice units = 46.27 mm; every other strut follows by the exact
/// lattice ratios (b1 = φ·b0, b2 = φ²·b0, y0 = (√3/2)·b0, r0 = (√(2+φ)/2)·b0, ...).
///
/// Axis convention: the physical model stands the way the surface stands in its world frame:
/// width = world X extent, height = world Y extent, depth = world Z extent (the node centres'
/// bounding box after the model's rotation; the world scale does not matter for real size).
#include <array>
#include <string>

#include <Eigen/Core>

#include "zome/lattice.hpp"
#include "zome/model.hpp"

namespace zome::io {

/// Diameter of a Zometool ball across opposite blue holes, in millimetres (vZome: 1.7673 cm).
constexpr double kBallBlueDiameterMm = 17.673;
/// The same ball in lattice units (vZome's VZOME_BLUE_DIAMETER).
constexpr double kBallBlueDiameterLattice = 2.0;
/// Millimetres per lattice unit of a model built from real parts (8.8365 mm).
constexpr double kMmPerLatticeUnit = kBallBlueDiameterMm / kBallBlueDiameterLattice;

/// Ball-centre to ball-centre length of b0 in millimetres: 2φ² · 8.8365 mm ≈ 46.27 mm.
double b0Millimetres();
/// Ball-centre to ball-centre length of a strut kind (B0..R2) in millimetres.
double strutMillimetres(StrutKind kind);

/// Parses a length with a unit: "1.4m", "140cm", "1400mm", "55in" (also "55 in", "2.5e-1m").
/// @return the length in metres (> 0).
/// @throws zome::OptionsError naming `what` and the value on a missing/unknown unit, a malformed
///         number, or a value that is not positive and finite.
double parseLengthMetres(const std::string& text, const std::string& what = "length");

/// Formats millimetres for people: "463 mm", "1.42 m" (three significant digits, mm below 1 m).
std::string formatMillimetres(double mm);

/// Real dimensions of a model built from Zometool parts.
struct PhysicalSize {
  double b0Mm = 0;                 ///< ball-centre to ball-centre length of b0, mm
  Eigen::Vector3d minMm{0, 0, 0};  ///< bounding box of the ball centres, mm, world axes
  Eigen::Vector3d maxMm{0, 0, 0};
  double widthMm() const { return maxMm.x() - minMm.x(); }   ///< world X extent
  double heightMm() const { return maxMm.y() - minMm.y(); }  ///< world Y extent
  double depthMm() const { return maxMm.z() - minMm.z(); }   ///< world Z extent
};

/// Bounding box of the node centres in millimetres, in the model's world orientation
/// (rotation applied, scale and translation ignored). An empty model gives a zero box.
PhysicalSize physicalSize(const ZomeModel& model);

/// The axis a real size is given along (the axis convention above).
enum class SizeAxis { Width, Height };

/// The factor by which every part length of `size` must be multiplied so that the model measures
/// `targetMetres` along `axis` when built from parts cut to those lengths (1 = Zometool's parts).
/// @throws zome::OptionsError if the target is not positive and finite, or the model has no
///         extent along the axis (e.g. a flat model asked for its height along its normal).
double partsScaleForSize(const PhysicalSize& size, SizeAxis axis, double targetMetres);

/// The world length b0 must have so that a surface whose extent (along the chosen axis, in
/// world units) is `surfaceExtentWorld` becomes `targetMetres` long when built from real parts:
/// surfaceExtentWorld · b0(m) / targetMetres.
/// @throws zome::OptionsError if either argument is not positive and finite.
double b0WorldForPhysicalSize(double surfaceExtentWorld, double targetMetres);

}  // namespace zome::io
