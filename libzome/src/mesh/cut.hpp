#pragma once
// Private to zome_mesh: opening a surface along a level set (a plane, a geodesic circle), and the
// small topology helpers the input repairs share. No CGAL here: a level-set cut needs only edge
// splits, done with OpenMesh's TriMesh::split.
#include <string>
#include <vector>

#include "zome/trimesh.hpp"

namespace zome::detail {

/// Splits every edge along which `level` (one value per vertex) changes sign at the linearly
/// interpolated zero, then deletes the faces with a vertex where level < 0 (and the faces lying
/// on the zero set), and garbage-collects. Values within `eps` of 0 count as 0, so no edge is
/// split next to a vertex. Returns the area removed.
double cutAtLevel(TriMesh& mesh, std::vector<double> level, double eps);

/// Keeps the largest edge-connected component by area (ties: the one with the lowest face).
/// Returns the number of components there were; `removedArea` receives the area dropped.
int keepLargestComponent(TriMesh& mesh, double* removedArea = nullptr);

/// Shortest edge-path distances from vertex `source` (Dijkstra).
std::vector<double> edgeDistances(const TriMesh& mesh, int source);

/// One boundary halfedge per boundary loop, and the loops' lengths (world units).
struct BoundaryLoop {
  TriMesh::HalfedgeHandle start;
  int edges = 0;
  double length = 0;
};
std::vector<BoundaryLoop> boundaryLoops(const TriMesh& mesh);

/// MeshReport::diskProblem() of the mesh's triangles ("" for a usable disk).
std::string diskProblemOf(const TriMesh& mesh);

}  // namespace zome::detail
