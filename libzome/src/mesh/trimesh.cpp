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
    if (mesh.is_boundary(e)) continue;
    const auto h = mesh.halfedge_handle(e, 0);
    const TriMesh::Point n0 = faceCross(mesh, mesh.face_handle(h));
    const TriMesh::Point n1 = faceCross(mesh, mesh.face_handle(mesh.opposite_halfedge_handle(h)));
    const double l0 = n0.norm(), l1 = n1.norm();
    if (!(l0 > 0) || !(l1 > 0)) continue;
    const double angle = std::acos(std::clamp((n0 | n1) / (l0 * l1), -1.0, 1.0));
    const double length = (mesh.point(mesh.to_vertex_handle(h)) - mesh.point(mesh.from_vertex_handle(h))).norm();
    if (std::isfinite(angle) && std::isfinite(length)) sum += 0.5 * angle * length;
  }
  return sum;
}

}  // namespace zome
