#pragma once
/// @file SurfaceObject.hh
/// A freeform surface: the ORIGINAL input mesh as zome::readSurface returned it (vertex i is
/// vertex i of the file, the index `zome rationalize --seed-vertex` takes).
#include <vector>

#include "studio/common/BaseObject.hh"
#include "zome/symmetry.hpp"
#include "zome/trimesh.hpp"

namespace studio {

class SurfaceObject : public BaseObject {
public:
  DataType dataType() const override { return DATA_SURFACE; }

  zome::TriMesh mesh;
  /// Per-vertex colours (a colour map set by a plugin); empty = the default surface colour.
  /// When not empty it has mesh.n_vertices() entries.
  std::vector<Rgba> vertexColors;
  bool wireframe = false;  ///< draw the edges over the shaded surface
  /// The surface's symmetry setting (Plugin-ZomeSymmetry sets it; Plugin-ZomeRationalize grows
  /// with it). Disabled by default; no plane = fit one when growing.
  zome::SymmetryOptions symmetry;
};

}  // namespace studio
