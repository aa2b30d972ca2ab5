// Level-set cuts and topology helpers of the input repairs (see cut.hpp).
#include "cut.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "zome/inspect.hpp"
#include "zome/mesh_io.hpp"

namespace zome::detail {

namespace {

// Deletes the marked faces (and the vertices they leave isolated), then garbage-collects.
void deleteFaces(TriMesh& mesh, const std::vector<char>& remove) {
  for (auto f : mesh.faces())
    if (remove[(size_t)f.idx()]) mesh.delete_face(f, true);
  mesh.garbage_collection();
  for (auto v : mesh.vertices()) mesh.adjust_outgoing_halfedge(v);
}

}  // namespace

double cutAtLevel(TriMesh& mesh, std::vector<double> level, double eps) {
  for (double& s : level)
    if (std::abs(s) <= eps) s = 0;
  // Split the crossing edges first (their handles stay valid: a split keeps one half in the old edge).
  struct Crossing {
    TriMesh::EdgeHandle edge;
    TriMesh::Point at;
  };
  std::vector<Crossing> crossings;
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
    const double sa = level[(size_t)a], sb = level[(size_t)b];
    if (!((sa < 0 && sb > 0) || (sa > 0 && sb < 0))) continue;
    const double t = sa / (sa - sb);
    const auto pa = mesh.point(TriMesh::VertexHandle(a)), pb = mesh.point(TriMesh::VertexHandle(b));
    crossings.push_back({e, pa + (pb - pa) * t});
  }
  for (const Crossing& c : crossings) {
    mesh.split(c.edge, c.at);
    level.push_back(0.0);  // the new vertex lies on the zero set
  }
  std::vector<char> remove(mesh.n_faces(), 0);
  double removed = 0;
  for (auto f : mesh.faces()) {
    bool below = false, above = false;
    for (auto v : mesh.fv_range(f)) {
      below = below || level[(size_t)v.idx()] < 0;
      above = above || level[(size_t)v.idx()] > 0;
    }
    if (below || !above) {
      remove[(size_t)f.idx()] = 1;
      removed += faceArea(mesh, f);
    }
  }
  deleteFaces(mesh, remove);
  return removed;
}

int keepLargestComponent(TriMesh& mesh, double* removedArea) {
  std::vector<int> component(mesh.n_faces(), -1);
  std::vector<double> area;
  for (auto f0 : mesh.faces()) {
    if (component[(size_t)f0.idx()] >= 0) continue;
    const int c = (int)area.size();
    area.push_back(0);
    std::vector<TriMesh::FaceHandle> stack{f0};
    component[(size_t)f0.idx()] = c;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      area[(size_t)c] += faceArea(mesh, f);
      for (auto g : mesh.ff_range(f))
        if (component[(size_t)g.idx()] < 0) {
          component[(size_t)g.idx()] = c;
          stack.push_back(g);
        }
    }
  }
  if (removedArea) *removedArea = 0;
  if (area.size() <= 1) return (int)area.size();
  int best = 0;
  for (int c = 1; c < (int)area.size(); ++c)
    if (area[(size_t)c] > area[(size_t)best]) best = c;
  std::vector<char> remove(mesh.n_faces(), 0);
  for (size_t f = 0; f < component.size(); ++f) remove[f] = component[f] != best;
  if (removedArea)
    for (int c = 0; c < (int)area.size(); ++c)
      if (c != best) *removedArea += area[(size_t)c];
  deleteFaces(mesh, remove);
  return (int)area.size();
}

std::vector<double> edgeDistances(const TriMesh& mesh, int source) {
  std::vector<double> d(mesh.n_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  d[(size_t)source] = 0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [dist, v] = queue.top();
    queue.pop();
    if (dist > d[(size_t)v]) continue;
    const TriMesh::VertexHandle vh(v);
    for (auto w : mesh.vv_range(vh)) {
      const double nd = dist + (mesh.point(w) - mesh.point(vh)).norm();
      if (nd < d[(size_t)w.idx()]) {
        d[(size_t)w.idx()] = nd;
        queue.push({nd, w.idx()});
      }
    }
  }
  return d;
}

std::vector<BoundaryLoop> boundaryLoops(const TriMesh& mesh) {
  std::vector<char> seen(mesh.n_halfedges(), 0);
  std::vector<BoundaryLoop> loops;
  for (auto h0 : mesh.halfedges()) {
    if (!mesh.is_boundary(h0) || seen[(size_t)h0.idx()]) continue;
    BoundaryLoop loop;
    loop.start = h0;
    auto h = h0;
    // A boundary loop is closed by next_halfedge; the guard stops at a (non-manifold) revisit.
    while (!seen[(size_t)h.idx()]) {
      seen[(size_t)h.idx()] = 1;
      ++loop.edges;
      loop.length += (mesh.point(mesh.to_vertex_handle(h)) - mesh.point(mesh.from_vertex_handle(h))).norm();
      h = mesh.next_halfedge_handle(h);
    }
    loops.push_back(loop);
  }
  return loops;
}

std::string diskProblemOf(const TriMesh& mesh) {
  return inspectPolygons(polygonSoup(mesh)).diskProblem();
}

}  // namespace zome::detail
