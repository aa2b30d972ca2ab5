#include "zome/intersect.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "zome/error.hpp"

namespace zome {

// ---------------------------------------------------------------------------------------------
// Node intersection table

namespace {

// Per ordered direction pair (d0, d1): the corner's normal n = u1 × u2 and the two inward edge
// normals m1 = n × u1, m2 = u2 × n, so that w lies in the closed span iff w·m1 ≥ 0 and w·m2 ≥ 0
// (the same test as inAngleSpan, rearranged so that a table entry costs one cross product and a
// few dot products).
struct Corner {
  GVec3 u1, u2, n, m1, m2;
  bool degenerate = true;
  bool contains(const GVec3& w) const { return dot(w, m1).sign() >= 0 && dot(w, m2).sign() >= 0; }
};

const std::vector<Corner>& corners() {
  static const std::vector<Corner> all = [] {
    const Lattice& L = Lattice::instance();
    std::vector<Corner> out(kNumDirections * kNumDirections);
    for (int d0 = 0; d0 < kNumDirections; ++d0)
      for (int d1 = 0; d1 < kNumDirections; ++d1) {
        Corner& c = out[d0 * kNumDirections + d1];
        c.u1 = L.direction(d0).vector0;
        c.u2 = L.direction(d1).vector0;
        c.n = cross(c.u1, c.u2);
        c.degenerate = c.n.isZero();
        c.m1 = cross(c.n, c.u1);
        c.m2 = cross(c.u2, c.n);
      }
    return out;
  }();
  return all;
}

// angleSpansOverlap for two lattice corners (same decision, precomputed parts).
bool cornerPairOverlaps(const Corner& a, const Corner& b) {
  if (a.degenerate || b.degenerate) return true;
  const GVec3 axis = cross(a.n, b.n);
  if (axis.isZero())
    return a.contains(b.u1) || a.contains(b.u2) || b.contains(a.u1) || b.contains(a.u2);
  const int s1 = dot(axis, a.m1).sign(), s2 = dot(axis, a.m2).sign();
  const int s3 = dot(axis, b.m1).sign(), s4 = dot(axis, b.m2).sign();
  const bool plus = s1 >= 0 && s2 >= 0 && s3 >= 0 && s4 >= 0;
  const bool minus = s1 <= 0 && s2 <= 0 && s3 <= 0 && s4 <= 0;
  return plus || minus;
}

// The lattice's symmetries that are signed permutations of the coordinates (in vZome's
// orientation the pyritohedral group: cyclic permutations times sign changes, 24 maps), each as a
// permutation of the 62 direction indices. The table's test is invariant under every orthogonal
// map, so entry (d0, d1, d2, d3) equals entry (g d0, g d1, g d2, g d3): a row is a permutation
// of its orbit's representative row. A map is kept only if it sends every direction to a
// direction, so the group is found, not assumed.
using DirectionMap = std::array<unsigned char, kNumDirections>;

std::vector<DirectionMap> signedPermutationSymmetries() {
  const Lattice& L = Lattice::instance();
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  std::vector<DirectionMap> out;
  for (const auto& perm : perms)
    for (int signs = 0; signs < 8; ++signs) {
      DirectionMap g{};
      bool closed = true;
      for (int d = 0; d < kNumDirections && closed; ++d) {
        const GVec3& v = L.direction(d).vector0;
        GVec3 w;
        for (int k = 0; k < 3; ++k) w[k] = (signs >> k & 1) ? -v[perm[k]] : v[perm[k]];
        const std::optional<int> image = L.directionOf(w);
        closed = image.has_value();
        if (closed) g[d] = (unsigned char)*image;
      }
      if (closed) out.push_back(g);
    }
  return out;
}

int rowIndex(int d0, int d1) { return std::min(d0, d1) * kNumDirections + std::max(d0, d1); }

}  // namespace

NodeIntersectionTable::NodeIntersectionTable()
    : rows_(new Row[kRow]), once_(new std::once_flag[kRow]), source_(kRow, -1) {
  // Each row's representative: the least row index in its orbit, and a map into it.
  maps_ = signedPermutationSymmetries();
  for (int d0 = 0; d0 < kNumDirections; ++d0)
    for (int d1 = d0; d1 < kNumDirections; ++d1) {
      const int r = rowIndex(d0, d1);
      int best = r, via = -1;
      for (size_t k = 0; k < maps_.size(); ++k) {
        const int image = rowIndex(maps_[k][d0], maps_[k][d1]);
        if (image < best) best = image, via = (int)k;
      }
      source_[r] = via;
      representatives_ += via < 0;
    }
}

const NodeIntersectionTable& NodeIntersectionTable::instance() {
  static const NodeIntersectionTable table;
  return table;
}

const NodeIntersectionTable::Row& NodeIntersectionTable::row(int d0, int d1) const {
  // The test does not depend on the order of a corner's two edges, so rows (d0, d1) and (d1, d0)
  // are one row, and within a row entries (d2, d3) and (d3, d2) are computed once.
  const int r = rowIndex(d0, d1);
  std::call_once(once_[r], [&] {
    Row& bits = rows_[r];
    if (source_[r] >= 0) {
      // Entry (d2, d3) of this row is entry (g d2, g d3) of the row of (g d0, g d1).
      const DirectionMap& g = maps_[source_[r]];
      const Row& from = row(g[d0], g[d1]);
      for (int d2 = 0; d2 < kNumDirections; ++d2)
        for (int d3 = 0; d3 < kNumDirections; ++d3) bits[d2 * kNumDirections + d3] = from[g[d2] * kNumDirections + g[d3]];
    } else {
      const std::vector<Corner>& all = corners();
      const Corner& a = all[r];
      for (int d2 = 0; d2 < kNumDirections; ++d2)
        for (int d3 = d2; d3 < kNumDirections; ++d3) {
          const bool hit = cornerPairOverlaps(a, all[d2 * kNumDirections + d3]);
          bits[d2 * kNumDirections + d3] = hit;
          bits[d3 * kNumDirections + d2] = hit;
        }
    }
    rowsBuilt_.fetch_add(1);
  });
  return rows_[r];
}

bool NodeIntersectionTable::intersects(int d0, int d1, int d2, int d3) const {
  auto bad = [](int d) { return d < 0 || d >= kNumDirections; };
  if (bad(d0) || bad(d1) || bad(d2) || bad(d3))
    throw Error("NodeIntersectionTable: direction index out of range 0..61 (" + std::to_string(d0) + "," +
                std::to_string(d1) + "," + std::to_string(d2) + "," + std::to_string(d3) + ")");
  return row(d0, d1)[d2 * kNumDirections + d3];
}

void NodeIntersectionTable::buildAll() const {
  for (int d0 = 0; d0 < kNumDirections; ++d0)
    for (int d1 = d0; d1 < kNumDirections; ++d1) row(d0, d1);
}

int slotOf(const GVec3& from, const GVec3& to) {
  const GVec3 v = to - from;
  const Lattice& L = Lattice::instance();
  if (auto s = L.strutFor(v)) return s->direction;
  if (auto d = L.directionOf(v)) return *d;
  return -1;
}

// ---------------------------------------------------------------------------------------------
// Panel / panel

namespace {

// Exact bounding-box separation on one axis (cheap rejection before the triangle tests).
bool boxesDisjoint(const std::vector<GVec3>& a, const std::vector<GVec3>& b) {
  for (int k = 0; k < 3; ++k) {
    Golden amin = a[0][k], amax = a[0][k], bmin = b[0][k], bmax = b[0][k];
    for (const GVec3& p : a) {
      if (p[k] < amin) amin = p[k];
      if (p[k] > amax) amax = p[k];
    }
    for (const GVec3& p : b) {
      if (p[k] < bmin) bmin = p[k];
      if (p[k] > bmax) bmax = p[k];
    }
    if (amax < bmin || bmax < amin) return true;
  }
  return false;
}

// Closed convex polygons without a common node: do they share a point? Fan triangulation of
// each (from corner 0) and exact triangle/triangle tests.
bool convexPolygonsMeet(const std::vector<GVec3>& a, const std::vector<GVec3>& b) {
  if (boxesDisjoint(a, b)) return false;
  for (size_t i = 1; i + 1 < a.size(); ++i)
    for (size_t j = 1; j + 1 < b.size(); ++j)
      if (trianglesIntersect(a[0], a[i], a[i + 1], b[0], b[j], b[j + 1])) return true;
  return false;
}

// The node test at a shared corner, with the table when the four edges are struts.
bool cornersOverlap(const std::vector<GVec3>& a, size_t i, const std::vector<GVec3>& b, size_t j) {
  const size_t na = a.size(), nb = b.size();
  const GVec3& v = a[i];
  const GVec3& a1 = a[(i + 1) % na];
  const GVec3& a2 = a[(i + na - 1) % na];
  const GVec3& b1 = b[(j + 1) % nb];
  const GVec3& b2 = b[(j + nb - 1) % nb];
  const Lattice& L = Lattice::instance();
  const auto s0 = L.strutFor(a1 - v), s1 = L.strutFor(a2 - v), s2 = L.strutFor(b1 - v), s3 = L.strutFor(b2 - v);
  if (s0 && s1 && s2 && s3)
    return NodeIntersectionTable::instance().intersects(s0->direction, s1->direction, s2->direction, s3->direction);
  return angleSpansOverlap(a1 - v, a2 - v, b1 - v, b2 - v);
}

}  // namespace

bool panelsIntersect(const std::vector<GVec3>& a, const std::vector<GVec3>& b) {
  if (a.size() < 3 || b.size() < 3) throw Error("panelsIntersect: a panel needs at least 3 corners");
  struct Shared {
    size_t i, j;
  };
  Shared shared[3];
  int count = 0;
  for (size_t i = 0; i < a.size() && count < 3; ++i)
    for (size_t j = 0; j < b.size(); ++j)
      if (a[i] == b[j]) {
        shared[count++] = {i, j};
        break;
      }
  if (count == 0) return convexPolygonsMeet(a, b);
  if (count == 1) return cornersOverlap(a, shared[0].i, b, shared[0].j);
  if (count >= 3) return true;

  // Two shared nodes u = a[i0] = b[j0], v = a[i1] = b[j1]: the intersection contains segment uv,
  // which is allowed only as a common edge of both panels.
  const size_t na = a.size(), nb = b.size();
  const size_t i0 = shared[0].i, i1 = shared[1].i, j0 = shared[0].j, j1 = shared[1].j;
  auto adjacent = [](size_t x, size_t y, size_t n) { return (x + 1) % n == y || (y + 1) % n == x; };
  if (!adjacent(i0, i1, na) || !adjacent(j0, j1, nb)) return true;
  const GVec3 na3 = polygonNormal(a), nb3 = polygonNormal(b);
  if (!parallel(na3, nb3)) return false;  // the planes meet exactly in the line uv
  // Coplanar: a proper pair lies on opposite sides of uv. Any corner off the edge decides the side
  // of a strictly convex panel.
  const GVec3& u = a[i0];
  const GVec3& v = a[i1];
  auto offEdge = [](const std::vector<GVec3>& poly, size_t x, size_t y) -> const GVec3& {
    for (size_t k = 0; k < poly.size(); ++k)
      if (k != x && k != y) return poly[k];
    return poly[x];  // unreachable: a panel has at least 3 corners
  };
  const GVec3& pa = offEdge(a, i0, i1);
  const GVec3* pb = &offEdge(b, j0, j1);
  const GVec3 side = cross(v - u, pa - u);  // normal of the plane, oriented towards pa's side
  const int sb = dot(cross(v - u, *pb - u), side).sign();
  return sb >= 0;
}

}  // namespace zome
