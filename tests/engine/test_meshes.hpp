#pragma once
/// @file test_meshes.hpp
/// The bundled surfaces (data/, ZOME_MESHES) for the engine tests: a file's path, and a disk read
/// as `zome rationalize` requires one.
#include <string>

#include "zome/mesh_io.hpp"

namespace zome::test {

inline std::string meshPath(const std::string& name) { return std::string(ZOME_MESHES) + "/" + name; }

/// Reads a bundled surface that must be a disk (an InputError otherwise).
inline TriMesh readDisk(const std::string& name) {
  ReadOptions ro;
  ro.requireDisk = true;
  return readSurface(meshPath(name), ro);
}

}  // namespace zome::test
