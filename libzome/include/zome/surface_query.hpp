#pragma once
/// @file surface_query.hpp
/// What the growing engine asks of the freeform surface S: the closest-point projection π with the
/// normal and the arrival-time field G there. An interface, so that the engine can be tested on
/// analytic surfaces and the CGAL-backed Surface stays in its own translation units.
#include <limits>

#include <Eigen/Core>

namespace zome {

/// π(x) and what lives there. All positions in WORLD coordinates.
struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< π(x), the closest point of S
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< unit normal of S at π(x) (interpolated)
  double field = 0.0;     ///< G(π(x)): harmonic arrival time, 0 at the start, 1 on ∂S
  double distance = 0.0;  ///< |x − π(x)|
  bool onBoundary = false;///< π(x) lies on ∂S: x is beside or past the rim, not over S
  /// Distance from π(x) to ∂S measured along S (world units; shortest edge paths on a mesh, so a
  /// slight over-estimate). +inf when the surface does not know it.
  double rimDistance = std::numeric_limits<double>::infinity();
  int face = -1;          ///< face of S holding π(x) (-1 for analytic surfaces)
  /// Set only by projectWithin(): x lies farther than its limit from S, and nothing else here is
  /// S's. `point` is then a point at that distance from x (so every distance rule below the
  /// limit refuses x), `distance` its distance, and the rest keeps the defaults above.
  bool far = false;
};

class SurfaceQuery {
public:
  virtual ~SurfaceQuery() = default;
  /// Closest point of S to x. Must be safe to call from several threads at once.
  virtual SurfacePoint project(const Eigen::Vector3d& x) const = 0;
  /// π(x) where x lies within `limit` of S; farther, a surface may stop the search early and
  /// return a point marked `far` instead. The engine asks only whether such points are close
  /// enough (most corners of the placements it judges point away from S, and proving that no
  /// triangle is near costs a mesh far less than finding the nearest). By default: project(x).
  virtual SurfacePoint projectWithin(const Eigen::Vector3d& x, double limit) const {
    (void)limit;
    return project(x);
  }
};

}  // namespace zome
