#include "zome/trimesh.hpp"

namespace zome {

double faceArea(const TriMesh& mesh, TriMesh::FaceHandle f) {
  auto h = mesh.halfedge_handle(f);
  const auto p0 = mesh.point(mesh.from_vertex_handle(h));
  const auto p1 = mesh.point(mesh.to_vertex_handle(h));
  const auto p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
  return 0.5 * ((p1 - p0) % (p2 - p0)).norm();
}

double meshArea(const TriMesh& mesh) {
  double a = 0;
  for (auto f : mesh.faces()) a += faceArea(mesh, f);
  return a;
}

}  // namespace zome
