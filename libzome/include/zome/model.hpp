#pragma once
/// @file model.hpp
/// ZomeModel: a committed Zome model, the unit that every stage exchanges and the native file
/// format (.zome.json, see docs/format.md) stores. Nodes are exact points of Z[φ]³ in vZome's
/// orientation and scale; panels list node indices counter-clockwise seen from the side the
/// surface normal points to. world = translation + scale · rotation · node.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/gvec.hpp"

namespace zome {

/// Lattice → world map (the only place doubles meet the lattice).
struct Transform {
  double scale = 1.0;                                      ///< world units per lattice unit
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< global node orientation (proper rotation)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   ///< world position of the lattice origin

  Eigen::Vector3d apply(const Eigen::Vector3d& latticePoint) const {
    return translation + scale * (rotation * latticePoint);
  }
  Eigen::Vector3d apply(const GVec3& node) const { return apply(node.toDouble()); }
  /// world → lattice coordinates (doubles).
  Eigen::Vector3d inverse(const Eigen::Vector3d& world) const {
    return rotation.transpose() * (world - translation) / scale;
  }
  /// World direction of a lattice direction (unit stays unit).
  Eigen::Vector3d applyDirection(const Eigen::Vector3d& v) const { return rotation * v; }
};

struct ZomeModel {
  Transform transform;
  std::vector<GVec3> nodes;               ///< exact node positions (lattice coordinates)
  std::vector<std::vector<int>> panels;   ///< 3 or 4 node indices each, CCW seen from the normal side
  /// Further keys of the file (parameters, statistics, source, history, ...) kept verbatim.
  nlohmann::json extra = nlohmann::json::object();

  Eigen::Vector3d worldPosition(int node) const { return transform.apply(nodes[node]); }
  bool empty() const { return panels.empty(); }
};

}  // namespace zome
