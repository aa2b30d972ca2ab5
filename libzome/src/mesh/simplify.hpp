#pragma once
// Private to zome_mesh: CGAL edge-collapse simplification of a disk that is far denser than the
// scale needs (a 1M-triangle scan grown at a few hundred panels), in its own translation unit.
#include <cstddef>

#include "zome/trimesh.hpp"

namespace zome::detail {

/// Collapses edges (CGAL Surface_mesh_simplification, Lindstrom–Turk cost and placement) until
/// at most `targetFaces` faces remain. Rim edges are constrained: never collapsed, their
/// vertices never moved, so the rim polyline is kept exactly. Garbage-collects afterwards.
void simplifyToFaces(TriMesh& mesh, std::size_t targetFaces);

}  // namespace zome::detail
