#pragma once
// Private to zome_mesh: CGAL Polygon Mesh Processing steps of the input repairs, run directly on
// the OpenMesh TriMesh through CGAL's graph traits (hole filling) or on a polygon soup
// (orientation, non-manifold splitting). CGAL stays in hole_fill.cpp.
#include <vector>

#include <Eigen/Core>

#include "zome/input_repair.hpp"
#include "zome/trimesh.hpp"

namespace zome::detail {

/// Fills the hole bounded by boundary halfedge `h` with CGAL's triangulate_refine_and_fair_hole
/// (a minimal-area triangulation, refined to the density around it, faired for curvature
/// continuity). Falls back to the refined, unfaired patch when fairing fails.
FilledHole fillHole(TriMesh& mesh, TriMesh::HalfedgeHandle h);

/// CGAL::Polygon_mesh_processing::orient_polygon_soup: orients the polygons of each component
/// consistently and duplicates the points at non-manifold vertices and edges, so that the soup
/// can be stored as a manifold mesh. `points` grows by the duplicated points. Returns the number
/// of points added.
int orientSoup(std::vector<Eigen::Vector3d>& points, std::vector<std::vector<int>>& faces);

}  // namespace zome::detail
