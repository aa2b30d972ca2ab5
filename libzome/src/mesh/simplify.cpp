// CGAL edge-collapse simplification run directly on the OpenMesh TriMesh through CGAL's graph traits.
#include "simplify.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Constrained_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

namespace zome::detail {

namespace {

// Rim edges are constraints (a read-only property map over CGAL's edge descriptors).
struct RimIsConstrained {
  using key_type = boost::graph_traits<TriMesh>::edge_descriptor;
  using value_type = bool;
  using reference = bool;
  using category = boost::readable_property_map_tag;
  const TriMesh* mesh;
  friend bool get(const RimIsConstrained& m, const key_type& e) { return CGAL::is_border(e, *m.mesh); }
};

}  // namespace

void simplifyToFaces(TriMesh& mesh, std::size_t targetFaces) {
  namespace SMS = CGAL::Surface_mesh_simplification;
  const RimIsConstrained rim{&mesh};
  // The predicate counts edges: a triangulated disk has about 3/2 edges per face.
  SMS::Count_stop_predicate<TriMesh> stop(targetFaces * 3 / 2);
  SMS::Constrained_placement<SMS::LindstromTurk_placement<TriMesh>, RimIsConstrained> placement(rim);
  SMS::edge_collapse(mesh, stop,
                     CGAL::parameters::edge_is_constrained_map(rim)
                         .get_cost(SMS::LindstromTurk_cost<TriMesh>())
                         .get_placement(placement));
  mesh.garbage_collection();
  // CGAL's graph traits do not keep OpenMesh's boundary-halfedge rule (see remesh.cpp).
  for (auto v : mesh.vertices()) mesh.adjust_outgoing_halfedge(v);
}

}  // namespace zome::detail
