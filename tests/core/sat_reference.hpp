#pragma once
// Independent reference for the exact intersection tests: the separating-axis test on exact
// points. Shared by tests/core/geometry_test.cpp and tests/core/intersect_test.cpp.
#include <algorithm>
#include <vector>

#include "zome/gvec.hpp"

namespace zome::reference {

inline Golden minDot(const std::vector<GVec3>& pts, const GVec3& axis) {
  Golden m = dot(pts[0], axis);
  for (const GVec3& p : pts) m = std::min(m, dot(p, axis));
  return m;
}
inline Golden maxDot(const std::vector<GVec3>& pts, const GVec3& axis) {
  Golden m = dot(pts[0], axis);
  for (const GVec3& p : pts) m = std::max(m, dot(p, axis));
  return m;
}

// Independent reference: separating-axis test for two closed flat convex polygons (or segments) in
// 3D. They are disjoint iff one of the candidate axes (plane normals, in-plane edge normals, edge
// cross products) separates their projections strictly.
inline bool satIntersect(const std::vector<GVec3>& a, const std::vector<GVec3>& b) {
  std::vector<GVec3> axes;
  auto edges = [](const std::vector<GVec3>& p) {
    std::vector<GVec3> e;
    for (size_t i = 0; i < p.size(); ++i) e.push_back(p[(i + 1) % p.size()] - p[i]);
    return e;
  };
  const auto ea = edges(a), eb = edges(b);
  GVec3 na, nb;
  if (a.size() >= 3) na = cross(ea[0], ea[1]);
  if (b.size() >= 3) nb = cross(eb[0], eb[1]);
  axes.push_back(na);
  axes.push_back(nb);
  for (const auto& e : ea) {
    axes.push_back(cross(na, e));
    axes.push_back(cross(nb, e));
    for (const auto& f : eb) axes.push_back(cross(e, f));
  }
  for (const auto& f : eb) {
    axes.push_back(cross(nb, f));
    axes.push_back(cross(na, f));
  }
  // Segments have no normal: add the edge directions and the in-plane perpendiculars (any extra
  // axis is safe, since an axis that separates proves disjointness).
  const GVec3 w = b[0] - a[0];
  for (const auto& e : ea) {
    axes.push_back(e);
    axes.push_back(cross(e, cross(e, w)));
    for (const auto& f : eb) axes.push_back(cross(e, cross(e, f)));
  }
  for (const auto& f : eb) {
    axes.push_back(f);
    axes.push_back(cross(f, cross(f, w)));
    for (const auto& e : ea) axes.push_back(cross(f, cross(f, e)));
  }
  for (const GVec3& ax : axes) {
    if (ax.isZero()) continue;
    if (maxDot(a, ax) < minDot(b, ax) || maxDot(b, ax) < minDot(a, ax)) return false;
  }
  return true;
}

}  // namespace zome::reference
