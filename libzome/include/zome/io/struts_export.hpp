#pragma once
/// @file struts_export.hpp
/// The physical model as solids, for rendering or 3D printing: every ball a small
/// rhombicosidodecahedron (the Zometool ball: 30 rectangular blue holes, 20 triangular yellow,
/// 12 pentagonal red, face centres along the 62 slot directions), every strut a prism between
/// the two balls' holes with the hole's cross-section (blue rectangular, yellow triangular, red
/// pentagonal), in real proportions (sizes and their sources in docs/export.md).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zome/lattice.hpp"
#include "zome/model.hpp"

namespace zome::io {

/// Units of the solid model.
enum class SolidUnits {
  World,        ///< the model's world frame (overlays the panel mesh and the input surface)
  Millimetres,  ///< real size in mm, built from Zometool parts (rotation applied, origin at the lattice origin)
};

struct StrutSolidOptions {
  SolidUnits units = SolidUnits::World;  ///< default World
  double crossSection = 0.8;  ///< strut cross-section as a fraction of the ball's hole, default 0.8, range (0, 1]
  bool balls = true;          ///< default true: include the balls
  bool struts = true;         ///< default true: include the struts
  /// @throws zome::OptionsError naming the field if crossSection is outside (0, 1] or nothing is included.
  void validate() const;
};

/// The ball as a polyhedron in lattice units (centre at the origin, vZome orientation): the
/// intersection of the 62 half-spaces n·x ≤ d(colour) with d = 1 for blue (the ball's blue
/// diameter is 2 lattice units), and the yellow and red distances of the uniform small
/// rhombicosidodecahedron with that blue distance. Faces are counter-clockwise seen from outside.
struct BallPolyhedron {
  std::vector<Eigen::Vector3d> vertices;  ///< 60
  std::vector<std::vector<int>> faces;    ///< 62: 30 quads, 20 triangles, 12 pentagons
  std::vector<int> faceDirection;         ///< the slot direction (0..61) each face is normal to
  std::vector<double> faceDistance;       ///< distance of each face from the centre, lattice units
};
/// The shared ball polyhedron (built once).
const BallPolyhedron& ballPolyhedron();

/// OBJ text of the solids, with `mtllib mtlName` when not empty (materials ball, blue, yellow, red).
std::string strutsObjText(const ZomeModel& model, const StrutSolidOptions& options, const std::string& mtlName);
/// MTL text for strutsObjText.
std::string strutsMtlText();

/// Writes F.obj and F.mtl beside it, atomically; refuses an invalid model before writing.
/// @throws zome::InputError (invalid model), zome::OptionsError, zome::Error (file system).
void writeStrutsObj(const ZomeModel& model, const std::string& path, const StrutSolidOptions& options = {});

}  // namespace zome::io
