#pragma once
/// @file intersect.hpp
/// Exact intersection tests between Zome panels, struts and node slots, as used by the engine
/// while growing and by the validator (`zome check`). All answers are exact (Z[φ] arithmetic).
///
/// Two panels of a proper Zome mesh may share a node, or a full edge between two shared nodes,
/// and nothing else. panelsIntersect() answers "do they share anything more?":
/// - no shared node: any common point is an intersection (exact triangle/triangle tests, quads
///   split in two);
/// - one shared node v: panels are convex, so their intersection is convex and contains v; it
///   holds more than v iff the panels overlap in every neighbourhood of v, which is the
///   node-based test of the two angle spans at v [Zimmer et al. 2014, §3.2.2], looked up in the
///   NodeIntersectionTable when the edges at v are struts;
/// - two shared nodes u, v: allowed only if uv is an edge of both panels and, when the panels are
///   coplanar, they lie on opposite sides of it (same side = fold-over); a shared diagonal is an
///   intersection;
/// - three or more shared nodes: always an intersection.
#include <array>
#include <atomic>
#include <bitset>
#include <memory>
#include <mutex>
#include <vector>

#include "zome/geometry.hpp"
#include "zome/lattice.hpp"

namespace zome {

/// True iff two planar, strictly convex panels (3 or more corners in cyclic order, either sense)
/// share any point beyond what a proper mesh allows (one common node, or one common full edge).
/// Common nodes are recognised by exact coordinates.
/// @pre each panel is planar and strictly convex (see strictlyConvexPlanar); the answer for other
/// polygons is unspecified but never a crash.
bool panelsIntersect(const std::vector<GVec3>& a, const std::vector<GVec3>& b);

/// The node-based test for two panels p, p' that meet at a node v, precomputed over slot
/// direction indices: (d0, d1) are the directions of p's two edges at v, pointing away from v, and
/// (d2, d3) those of p'. intersects() is true iff the closed angle spans overlap beyond v
/// (angleSpansOverlap on the directions' vectors). The table is exact: one 62×62 row per unordered
/// pair {d0, d1}, built on first use of that row (thread-safe), 1 bit per entry (62⁴ bits ≈ 1.8 MB
/// allocated). Only one row per orbit of the lattice's signed-permutation symmetries is computed
/// with Golden arithmetic (about 0.1 ms); every other row is that row with its directions
/// permuted, since the test is invariant under orthogonal maps.
/// A pair of parallel directions (d0 ∥ d1, or d2 ∥ d3) is not the corner of a convex panel and
/// reads as intersecting. Note d0 == d2 reads as intersecting too: two panels that share a node and
/// one edge direction at it overlap along that edge unless they share the whole edge (two shared
/// nodes), which panelsIntersect() handles separately.
class NodeIntersectionTable {
public:
  /// The process-wide table (rows are built lazily and shared by all threads).
  static const NodeIntersectionTable& instance();

  /// @pre every index in 0..61 (throws zome::Error otherwise).
  bool intersects(int d0, int d1, int d2, int d3) const;

  /// Builds every row now (for timing and for callers that want no lazy work later).
  void buildAll() const;
  /// Number of distinct rows built so far: (d0, d1) and (d1, d0) share one row, so a full build
  /// has 62·63/2 = 1953.
  int rowsBuilt() const { return rowsBuilt_.load(); }
  /// Number of rows computed with the exact test (one per orbit); the others are permutations.
  int representativeRows() const { return representatives_; }

  NodeIntersectionTable(const NodeIntersectionTable&) = delete;
  NodeIntersectionTable& operator=(const NodeIntersectionTable&) = delete;

private:
  NodeIntersectionTable();
  static constexpr int kRow = kNumDirections * kNumDirections;
  using Row = std::bitset<kRow>;
  const Row& row(int d0, int d1) const;

  mutable std::unique_ptr<Row[]> rows_;
  mutable std::unique_ptr<std::once_flag[]> once_;
  mutable std::atomic<int> rowsBuilt_{0};
  // Per row: the symmetry that maps it to its orbit's representative row, or -1 for a
  // representative; the symmetries as permutations of the direction indices.
  std::vector<int> source_;
  std::vector<std::array<unsigned char, kNumDirections>> maps_;
  int representatives_ = 0;
};

/// True iff node p lies strictly inside strut ab (b2 = b0 + b1 makes a node in the middle of a
/// long strut possible: such a model cannot be built).
inline bool strutThroughNode(const GVec3& a, const GVec3& b, const GVec3& p) { return strictlyInsideSegment(p, a, b); }

/// True iff edge vectors u and v (both leaving one node) would use the same slot: they are
/// parallel and point the same way. Two distinct struts of one node in the same slot are a slot
/// conflict; u == v is the same strut.
inline bool sameSlot(const GVec3& u, const GVec3& v) {
  return !u.isZero() && !v.isZero() && parallel(u, v) && dot(u, v).sign() > 0;
}

/// True iff struts node→end1 and node→end2 are different struts in the same slot of `node`.
inline bool slotConflict(const GVec3& node, const GVec3& end1, const GVec3& end2) {
  return end1 != end2 && sameSlot(end1 - node, end2 - node);
}

/// Slot direction index (0..61) of the strut leaving `from` towards `to`, or -1 if to − from is
/// not along a slot axis.
int slotOf(const GVec3& from, const GVec3& to);

}  // namespace zome
