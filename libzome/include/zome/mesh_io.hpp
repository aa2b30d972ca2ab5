#pragma once
/// @file mesh_io.hpp
/// Reading freeform surfaces: OBJ, OFF (ascii), PLY (ascii and binary) and STL (ascii and binary)
/// into the TriMesh of zome/trimesh.hpp. The files are parsed strictly by libzome itself (OpenMesh's
/// readers silently skip or zero malformed records), then the raw polygons are inspected
/// (zome/inspect.hpp) and only then turned into a TriMesh, so nothing is dropped or repaired
/// without the caller knowing. Vertex i of the file is vertex i of the mesh.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zome/inspect.hpp"
#include "zome/trimesh.hpp"

namespace zome {

/// The polygons of a surface file exactly as written: points in file order (NaN/inf kept),
/// faces as 0-based indices (all in range, at least three per face).
struct PolygonSoup {
  std::string file;    ///< path as given
  std::string format;  ///< "obj", "off", "ply" or "stl"
  std::string encoding = "ascii";  ///< "ascii", "binary_little_endian" or "binary_big_endian"
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> faces;
};

/// A triangle mesh as a polygon soup (format "mesh"): point i is vertex i, one triangle per face,
/// in order; what the inspection and the repairs read when the surface is already a mesh.
PolygonSoup polygonSoup(const TriMesh& mesh);

/// Parses a surface file; the format comes from the extension (case-insensitive).
/// STL files, which store every triangle's corners separately, are welded on exactly equal points.
/// @throws InputError "<file>: <problem>" if the file cannot be read, has an unknown extension, is
///   empty, malformed or truncated, has no vertices or no faces, a face with fewer than three
///   corners, or a face index that refers to a missing vertex.
PolygonSoup readPolygonSoup(const std::string& path);

/// The same parser on bytes in memory (the fuzz targets use it): `format` is "obj", "off", "ply"
/// or "stl", `name` is used in messages. Throws exactly what readPolygonSoup() throws.
PolygonSoup parsePolygonSoup(const std::string& content, const std::string& format, const std::string& name);

struct ReadOptions {
  /// Also throw for every defect MeshReport::diskProblem() reports (default false).
  bool requireDisk = false;
};

/// Reads a surface as a TriMesh (vertex and face normals computed). Polygons are triangulated
/// (ear clipping in their best-fit plane). Vertex indices are the file's.
/// @param[out] report filled (if non-null) before anything is thrown for a defect
/// @throws InputError "<file>: <problem>" for what readPolygonSoup() rejects, for NaN/inf
///   coordinates, for faces a manifold TriMesh cannot hold (repeated corner, non-manifold edge or
///   vertex, inconsistent orientation) and, when options.requireDisk, for any diskProblem().
TriMesh readSurface(const std::string& path, const ReadOptions& options = {}, MeshReport* report = nullptr);

/// The same for polygons already in memory (e.g. from readPolygonSoup()).
TriMesh surfaceFromPolygons(const PolygonSoup& soup, const ReadOptions& options = {}, MeshReport* report = nullptr);

}  // namespace zome
