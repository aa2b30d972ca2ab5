#pragma once
/// @file panels.hpp
/// The panel set P of [Zimmer et al. 2014] and the per-strut look-up table Panels(s).
///
/// P = the Zome triangles plus the planar, strictly convex Zome quads:
///  - a triangle is three struts forming a closed loop (non-parallel edges);
///  - a quad is four struts forming a closed loop that is planar (exactly), strictly convex
///    (every corner turns the same way, strictly: no reflex or straight corner, no adjacent
///    parallel edges), hence simple.
/// Panel classes: the cyclic sequence of edge kinds (colour, length) up to rotation and reversal.
///  - Triangles: a triangle is determined up to congruence by its three edge lengths, and the 9
///    strut kinds have 9 distinct lengths, so the class is the triangle's shape up to rigid
///    motion (a planar mirror image is a 3D rotation). There are 29 classes, named T01..T29.
///  - Quads: 118 classes, named Q001..Q118; 45 of them are parallelogram sequences (a b a b),
///    most of which stand for several shapes (different angles; the 6 all-red ones for one).
///    Non-parallelogram classes are one shape each. 225 shapes in all (Placement::shape).
///    Placements are never merged by class or shape.
/// Classes are ordered: triangles first, then quads; within each, by canonical sequence.
///
/// The table is built once (PanelTable::instance(), well under a second), immutable and safe to
/// share between threads.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "zome/gvec.hpp"
#include "zome/lattice.hpp"

namespace zome {

constexpr int kNumTriangleClasses = 29;
constexpr int kNumQuadClasses = 118;

/// One panel class of P.
struct PanelClass {
  int index = -1;                    ///< position in PanelTable::classes()
  int corners = 0;                   ///< 3 or 4
  std::vector<StrutKind> edgeKinds;  ///< canonical cyclic sequence: the lexicographically smallest
                                     ///< kind-index sequence over all rotations and reversals
  bool parallelogram = false;        ///< quad with sequence (a b a b): opposite edges parallel
  std::string name;                  ///< "T01".."T29", "Q001".."Q118"
  int placements = 0;                ///< number of placements of this class in the whole table
  int shapes = 0;                    ///< distinct shapes (up to rigid motion and mirroring) among
                                     ///< them: 1 for triangles, several for flexible quad sequences
  int firstShape = -1;               ///< this class's shapes are firstShape .. firstShape+shapes-1
};

/// One placement of a panel of P on a directed strut s (s starts at the origin).
struct Placement {
  int corners = 0;              ///< 3 or 4
  std::array<GVec3, 4> offset;  ///< corner positions relative to s's start: offset[0] = 0,
                                ///< offset[1] = strutVector(s); offset[3] unused for triangles
  std::array<Strut, 4> edges;   ///< edges[i] goes from corner i to corner (i+1)%corners; edges[0] == s
  int panelClass = -1;          ///< index into PanelTable::classes()
  int plane = -1;               ///< PlaneSet index
  GVec3 normal;                 ///< exact, cross(offset[1]-offset[0], offset[2]-offset[1]): the
                                ///< normal of the counter-clockwise orientation
  int shape = -1;               ///< shape index 0..shapeCount()-1 (congruence up to mirroring)
};

/// Where an exact polygon is in the table: placements(strut)[placement] anchored at its corner
/// `anchorCorner` (edge 0 runs from that corner to the next). anchorCorner is -1 if it is none.
struct PlacementRef {
  int anchorCorner = -1;
  int strut = -1;
  int placement = -1;
};

/// A run of placement indices into PanelTable::placements(s), in increasing order.
struct PlacementRun {
  const int* first = nullptr;
  const int* last = nullptr;
  const int* begin() const { return first; }
  const int* end() const { return last; }
  bool empty() const { return first == last; }
  size_t size() const { return (size_t)(last - first); }
};

class PanelTable {
public:
  /// The process-wide table (built on first use, immutable, thread-safe).
  static const PanelTable& instance();

  /// Every placement with edge 0 == s: triangles first, then quads; each group in a fixed
  /// order (by the id of edge 1, then edge 2).
  const std::vector<Placement>& placements(Strut s) const { return table_[s.id()]; }
  /// The placements of s whose last corner (offset[corners − 1], the one joined to the anchor)
  /// is at `lastOffset`: the panels that take the front edge from the anchor to the node at
  /// anchor + lastOffset as their closing edge (optFill's last level, docs/engine.md, "Exact fills").
  PlacementRun placementsEndingAt(Strut s, const GVec3& lastOffset) const;
  /// Number of leading triangle placements in placements(s).
  int triangleCount(Strut s) const { return triangleCount_[s.id()]; }
  /// 29 triangle classes first, then 118 quad classes.
  const std::vector<PanelClass>& classes() const { return classes_; }
  const PanelClass& panelClass(int i) const { return classes_[i]; }
  int triangleCount() const { return numTriangles_; }  ///< number of triangle classes (29)
  int quadCount() const { return numQuads_; }          ///< number of quad classes (118)
  int parallelogramCount() const;                      ///< quad classes that are parallelograms (45)
  int shapeCount() const { return numShapes_; }        ///< distinct shapes over all classes (225)
  /// Shape index (see Placement::shape) of an exact polygon, or -1 if it is not a panel of P.
  /// Two panels have the same shape iff they are congruent (a mirror image counts as congruent).
  int shapeOf(const std::vector<GVec3>& corners) const;

  /// Panel class of an exact polygon (3 or 4 corners in order, either orientation), or -1 if it
  /// is not a panel of P (not all edges struts, not planar, not strictly convex, adjacent edges
  /// parallel, ...).
  /// @throws NumericError if the coordinates are so large that exact arithmetic would overflow.
  int classify(const std::vector<GVec3>& corners) const;
  /// The placement that is this polygon (3 or 4 corners in order, this winding), anchored at its
  /// first corner whose outgoing edge has one: every panel the engine places is found this way.
  PlacementRef findPlacement(const std::vector<GVec3>& corners) const;
  /// Panel class of a cyclic edge-kind sequence (3 or 4 kinds, any rotation/direction), or -1.
  int classOfKinds(const std::vector<StrutKind>& kinds) const;

  /// Average number of triangle / quad placements per strut, over all 186 struts.
  double averageTriangles() const;
  double averageQuads() const;
  /// Total placements in the table.
  long totalTrianglePlacements() const { return totalTri_; }
  long totalQuadPlacements() const { return totalQuad_; }
  /// Seconds spent building the table (wall clock).
  double buildSeconds() const { return buildSeconds_; }

private:
  PanelTable();
  std::array<std::vector<Placement>, kNumStruts> table_;
  std::array<int, kNumStruts> triangleCount_{};
  // Per strut: every placement's last corner offset, sorted (ties by index), and the indices.
  std::array<std::vector<GVec3>, kNumStruts> lastCorner_;
  std::array<std::vector<int>, kNumStruts> byLastCorner_;
  std::vector<PanelClass> classes_;
  std::vector<int> triClass_, quadClass_;  // canonical kind code -> class index or -1
  std::vector<std::map<std::array<int64_t, 8>, int>> shapeIndex_;  // per quad class: shape key -> shape
  int numShapes_ = 0;
  int numTriangles_ = 0, numQuads_ = 0;
  long totalTri_ = 0, totalQuad_ = 0;
  double buildSeconds_ = 0;
};

/// Canonical cyclic sequence of kind indices: smallest over rotations and reversals.
std::vector<int> canonicalKindSequence(const std::vector<int>& kinds);

}  // namespace zome
