// Topology and defects of raw polygons (see inspect.hpp for the definitions used).
#include "zome/inspect.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "union_find.hpp"
#include "zome/mesh_io.hpp"

namespace zome {
namespace {

uint64_t edgeKey(int a, int b) {
  const uint32_t lo = (uint32_t)std::min(a, b), hi = (uint32_t)std::max(a, b);
  return (uint64_t)lo << 32 | hi;
}

std::string plural(size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

std::string edgeName(const std::array<long, 2>& e) {
  return "(" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ")";
}

}  // namespace

MeshReport inspectPolygons(const PolygonSoup& soup) {
  MeshReport r;
  r.file = soup.file;
  r.format = soup.format;
  r.encoding = soup.encoding;
  r.vertices = soup.points.size();
  r.faces = soup.faces.size();

  // Coordinates and bounds.
  for (size_t i = 0; i < soup.points.size(); ++i) {
    if (soup.points[i].allFinite()) {
      r.bounds.extend(soup.points[i]);
    } else {
      if (r.nonFiniteCoordinates == 0) r.firstNonFiniteVertex = (long)i;
      ++r.nonFiniteCoordinates;
    }
  }
  const double diagonal = r.bounds.isEmpty() ? 0.0 : r.bounds.diagonal().norm();
  const double areaTolerance = 1e-12 * diagonal * diagonal;

  // Faces: degenerate (repeated corner, zero area) and duplicates. Flat arrays sorted once
  // instead of a set of vectors and a map of edges: a scan of 16 000 faces is inspected several
  // times on the way to a model (the CLI's repairs, the session), and node-based containers
  // spent most of that time allocating.
  std::vector<char> good(soup.faces.size(), 1);
  std::vector<char> used(soup.points.size(), 0);
  std::vector<size_t> keyBase(soup.faces.size() + 1, 0);  // face f's sorted corners: keys[keyBase[f]..]
  std::vector<int> keys;
  keys.reserve(3 * soup.faces.size());
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    const std::vector<int>& face = soup.faces[f];
    if (face.size() > 3) ++r.nonTriangleFaces;
    for (int v : face) used[(size_t)v] = 1;
    keys.insert(keys.end(), face.begin(), face.end());
    keyBase[f + 1] = keys.size();
    const auto sorted = keys.begin() + (std::ptrdiff_t)keyBase[f];
    std::sort(sorted, keys.end());
    const bool repeated = std::adjacent_find(sorted, keys.end()) != keys.end();
    Eigen::Vector3d newell = Eigen::Vector3d::Zero();
    bool finite = true;
    for (size_t k = 0; k < face.size(); ++k) {
      const Eigen::Vector3d& p = soup.points[(size_t)face[k]];
      const Eigen::Vector3d& q = soup.points[(size_t)face[(k + 1) % face.size()]];
      finite = finite && p.allFinite();
      // Relative to the first corner, so that far-away polygons keep their precision.
      newell += (p - soup.points[(size_t)face[0]]).cross(q - soup.points[(size_t)face[0]]);
    }
    const double area = finite ? 0.5 * newell.norm() : 0.0;
    if (finite) r.area += area;
    if (repeated || (finite && area <= areaTolerance)) {
      if (r.degenerateFaces == 0) r.firstDegenerateFace = (long)f;
      ++r.degenerateFaces;
      good[f] = 0;
    }
  }
  {
    // A good face is a duplicate when an earlier good face has the same corner set: sort the good
    // faces by corner set, then by index; in each run of equal sets all but the first are
    // duplicates.
    std::vector<int> order;
    order.reserve(soup.faces.size());
    for (size_t f = 0; f < soup.faces.size(); ++f)
      if (good[f]) order.push_back((int)f);
    auto key = [&](int f) {
      return std::make_pair(keys.begin() + (std::ptrdiff_t)keyBase[(size_t)f],
                            keys.begin() + (std::ptrdiff_t)keyBase[(size_t)f + 1]);
    };
    auto sameSet = [&](int a, int b) {
      const auto [a0, a1] = key(a);
      const auto [b0, b1] = key(b);
      return std::equal(a0, a1, b0, b1);
    };
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const auto [a0, a1] = key(a);
      const auto [b0, b1] = key(b);
      if (a1 - a0 != b1 - b0) return a1 - a0 < b1 - b0;
      const auto [ma, mb] = std::mismatch(a0, a1, b0);
      return ma != a1 ? *ma < *mb : a < b;
    });
    for (size_t i = 1; i < order.size(); ++i)
      if (sameSet(order[i - 1], order[i])) {
        if (r.duplicateFaces == 0 || order[i] < r.firstDuplicateFace) r.firstDuplicateFace = order[i];
        ++r.duplicateFaces;
      }
  }
  for (size_t i = 0; i < used.size(); ++i)
    if (!used[i]) {
      if (r.isolatedVertices == 0) r.firstIsolatedVertex = (long)i;
      ++r.isolatedVertices;
    }

  // Edges of the non-degenerate faces: every use (key, face, corner k such that the edge is
  // face[k] → face[k+1]), sorted by key, then in file order.
  struct EdgeUse {
    uint64_t key;
    int face, k;
    bool operator<(const EdgeUse& o) const {
      return key != o.key ? key < o.key : (face != o.face ? face < o.face : k < o.k);
    }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(keys.size());
  size_t goodFaces = 0;
  std::vector<char> usedByGood(soup.points.size(), 0);
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    if (!good[f]) continue;
    ++goodFaces;
    const std::vector<int>& face = soup.faces[f];
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      usedByGood[(size_t)a] = 1;
      uses.push_back({edgeKey(a, b), (int)f, (int)k});
    }
  }
  std::sort(uses.begin(), uses.end());

  // Per-edge classification; corners (face, vertex) are joined across manifold edges to find fans.
  std::vector<size_t> cornerBase(soup.faces.size() + 1, 0);
  for (size_t f = 0; f < soup.faces.size(); ++f) cornerBase[f + 1] = cornerBase[f] + soup.faces[f].size();
  UnionFind corners(cornerBase.back());
  UnionFind boundary(soup.points.size());
  std::vector<char> onBoundary(soup.points.size(), 0);
  double lengthSum = 0;
  size_t lengthCount = 0;
  r.minEdgeLength = 0;
  r.maxEdgeLength = 0;
  std::array<long, 2> firstNonManifold{-1, -1}, firstInconsistent{-1, -1};
  auto earlier = [](const std::array<long, 2>& cand, const std::array<long, 2>& best) {
    return best[0] < 0 || cand < best;
  };
  for (size_t first = 0, last = 0; first < uses.size(); first = last) {
    const uint64_t key = uses[first].key;
    for (last = first; last < uses.size() && uses[last].key == key; ++last) {}
    ++r.edges;
    const size_t count = last - first;
    const int lo = (int)(key >> 32), hi = (int)(key & 0xffffffffu);
    const std::array<long, 2> name{lo, hi};
    const Eigen::Vector3d& pa = soup.points[(size_t)lo];
    const Eigen::Vector3d& pb = soup.points[(size_t)hi];
    if (pa.allFinite() && pb.allFinite()) {
      const double len = (pa - pb).norm();
      r.minEdgeLength = lengthCount == 0 ? len : std::min(r.minEdgeLength, len);
      r.maxEdgeLength = std::max(r.maxEdgeLength, len);
      lengthSum += len;
      ++lengthCount;
    }
    if (count == 1) {
      ++r.boundaryEdges;
      boundary.unite((size_t)lo, (size_t)hi);
      onBoundary[(size_t)lo] = onBoundary[(size_t)hi] = 1;
    } else if (count == 2) {
      // Uses that go from the smaller to the larger vertex: one of two on a consistent edge.
      int forward = 0;
      for (size_t u = first; u < last; ++u) forward += soup.faces[(size_t)uses[u].face][(size_t)uses[u].k] == lo;
      if (forward != 1) {
        ++r.inconsistentOrientation;
        if (earlier(name, firstInconsistent)) firstInconsistent = name;
      }
      // Join the two faces' corners at each end of the edge.
      const int f0 = uses[first].face, k0 = uses[first].k;
      const int f1 = uses[first + 1].face, k1 = uses[first + 1].k;
      const size_t n0 = soup.faces[(size_t)f0].size(), n1 = soup.faces[(size_t)f1].size();
      auto corner = [&](int f, int k, size_t n, int vertex) {
        const int kk = soup.faces[(size_t)f][(size_t)k] == vertex ? k : (int)((k + 1) % n);
        return cornerBase[(size_t)f] + (size_t)kk;
      };
      for (int vertex : {lo, hi}) corners.unite(corner(f0, k0, n0, vertex), corner(f1, k1, n1, vertex));
    } else {
      ++r.nonManifoldEdges;
      if (earlier(name, firstNonManifold)) firstNonManifold = name;
    }
  }
  r.meanEdgeLength = lengthCount ? lengthSum / (double)lengthCount : 0.0;
  r.firstNonManifoldEdge = firstNonManifold;
  r.firstInconsistentEdge = firstInconsistent;

  // Fans per vertex: distinct corner classes among the vertex's corners.
  std::vector<size_t> fanRoot(soup.points.size(), SIZE_MAX);
  std::vector<char> multiFan(soup.points.size(), 0);
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    if (!good[f]) continue;
    for (size_t k = 0; k < soup.faces[f].size(); ++k) {
      const size_t v = (size_t)soup.faces[f][k];
      const size_t root = corners.find(cornerBase[f] + k);
      if (fanRoot[v] == SIZE_MAX) fanRoot[v] = root;
      else if (fanRoot[v] != root) multiFan[v] = 1;
    }
  }
  for (size_t v = 0; v < multiFan.size(); ++v)
    if (multiFan[v]) {
      if (r.nonManifoldVertices == 0) r.firstNonManifoldVertex = (long)v;
      ++r.nonManifoldVertices;
    }

  // Components (through shared vertices) and boundary loops.
  UnionFind components(soup.points.size());
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    if (!good[f]) continue;
    for (int v : soup.faces[f]) components.unite((size_t)soup.faces[f][0], (size_t)v);
  }
  size_t usedVertices = 0;
  for (size_t v = 0; v < soup.points.size(); ++v) {
    if (usedByGood[v]) {
      ++usedVertices;
      if (components.find(v) == v) ++r.components;
    }
    if (onBoundary[v] && boundary.find(v) == v) ++r.boundaryLoops;
  }
  r.eulerCharacteristic = (long)usedVertices - (long)r.edges + (long)goodFaces;
  r.genus = -1;
  if (r.nonManifoldEdges == 0 && r.nonManifoldVertices == 0 && r.inconsistentOrientation == 0 && goodFaces > 0) {
    const long twiceGenus = 2 * (long)r.components - (long)r.boundaryLoops - r.eulerCharacteristic;
    if (twiceGenus >= 0 && twiceGenus % 2 == 0) r.genus = twiceGenus / 2;
  }
  return r;
}

