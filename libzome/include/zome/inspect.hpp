#pragma once
/// @file inspect.hpp
/// The inspection report of a surface file: topology and defects measured on the RAW polygons as
/// they are written in the file (before any mesh data structure could drop a face it cannot
/// represent), so that nothing is silently repaired. `zome inspect` prints this report.
#include <array>
#include <cstddef>
#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace zome {

struct PolygonSoup;  // zome/mesh_io.hpp

/// Topology and defects of a surface file.
///
/// Counts follow these definitions (see docs/format.md, "Surface input"):
/// - an edge is an unordered pair of vertices that are consecutive in some face;
/// - a face is degenerate if it repeats a vertex or its area is at most 1e-12 · (bounding-box
///   diagonal)²; degenerate faces are left out of every topological count below;
/// - components are connected through shared vertices; isolated vertices belong to no face;
/// - a boundary loop is a connected set of boundary edges (edges of exactly one face);
/// - χ = V − E + F over the vertices used by faces; genus from χ = 2·components − 2·genus − loops.
struct MeshReport {
  std::string file;    ///< path as given
  std::string format;  ///< "obj", "off", "ply" or "stl"
  std::string encoding = "ascii";  ///< "ascii", "binary_little_endian" or "binary_big_endian"
  size_t vertices = 0;             ///< vertices in the file (all of them, used or not)
  size_t faces = 0;                ///< polygons in the file
  size_t nonTriangleFaces = 0;     ///< polygons with more than three corners
  size_t edges = 0;                ///< distinct edges of the non-degenerate faces
  size_t components = 0;           ///< connected components of the non-degenerate faces
  size_t boundaryLoops = 0;
  size_t boundaryEdges = 0;
  long eulerCharacteristic = 0;
  long genus = -1;  ///< of the orientable manifold surface; -1 when undefined (not manifold / not orientable)
  size_t nonManifoldEdges = 0;         ///< edges with more than two faces
  size_t nonManifoldVertices = 0;      ///< vertices whose faces form more than one fan (bow-ties)
  size_t degenerateFaces = 0;          ///< repeated corner or (near) zero area
  size_t nonFiniteCoordinates = 0;     ///< vertices with a NaN or infinite coordinate
  size_t isolatedVertices = 0;         ///< vertices used by no face
  size_t duplicateFaces = 0;           ///< faces with the same vertex set as an earlier face
  size_t inconsistentOrientation = 0;  ///< edges that two faces traverse in the same direction
  double area = 0;                     ///< total area of the faces (finite coordinates only)
  double minEdgeLength = 0, maxEdgeLength = 0, meanEdgeLength = 0;  ///< over distinct edges
  Eigen::AlignedBox3d bounds;          ///< of the finite vertices (empty if none)
  /// Where each defect first occurs (smallest index, 0-based as in the file; -1: none), so that a
  /// message can point at it.
  long firstNonFiniteVertex = -1, firstDegenerateFace = -1, firstDuplicateFace = -1, firstNonManifoldVertex = -1,
       firstIsolatedVertex = -1;
  std::array<long, 2> firstNonManifoldEdge{{-1, -1}}, firstInconsistentEdge{{-1, -1}};  ///< vertex pairs

  /// Every edge has one or two faces, consistently oriented, every vertex has one fan, and there
  /// are no degenerate faces or non-finite coordinates.
  bool isManifold() const;
  /// Manifold, one component, one boundary loop, χ = 1, no isolated vertices.
  bool isDisk() const;
  /// The report as a JSON object (keys are the field names above, plus "manifold", "disk",
  /// "disk_problem").
  nlohmann::json toJson() const;
  /// Human-readable report, several lines, ending with whether the surface is a usable disk.
  std::string toText() const;
  /// One-line description of the first defect that stops rationalization, or "" if the surface
  /// is a usable disk.
  std::string diskProblem() const;
};

/// Reads a surface file and reports its topology and defects.
/// @throws InputError ("<file>: <problem>") only if the file cannot be read or parsed.
MeshReport inspectSurface(const std::string& path);

/// The same report for polygons already in memory (file/format are copied from the soup).
MeshReport inspectPolygons(const PolygonSoup& soup);

}  // namespace zome
