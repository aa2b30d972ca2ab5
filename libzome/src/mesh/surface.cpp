#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/surface.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>

#include "projection_cache.hpp"
#include "remesh.hpp"
#include "simplify.hpp"
#include "zome/angles.hpp"
#include "zome/error.hpp"
#include "zome/field.hpp"

namespace zome {

void SurfaceOptions::validate() const {
  auto fail = [](const std::string& field, const std::string& value, const std::string& range) {
    throw OptionsError("surface option " + field + " = " + value + " is invalid (" + range + ")");
  };
  if (!std::isfinite(targetEdgeLength))
    fail("targetEdgeLength", std::to_string(targetEdgeLength), "a finite length; <= 0 derives it from the mesh");
  if (!(sliverAngleDeg >= 0.0 && sliverAngleDeg < 60.0))
    fail("sliverAngleDeg", std::to_string(sliverAngleDeg), "degrees in [0, 60)");
  if (remeshIterations < 1 || remeshIterations > 100)
    fail("remeshIterations", std::to_string(remeshIterations), "1..100");
  if (maxWorkingFaces < 100) fail("maxWorkingFaces", std::to_string(maxWorkingFaces), ">= 100");
}

namespace {

Eigen::Vector3d pos(const TriMesh& m, TriMesh::VertexHandle v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}

// Rejects what no later stage could work on, with a message that says what is wrong.
void requireDisk(const TriMesh& mesh) {
  if (mesh.n_faces() == 0) throw InputError("surface has no faces");
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError("surface vertex " + std::to_string(v.idx()) + " has a non-finite coordinate");
  }
  // Non-manifold vertex: more than one boundary halfedge leaves it (several fans of faces meet).
  std::vector<int> boundaryOut(mesh.n_vertices(), 0);
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h) && ++boundaryOut[mesh.from_vertex_handle(h).idx()] == 2)
      throw InputError("surface is non-manifold at vertex " + std::to_string(mesh.from_vertex_handle(h).idx()) +
                       " (several fans of faces meet there)");
  // Components, by a walk over faces.
  std::vector<char> seen(mesh.n_faces(), 0);
  int components = 0;
  for (auto f0 : mesh.faces()) {
    if (seen[f0.idx()]) continue;
    ++components;
    std::vector<TriMesh::FaceHandle> stack{f0};
    seen[f0.idx()] = 1;
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (auto g : mesh.ff_range(f))
        if (!seen[g.idx()]) seen[g.idx()] = 1, stack.push_back(g);
    }
  }
  if (components != 1)
    throw InputError("surface has " + std::to_string(components) +
                     " connected components; a disk needs exactly one");
  boundaryLoop(mesh);  // throws unless exactly one boundary loop
  long vertices = 0;
  for (auto v : mesh.vertices())
    if (mesh.halfedge_handle(v).is_valid()) ++vertices;
  const long chi = vertices - static_cast<long>(mesh.n_edges()) + static_cast<long>(mesh.n_faces());
  if (chi != 1)
    throw InputError("surface has one boundary loop but Euler characteristic " + std::to_string(chi) +
                     " (genus " + std::to_string((1 - chi) / 2) + "); a disk has 1");
}

struct Quality {
  double meanEdge = 0, minAngleDeg = 180, longShare = 0, sliverShare = 0;
};

Quality measure(const TriMesh& mesh, double longEdge, double sliverDeg) {
  Quality q;
  long nLong = 0, nEdges = 0, nSliver = 0, nFaces = 0;
  for (auto e : mesh.edges()) {
    const double len = mesh.calc_edge_length(e);
    q.meanEdge += len;
    ++nEdges;
    if (longEdge > 0 && len > longEdge) ++nLong;
  }
  for (auto f : mesh.faces()) {
    Eigen::Vector3d p[3];
    int k = 0;
    for (auto v : mesh.fv_range(f)) p[k++] = pos(mesh, v);
    double minAngle = 180;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
      minAngle = std::min(minAngle, angle);
    }
    q.minAngleDeg = std::min(q.minAngleDeg, minAngle);
    if (minAngle < sliverDeg) ++nSliver;
    ++nFaces;
  }
  if (nEdges) q.meanEdge /= nEdges, q.longShare = double(nLong) / nEdges;
  if (nFaces) q.sliverShare = double(nSliver) / nFaces;
  return q;
}