MeshReport inspectSurface(const std::string& path) { return inspectPolygons(readPolygonSoup(path)); }

bool MeshReport::isManifold() const {
  return faces > 0 && nonManifoldEdges == 0 && nonManifoldVertices == 0 && inconsistentOrientation == 0 &&
         degenerateFaces == 0 && nonFiniteCoordinates == 0 && duplicateFaces == 0;
}

bool MeshReport::isDisk() const {
  return isManifold() && isolatedVertices == 0 && components == 1 && boundaryLoops == 1 && eulerCharacteristic == 1;
}

std::string MeshReport::diskProblem() const {
  if (faces == 0) return "no faces";
  if (nonFiniteCoordinates)
    return plural(nonFiniteCoordinates, "vertex has", "vertices have") + " a NaN or infinite coordinate (first: vertex " +
           std::to_string(firstNonFiniteVertex) + ")";
  if (degenerateFaces)
    return plural(degenerateFaces, "face is", "faces are") + " degenerate: zero area or a repeated corner (first: face " +
           std::to_string(firstDegenerateFace) + ")";
  if (duplicateFaces)
    return plural(duplicateFaces, "face repeats", "faces repeat") + " the vertices of an earlier face (first: face " +
           std::to_string(firstDuplicateFace) + ")";
  if (nonManifoldEdges)
    return plural(nonManifoldEdges, "edge is", "edges are") + " non-manifold, shared by more than two faces (first: edge " +
           edgeName(firstNonManifoldEdge) + ")";
  if (nonManifoldVertices)
    return plural(nonManifoldVertices, "vertex is", "vertices are") +
           " non-manifold: its faces form several fans, like a bow-tie (first: vertex " +
           std::to_string(firstNonManifoldVertex) + ")";
  if (inconsistentOrientation)
    return plural(inconsistentOrientation, "edge has", "edges have") +
           " inconsistently oriented faces (both traverse it the same way; first: edge " + edgeName(firstInconsistentEdge) + ")";
  if (isolatedVertices)
    return plural(isolatedVertices, "vertex is", "vertices are") + " isolated, used by no face (first: vertex " +
           std::to_string(firstIsolatedVertex) + ")";
  if (components != 1) return std::to_string(components) + " connected components; a disk has one";
  if (boundaryLoops == 0) return "closed surface (no boundary); a disk has exactly one boundary loop";
  if (boundaryLoops != 1) return std::to_string(boundaryLoops) + " boundary loops (holes); a disk has exactly one";
  if (eulerCharacteristic != 1)
    return "Euler characteristic " + std::to_string(eulerCharacteristic) +
           (genus > 0 ? " (genus " + std::to_string(genus) + ")" : std::string()) + "; a disk has 1";
  return "";
}

