// CGAL's AABB tree behind TriangleTree, and the mesh projection built on it. This is one of the
// two CGAL translation units of zome_mesh (the other is remesh.cpp).
#include "projection_cache.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "zome/error.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace zome::detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
// May the box [lo, hi] hold a point no farther from p than `bound` is? In plain doubles, erring
// towards yes by a relative margin far above the rounding of a few products, so that no box that
// holds a nearer point is ever skipped.
bool mayBeNearer(const Point& p, const Point& bound, const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  const double px = p.x(), py = p.y(), pz = p.z();
  const double bx = bound.x() - px, by = bound.y() - py, bz = bound.z() - pz;
  const double radius2 = bx * bx + by * by + bz * bz;
  const double q[3] = {px, py, pz};
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = q[i] < lo[i] ? lo[i] - q[i] : (q[i] > hi[i] ? q[i] - hi[i] : 0.0);
    d2 += d * d;
  }
  return d2 <= radius2 * (1 + 1e-9);
}

// CGAL's traits with two shortcuts of the closest-point traversal, both by mayBeNearer, so the
// closest point is CGAL's but where two points lie at exactly the same distance (the benchmark's
// models are byte-identical):
// - the node test ("may the sphere about p through `bound` meet the box?") in plain doubles,
//   where CGAL builds a Sphere_3 and runs a filtered exact predicate per node (about 3 % less CPU
//   per growth);
// - a triangle's own box before its projection: CGAL's closest point of a primitive projects the
//   query onto the triangle first and compares after, though most triangles a traversal reaches
//   lie wholly farther than the best point so far (a leaf box holds two). Where even the box lies
//   farther, CGAL's rule would return the bound, and so does this; nearer triangles go through
//   CGAL's own functor (about 4 % less CPU).
struct Traits : CGAL::AABB_traits<K, Primitive> {
  class Compare_distance {
  public:
    CGAL::Comparison_result operator()(const Point& p, const CGAL::Bbox_3& box, const Point& bound) const {
      return mayBeNearer(p, bound, {box.xmin(), box.ymin(), box.zmin()}, {box.xmax(), box.ymax(), box.zmax()})
                 ? CGAL::SMALLER
                 : CGAL::LARGER;
    }
  };
  Compare_distance compare_distance_object() const { return Compare_distance(); }

  class Closest_point {
    const Traits& traits_;

  public:
    explicit Closest_point(const Traits& traits) : traits_(traits) {}
    Point operator()(const Point& p, const Primitive& pr, const Point& bound) const {
      const Triangle& t = pr.datum();
      std::array<double, 3> lo{}, hi{};
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min({t[0][i], t[1][i], t[2][i]});
        hi[i] = std::max({t[0][i], t[1][i], t[2][i]});
      }
      if (!mayBeNearer(p, bound, lo, hi)) return bound;
      return CGAL::AABB_traits<K, Primitive>::Closest_point(traits_)(p, pr, bound);
    }
  };
  Closest_point closest_point_object() const { return Closest_point(*this); }
};
using Tree = CGAL::AABB_tree<Traits>;

Point toCgal(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
}  // namespace

struct TriangleTree::Impl {
  std::vector<Triangle> triangles;  // the usable triangles (the tree points into this vector)
  std::vector<int> ids;             // their indices in the caller's list
  Tree tree;

  Hit hitOf(const Tree::Point_and_primitive_id& pp, const Eigen::Vector3d& x) const {
    Hit hit;
    hit.point = {pp.first.x(), pp.first.y(), pp.first.z()};
    hit.triangle = ids[static_cast<size_t>(pp.second - triangles.cbegin())];
    hit.squaredDistance = (hit.point - x).squaredNorm();
    return hit;
  }
};

TriangleTree::TriangleTree(const std::vector<std::array<Eigen::Vector3d, 3>>& triangles)
    : impl_(std::make_unique<Impl>()) {
  impl_->triangles.reserve(triangles.size());
  impl_->ids.reserve(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    if (!t[0].allFinite() || !t[1].allFinite() || !t[2].allFinite()) continue;
    Point a = toCgal(t[0]), b = toCgal(t[1]), c = toCgal(t[2]);
    if (CGAL::collinear(a, b, c)) continue;
    impl_->triangles.emplace_back(a, b, c);
    impl_->ids.push_back(static_cast<int>(i));
  }
  if (!impl_->triangles.empty()) {
    impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
    // Build both the tree and the KD-tree of hints now, so that concurrent const queries never
    // trigger a lazy build.
    impl_->tree.build();
    impl_->tree.accelerate_distance_queries();
    (void)impl_->tree.closest_point(impl_->triangles.front().vertex(0));
  }
}

