#pragma once
/// @file lattice.hpp
/// The Zome system: 62 slot directions (30 blue, 20 yellow, 12 red), 3 lengths each, in vZome's
/// default orientation and scale. A strut is (direction, length); its vector is exact in Z[φ]³.
///   b0 along +x = (2+2φ, 0, 0) = 2φ²(1,0,0); y0 = φ²(1,1,1); r0 = φ²(0,φ,1);
///   length l multiplies by φ^l (b1 = (2+4φ,0,0), b2 = b0 + b1).
/// The lattice is built once (Lattice::instance()), immutable and safe to share between threads.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zome/gvec.hpp"
#include "zome/stable_hash_map.hpp"

namespace zome {

enum class Color : uint8_t { Blue = 0, Yellow = 1, Red = 2 };
constexpr int kNumDirections = 62;
constexpr int kNumLengths = 3;
constexpr int kNumStrutKinds = 9;  ///< colour × length

const char* colorName(Color c);   ///< "blue", "yellow", "red"
char colorLetter(Color c);        ///< 'B', 'Y', 'R' (Zometool part names: B0, Y1, R2 ...)

/// One of the 62 node slots.
struct Direction {
  int index = -1;          ///< 0..61; blue 0..29, yellow 30..49, red 50..61
  Color color = Color::Blue;
  int axis = -1;           ///< index of the axis within its colour (blue 0..14, yellow 0..9, red 0..5)
  int opposite = -1;       ///< index of the slot pointing the other way
  GVec3 vector0;           ///< exact vector of the length-0 strut in this slot
  Eigen::Vector3d unit;    ///< unit vector (doubles, for the surface only)
};

/// A strut: a slot direction and a length 0 (short), 1 (medium) or 2 (long).
struct Strut {
  int direction = -1;
  int length = 0;
  bool operator==(const Strut& o) const { return direction == o.direction && length == o.length; }
  bool operator!=(const Strut& o) const { return !(*this == o); }
  /// Dense index 0..185 = direction * 3 + length.
  int id() const { return direction * kNumLengths + length; }
  static Strut fromId(int id) { return {id / kNumLengths, id % kNumLengths}; }
};
constexpr int kNumStruts = kNumDirections * kNumLengths;  ///< 186 directed struts

/// Strut kind (colour, length): 9 kinds, index colour*3 + length.
struct StrutKind {
  Color color;
  int length;
  int index() const { return (int)color * 3 + length; }
  std::string name() const;  ///< "B0", "Y2", ...
};

class Lattice {
public:
  /// The process-wide lattice (built on first use, thread-safe).
  static const Lattice& instance();

  const std::array<Direction, kNumDirections>& directions() const { return directions_; }
  const Direction& direction(int d) const { return directions_[d]; }
  /// Exact vector of strut (d, l).
  const GVec3& strutVector(Strut s) const { return strutVectors_[s.id()]; }
  const GVec3& strutVector(int d, int l) const { return strutVectors_[d * kNumLengths + l]; }
  /// World length of strut (d, l) in lattice units (b0 = 2φ² ≈ 5.236).
  double strutLength(Strut s) const { return lengths_[s.id()]; }
  StrutKind kind(Strut s) const { return {directions_[s.direction].color, s.length}; }
  /// The strut whose vector is exactly v, if any.
  std::optional<Strut> strutFor(const GVec3& v) const;
  /// The direction index parallel to v and pointing the same way, if v is along a slot axis.
  std::optional<int> directionOf(const GVec3& v) const;
  /// Length of b0 in lattice units: |2φ²| ≈ 5.236.
  static double b0Length();
  /// Longest strut in lattice units (b2 ≈ 13.71).
  double longestStrut() const { return longest_; }

  int count(Color c) const;

private:
  Lattice();
  std::array<Direction, kNumDirections> directions_;
  std::array<GVec3, kNumStruts> strutVectors_;
  std::array<double, kNumStruts> lengths_;
  StableHashMap<GVec3, int, std::hash<GVec3>> strutIndex_;  // vector -> strut id
  double longest_ = 0;
};

}  // namespace zome
