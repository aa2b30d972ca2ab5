#include "zome/trimesh.hpp"

#include <algorithm>
#include <cmath>

namespace zome {

namespace {
// The unnormalised normal of f (twice its area in length).
TriMesh::Point faceCross(const TriMesh& mesh, TriMesh::FaceHandle f) {
  auto h = mesh.halfedge_handle(f);
  const auto p0 = mesh.point(mesh.from_vertex_handle(h));
  const auto p1 = mesh.point(mesh.to_vertex_handle(h));
  const auto p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
  return (p1 - p0) % (p2 - p0);
}
}  // namespace

double faceArea(const TriMesh& mesh, TriMesh::FaceHandle f) { return 0.5 * faceCross(mesh, f).norm(); }

double meshArea(const TriMesh& mesh) {
  double a = 0;
  for (auto f : mesh.faces()) a += faceArea(mesh, f);
  return a;
}

double totalMeanCurvature(const TriMesh& mesh) {
  double sum = 0;
  for (auto e : mesh.edges()) {
    // OpenMesh's signed angle between the two faces' normals (0 on the boundary and beside a
    // degenerate face, whose normal has no length).
    const double angle = std::abs(mesh.calc_dihedral_angle(e));
    const double length = mesh.calc_edge_length(e);
    if (std::isfinite(angle) && std::isfinite(length)) sum += 0.5 * angle * length;
  }
  return sum;
}

}  // namespace zome