TriangleTree::~TriangleTree() = default;

bool TriangleTree::empty() const { return impl_->triangles.empty(); }

TriangleTree::Hit TriangleTree::closest(const Eigen::Vector3d& x) const {
  return impl_->hitOf(impl_->tree.closest_point_and_primitive(toCgal(x)), x);
}

TriangleTree::Hit TriangleTree::closest(const Eigen::Vector3d& x, double limit) const {
  // CGAL's closest_point(q) is closest_point(q, best_hint(q)) (the nearest reference point of
  // the KD-tree bounds the traversal). Where that hint lies beyond the limit, a stand-in point at
  // the limit bounds it instead: every box farther than the limit is skipped, and the result is
  // the stand-in itself exactly when no triangle lies closer. Where a triangle does, the
  // traversal finds the same closest point as with the hint (its box meets both spheres).
  const Point q = toCgal(x);
  auto hint = impl_->tree.best_hint(q);
  if (CGAL::squared_distance(q, hint.first) <= limit * limit)
    return impl_->hitOf(impl_->tree.closest_point_and_primitive(q, hint), x);
  const Point standIn(x.x() + limit, x.y(), x.z());
  if (!(standIn.x() > x.x())) return closest(x);  // a limit below the resolution of x: search in full
  hint.first = standIn;
  const auto pp = impl_->tree.closest_point_and_primitive(q, hint);
  if (!(pp.first == standIn)) return impl_->hitOf(pp, x);
  Hit hit;
  hit.far = true;
  hit.point = {standIn.x(), standIn.y(), standIn.z()};
  hit.squaredDistance = (hit.point - x).squaredNorm();
  return hit;
}

// ---------------------------------------------------------------------------------------------

Eigen::Vector3d barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denom = d00 * d11 - d01 * d01;
  const double scale = std::max({d00, d11, (c - b).squaredNorm()});
  if (denom > 1e-12 * scale * scale) {
    double v = (d11 * d20 - d01 * d21) / denom;
    double w = (d00 * d21 - d01 * d20) / denom;
    double u = 1.0 - v - w;
    if (u >= 0 && v >= 0 && w >= 0) return {u, v, w};
    // Slightly outside (rounding): clamp and renormalise.
    u = std::max(u, 0.0), v = std::max(v, 0.0), w = std::max(w, 0.0);
    const double s = u + v + w;
    if (s > 0) return {u / s, v / s, w / s};
  }
  // Needle or cap: the closest point on the three edges decides.
  const Eigen::Vector3d corners[3] = {a, b, c};
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d result(1, 0, 0);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& s = corners[k];
    const Eigen::Vector3d& e = corners[(k + 1) % 3];
    const Eigen::Vector3d d = e - s;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist2 = (s + t * d - p).squaredNorm();
    if (dist2 < best) {
      best = dist2;
      result.setZero();
      result[k] = 1.0 - t;
      result[(k + 1) % 3] = t;
    }
  }
  return result;
}

