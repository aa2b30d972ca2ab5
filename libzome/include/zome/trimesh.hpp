#pragma once
/// @file trimesh.hpp
/// The one triangle-mesh type of libzome: OpenMesh's array-kernel TriMesh with double points.
/// CGAL's OpenMesh graph traits let Polygon Mesh Processing run on it directly (no conversions).
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace zome {

struct TriMeshTraits : public OpenMesh::DefaultTraitsDouble {
  VertexAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<TriMeshTraits>;

/// Area of one triangle of a mesh (world units²).
double faceArea(const TriMesh& mesh, TriMesh::FaceHandle f);
/// Sum of triangle areas of a mesh (world units²); the one copy (src/mesh/trimesh.cpp).
double meshArea(const TriMesh& mesh);
/// Total mean curvature of a mesh, ∫|H| dA = ½ Σ |θ_e| ℓ_e over interior edges (θ_e the angle
/// between the normals of the edge's two faces; edges beside a degenerate face count 0), world
/// units. Over √area it is scale-free: 2.5 for a hemisphere, more the more S bends and folds.
double totalMeanCurvature(const TriMesh& mesh);

}  // namespace zome
