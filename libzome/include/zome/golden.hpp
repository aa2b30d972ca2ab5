#pragma once
/// @file golden.hpp
/// Exact numbers of the ring Z[φ] = { a + bφ : a, b integers }, φ = (1+√5)/2, φ² = φ + 1.
/// Every Zome node coordinate is such a number (vZome's "golden" field, {1, φ} basis), so all
/// lattice predicates (equality, parallelism, coplanarity, convexity, sides) are decided exactly.
/// Overflow of the 64-bit coefficients is detected and thrown as NumericError, never silent.
/// There is deliberately no construction from double: toDouble() is for output and the surface.
#include <cstdint>
#include <functional>
#include <string>

#include "zome/error.hpp"

namespace zome {

namespace detail {
[[noreturn]] inline void goldenOverflow() {
  throw NumericError("golden-field arithmetic overflowed 64-bit coefficients");
}
inline int64_t addChecked(int64_t x, int64_t y) {
  int64_t r;
  if (__builtin_add_overflow(x, y, &r)) goldenOverflow();
  return r;
}
inline int64_t subChecked(int64_t x, int64_t y) {
  int64_t r;
  if (__builtin_sub_overflow(x, y, &r)) goldenOverflow();
  return r;
}
inline int64_t mulChecked(int64_t x, int64_t y) {
  int64_t r;
  if (__builtin_mul_overflow(x, y, &r)) goldenOverflow();
  return r;
}
}  // namespace detail

/// a + bφ with 64-bit integer coefficients.
struct Golden {
  int64_t a = 0;  ///< rational part
  int64_t b = 0;  ///< coefficient of φ

  constexpr Golden() = default;
  constexpr Golden(int64_t a_, int64_t b_) : a(a_), b(b_) {}
  static constexpr Golden integer(int64_t n) { return {n, 0}; }
  static constexpr Golden phi() { return {0, 1}; }
  /// φ^k for any integer k (φ⁻¹ = φ − 1, so negative powers stay in Z[φ]).
  static Golden phiPow(int k);

  double toDouble() const;
  bool isZero() const { return a == 0 && b == 0; }
  /// Sign of the real number a + bφ: -1, 0 or +1, decided exactly.
  int sign() const;
  /// Galois conjugate a + bφ' with φ' = 1 − φ = −1/φ.
  Golden conjugate() const { return {detail::addChecked(a, b), -b}; }
  /// Field norm (a + bφ)(a + bφ') = a² + ab − b²; units have norm ±1.
  int64_t norm() const;
  std::string toString() const;  ///< "a+bφ" in vZome's order: "a b"
};

inline Golden operator+(Golden x, Golden y) { return {detail::addChecked(x.a, y.a), detail::addChecked(x.b, y.b)}; }
inline Golden operator-(Golden x, Golden y) { return {detail::subChecked(x.a, y.a), detail::subChecked(x.b, y.b)}; }
inline Golden operator-(Golden x) { return {detail::subChecked(0, x.a), detail::subChecked(0, x.b)}; }
/// (a + bφ)(c + dφ) = (ac + bd) + (ad + bc + bd)φ, using φ² = φ + 1.
inline Golden operator*(Golden x, Golden y) {
  using namespace detail;
  const int64_t bd = mulChecked(x.b, y.b);
  return {addChecked(mulChecked(x.a, y.a), bd), addChecked(addChecked(mulChecked(x.a, y.b), mulChecked(x.b, y.a)), bd)};
}
inline Golden operator*(int64_t k, Golden x) { return {detail::mulChecked(k, x.a), detail::mulChecked(k, x.b)}; }
inline Golden& operator+=(Golden& x, Golden y) { return x = x + y; }
inline Golden& operator-=(Golden& x, Golden y) { return x = x - y; }
inline Golden& operator*=(Golden& x, Golden y) { return x = x * y; }
inline bool operator==(Golden x, Golden y) { return x.a == y.a && x.b == y.b; }
inline bool operator!=(Golden x, Golden y) { return !(x == y); }
inline bool operator<(Golden x, Golden y) { return (x - y).sign() < 0; }
inline bool operator>(Golden x, Golden y) { return y < x; }
inline bool operator<=(Golden x, Golden y) { return !(y < x); }
inline bool operator>=(Golden x, Golden y) { return !(x < y); }

inline int Golden::sign() const {
  // a + bφ = (x + y√5)/2 with x = 2a + b, y = b. Compare x² with 5y² in 128 bits.
  const __int128 x = (__int128)2 * a + b;
  const __int128 y = b;
  const int sx = (x > 0) - (x < 0);
  const int sy = (y > 0) - (y < 0);
  if (sx == 0) return sy;
  if (sy == 0 || sx == sy) return sx;
  const __int128 x2 = x * x, y2 = 5 * y * y;
  if (x2 == y2) return 0;  // impossible for integers unless both 0, kept for clarity
  return x2 > y2 ? sx : sy;
}

inline double Golden::toDouble() const {
  constexpr double kPhi = 1.6180339887498948482;
  return (double)a + (double)b * kPhi;
}

inline int64_t Golden::norm() const {
  using namespace detail;
  return subChecked(addChecked(mulChecked(a, a), mulChecked(a, b)), mulChecked(b, b));
}

inline Golden Golden::phiPow(int k) {
  Golden r{1, 0};
  const Golden step = k >= 0 ? Golden{0, 1} : Golden{-1, 1};  // φ or 1/φ = φ − 1
  for (int i = 0; i < (k >= 0 ? k : -k); ++i) r = r * step;
  return r;
}

inline std::string Golden::toString() const { return std::to_string(a) + " " + std::to_string(b); }

}  // namespace zome

template <>
struct std::hash<zome::Golden> {
  size_t operator()(const zome::Golden& g) const noexcept {
    return std::hash<int64_t>()(g.a) * 0x9E3779B97F4A7C15ull ^ std::hash<int64_t>()(g.b);
  }
};
