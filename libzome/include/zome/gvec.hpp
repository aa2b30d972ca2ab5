#pragma once
/// @file gvec.hpp
/// Exact 3-vectors over Z[φ] (Zome node positions and strut vectors), with the free-function
/// API of a small POD vector: dot, cross, triple product, parallelism — all exact.
#include <array>
#include <functional>
#include <string>

#include <Eigen/Core>

#include "zome/golden.hpp"

namespace zome {

struct GVec3 {
  Golden x, y, z;

  Golden& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  const Golden& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  bool isZero() const { return x.isZero() && y.isZero() && z.isZero(); }
  /// Double coordinates, for the surface, rendering and export only.
  Eigen::Vector3d toDouble() const { return {x.toDouble(), y.toDouble(), z.toDouble()}; }
  /// The six integers "ax bx ay by az bz" (vZome's point notation).
  std::array<int64_t, 6> coefficients() const { return {x.a, x.b, y.a, y.b, z.a, z.b}; }
  static GVec3 fromCoefficients(const std::array<int64_t, 6>& c) {
    return {{c[0], c[1]}, {c[2], c[3]}, {c[4], c[5]}};
  }
  std::string toString() const { return x.toString() + " " + y.toString() + " " + z.toString(); }
};

inline GVec3 operator+(const GVec3& u, const GVec3& v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
inline GVec3 operator-(const GVec3& u, const GVec3& v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
inline GVec3 operator-(const GVec3& u) { return {-u.x, -u.y, -u.z}; }
inline GVec3 operator*(Golden s, const GVec3& v) { return {s * v.x, s * v.y, s * v.z}; }
inline GVec3& operator+=(GVec3& u, const GVec3& v) { return u = u + v; }
inline GVec3& operator-=(GVec3& u, const GVec3& v) { return u = u - v; }
inline bool operator==(const GVec3& u, const GVec3& v) { return u.x == v.x && u.y == v.y && u.z == v.z; }
inline bool operator!=(const GVec3& u, const GVec3& v) { return !(u == v); }
/// Lexicographic order on the coefficients (a total order for maps and canonical forms; not geometric).
inline bool operator<(const GVec3& u, const GVec3& v) { return u.coefficients() < v.coefficients(); }

inline Golden dot(const GVec3& u, const GVec3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline GVec3 cross(const GVec3& u, const GVec3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
/// det[u v w] = u · (v × w).
inline Golden triple(const GVec3& u, const GVec3& v, const GVec3& w) { return dot(u, cross(v, w)); }
inline Golden norm2(const GVec3& v) { return dot(v, v); }
inline bool parallel(const GVec3& u, const GVec3& v) { return cross(u, v).isZero(); }

}  // namespace zome

template <>
struct std::hash<zome::GVec3> {
  size_t operator()(const zome::GVec3& v) const noexcept {
    std::hash<zome::Golden> h;
    size_t s = h(v.x);
    s = s * 1000003u ^ h(v.y);
    s = s * 1000003u ^ h(v.z);
    return s;
  }
};
