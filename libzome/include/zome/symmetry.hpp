#pragma once
/// @file symmetry.hpp
/// Symmetry mode [Zimmer et al. 2014, §4]: an exactly mirror-symmetric model of a surface S with
/// a symmetry plane Σ. The lattice's own mirror x = 0 (the type-1 Zome plane normal to the blue
/// axis (1,0,0)) is turned onto Σ: the global orientation maps the lattice x axis to Σ's normal
/// and the lattice origin (the first node) lies on Σ. Then
///   - the reflection of the lattice across x = 0 is the exact map (x, y, z) → (−x, y, z): it maps
///     Z[φ]³ and the 62 slot directions to themselves (lattice_test checks it, and that no plane
///     of type 2 or 3 has this property);
///   - a node is a symmetry node iff its x coordinate is exactly 0;
///   - the grower (GrowOptions::symmetric) grows the half x ≥ 0 only, with the chain of symmetry
///     nodes on its boundary, and mirrorHalfModel() merges the half with its mirror image.
/// docs/symmetry.md describes the rules, the plane fit and the figures.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/gvec.hpp"
#include "zome/model.hpp"
#include "zome/surface_query.hpp"
#include "zome/trimesh.hpp"

namespace zome {

// ---- exact lattice side

/// True iff p lies on the lattice mirror plane x = 0 (exact).
inline bool onMirror(const GVec3& p) { return p.x.isZero(); }
/// The reflection of p across the lattice mirror plane x = 0 (exact).
inline GVec3 mirrored(const GVec3& p) { return {-p.x, p.y, p.z}; }
/// Sign (−1, 0, +1) of p's side of the mirror plane; the half model lies on side ≥ 0.
inline int mirrorSide(const GVec3& p) { return p.x.sign(); }

/// Does the reflection across the plane through the origin with exact normal n map every one of the
/// 62 slot directions onto a slot direction (and so Z[φ]³ node positions of struts onto struts)?
/// Decided exactly: (n·n)·v − 2(v·n)·n is compared with (n·n)·d for every slot d.
bool reflectionPreservesSlots(const GVec3& normal);

/// Why a symmetry plane of Zome plane type 1..6 can or cannot give a buildable mirrored model:
/// empty if it can (type 1), otherwise a one-line reason computed from the lattice (types 2 and 3:
/// the reflection maps some slot to no slot; types 4-6 have no slot along their normal).
std::string mirrorPlaneTypeProblem(int planeType);

/// The slot directions lying in the lattice mirror x = 0 (exact test): the in-plane axes of the
/// type-1 Zome plane the model is aligned to, 2 blue, 2 yellow and 2 red axes in both senses
/// (12 indices, ascending). world = transform.rotation · vector0 gives them in a model's frame.
const std::vector<int>& mirrorPlaneDirections();

/// The rotation about the lattice x axis that turns the lattice's in-plane directions of x = 0
/// by `angle` (radians), followed by the map of the x axis onto `normal`: lattice → world.
Eigen::Matrix3d mirrorAlignedRotation(const Eigen::Vector3d& normal, double angle);

// ---- the plane and the surface (doubles)

struct SymmetryPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< unit
  /// Reflection of a world point across the plane.
  Eigen::Vector3d reflect(const Eigen::Vector3d& x) const { return x - 2.0 * normal.dot(x - point) * normal; }
  double signedDistance(const Eigen::Vector3d& x) const { return normal.dot(x - point); }
  /// Two unit in-plane axes (u, w) with u × w = normal: u is normal × the world axis least parallel
  /// to it (the axes a mouse turns the plane about).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> inPlaneAxes() const;
  /// The plane moved by `distance` along its normal.
  SymmetryPlane translated(double distance) const;
  /// The plane turned by `angle` (radians) about the line through its point along the unit
  /// in-plane `axis`: the point stays, the normal turns.
  SymmetryPlane turned(const Eigen::Vector3d& axis, double angle) const;
};

/// The curve S ∩ Σ as segments (world), one per crossed triangle of `mesh`.
struct PlaneSection {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;
  double length() const;
  bool empty() const { return segments.empty(); }
  /// Closest point of the section to x (the section must not be empty).
  Eigen::Vector3d closestPoint(const Eigen::Vector3d& x) const;
  double distance(const Eigen::Vector3d& x) const { return (closestPoint(x) - x).norm(); }
};
PlaneSection planeSection(const TriMesh& mesh, const SymmetryPlane& plane);

/// Why symmetry mode cannot use `plane` on the surface `mesh`: empty when the plane crosses a
/// triangle; otherwise the one-line reason prepareSymmetry refuses it with ("the symmetry plane
/// (…) misses the surface: it crosses no triangle"). A plane outside the bounding box is one.
std::string symmetryPlaneProblem(const TriMesh& mesh, const SymmetryPlane& plane);

