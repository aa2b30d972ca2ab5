#include "zome/field.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "zome/error.hpp"

namespace zome {

namespace {

// A vertex is on the boundary when a boundary halfedge leaves it. Found from the halfedges, so
// that it does not depend on OpenMesh's convention that a boundary vertex's own halfedge is a
// boundary one; isolated vertices are not boundary vertices here (they are reported instead).
std::vector<char> boundaryVertices(const TriMesh& mesh) {
  std::vector<char> b(mesh.n_vertices(), 0);
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) b[mesh.from_vertex_handle(h).idx()] = 1;
  return b;
}

// Solves the uniform graph-Laplacian Dirichlet problem: rows of `values` at `fixed` vertices are
// kept, the others are overwritten by the harmonic interpolation (one column per function).
void solveDirichlet(const TriMesh& mesh, const std::vector<char>& fixed, Eigen::MatrixXd& values,
                    const char* what) {
  const int n = static_cast<int>(mesh.n_vertices());
  std::vector<int> freeIndex(n, -1);
  int nFree = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed[i]) freeIndex[i] = nFree++;
  if (nFree == 0) return;

  // Every free vertex must reach a fixed one, or the system is singular there.
  std::vector<char> reached(n, 0);
  std::vector<int> stack;
  for (int i = 0; i < n; ++i)
    if (fixed[i]) reached[i] = 1, stack.push_back(i);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (auto w : mesh.vv_range(TriMesh::VertexHandle(i)))
      if (!reached[w.idx()]) reached[w.idx()] = 1, stack.push_back(w.idx());
  }
  for (int i = 0; i < n; ++i)
    if (!reached[i])
      throw InputError(std::string(what) + ": vertex " + std::to_string(i) +
                       " is not connected to the boundary" +
                       (mesh.halfedge_handle(TriMesh::VertexHandle(i)).is_valid() ? "" : " (isolated vertex)"));

  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(nFree) * 7);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nFree, values.cols());
  for (int i = 0; i < n; ++i) {
    const int r = freeIndex[i];
    if (r < 0) continue;
    double degree = 0;
    for (auto w : mesh.vv_range(TriMesh::VertexHandle(i))) {
      degree += 1;
      const int c = freeIndex[w.idx()];
      if (c >= 0)
        triplets.emplace_back(r, c, -1.0);
      else
        rhs.row(r) += values.row(w.idx());
    }
    triplets.emplace_back(r, r, degree);
  }
  Eigen::SparseMatrix<double> A(nFree, nFree);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
    throw NumericError(std::string(what) + ": sparse factorisation of the graph Laplacian failed");
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite())
    throw NumericError(std::string(what) + ": sparse solve of the graph Laplacian failed");
  for (int i = 0; i < n; ++i)
    if (freeIndex[i] >= 0) values.row(i) = x.row(freeIndex[i]);
}

Eigen::Vector3d position(const TriMesh& mesh, int v) {
  const auto& p = mesh.point(TriMesh::VertexHandle(v));
  return {p[0], p[1], p[2]};
}

}  // namespace

std::vector<double> harmonicField(const TriMesh& mesh, const std::vector<int>& sourceVertices) {
  const int n = static_cast<int>(mesh.n_vertices());
  if (sourceVertices.empty()) throw InputError("harmonic field: no source vertex given");
  std::vector<char> fixed(n, 0);
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(n, 1);
  bool anyBoundary = false;
  const std::vector<char> boundary = boundaryVertices(mesh);
  for (int v = 0; v < n; ++v)
    if (boundary[v]) fixed[v] = 1, values(v, 0) = 1.0, anyBoundary = true;
  if (!anyBoundary) throw InputError("harmonic field: the mesh has no boundary (G = 1 needs a rim)");
  for (int s : sourceVertices) {
    if (s < 0 || s >= n)
      throw InputError("harmonic field: source vertex " + std::to_string(s) + " is out of range [0, " +
                       std::to_string(n) + ")");
    if (boundary[s])
      throw InputError("harmonic field: source vertex " + std::to_string(s) +
                       " lies on the boundary (where G = 1)");
    fixed[s] = 1;
    values(s, 0) = 0.0;
  }
  solveDirichlet(mesh, fixed, values, "harmonic field");
  std::vector<double> g(n);
  // The maximum principle keeps G in [0, 1]; clamping only removes rounding noise.
  for (int i = 0; i < n; ++i) g[i] = std::clamp(values(i, 0), 0.0, 1.0);
  return g;
}

std::vector<int> boundaryLoop(const TriMesh& mesh) {
  std::vector<char> seen(mesh.n_halfedges(), 0);
  std::vector<std::vector<int>> loops;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    std::vector<int> loop;
    auto cur = h;
    size_t guard = 0;
    do {
      seen[cur.idx()] = 1;
      loop.push_back(mesh.from_vertex_handle(cur).idx());
      cur = mesh.next_halfedge_handle(cur);
      if (++guard > mesh.n_halfedges()) throw InputError("boundary loop: broken halfedge connectivity");
    } while (cur != h);
    loops.push_back(std::move(loop));
  }
  if (loops.size() != 1)
    throw InputError("surface has " + std::to_string(loops.size()) +
                     " boundary loops; a disk needs exactly one" +
                     (loops.empty() ? " (the surface is closed)" : ""));
  return loops.front();
}

std::vector<Eigen::Vector2d> harmonicDiscParametrization(const TriMesh& mesh) {
  const std::vector<int> loop = boundaryLoop(mesh);
  const int n = static_cast<int>(mesh.n_vertices());
  std::vector<double> arc(loop.size() + 1, 0.0);
  for (size_t i = 0; i < loop.size(); ++i)
    arc[i + 1] = arc[i] + (position(mesh, loop[(i + 1) % loop.size()]) - position(mesh, loop[i])).norm();
  const double total = arc.back();
  if (!(total > 0) || !std::isfinite(total))
    throw InputError("disc parametrization: the boundary loop has zero or non-finite length");

  std::vector<char> fixed(n, 0);
  Eigen::MatrixXd uv = Eigen::MatrixXd::Zero(n, 2);
  const double kTwoPi = 6.283185307179586476925;
  for (size_t i = 0; i < loop.size(); ++i) {
    const double t = kTwoPi * arc[i] / total;
    fixed[loop[i]] = 1;
    uv(loop[i], 0) = std::cos(t);
    uv(loop[i], 1) = std::sin(t);
  }
  solveDirichlet(mesh, fixed, uv, "disc parametrization");
  std::vector<Eigen::Vector2d> out(n);
  for (int i = 0; i < n; ++i) out[i] = uv.row(i).transpose();
  return out;
}

int harmonicCentreVertex(const TriMesh& mesh) {
  const std::vector<Eigen::Vector2d> uv = harmonicDiscParametrization(mesh);
  const std::vector<char> boundary = boundaryVertices(mesh);
  int best = -1, bestAny = -1;
  double bestD = 0, bestAnyD = 0;
  for (auto v : mesh.vertices()) {
    const double d = uv[v.idx()].squaredNorm();
    if (bestAny < 0 || d < bestAnyD) bestAny = v.idx(), bestAnyD = d;
    if (boundary[v.idx()]) continue;
    if (best < 0 || d < bestD) best = v.idx(), bestD = d;
  }
  return best >= 0 ? best : bestAny;
}

}  // namespace zome
