// CGAL Polygon Mesh Processing run directly on the OpenMesh TriMesh through CGAL's graph traits
// (no conversion). One of the two CGAL translation units of zome_mesh.
#include "remesh.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

namespace zome::detail {

void isotropicRemesh(TriMesh& mesh, double targetEdgeLength, int iterations) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  // Patch-boundary edges are constrained by default: split/collapsed along the rim, never
  // flipped; relax_constraints lets rim vertices slide along the rim polyline so that the rim
  // spacing evens out as well.
  PMP::isotropic_remeshing(faces(mesh), targetEdgeLength, mesh,
                           PMP::parameters::number_of_iterations(static_cast<unsigned>(iterations))
                               .relax_constraints(true));
  mesh.garbage_collection();
}

}  // namespace zome::detail
