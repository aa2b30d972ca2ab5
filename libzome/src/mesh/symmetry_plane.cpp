// The symmetry plane Σ against the surface (doubles): the section S ∩ Σ, the residual of S against
// its mirror image, the plane fit, and the in-plane rotation that follows the section.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "zome/error.hpp"
#include "zome/symmetry.hpp"

namespace zome {

namespace {

Eigen::Vector3d pointOf(const TriMesh& m, TriMesh::VertexHandle v) {
  const auto p = m.point(v);
  return {p[0], p[1], p[2]};
}

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& x) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

double diagonal(const TriMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (auto v : mesh.vertices()) box.extend(pointOf(mesh, v));
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

}  // namespace

std::pair<Eigen::Vector3d, Eigen::Vector3d> SymmetryPlane::inPlaneAxes() const {
  const Eigen::Vector3d n = normal.normalized();
  Eigen::Index k = 0;
  n.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d u = n.cross(Eigen::Vector3d::Unit(k)).normalized();
  return {u, n.cross(u)};
}

SymmetryPlane SymmetryPlane::translated(double distance) const { return {point + distance * normal, normal}; }

SymmetryPlane SymmetryPlane::turned(const Eigen::Vector3d& axis, double angle) const {
  return {point, (Eigen::AngleAxisd(angle, axis.normalized()) * normal).normalized()};
}

double PlaneSection::length() const {
  double l = 0;
  for (const auto& s : segments) l += (s.second - s.first).norm();
  return l;
}

Eigen::Vector3d PlaneSection::closestPoint(const Eigen::Vector3d& x) const {
  ZOME_ASSERT(!segments.empty(), "closest point of an empty plane section");
  Eigen::Vector3d best = segments.front().first;
  double bd = std::numeric_limits<double>::infinity();
  for (const auto& s : segments) {
    const Eigen::Vector3d c = closestOnSegment(s.first, s.second, x);
    const double d = (c - x).squaredNorm();
    if (d < bd) {
      bd = d;
      best = c;
    }
  }
  return best;
}

PlaneSection planeSection(const TriMesh& mesh, const SymmetryPlane& plane) {
  PlaneSection out;
  for (auto f : mesh.faces()) {
    std::array<Eigen::Vector3d, 3> p;
    std::array<double, 3> d;
    int i = 0;
    for (auto v : mesh.fv_range(f)) {
      p[i] = pointOf(mesh, v);
      d[i] = plane.signedDistance(p[i]);
      ++i;
    }
    // Crossing points on the edges whose ends lie strictly on opposite sides, or on the plane.
    std::vector<Eigen::Vector3d> cut;
    for (int e = 0; e < 3; ++e) {
      const int a = e, b = (e + 1) % 3;
      if (d[a] == 0) cut.push_back(p[a]);
      if ((d[a] < 0 && d[b] > 0) || (d[a] > 0 && d[b] < 0)) cut.push_back(p[a] + (d[a] / (d[a] - d[b])) * (p[b] - p[a]));
    }
    if (cut.size() >= 2 && (cut[0] - cut[1]).squaredNorm() > 0) out.segments.emplace_back(cut[0], cut[1]);
  }
  return out;
}

double symmetryResidual(const TriMesh& mesh, const SurfaceQuery& surface, const SymmetryPlane& plane, int maxSamples) {
  const int n = (int)mesh.n_vertices();
  const double diag = diagonal(mesh);
  if (n == 0 || !(diag > 0)) throw InputError("the surface has no extent: no symmetry can be measured");
  const int step = std::max(1, n / std::max(1, maxSamples));
  std::vector<Eigen::Vector3d> samples;
  for (int i = 0; i < n; i += step) samples.push_back(pointOf(mesh, TriMesh::VertexHandle(i)));
  std::vector<double> d2(samples.size());
  const long m = (long)samples.size();
#pragma omp parallel for schedule(static) if (m > 64)
  for (long i = 0; i < m; ++i) {
    const double d = surface.project(plane.reflect(samples[i])).distance;
    d2[i] = d * d;
  }
  double sum = 0;
  for (double x : d2) sum += x;  // sequential: the same sum whatever the thread count
  return std::sqrt(sum / (double)m) / diag;
}

SymmetryFit fitSymmetryPlane(const TriMesh& mesh, const SurfaceQuery& surface) {
  // Area-weighted centroid and covariance of the triangles (their centroids).
  double area = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  std::vector<std::pair<Eigen::Vector3d, double>> tris;
  for (auto f : mesh.faces()) {
    std::array<Eigen::Vector3d, 3> p;
    int i = 0;
    for (auto v : mesh.fv_range(f)) p[i++] = pointOf(mesh, v);
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const Eigen::Vector3d g = (p[0] + p[1] + p[2]) / 3.0;
    tris.emplace_back(g, a);
    area += a;
    c += a * g;
  }
  if (!(area > 0)) throw InputError("the surface has no area: no symmetry plane can be fitted");
  c /= area;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& t : tris) cov += t.second * (t.first - c) * (t.first - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const double diag = diagonal(mesh);

  SymmetryFit best;
  best.residual = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  auto residualOf = [&](const SymmetryPlane& p) {
    ++evaluations;
    return symmetryResidual(mesh, surface, p, 300);
  };
  std::array<SymmetryPlane, 3> start;
  std::array<double, 3> startResidual;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d n = eig.eigenvectors().col(axis).normalized();
    // A deterministic sign: the largest coordinate positive.
    int big = 0;
    n.cwiseAbs().maxCoeff(&big);
    if (n[big] < 0) n = -n;
    start[axis] = {c, n};
    startResidual[axis] = residualOf(start[axis]);
  }
  const double bestStart = *std::min_element(startResidual.begin(), startResidual.end());
  for (int axis = 0; axis < 3; ++axis) {
    // Candidates far worse than the best one are not refined (a principal plane of a nearly
    // symmetric surface starts close to its mirror plane).
    if (startResidual[axis] > 3.0 * bestStart + 1e-3) continue;
    SymmetryPlane p = start[axis];
    const Eigen::Vector3d n = p.normal;
    double r = startResidual[axis];
    // Pattern search: tilt the normal about two axes ⟂ n, shift along n; halve the steps when no
    // move improves.
    const Eigen::Vector3d e1 = n.unitOrthogonal();
    double angle = 0.05, shift = 0.01 * diag;
    for (int round = 0; round < 40 && angle > 1e-3; ++round) {
      bool moved = false;
      const Eigen::Vector3d u1 = p.normal.cross(e1).normalized().cross(p.normal).normalized();
      const Eigen::Vector3d u2 = p.normal.cross(u1).normalized();
      for (int k = 0; k < 6; ++k) {
        SymmetryPlane q = p;
        const double s = (k % 2 == 0) ? 1.0 : -1.0;
        if (k < 2) q.normal = (p.normal + s * std::tan(angle) * u1).normalized();
        else if (k < 4) q.normal = (p.normal + s * std::tan(angle) * u2).normalized();
        else q.point = p.point + s * shift * p.normal;
        const double rq = residualOf(q);
        if (rq < r) {
          r = rq;
          p = q;
          moved = true;
        }
      }
      if (!moved) {
        angle *= 0.5;
        shift *= 0.5;
      }
    }
    if (r < best.residual) {
      best.plane = p;
      best.residual = r;
    }
  }
  // The final figure with the full sample count (the search used fewer samples).
  best.residual = symmetryResidual(mesh, surface, best.plane);
  best.evaluations = evaluations + 1;
  // Put the plane's point at the foot of the centroid (a canonical point on Σ).
  best.plane.point = c - best.plane.normal.dot(c - best.plane.point) * best.plane.normal;
  return best;
}

}  // namespace zome
