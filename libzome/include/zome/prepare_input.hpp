#pragma once
/// @file prepare_input.hpp
/// From what a user brings to what the engine grows on, one way for the CLI and the studio: the
/// input repairs (prepareSurface, zome/input_repair.hpp) and what they mean for a run. A repaired
/// mesh numbers its vertices differently, so a seed given as a vertex of the file becomes that
/// vertex's position (the start is the surface point closest to it); the holes filled inside the
/// rim go to the growth, which leaves those larger than a panel open again (openLargeHoles).
/// `zome rationalize` repairs every file with it; zome::Session repairs with it an input that is
/// not a disk (e.g. a surface the studio loaded as read), so both grow on the same mesh.
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/input_repair.hpp"
#include "zome/mesh_io.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct RationalizeOptions;

struct PreparedInput {
  PreparedSurface prepared;                   ///< the disk to grow on and the steps that made it
  std::vector<Eigen::Vector3d> inputPoints;   ///< the input's points: vertex i of the file
  std::vector<std::vector<int>> filledHoles;  ///< face patches of the holes filled inside the rim
  std::vector<size_t> holeIndex;              ///< filledHoles[j] is prepared.holes[holeIndex[j]]

  /// True when prepared.mesh is the input as read (vertex i is vertex i of the file).
  bool unchanged() const { return prepared.unchanged(); }
  /// The position of input vertex `i`. @throws OptionsError naming `label` for an index out of
  /// range or a non-finite vertex.
  Eigen::Vector3d inputPoint(long i, const char* label = "seedVertex") const;
  /// Adapts `o` to prepared.mesh: a seedVertex becomes a seedPoint when the mesh was changed, and
  /// o.filledHoles becomes filledHoles. @throws as inputPoint (`seedLabel` names the seed).
  void adapt(RationalizeOptions& o, const char* seedLabel = "seedVertex") const;
  /// Sets report["input"]: prepared.toJson(), each filled hole with "larger_than_a_panel" and, for
  /// those the growth handed to openLargeHoles, its "opened" and "what" (from report["holes"]).
  void addToReport(nlohmann::json& report) const;
};

/// Repairs `soup` into a disk (prepareSurface) and records what a run needs to know of it.
/// @throws as prepareSurface.
PreparedInput prepareInput(const PolygonSoup& soup, const PrepareOptions& repair = {});

}  // namespace zome
