// CGAL Polygon Mesh Processing run directly on the OpenMesh TriMesh through CGAL's graph traits
// (no conversion). One of the two CGAL translation units of zome_mesh.
#include "remesh.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

namespace zome::detail {

void isotropicRemesh(TriMesh& mesh, double targetEdgeLength, int iterations) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  // Patch-boundary edges are constrained by default: split and collapsed along the rim, never
  // flipped, their vertices not moved by smoothing (relax_constraints would let them slide, but
  // CGAL's 1-D relaxation leaves the rim polyline where it bends).
  PMP::isotropic_remeshing(faces(mesh), targetEdgeLength, mesh,
                           PMP::parameters::number_of_iterations(static_cast<unsigned>(iterations)));
  mesh.garbage_collection();
  // CGAL's graph traits do not keep OpenMesh's invariant that a boundary vertex's outgoing
  // halfedge is a boundary halfedge, on which OpenMesh's is_boundary(v) and is_manifold(v) rely.
  for (auto v : mesh.vertices()) mesh.adjust_outgoing_halfedge(v);
}

}  // namespace zome::detail
