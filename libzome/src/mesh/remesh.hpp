#pragma once
// Private to zome_mesh: CGAL isotropic remeshing of a disk, kept in its own translation unit.
#include "zome/trimesh.hpp"

namespace zome::detail {

/// Remeshes `mesh` in place with CGAL::Polygon_mesh_processing::isotropic_remeshing towards
/// `targetEdgeLength`. Boundary edges are constraints: they are split and collapsed along the
/// rim, their vertices never leave it, so the result is a disk with the same rim polyline (up to
/// collapsed rim vertices). The mesh is garbage-collected afterwards.
void isotropicRemesh(TriMesh& mesh, double targetEdgeLength, int iterations);

}  // namespace zome::detail