bool isDisk(const TriMesh& mesh) {
  try {
    requireDisk(mesh);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

constexpr double kLongEdgeFactor = 1.5;   // "coarser than 1.5 × target"
constexpr double kLongEdgeShare = 0.05;   // ... for more than 5 % of the edges
constexpr double kSliverShare = 0.01;     // more than 1 % slivers
constexpr double kDenseFactor = 4.0;      // "far denser": more than 4 × the faces the target needs

// Dijkstra over the edges from every boundary vertex: the distance along S to ∂S per vertex.
std::vector<double> distanceToBoundary(const TriMesh& mesh, const std::vector<char>& boundary) {
  std::vector<double> d(mesh.n_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (size_t v = 0; v < boundary.size(); ++v)
    if (boundary[v]) {
      d[v] = 0;
      queue.push({0.0, (int)v});
    }
  while (!queue.empty()) {
    const auto [dv, v] = queue.top();
    queue.pop();
    if (dv > d[v]) continue;
    const auto vh = TriMesh::VertexHandle(v);
    for (auto w : mesh.vv_range(vh)) {
      const double dw = dv + (pos(mesh, w) - pos(mesh, vh)).norm();
      if (dw < d[w.idx()]) {
        d[w.idx()] = dw;
        queue.push({dw, w.idx()});
      }
    }
  }
  return d;
}

}  // namespace

struct Surface::Impl {
  TriMesh original;
  TriMesh working;
  SurfaceOptions options;
  SurfacePreparation prep;
  double area = 0;
  Eigen::AlignedBox3d bounds;
  std::unique_ptr<detail::MeshProjector> projector;
  std::unique_ptr<detail::ProjectionCache<detail::MeshProjection>> cache;
  std::vector<double> field;
  std::vector<int> sources;
  std::vector<char> workingBoundary;  // per working vertex: a boundary halfedge leaves it
  std::vector<double> rimDistance;    // per working vertex: shortest edge path to ∂S
  int centre = -1;

  SurfacePoint toSurfacePoint(const detail::MeshProjection& p) const {
    SurfacePoint s;
    s.point = p.point;
    s.normal = p.normal;
    s.distance = p.distance;
    s.onBoundary = p.onBoundary;
    s.face = p.face;
    if (!field.empty()) {
      const auto& fv = projector->faceVertices(p.face);
      s.field = std::clamp(p.bary[0] * field[fv[0]] + p.bary[1] * field[fv[1]] + p.bary[2] * field[fv[2]], 0.0, 1.0);
    }
    if (!rimDistance.empty() && p.face >= 0) {
      const auto& fv = projector->faceVertices(p.face);
      s.rimDistance = p.onBoundary ? 0.0
                                   : p.bary[0] * rimDistance[fv[0]] + p.bary[1] * rimDistance[fv[1]] +
                                         p.bary[2] * rimDistance[fv[2]];
    }
    return s;
  }
};

Surface::Surface(const TriMesh& input, const SurfaceOptions& options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  Impl& m = *impl_;
  m.options = options;
  m.original = input;
  m.original.garbage_collection();
  requireDisk(m.original);

  m.area = meshArea(m.original);
  for (auto v : m.original.vertices())
    if (m.original.halfedge_handle(v).is_valid()) m.bounds.extend(pos(m.original, v));
  if (!(m.area > 0)) throw InputError("surface has zero area");

  // Working copy: without isolated vertices (they would sit outside the field's domain).
  m.working = m.original;
  size_t isolated = 0;
  for (auto v : m.working.vertices())
    if (!m.working.halfedge_handle(v).is_valid()) ++isolated;
  if (isolated) {
    m.working.delete_isolated_vertices();
    m.working.garbage_collection();
    m.prep.warnings.push_back(std::to_string(isolated) + " isolated vertices dropped from the working copy");
  }

  SurfacePreparation& prep = m.prep;
  prep.inputVertices = static_cast<int>(m.original.n_vertices());
  prep.inputFaces = static_cast<int>(m.original.n_faces());
  const Quality q0 = measure(m.working, 0, options.sliverAngleDeg);
  double target = options.targetEdgeLength > 0 ? options.targetEdgeLength : q0.meanEdge;
  // Keep the remeshed copy below maxWorkingFaces (an equilateral face of edge t has area √3/4 t²).
  const double minTarget = std::sqrt(m.area / (0.4330127018922193 * options.maxWorkingFaces));
  if (target < minTarget) {
    prep.warnings.push_back("target edge length " + fmt(target) + " raised to " + fmt(minTarget) +
                            " to keep the working copy under " + std::to_string(options.maxWorkingFaces) +
                            " faces");
    target = minTarget;
  }
  const Quality q = measure(m.working, kLongEdgeFactor * target, options.sliverAngleDeg);
  prep.targetEdgeLength = target;
  prep.inputMeanEdge = q.meanEdge;
  prep.inputLongEdgeShare = q.longShare;
  prep.inputSliverShare = q.sliverShare;
  prep.inputMinAngleDeg = q.minAngleDeg;

  const bool coarse = q.longShare > kLongEdgeShare;
  const bool slivers = q.sliverShare > kSliverShare;
  // A huge input (a 1M-triangle scan grown at a few hundred panels) is first collapsed to what
  // the target needs, so that remeshing, the projection tree and the field stay small.
  const double neededFaces = m.area / (0.4330127018922193 * target * target);
  const bool dense = options.allowRemesh && (double)m.working.n_faces() > kDenseFactor * neededFaces &&
                     m.working.n_faces() > 2000;
  if (dense) {
    detail::simplifyToFaces(m.working, (std::size_t)std::max(1000.0, 2 * neededFaces));
    if (m.working.n_faces() == 0 || !isDisk(m.working)) {  // never seen: fall back to the input
      m.working = m.original;
      m.working.delete_isolated_vertices();
      m.working.garbage_collection();
      prep.warnings.push_back("simplification did not yield a disk; the input is remeshed as it is");
    } else {
      prep.simplified = true;
      prep.simplifiedFaces = (int)m.working.n_faces();
    }
  }
  if (!options.allowRemesh) {
    prep.reason = "remeshing disabled";
  } else if (coarse || slivers || dense) {
    TriMesh remeshed = m.working;
    detail::isotropicRemesh(remeshed, target, options.remeshIterations);
    if (remeshed.n_faces() > 0 && isDisk(remeshed)) {
      m.working = std::move(remeshed);
      prep.remeshed = true;
      prep.reason = std::string(prep.simplified ? "simplified (" + std::to_string(prep.inputFaces) + " faces, " +
                                                      fmt((double)prep.inputFaces / neededFaces) +
                                                      " x what the target needs) to " +
                                                      std::to_string(prep.simplifiedFaces) + " faces by edge collapse, then " : "") +
                    "remeshed" + (coarse || slivers ? ": " : "") +
                    (coarse ? fmt(100 * q.longShare) + "% of the edges longer than 1.5 x target" : "") +
                    (coarse && slivers ? ", " : "") +
                    (slivers ? fmt(100 * q.sliverShare) + "% slivers (min angle < " + fmt(options.sliverAngleDeg) +
                                   " deg)"
                             : "");
    } else {
      prep.reason = "remeshing did not yield a disk; the input is used as it is";
      prep.warnings.push_back(prep.reason);
    }
  } else {
    prep.reason = "input is fine enough and regular: used as it is";
  }
  const Quality qw = measure(m.working, 0, 0);
  prep.workingMeanEdge = qw.meanEdge;
  prep.workingMinAngleDeg = qw.minAngleDeg;
  prep.workingVertices = static_cast<int>(m.working.n_vertices());
  prep.workingFaces = static_cast<int>(m.working.n_faces());

  m.workingBoundary.assign(m.working.n_vertices(), 0);
  for (auto h : m.working.halfedges())
    if (m.working.is_boundary(h)) m.workingBoundary[m.working.from_vertex_handle(h).idx()] = 1;
  m.rimDistance = distanceToBoundary(m.working, m.workingBoundary);
  m.projector = std::make_unique<detail::MeshProjector>(m.working);
  if (m.projector->empty()) throw InputError("surface has only degenerate faces");
  m.cache = std::make_unique<detail::ProjectionCache<detail::MeshProjection>>(options.cacheEntries);
  m.centre = zome::harmonicCentreVertex(m.working);
}

Surface::~Surface() = default;

void Surface::setStart(const Eigen::Vector3d& start) {
  Impl& m = *impl_;
  if (!start.allFinite()) throw InputError("start point is not finite");
  const detail::MeshProjection p = m.projector->project(start);
  std::vector<int> sources;
  for (int v : m.projector->faceVertices(p.face))
    if (!m.workingBoundary[v]) sources.push_back(v);
  if (sources.empty()) {
    int best = -1;
    double bestD = 0;
    for (auto v : m.working.vertices()) {
      if (m.workingBoundary[v.idx()]) continue;
      const double d = (pos(m.working, v) - p.point).squaredNorm();
      if (best < 0 || d < bestD) best = v.idx(), bestD = d;
    }
    if (best < 0) throw InputError("surface has no interior vertex: remesh it finer (smaller target edge length)");
    sources.push_back(best);
  }
  m.field = harmonicField(m.working, sources);
  m.sources = std::move(sources);
}

void Surface::setStartVertex(int originalVertex) {
  const TriMesh& o = impl_->original;
  if (originalVertex < 0 || originalVertex >= static_cast<int>(o.n_vertices()))
    throw InputError("start vertex " + std::to_string(originalVertex) + " is out of range [0, " +
                     std::to_string(o.n_vertices()) + ")");
  setStart(pos(o, TriMesh::VertexHandle(originalVertex)));
}

const std::vector<int>& Surface::startVertices() const { return impl_->sources; }

Eigen::Vector3d Surface::harmonicCentre() const {
  return pos(impl_->working, TriMesh::VertexHandle(impl_->centre));
}
int Surface::harmonicCentreVertex() const { return impl_->centre; }

SurfacePoint Surface::project(const Eigen::Vector3d& x) const {
  if (!x.allFinite()) throw NumericError("projection of a non-finite point");
  const Impl& m = *impl_;
  return m.toSurfacePoint(m.cache->get(x, [&](const Eigen::Vector3d& q) { return m.projector->project(q); }));
}

SurfacePoint Surface::projectWithin(const Eigen::Vector3d& x, double limit) const {
  if (!x.allFinite()) throw NumericError("projection of a non-finite point");
  const detail::MeshProjection p = impl_->projector->project(x, limit);
  if (!p.far) return impl_->toSurfacePoint(p);
  SurfacePoint s;
  s.point = p.point;
  s.distance = p.distance;
  s.far = true;
  return s;
}

SurfacePoint Surface::projectUncached(const Eigen::Vector3d& x) const {
  if (!x.allFinite()) throw NumericError("projection of a non-finite point");
  return impl_->toSurfacePoint(impl_->projector->project(x));
}

ProjectionCacheStats Surface::cacheStats() const {
  return {impl_->cache->hits(), impl_->cache->misses(), impl_->cache->size()};
}

const TriMesh& Surface::original() const { return impl_->original; }
const TriMesh& Surface::working() const { return impl_->working; }
bool Surface::wasRemeshed() const { return impl_->prep.remeshed; }
const SurfacePreparation& Surface::preparation() const { return impl_->prep; }
double Surface::area() const { return impl_->area; }
Eigen::AlignedBox3d Surface::bounds() const { return impl_->bounds; }
const std::vector<double>& Surface::field() const { return impl_->field; }

}  // namespace zome
