#pragma once
/// @file surface.hpp
/// The freeform input S prepared for growing: a working copy (isotropically remeshed with CGAL
/// where the input is coarse or irregular; the original is kept for measuring error), a CGAL AABB
/// tree for the closest-point projection π with a spatial-hash cache of projections, interpolated
/// normals, and the harmonic arrival-time field G (see field.hpp). CGAL stays inside the .cpp (pimpl).
#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include "zome/surface_query.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct SurfaceOptions {
  /// Target edge length of the working copy, world units; <= 0 means "derive from the mesh".
  /// The engine passes b0_world / 4 (the paper assumes a dense, uniform input).
  double targetEdgeLength = 0.0;
  /// Remesh when the input is coarser than 1.5 × target or has slivers (min angle below this, degrees).
  double sliverAngleDeg = 15.0;
  bool allowRemesh = true;   ///< false: use the input as it is
  int remeshIterations = 3;  ///< CGAL isotropic remeshing iterations
  void validate() const;     ///< throws OptionsError naming the field
};

class Surface final : public SurfaceQuery {
public:
  /// @pre `input` is a disk (one boundary loop, one component, manifold); throws InputError otherwise.
  Surface(const TriMesh& input, const SurfaceOptions& options = {});
  ~Surface() override;
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  /// Computes G with G = 0 at the working-mesh vertex closest to `start` and G = 1 on ∂S.
  void setStart(const Eigen::Vector3d& start);
  /// The harmonic centre: middle vertex of the harmonic disc parametrization with circular boundary.
  Eigen::Vector3d harmonicCentre() const;

  SurfacePoint project(const Eigen::Vector3d& x) const override;

  const TriMesh& original() const;
  const TriMesh& working() const;
  bool wasRemeshed() const;
  double area() const;                   ///< area of the original input
  Eigen::AlignedBox3d bounds() const;    ///< bounding box of the original input
  /// G at each working-mesh vertex (empty before setStart).
  const std::vector<double>& field() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace zome
