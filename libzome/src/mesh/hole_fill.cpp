// CGAL Polygon Mesh Processing for the input repairs: hole filling on the OpenMesh TriMesh through
// CGAL's graph traits, and orientation / non-manifold splitting of a polygon soup.
#include "hole_fill.hpp"

#include <array>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

namespace zome::detail {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

FilledHole fillHole(TriMesh& mesh, TriMesh::HalfedgeHandle h) {
  FilledHole hole;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  TriMesh::HalfedgeHandle g = h;
  do {
    const auto a = mesh.point(mesh.from_vertex_handle(g)), b = mesh.point(mesh.to_vertex_handle(g));
    hole.perimeter += (b - a).norm();
    sum += Eigen::Vector3d(a[0], a[1], a[2]);
    ++hole.edges;
    g = mesh.next_halfedge_handle(g);
  } while (g != h);
  hole.centre = sum / hole.edges;

  std::vector<TriMesh::FaceHandle> patch;
  std::vector<TriMesh::VertexHandle> added;
  const auto result = PMP::triangulate_refine_and_fair_hole(mesh, h, std::back_inserter(patch), std::back_inserter(added));
  hole.faired = std::get<0>(result);
  // CGAL's Euler operations do not keep OpenMesh's rule that a boundary vertex's outgoing
  // halfedge is a boundary halfedge (is_boundary(v) relies on it).
  for (auto v : mesh.vertices()) mesh.adjust_outgoing_halfedge(v);
  hole.patchFaces = (int)patch.size();
  for (auto f : patch) hole.patch.push_back(f.idx());
  for (auto f : patch) {
    auto fh = mesh.halfedge_handle(f);
    const auto p0 = mesh.point(mesh.from_vertex_handle(fh));
    const auto p1 = mesh.point(mesh.to_vertex_handle(fh));
    const auto p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(fh)));
    hole.area += 0.5 * ((p1 - p0) % (p2 - p0)).norm();
  }
  return hole;
}

int orientSoup(std::vector<Eigen::Vector3d>& points, std::vector<std::vector<int>>& faces) {
  std::vector<Kernel::Point_3> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polys(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) polys[f].assign(faces[f].begin(), faces[f].end());
  const size_t before = pts.size();
  PMP::orient_polygon_soup(pts, polys);
  for (size_t i = before; i < pts.size(); ++i) points.emplace_back(pts[i].x(), pts[i].y(), pts[i].z());
  for (size_t f = 0; f < faces.size(); ++f) faces[f].assign(polys[f].begin(), polys[f].end());
  return (int)(pts.size() - before);
}

}  // namespace zome::detail