std::vector<Eigen::Vector3d> vertexNormals(const TriMesh& mesh) {
  std::vector<Eigen::Vector3d> sum(mesh.n_vertices(), Eigen::Vector3d::Zero());
  std::vector<double> largest(mesh.n_vertices(), 0.0);
  std::vector<Eigen::Vector3d> largestNormal(mesh.n_vertices(), Eigen::Vector3d::UnitZ());
  for (auto f : mesh.faces()) {
    std::array<int, 3> v{};
    int k = 0;
    for (auto fv : mesh.fv_range(f)) v[k++] = fv.idx();
    const auto& p0 = mesh.point(OpenMesh::VertexHandle(v[0]));
    const auto& p1 = mesh.point(OpenMesh::VertexHandle(v[1]));
    const auto& p2 = mesh.point(OpenMesh::VertexHandle(v[2]));
    const Eigen::Vector3d a(p0[0], p0[1], p0[2]), b(p1[0], p1[1], p1[2]), c(p2[0], p2[1], p2[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    for (int i : v) {
      sum[i] += n;
      if (len > largest[i]) largest[i] = len, largestNormal[i] = n / len;
    }
  }
  for (size_t i = 0; i < sum.size(); ++i) {
    const double len = sum[i].norm();
    sum[i] = len > 0 && std::isfinite(len) ? Eigen::Vector3d(sum[i] / len) : largestNormal[i];
  }
  return sum;
}

std::vector<std::array<Eigen::Vector3d, 3>> MeshProjector::triangles(const TriMesh& mesh) {
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  out.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::array<Eigen::Vector3d, 3> t;
    int k = 0;
    for (auto fv : mesh.fv_range(f)) {
      const auto& p = mesh.point(fv);
      t[k++] = {p[0], p[1], p[2]};
    }
    out.push_back(t);
  }
  return out;
}

MeshProjector::MeshProjector(const TriMesh& mesh) : tree_(triangles(mesh)) {
  size_t live = 0;
  for (auto f : mesh.faces()) (void)f, ++live;
  ZOME_ASSERT(live == mesh.n_faces(), "MeshProjector needs a garbage-collected mesh");
  faceVertices_.resize(mesh.n_faces());
  edgeOnBoundary_.resize(mesh.n_faces());
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto fv : mesh.fv_range(f)) faceVertices_[f.idx()][k++] = fv.idx();
    // The edge opposite corner k joins corners k+1 and k+2.
    for (auto fh : mesh.fh_range(f)) {
      const int from = mesh.from_vertex_handle(fh).idx();
      const int to = mesh.to_vertex_handle(fh).idx();
      const bool boundary = mesh.is_boundary(mesh.opposite_halfedge_handle(fh));
      for (int c = 0; c < 3; ++c) {
        const int u = faceVertices_[f.idx()][(c + 1) % 3], w = faceVertices_[f.idx()][(c + 2) % 3];
        if ((u == from && w == to) || (u == to && w == from)) edgeOnBoundary_[f.idx()][c] = boundary;
      }
    }
  }
  vertexOnBoundary_.assign(mesh.n_vertices(), false);
  for (auto h : mesh.halfedges())
    if (mesh.is_boundary(h)) vertexOnBoundary_[mesh.from_vertex_handle(h).idx()] = true;
  points_.resize(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    points_[v.idx()] = {p[0], p[1], p[2]};
  }
  normals_ = vertexNormals(mesh);
}

MeshProjection MeshProjector::project(const Eigen::Vector3d& x) const { return fromHit(tree_.closest(x)); }

MeshProjection MeshProjector::project(const Eigen::Vector3d& x, double limit) const {
  return fromHit(tree_.closest(x, limit));
}

MeshProjection MeshProjector::fromHit(const TriangleTree::Hit& hit) const {
  MeshProjection r;
  if (hit.far) {
    r.far = true;
    r.point = hit.point;
    r.distance = std::sqrt(hit.squaredDistance);
    return r;
  }
  r.point = hit.point;
  r.distance = std::sqrt(hit.squaredDistance);
  r.face = hit.triangle;
  const auto& fv = faceVertices_[hit.triangle];
  r.bary = barycentric(hit.point, points_[fv[0]], points_[fv[1]], points_[fv[2]]);
  Eigen::Vector3d n = r.bary[0] * normals_[fv[0]] + r.bary[1] * normals_[fv[1]] + r.bary[2] * normals_[fv[2]];
  const double len = n.norm();
  if (len > 1e-12) {
    r.normal = n / len;
  } else {  // opposite vertex normals cancel (a fold): fall back to the face normal
    const Eigen::Vector3d fn = (points_[fv[1]] - points_[fv[0]]).cross(points_[fv[2]] - points_[fv[0]]);
    r.normal = fn.normalized();
  }
  // On ∂S: on a boundary edge (its opposite barycentric vanishes) or at a boundary vertex.
  constexpr double kTol = 1e-9;
  for (int c = 0; c < 3 && !r.onBoundary; ++c) {
    if (r.bary[c] <= kTol && edgeOnBoundary_[hit.triangle][c]) r.onBoundary = true;
    if (r.bary[c] >= 1.0 - kTol && vertexOnBoundary_[fv[c]]) r.onBoundary = true;
  }
  return r;
}

}  // namespace zome::detail
