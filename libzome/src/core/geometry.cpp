#include "zome/geometry.hpp"

#include "zome/error.hpp"

namespace zome {

namespace {

// Sign of the 2D orientation of (a, b, c) inside a plane with normal n, computed on the coordinate
// plane that drops axis k (n[k] ≠ 0, so the projection is one-to-one on the plane). Only products
// of two differences are formed; the factor sign(n[k]) makes the answer agree with the 3D sense
// sign(((b−a)×(c−a))·n).
struct PlaneFrame {
  int i = 0, j = 1;  // kept axes
  int flip = 1;      // sign(n[k]) with the right-handed order of (i, j, k)

  explicit PlaneFrame(const GVec3& n) {
    int k = -1;
    for (int t = 0; t < 3; ++t)
      if (!n[t].isZero()) {
        k = t;
        break;
      }
    ZOME_ASSERT(k >= 0, "plane frame of a zero normal");
    i = (k + 1) % 3;
    j = (k + 2) % 3;
    flip = n[k].sign();
  }
  int orient(const GVec3& a, const GVec3& b, const GVec3& c) const {
    const Golden ux = b[i] - a[i], uy = b[j] - a[j], vx = c[i] - a[i], vy = c[j] - a[j];
    return flip * (ux * vy - uy * vx).sign();
  }
};

// p on the closed segment ab, given that a, b, p are collinear.
bool onCollinearSegment(const GVec3& p, const GVec3& a, const GVec3& b) {
  return dot(p - a, b - a).sign() >= 0 && dot(p - b, a - b).sign() >= 0;
}

bool pointOnSegment(const GVec3& p, const GVec3& a, const GVec3& b) {
  return collinear(a, b, p) && onCollinearSegment(p, a, b);
}

// Closed segments pq and ab that are known to be coplanar (in a plane with normal frame f).
bool coplanarSegmentsIntersect(const PlaneFrame& f, const GVec3& p, const GVec3& q, const GVec3& a,
                               const GVec3& b) {
  const int o1 = f.orient(p, q, a), o2 = f.orient(p, q, b);
  const int o3 = f.orient(a, b, p), o4 = f.orient(a, b, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && pointOnSegment(a, p, q)) return true;
  if (o2 == 0 && pointOnSegment(b, p, q)) return true;
  if (o3 == 0 && pointOnSegment(p, a, b)) return true;
  if (o4 == 0 && pointOnSegment(q, a, b)) return true;
  return false;
}

// p in the closed triangle abc, all in one plane with frame f.
bool coplanarPointInTriangle(const PlaneFrame& f, const GVec3& p, const GVec3& a, const GVec3& b,
                             const GVec3& c) {
  const int s = f.orient(a, b, c);
  return f.orient(a, b, p) * s >= 0 && f.orient(b, c, p) * s >= 0 && f.orient(c, a, p) * s >= 0;
}

}  // namespace

int orient3d(const GVec3& a, const GVec3& b, const GVec3& c, const GVec3& d) {
  return triple(b - a, c - a, d - a).sign();
}

bool collinear(const GVec3& a, const GVec3& b, const GVec3& c) { return cross(b - a, c - a).isZero(); }

bool coplanar(const std::vector<GVec3>& pts) {
  const size_t n = pts.size();
  if (n < 4) return true;
  // Find a non-degenerate triangle to define the plane; if none, all points are collinear.
  for (size_t j = 1; j < n; ++j) {
    if (pts[j] == pts[0]) continue;
    for (size_t k = j + 1; k < n; ++k) {
      if (collinear(pts[0], pts[j], pts[k])) continue;
      for (size_t m = 1; m < n; ++m)
        if (orient3d(pts[0], pts[j], pts[k], pts[m]) != 0) return false;
      return true;
    }
    return true;  // every point on the line through pts[0], pts[j]
  }
  return true;  // all points equal
}

GVec3 polygonNormal(const std::vector<GVec3>& pts) {
  GVec3 n;
  const size_t k = pts.size();
  if (k < 3) return n;
  // Relative to the first corner keeps the numbers small (the sum is translation invariant).
  for (size_t i = 1; i + 1 < k; ++i) n += cross(pts[i] - pts[0], pts[i + 1] - pts[0]);
  return n;
}

bool strictlyConvexPlanar(const std::vector<GVec3>& pts) {
  const size_t n = pts.size();
  if (n < 3) return false;
  if (!coplanar(pts)) return false;
  const GVec3 normal = cross(pts[1] - pts[0], pts[2] - pts[0]);
  if (normal.isZero()) return false;
  const PlaneFrame f(normal);
  // Every corner strictly to the left of every edge it does not belong to. This implies distinct
  // corners, strictly convex corners (no straight corner, no parallel adjacent edges) and a simple
  // boundary winding once (a pentagram fails it).
  int sense = 0;
  for (size_t e = 0; e < n; ++e) {
    const GVec3& a = pts[e];
    const GVec3& b = pts[(e + 1) % n];
    for (size_t m = 0; m < n; ++m) {
      if (m == e || m == (e + 1) % n) continue;
      const int o = f.orient(a, b, pts[m]);
      if (o == 0) return false;
      if (sense == 0) sense = o;
      if (o != sense) return false;
    }
  }
  return true;
}

bool strictlyInsideSegment(const GVec3& p, const GVec3& a, const GVec3& b) {
  if (a == b || p == a || p == b) return false;
  return collinear(a, b, p) && dot(p - a, b - a).sign() > 0 && dot(p - b, a - b).sign() > 0;
}

bool segmentsIntersect(const GVec3& p, const GVec3& q, const GVec3& a, const GVec3& b) {
  if (p == q) return pointOnSegment(p, a, b);
  if (a == b) return pointOnSegment(a, p, q);
  if (orient3d(p, q, a, b) != 0) return false;  // skew lines
  GVec3 n = cross(q - p, b - a);
  if (n.isZero()) {
    // Parallel: collinear lines can overlap; distinct parallel lines never meet.
    if (!collinear(p, q, a)) return false;
    return onCollinearSegment(a, p, q) || onCollinearSegment(b, p, q) || onCollinearSegment(p, a, b);
  }
  return coplanarSegmentsIntersect(PlaneFrame(n), p, q, a, b);
}

SegmentTriangle segmentTriangle(const GVec3& p, const GVec3& q, const GVec3& a, const GVec3& b, const GVec3& c) {
  const GVec3 n = cross(b - a, c - a);
  if (n.isZero()) throw Error("segmentTriangle: degenerate triangle");
  const int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
  if (sp * sq > 0) return SegmentTriangle::Disjoint;
  if (sp == 0 && sq == 0) {
    const PlaneFrame f(n);
    if (coplanarPointInTriangle(f, p, a, b, c) || coplanarPointInTriangle(f, q, a, b, c) ||
        coplanarSegmentsIntersect(f, p, q, a, b) || coplanarSegmentsIntersect(f, p, q, b, c) ||
        coplanarSegmentsIntersect(f, p, q, c, a))
      return SegmentTriangle::CoplanarOverlap;
    return SegmentTriangle::Disjoint;
  }
  // The segment meets the plane in exactly one point X (an endpoint when sp or sq is 0). X lies in
  // the closed triangle iff the line pq passes no edge on the outside: the three signed volumes
  // spanned with the edges are never of opposite strict signs.
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  const bool pos = s1 > 0 || s2 > 0 || s3 > 0, neg = s1 < 0 || s2 < 0 || s3 < 0;
  return (pos && neg) ? SegmentTriangle::Disjoint : SegmentTriangle::Crossing;
}

TriangleTriangle triangleTriangle(const GVec3& a0, const GVec3& a1, const GVec3& a2, const GVec3& b0,
                                  const GVec3& b1, const GVec3& b2) {
  if (collinear(a0, a1, a2) || collinear(b0, b1, b2)) throw Error("triangleTriangle: degenerate triangle");
  // Quick rejection: one triangle strictly on one side of the other's plane.
  const int s0 = orient3d(a0, a1, a2, b0), s1 = orient3d(a0, a1, a2, b1), s2 = orient3d(a0, a1, a2, b2);
  if ((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0)) return TriangleTriangle::Disjoint;
  const bool coplanarPair = s0 == 0 && s1 == 0 && s2 == 0;
  if (!coplanarPair) {
    const int t0 = orient3d(b0, b1, b2, a0), t1 = orient3d(b0, b1, b2, a1), t2 = orient3d(b0, b1, b2, a2);
    if ((t0 > 0 && t1 > 0 && t2 > 0) || (t0 < 0 && t1 < 0 && t2 < 0)) return TriangleTriangle::Disjoint;
  }
  // Two closed triangles share a point iff an edge of one meets the other: the intersection is
  // convex, and its boundary (or, for a contained triangle, the inner triangle's edges) lies on
  // some triangle's edge.
  const GVec3* A[3] = {&a0, &a1, &a2};
  const GVec3* B[3] = {&b0, &b1, &b2};
  for (int e = 0; e < 3; ++e) {
    if (segmentTriangle(*A[e], *A[(e + 1) % 3], b0, b1, b2) != SegmentTriangle::Disjoint ||
        segmentTriangle(*B[e], *B[(e + 1) % 3], a0, a1, a2) != SegmentTriangle::Disjoint)
      return coplanarPair ? TriangleTriangle::CoplanarOverlap : TriangleTriangle::Crossing;
  }
  return TriangleTriangle::Disjoint;
}

bool inAngleSpan(const GVec3& w, const GVec3& u, const GVec3& v) {
  const GVec3 n = cross(u, v);
  return dot(cross(u, w), n).sign() >= 0 && dot(cross(w, v), n).sign() >= 0;
}

bool angleSpansOverlap(const GVec3& u1, const GVec3& u2, const GVec3& v1, const GVec3& v2) {
  const GVec3 nu = cross(u1, u2), nv = cross(v1, v2);
  if (nu.isZero() || nv.isZero()) return true;
  const GVec3 axis = cross(nu, nv);
  if (axis.isZero()) {
    // Coplanar: two closed sectors of less than 180° overlap beyond the apex iff a boundary ray of
    // one lies in the other.
    return inAngleSpan(v1, u1, u2) || inAngleSpan(v2, u1, u2) || inAngleSpan(u1, v1, v2) ||
           inAngleSpan(u2, v1, v2);
  }
  // Different planes meet in a line through the apex; the spans overlap iff one of its two rays
  // lies in both.
  if (inAngleSpan(axis, u1, u2) && inAngleSpan(axis, v1, v2)) return true;
  const GVec3 back = -axis;
  return inAngleSpan(back, u1, u2) && inAngleSpan(back, v1, v2);
}

}  // namespace zome