nlohmann::json MeshReport::toJson() const {
  nlohmann::json j;
  j["file"] = file;
  j["format"] = format;
  j["encoding"] = encoding;
  j["vertices"] = vertices;
  j["faces"] = faces;
  j["non_triangle_faces"] = nonTriangleFaces;
  j["edges"] = edges;
  j["components"] = components;
  j["boundary_loops"] = boundaryLoops;
  j["boundary_edges"] = boundaryEdges;
  j["euler_characteristic"] = eulerCharacteristic;
  j["genus"] = genus >= 0 ? nlohmann::json(genus) : nlohmann::json(nullptr);
  j["non_manifold_edges"] = nonManifoldEdges;
  j["non_manifold_vertices"] = nonManifoldVertices;
  j["degenerate_faces"] = degenerateFaces;
  j["non_finite_coordinates"] = nonFiniteCoordinates;
  j["isolated_vertices"] = isolatedVertices;
  j["duplicate_faces"] = duplicateFaces;
  j["inconsistent_orientation"] = inconsistentOrientation;
  j["area"] = area;
  j["edge_length"] = {{"min", minEdgeLength}, {"max", maxEdgeLength}, {"mean", meanEdgeLength}};
  if (bounds.isEmpty()) {
    j["bounds"] = nullptr;
  } else {
    const Eigen::Vector3d lo = bounds.min(), hi = bounds.max(), size = hi - lo;
    j["bounds"] = {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}, {"size", {size.x(), size.y(), size.z()}}};
  }
  nlohmann::json first = nlohmann::json::object();
  if (firstNonFiniteVertex >= 0) first["non_finite_vertex"] = firstNonFiniteVertex;
  if (firstDegenerateFace >= 0) first["degenerate_face"] = firstDegenerateFace;
  if (firstDuplicateFace >= 0) first["duplicate_face"] = firstDuplicateFace;
  if (firstNonManifoldEdge[0] >= 0) first["non_manifold_edge"] = firstNonManifoldEdge;
  if (firstNonManifoldVertex >= 0) first["non_manifold_vertex"] = firstNonManifoldVertex;
  if (firstInconsistentEdge[0] >= 0) first["inconsistent_edge"] = firstInconsistentEdge;
  if (firstIsolatedVertex >= 0) first["isolated_vertex"] = firstIsolatedVertex;
  j["first_defect_at"] = first;
  j["manifold"] = isManifold();
  j["disk"] = isDisk();
  j["disk_problem"] = diskProblem();
  return j;
}

