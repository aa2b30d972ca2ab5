#pragma once
/// @file geometry.hpp
/// Exact geometric predicates on Zome points (GVec3 over Z[φ]). Every answer is decided with
/// Golden arithmetic (Golden::sign is exact), so there is no epsilon anywhere: "inside", "on",
/// "touching" and "coplanar" mean exactly what they say. Products of up to three coordinate
/// differences are formed; with coefficients of a few thousand this stays far inside 64 bits, and
/// an overflow throws NumericError instead of giving a wrong answer.
///
/// Conventions: polygons are vectors of corners in cyclic order; segments and triangles are
/// closed point sets (endpoints, edges and corners belong to them).
#include <vector>

#include "zome/gvec.hpp"

namespace zome {

/// Sign of det[b−a, c−a, d−a]: +1 if d lies on the side of plane (a,b,c) that the normal
/// (b−a)×(c−a) points to, −1 on the other side, 0 if the four points are coplanar.
int orient3d(const GVec3& a, const GVec3& b, const GVec3& c, const GVec3& d);

/// True iff a, b, c lie on one line (includes coincident points).
bool collinear(const GVec3& a, const GVec3& b, const GVec3& c);

/// True iff every point of `pts` lies in one plane (always true for fewer than 4 points).
bool coplanar(const std::vector<GVec3>& pts);

/// Exact vector area of a polygon (Newell): Σ p_i × p_{i+1}. For a planar polygon it is normal to
/// the plane, points to the side from which the corners run counter-clockwise, and has length
/// twice the area. Zero for a degenerate polygon.
GVec3 polygonNormal(const std::vector<GVec3>& pts);

/// True iff `pts` (n ≥ 3 corners) is a planar, simple, strictly convex polygon: every corner turns
/// the same way, no corner is straight or reflex (so no two adjacent edges are parallel), no
/// corner repeats, and every corner lies strictly on the inner side of every edge it is not on.
bool strictlyConvexPlanar(const std::vector<GVec3>& pts);

/// True iff p lies on segment ab strictly between a and b (a ≠ b; p ≠ a, p ≠ b).
bool strictlyInsideSegment(const GVec3& p, const GVec3& a, const GVec3& b);

/// True iff the closed segments pq and ab share a point (any dimension; degenerate segments,
/// i.e. points, are allowed).
bool segmentsIntersect(const GVec3& p, const GVec3& q, const GVec3& a, const GVec3& b);

/// How a closed segment meets a closed, non-degenerate triangle.
enum class SegmentTriangle {
  Disjoint,        ///< no common point
  Crossing,        ///< the segment meets the triangle's plane in one point, which lies in the triangle
  CoplanarOverlap  ///< segment and triangle are coplanar and share at least one point
};

/// Classifies closed segment pq against closed triangle abc.
/// @pre a, b, c not collinear (throws zome::Error otherwise).
SegmentTriangle segmentTriangle(const GVec3& p, const GVec3& q, const GVec3& a, const GVec3& b, const GVec3& c);

/// How two closed, non-degenerate triangles meet.
enum class TriangleTriangle {
  Disjoint,        ///< no common point
  Crossing,        ///< not coplanar; they share a point or a segment
  CoplanarOverlap  ///< coplanar and sharing at least one point
};

/// Classifies closed triangles (a0,a1,a2) and (b0,b1,b2).
/// @pre neither triangle is degenerate (throws zome::Error otherwise).
TriangleTriangle triangleTriangle(const GVec3& a0, const GVec3& a1, const GVec3& a2, const GVec3& b0,
                                  const GVec3& b1, const GVec3& b2);

/// True iff the closed triangles share any point.
inline bool trianglesIntersect(const GVec3& a0, const GVec3& a1, const GVec3& a2, const GVec3& b0,
                               const GVec3& b1, const GVec3& b2) {
  return triangleTriangle(a0, a1, a2, b0, b1, b2) != TriangleTriangle::Disjoint;
}

/// True iff direction w lies in the closed angle span {s·u + t·v : s, t ≥ 0} of a corner.
/// @pre u, v not parallel; w in the plane of u and v (not checked: callers test coplanarity).
bool inAngleSpan(const GVec3& w, const GVec3& u, const GVec3& v);

/// True iff the closed angle spans (u1,u2) and (v1,v2), both with apex at the origin and opening
/// less than 180°, share a point other than the apex. This is the node-based intersection test
/// [Zimmer et al. 2014, §3.2.2, Fig. 8]: coplanar spans overlap, or the axis where the two planes meet
/// lies (in one of its two senses) in both spans.
/// @pre u1 ∦ u2 and v1 ∦ v2 (a parallel pair is not the corner of a convex panel; it returns true).
bool angleSpansOverlap(const GVec3& u1, const GVec3& u2, const GVec3& v1, const GVec3& v2);

}  // namespace zome
