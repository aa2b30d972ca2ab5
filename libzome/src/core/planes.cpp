#include "zome/planes.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace zome {

namespace {

// Size of a representative: total |coefficient|, ties broken towards fewer φ terms.
std::pair<int64_t, int64_t> size(const GVec3& v) {
  int64_t s = 0, b = 0;
  for (int i = 0; i < 3; ++i) {
    s += std::llabs(v[i].a) + std::llabs(v[i].b);
    b += std::llabs(v[i].b);
  }
  return {s, b};
}

GVec3 timesPhi(const GVec3& v) { return Golden::phi() * v; }
GVec3 timesInvPhi(const GVec3& v) { return Golden{-1, 1} * v; }

int64_t gcd64(int64_t a, int64_t b) {
  a = std::llabs(a);
  b = std::llabs(b);
  while (b) {
    const int64_t t = a % b;
    a = b;
    b = t;
  }
  return a;
}

// A smaller representative of the line through v: integer content and powers of φ (units of
// Z[φ]) divided out, first non-zero coordinate positive. Exact, deterministic.
GVec3 reduceNormal(GVec3 v) {
  for (;;) {
    GVec3 w = timesInvPhi(v);
    if (size(w) >= size(v)) break;
    v = w;
  }
  for (;;) {
    GVec3 w = timesPhi(v);
    if (size(w) >= size(v)) break;
    v = w;
  }
  int64_t g = 0;
  for (int64_t c : v.coefficients()) g = gcd64(g, c);
  if (g > 1) {
    auto c = v.coefficients();
    for (auto& x : c) x /= g;
    v = GVec3::fromCoefficients(c);
  }
  for (int i = 0; i < 3; ++i) {
    const int s = v[i].sign();
    if (s == 0) continue;
    if (s < 0) v = -v;
    break;
  }
  return v;
}

int typeOf(int blue, int yellow, int red) {
  if (blue == 2 && yellow == 2 && red == 2) return 1;
  if (blue == 5 && yellow == 0 && red == 0) return 2;
  if (blue == 3 && yellow == 0 && red == 0) return 3;
  if (blue == 1 && yellow == 1 && red == 0) return 4;
  if (blue == 1 && yellow == 2 && red == 0) return 5;
  if (blue == 1 && yellow == 0 && red == 1) return 6;
  return 0;
}

}  // namespace

PlaneSet::PlaneSet() {
  const Lattice& L = Lattice::instance();
  for (auto& row : pairPlane_) row.fill(-1);

  // Collect the distinct planes (normal lines) spanned by pairs of slots, in pair order.
  std::vector<Plane> found;
  for (int d0 = 0; d0 < kNumDirections; ++d0) {
    for (int d1 = d0 + 1; d1 < kNumDirections; ++d1) {
      const GVec3 n = cross(L.direction(d0).vector0, L.direction(d1).vector0);
      if (n.isZero()) continue;
      bool known = false;
      for (const Plane& p : found)
        if (parallel(p.normal, n)) {
          known = true;
          break;
        }
      if (known) continue;
      Plane p;
      p.normal = reduceNormal(n);
      ZOME_ASSERT(parallel(p.normal, n), "normal reduction must keep the line");
      found.push_back(p);
    }
  }
  for (Plane& p : found) {
    int axes[3] = {0, 0, 0};
    for (const Direction& d : L.directions()) {
      if (dot(p.normal, d.vector0).isZero()) {
        p.directions.push_back(d.index);
        if (d.index < d.opposite) ++axes[(int)d.color];
      }
      if (p.normalDirection < 0 && parallel(p.normal, d.vector0) && dot(p.normal, d.vector0).sign() > 0)
        p.normalDirection = d.index;
    }
    p.blueAxes = axes[0];
    p.yellowAxes = axes[1];
    p.redAxes = axes[2];
    p.type = typeOf(axes[0], axes[1], axes[2]);
    ZOME_ASSERT(p.type != 0, "a Zome plane with an unexpected slot set (" + std::to_string(axes[0]) + " blue, " +
                                 std::to_string(axes[1]) + " yellow, " + std::to_string(axes[2]) + " red axes)");
    ZOME_ASSERT((p.type <= 3) == (p.normalDirection >= 0), "types 1-3 are exactly the planes normal to a slot");
  }
  std::sort(found.begin(), found.end(), [](const Plane& a, const Plane& b) {
    if (a.type != b.type) return a.type < b.type;
    return a.directions < b.directions;
  });
  ZOME_ASSERT((int)found.size() == kNumPlanes, "the Zome system must have 121 planes, found " + std::to_string(found.size()));

  planes_ = std::move(found);
  inPlane_.assign(planes_.size(), {});
  for (size_t i = 0; i < planes_.size(); ++i) {
    planes_[i].index = (int)i;
    inPlane_[i].fill(false);
    for (int d : planes_[i].directions) inPlane_[i][d] = true;
    for (int d0 : planes_[i].directions)
      for (int d1 : planes_[i].directions)
        if (!parallel(L.direction(d0).vector0, L.direction(d1).vector0)) pairPlane_[d0][d1] = (int)i;
  }
  for (int d0 = 0; d0 < kNumDirections; ++d0)
    for (int d1 = 0; d1 < kNumDirections; ++d1) {
      const bool par = parallel(L.direction(d0).vector0, L.direction(d1).vector0);
      ZOME_ASSERT(par == (pairPlane_[d0][d1] < 0), "every non-parallel pair of slots spans one plane");
      if (!par) {
        const GVec3 n = cross(L.direction(d0).vector0, L.direction(d1).vector0);
        turn_[d0][d1] = (int8_t)dot(n, planes_[pairPlane_[d0][d1]].normal).sign();
      }
    }
}

const PlaneSet& PlaneSet::instance() {
  static const PlaneSet set;
  return set;
}

int PlaneSet::planeOfNormal(const GVec3& n) const {
  if (n.isZero()) return -1;
  for (const Plane& p : planes_)
    if (parallel(p.normal, n)) return p.index;
  return -1;
}

int PlaneSet::planeOfVectors(const GVec3& u, const GVec3& v) const { return planeOfNormal(cross(u, v)); }

std::array<int, kNumPlaneTypes> PlaneSet::countsPerType() const {
  std::array<int, kNumPlaneTypes> c{};
  for (const Plane& p : planes_) ++c[p.type - 1];
  return c;
}

}  // namespace zome
