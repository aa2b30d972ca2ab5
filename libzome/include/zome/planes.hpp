#pragma once
/// @file planes.hpp
/// The 121 Zome planes: every plane spanned by two non-parallel slot directions of a node.
/// Planes are classified into 6 types by the number and colours of the slot axes they contain
/// (numbering as in [Zimmer et al. 2014], Fig. 2):
///   type 1: normal to a blue axis   (2 blue, 2 yellow, 2 red axes in-plane)  15 planes
///   type 2: normal to a red axis    (5 blue axes)                             6 planes
///   type 3: normal to a yellow axis (3 blue axes)                            10 planes
///   type 4: normal to no direction  (1 blue, 1 yellow axis)                  30 planes
///   type 5: normal to no direction  (1 blue, 2 yellow axes)                  30 planes
///   type 6: normal to no direction  (1 blue, 1 red axis)                     30 planes
/// Types 4 and 6 hold only two axes, hence no triangle (only parallelograms).
/// The set is built once (PlaneSet::instance()), immutable and safe to share between threads.
#include <array>
#include <vector>

#include "zome/gvec.hpp"
#include "zome/lattice.hpp"

namespace zome {

constexpr int kNumPlaneTypes = 6;
constexpr int kNumPlanes = 121;

/// One Zome plane through the origin.
struct Plane {
  int index = -1;               ///< 0..120, ordered by type, then by canonical normal
  int type = 0;                 ///< 1..6, see the file comment
  GVec3 normal;                 ///< exact and reduced: integer content and powers of φ divided
                                ///< out (smallest coefficients), first non-zero coordinate
                                ///< positive; e.g. (1,0,0) for the plane x = 0
  std::vector<int> directions;  ///< the slot indices lying in the plane (both signs), ascending
  int blueAxes = 0, yellowAxes = 0, redAxes = 0;  ///< in-plane axes per colour
  int normalDirection = -1;     ///< a slot parallel to the normal (types 1-3; pointing like
                                ///< `normal`), -1 for types 4-6
};

class PlaneSet {
public:
  /// The process-wide plane set (built on first use, thread-safe).
  static const PlaneSet& instance();

  const std::vector<Plane>& planes() const { return planes_; }
  const Plane& plane(int i) const { return planes_[i]; }
  /// The plane containing directions d0 and d1 (slot indices), -1 if they are parallel.
  int planeOf(int d0, int d1) const { return pairPlane_[d0][d1]; }
  /// The plane whose normal is parallel to n (either sign, any non-zero scale); -1 if none.
  int planeOfNormal(const GVec3& n) const;
  /// The plane containing the non-parallel exact vectors u and v; -1 if parallel or not a Zome plane.
  int planeOfVectors(const GVec3& u, const GVec3& v) const;
  /// Number of planes of type 1..6 (element i is type i+1): {15, 6, 10, 30, 30, 30}.
  std::array<int, kNumPlaneTypes> countsPerType() const;
  /// Turn from slot d0 to slot d1 about the normal of their plane planeOf(d0, d1):
  /// sign of (v0 × v1) · normal, i.e. +1 counter-clockwise, -1 clockwise, 0 if parallel. Exact.
  int turn(int d0, int d1) const { return turn_[d0][d1]; }
  /// True if slot d lies in plane p.
  bool contains(int p, int d) const { return inPlane_[p][d]; }

private:
  PlaneSet();
  std::vector<Plane> planes_;
  std::array<std::array<int, kNumDirections>, kNumDirections> pairPlane_{};
  std::array<std::array<int8_t, kNumDirections>, kNumDirections> turn_{};
  std::vector<std::array<bool, kNumDirections>> inPlane_;
};

}  // namespace zome