std::string MeshReport::toText() const {
  std::ostringstream s;
  s << file << " (" << format << (encoding == "ascii" ? "" : ", " + encoding) << ")\n";
  s << "  vertices             " << vertices << "\n";
  s << "  faces                " << faces;
  if (nonTriangleFaces) s << " (" << nonTriangleFaces << " with more than 3 corners)";
  s << "\n";
  s << "  edges                " << edges << "\n";
  s << "  components           " << components << "\n";
  s << "  boundary loops       " << boundaryLoops << " (" << boundaryEdges << " boundary edges)\n";
  s << "  Euler characteristic " << eulerCharacteristic << "\n";
  s << "  genus                " << (genus >= 0 ? std::to_string(genus) : std::string("undefined (not an orientable manifold)")) << "\n";
  s << "  area                 " << area << "\n";
  if (!bounds.isEmpty()) {
    const Eigen::Vector3d size = bounds.max() - bounds.min();
    s << "  bounding box         " << size.x() << " x " << size.y() << " x " << size.z() << "\n";
  }
  s << "  edge length          min " << minEdgeLength << ", mean " << meanEdgeLength << ", max " << maxEdgeLength << "\n";
  s << "  defects:\n";
  s << "    non-manifold edges      " << nonManifoldEdges << "\n";
  s << "    non-manifold vertices   " << nonManifoldVertices << "\n";
  s << "    inconsistent edges      " << inconsistentOrientation << "\n";
  s << "    degenerate faces        " << degenerateFaces << "\n";
  s << "    duplicate faces         " << duplicateFaces << "\n";
  s << "    non-finite coordinates  " << nonFiniteCoordinates << "\n";
  s << "    isolated vertices       " << isolatedVertices << "\n";
  const std::string problem = diskProblem();
  if (problem.empty()) s << "usable disk: yes\n";
  else s << "usable disk: no: " << problem << "\n";
  return s.str();
}

}  // namespace zome