/// How far S is from its mirror image: the RMS of the distances from mirrored sample points of S
/// (its vertices, at most `maxSamples` of them, evenly picked) to S (closest points by `surface`,
/// an AABB tree of S), divided by the diagonal of S's bounding box. 0 for an exactly symmetric S.
double symmetryResidual(const TriMesh& mesh, const SurfaceQuery& surface, const SymmetryPlane& plane,
                        int maxSamples = 1500);

struct SymmetryFit {
  SymmetryPlane plane;
  double residual = 0;  ///< symmetryResidual of the plane (relative to the bounding-box diagonal)
  int evaluations = 0;  ///< residual evaluations the search used
};
/// Estimates Σ: candidates through the area centroid normal to each principal axis (Eigen), each
/// refined by a pattern search over the normal's two angles and the offset that minimises
/// symmetryResidual; the best is returned. Deterministic.
SymmetryFit fitSymmetryPlane(const TriMesh& mesh, const SurfaceQuery& surface);

// ---- options of the pipeline and the mirrored model

struct SymmetryOptions {
  bool enabled = false;
  /// Σ given by the user; std::nullopt = estimate it (fitSymmetryPlane, `--symmetry auto`).
  std::optional<SymmetryPlane> plane;
  /// Zome plane type aligned with Σ: 1 (the only one whose mirror is a lattice symmetry; 2 and 3
  /// are refused with the reason, mirrorPlaneTypeProblem). Default 1.
  int planeType = 1;
  /// Refuse a surface whose symmetryResidual exceeds this (relative to the bounding-box diagonal).
  /// Default 0.01 (1 %; the symmetric shared surfaces measure ≤ 0.3 %, docs/symmetry.md).
  double maxResidual = 0.01;
  void validate() const;  ///< throws OptionsError naming the field
};

/// The rotation angle (about Σ's normal, see mirrorAlignedRotation) whose in-plane slot directions
/// follow the section best: minimises Σ over section segments of length · sin²(angle to the nearest
/// in-plane slot). Returned: the best angles of distinct local minima, best first (at most `count`).
std::vector<double> sectionAlignedAngles(const PlaneSection& section, const Eigen::Vector3d& normal, int count);

/// What rationalize() needs for symmetry mode, checked and computed once per run.
struct SymmetrySetup {
  SymmetryPlane plane;
  bool fitted = false;       ///< estimated by fitSymmetryPlane (else given)
  double residual = 0;       ///< symmetryResidual of S about the plane
  int planeType = 1;
  PlaneSection section;      ///< S ∩ Σ (of the input)
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< on S ∩ Σ
  std::vector<double> angles;  ///< sectionAlignedAngles, best first
  /// Lattice → world rotation of try k: the k-th best section-aligned angle (then small turns).
  Eigen::Matrix3d rotation(int k) const;
  /// The report block: plane, type, residual, section length, the chain of `model` (nodes on the
  /// mirror plane) and its distance to S ∩ Σ (mean and max, in b0).
  nlohmann::json report(const ZomeModel& model, double b0World) const;
};
/// Checks the options against the surface: the plane type (mirrorPlaneTypeProblem, OptionsError),
/// the plane meeting S (InputError "misses the surface"), the residual (InputError naming it);
/// fits the plane when none is given. `start` (a point of S) moves to the closest point of S ∩ Σ.
SymmetrySetup prepareSymmetry(const TriMesh& input, const SurfaceQuery& surface, const SymmetryOptions& options,
                              const Eigen::Vector3d& start, int tries);

/// Reflects the half model (nodes with x ≥ 0, the chain of symmetry nodes x = 0 on its boundary)
/// across x = 0 and merges it with itself along the chain: nodes of the half keep their indices,
/// mirrored nodes off the plane follow, mirrored panels are reversed (consistent orientation).
/// `acrossPlane` lists triangles of the half (panel indices) with an edge on the plane that become
/// one quad with their mirror image (the growth's merge, docs/engine.md "Merging triangles"): the
/// quad takes the triangle's place and the image is left out.
/// @throws Error if a node lies on the wrong side (x < 0).
ZomeModel mirrorHalfModel(const ZomeModel& half, const std::vector<int>& acrossPlane = {});

/// True iff the set of node positions is mapped onto itself by the exact mirror (x → −x).
bool nodeSetIsMirrorSymmetric(const ZomeModel& model);

/// The symmetry chain of a model grown in symmetry mode: every panel edge whose two nodes lie on
/// the lattice mirror x = 0 (exact test), as node index pairs (lower first), each once, sorted.
std::vector<std::pair<int, int>> mirrorChainEdges(const ZomeModel& model);

/// True when two symmetry requests ask for the same run (a Session reuses its start for them):
/// both off, or both on with the same type, residual limit and the same (or no) given plane.
bool sameSymmetryRequest(const SymmetryOptions& a, const SymmetryOptions& b);

}  // namespace zome
