#pragma once
/// @file field.hpp
/// The harmonic arrival-time field G and the harmonic centre of a disk (paper §3.1, §3.1.1).
/// Both solve a Dirichlet problem of the uniform graph Laplacian [Zimmer et al. 2014]:
///   Σ_{j ∈ N(i)} (x_j − x_i) = 0 at every free vertex i,
/// with a sparse Cholesky factorisation (Eigen::SimplicialLDLT). The graph Laplacian obeys the
/// discrete maximum principle, so G has no interior local extremum besides its sources.
#include <vector>

#include <Eigen/Core>

#include "zome/trimesh.hpp"

namespace zome {

/// Harmonic field with G = 0 at `sourceVertices` and G = 1 at every boundary vertex.
/// @param[in] mesh a garbage-collected triangle mesh with at least one boundary vertex.
/// @param[in] sourceVertices vertex indices (non-empty, interior, duplicates allowed).
/// @return G per vertex, in [0, 1].
/// @throws InputError if a source is out of range or on the boundary, the mesh has no boundary,
///         or some vertex is not connected to a source or the boundary (e.g. an isolated vertex).
std::vector<double> harmonicField(const TriMesh& mesh, const std::vector<int>& sourceVertices);

/// The boundary loop of a disk as vertex indices in halfedge order.
/// @throws InputError unless the mesh has exactly one boundary loop.
std::vector<int> boundaryLoop(const TriMesh& mesh);

/// Harmonic (Tutte) disc parametrization: the boundary loop goes to the unit circle by arc length
/// (starting at boundaryLoop()[0], angle 0), interior vertices to the uniform-weight harmonic map.
/// @return a point in the closed unit disc per vertex.
/// @throws InputError unless the mesh is a disk (one boundary loop; every vertex connected to it).
std::vector<Eigen::Vector2d> harmonicDiscParametrization(const TriMesh& mesh);

/// The harmonic centre: the interior vertex whose parametric position is nearest the disc's centre
/// (ties: the lowest index). When the mesh has no interior vertex, the vertex nearest the centre.
/// @throws InputError as harmonicDiscParametrization.
int harmonicCentreVertex(const TriMesh& mesh);

}  // namespace zome
