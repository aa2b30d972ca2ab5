#pragma once
/// @file surface.hpp
/// The freeform input S prepared for growing: a working copy (isotropically remeshed with CGAL
/// where the input is coarse or irregular; the original is kept for measuring error), a CGAL AABB
/// tree for the closest-point projection π with a cache of projections, interpolated normals, and
/// the harmonic arrival-time field G (see field.hpp). CGAL stays inside the .cpp files (pimpl).
/// docs/surface.md describes the rules and defaults.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "zome/surface_query.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct SurfaceOptions {
  /// Target edge length of the working copy, world units; <= 0 means "derive from the mesh"
  /// (the input's mean edge length). Default 0. The engine passes b0_world / 4 (the paper assumes
  /// a dense, uniform input).
  double targetEdgeLength = 0.0;
  /// Remesh when more than 5 % of the input's edges are longer than 1.5 × target, or more than
  /// 1 % of its faces are slivers: minimum angle below this, degrees. Default 15.
  double sliverAngleDeg = 15.0;
  bool allowRemesh = true;   ///< false: use the input as it is. Default true.
  int remeshIterations = 3;  ///< CGAL isotropic remeshing iterations, 1..100. Default 3.
  /// Upper bound on the working copy's size: the target edge length is raised so that the
  /// remeshed copy has about this many faces at most. Default 400000.
  int maxWorkingFaces = 400000;
  /// Capacity of the projection cache in entries (about 130 bytes each); 0 disables it.
  /// Default 2^19 (about 65 MB when full).
  std::size_t cacheEntries = std::size_t(1) << 19;
  void validate() const;     ///< throws OptionsError naming the field
};

/// What the surface preparation found and did (for reports and the CLI).
struct SurfacePreparation {
  bool remeshed = false;
  /// The input was far denser than the target needs (more than 4 × the faces of an equilateral
  /// mesh of the target edge length): it was first simplified by CGAL edge collapse to twice that
  /// many faces (rim kept), then remeshed.
  bool simplified = false;
  int simplifiedFaces = 0;         ///< faces after the simplification (0: not simplified)
  double targetEdgeLength = 0.0;   ///< the target actually used (after deriving and capping), world units
  double inputMeanEdge = 0.0;      ///< mean edge length of the input, world units
  double inputLongEdgeShare = 0.0; ///< share of input edges longer than 1.5 × target
  double inputSliverShare = 0.0;   ///< share of input faces with minimum angle below sliverAngleDeg
  double inputMinAngleDeg = 0.0;   ///< smallest angle of the input
  double workingMeanEdge = 0.0;    ///< mean edge length of the working copy
  double workingMinAngleDeg = 0.0; ///< smallest angle of the working copy
  int inputVertices = 0, inputFaces = 0;
  int workingVertices = 0, workingFaces = 0;
  std::string reason;                 ///< why it was (not) remeshed, one line
  std::vector<std::string> warnings;  ///< e.g. isolated vertices dropped
};

/// Counters of the projection cache (hits + misses = cached project() calls).
struct ProjectionCacheStats {
  std::uint64_t hits = 0;
  std::uint64_t misses = 0;
  std::size_t entries = 0;
};

class Surface final : public SurfaceQuery {
public:
  /// Checks the input, prepares the working copy, builds the projection tree and the harmonic centre.
  /// @pre `input` is a disk (manifold, one boundary loop, one component, Euler characteristic 1,
  ///      finite coordinates); throws InputError naming the problem otherwise.
  /// @throws OptionsError if `options` is invalid.
  Surface(const TriMesh& input, const SurfaceOptions& options = {});
  ~Surface() override;
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  /// Computes G with G = 0 at the interior vertices of the working-mesh face holding π(start)
  /// (so G(π(start)) = 0; if that face has only boundary vertices, at the interior vertex nearest
  /// π(start)) and G = 1 on ∂S. Not to be called while other threads call project().
  /// @throws InputError if the working mesh has no interior vertex or `start` is not finite.
  void setStart(const Eigen::Vector3d& start);
  /// setStart at the position of vertex `originalVertex` of original() (the CLI's --seed-vertex).
  /// @throws InputError if the index is out of range.
  void setStartVertex(int originalVertex);
  /// The working-mesh vertices where G = 0 (empty before setStart).
  const std::vector<int>& startVertices() const;
  /// The harmonic centre: middle vertex of the harmonic disc parametrization with circular
  /// boundary (a vertex of the working mesh).
  Eigen::Vector3d harmonicCentre() const;
  int harmonicCentreVertex() const;  ///< its index in working()

  /// π(x) on the working mesh. Thread-safe; results do not depend on the cache or on the order
  /// of calls. `field` is 0 before setStart. @throws NumericError if x is not finite.
  SurfacePoint project(const Eigen::Vector3d& x) const override;
  /// π(x) where x lies within `limit` of the working mesh, else a point marked `far` (the AABB
  /// search is bounded by the limit). Not cached (the engine's SurfaceCache is its cache).
  SurfacePoint projectWithin(const Eigen::Vector3d& x, double limit) const override;
  /// π(x) without the cache (the reference the cache must reproduce; also for measuring it).
  SurfacePoint projectUncached(const Eigen::Vector3d& x) const;
  ProjectionCacheStats cacheStats() const;

  const TriMesh& original() const;
  const TriMesh& working() const;
  bool wasRemeshed() const;
  const SurfacePreparation& preparation() const;
  double area() const;                   ///< area of the original input
  Eigen::AlignedBox3d bounds() const;    ///< bounding box of the original input
  /// G at each working-mesh vertex (empty before setStart).
  const std::vector<double>& field() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace zome
