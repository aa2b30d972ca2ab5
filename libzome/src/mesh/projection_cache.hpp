#pragma once
// Private to zome_mesh: closest-point machinery shared by Surface (projection π) and the error
// metrics. TriangleTree hides CGAL's AABB tree (Epick) behind a pimpl so that only
// projection_cache.cpp pays for the CGAL headers; MeshProjector adds what a triangle mesh knows
// (barycentric coordinates, interpolated vertex normals, boundary flags); ProjectionCache is the
// exact-key concurrent cache of projections.
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "zome/stable_hash_map.hpp"
#include "zome/trimesh.hpp"

namespace zome::detail {

/// Closest-point queries over a fixed soup of triangles. Thread-safe for queries once constructed.
class TriangleTree {
public:
  struct Hit {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< closest point
    int triangle = -1;                                 ///< index into the constructor's list
    double squaredDistance = 0.0;
    bool far = false;  ///< closest(x, limit) only: nothing within the limit (`point` a stand-in at the limit, no triangle)
  };
  /// Exactly degenerate (collinear) triangles are left out of the tree: they have no interior
  /// and their edges belong to neighbouring triangles or are themselves degenerate.
  explicit TriangleTree(const std::vector<std::array<Eigen::Vector3d, 3>>& triangles);
  ~TriangleTree();
  TriangleTree(const TriangleTree&) = delete;
  TriangleTree& operator=(const TriangleTree&) = delete;

  bool empty() const;  ///< no usable triangle
  /// @pre !empty()
  Hit closest(const Eigen::Vector3d& x) const;
  /// The same where the closest point lies within `limit` of x (the same hit, bit for bit);
  /// otherwise a hit marked `far`, found with the search bounded by the limit (or, for a limit
  /// too small to move x's first coordinate, or not finite, the full search's hit).
  Hit closest(const Eigen::Vector3d& x, double limit) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Barycentric coordinates of p (assumed in or near the triangle's plane) w.r.t. (a, b, c),
/// clamped to the triangle; robust for needle and cap triangles (falls back to the closest edge).
Eigen::Vector3d barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c);

/// Area-weighted vertex normals (sum of face cross products, normalised); a vertex whose sum
/// vanishes gets the normal of its largest incident face, or +z when it has none.
std::vector<Eigen::Vector3d> vertexNormals(const TriMesh& mesh);

/// Closest point on a triangle mesh with what lives there.
struct MeshProjection {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< barycentric blend of vertex normals, unit
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();     ///< w.r.t. the face's vertices in OpenMesh order
  double distance = 0.0;
  int face = -1;
  bool onBoundary = false;  ///< the closest point lies on a boundary edge or boundary vertex
  bool far = false;         ///< project(x, limit) only: nothing within the limit (`point` a stand-in at the limit, the rest unset)
};

/// Projection onto a (garbage-collected) TriMesh. Immutable and thread-safe after construction.
class MeshProjector {
public:
  explicit MeshProjector(const TriMesh& mesh);
  bool empty() const { return tree_.empty(); }
  MeshProjection project(const Eigen::Vector3d& x) const;
  /// project(x) where x lies within `limit` of the mesh, else a projection marked `far`.
  MeshProjection project(const Eigen::Vector3d& x, double limit) const;
  const std::array<int, 3>& faceVertices(int f) const { return faceVertices_[f]; }

private:
  static std::vector<std::array<Eigen::Vector3d, 3>> triangles(const TriMesh& mesh);
  MeshProjection fromHit(const TriangleTree::Hit& hit) const;
  std::vector<std::array<int, 3>> faceVertices_;
  std::vector<std::array<bool, 3>> edgeOnBoundary_;  ///< [f][k]: edge opposite corner k is a boundary edge
  std::vector<bool> vertexOnBoundary_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<Eigen::Vector3d> normals_;
  TriangleTree tree_;
};

/// A cache from exact query points to projections. The key is the bit pattern of the three
/// doubles and the stored key is compared in full, so a hit returns exactly what a fresh
/// computation of the same query returns: the cache changes speed, never results, whatever the
/// order of queries or the number of threads. Shards with one mutex each keep threads apart;
/// a shard that reaches its share of the capacity is emptied (memory stays bounded).
template <class Value>
class ProjectionCache {
public:
  /// @param capacity maximum number of entries in total; 0 disables the cache.
  explicit ProjectionCache(size_t capacity) : perShard_(capacity / kShards + (capacity % kShards != 0)) {}

  bool enabled() const { return perShard_ > 0; }

  /// Looks x up; on a miss computes `compute(x)` outside any lock and stores it.
  template <class Compute>
  Value get(const Eigen::Vector3d& x, Compute&& compute) const {
    if (!enabled()) return compute(x);
    const Key key = makeKey(x);
    const size_t h = KeyHash{}(key);
    Shard& shard = shards_[h % kShards];
    {
      std::lock_guard<std::mutex> lock(shard.mutex);
      auto it = shard.map.find(key);
      if (it != shard.map.end()) {
        hits_.fetch_add(1, std::memory_order_relaxed);
        return it->second;
      }
    }
    misses_.fetch_add(1, std::memory_order_relaxed);
    Value value = compute(x);
    std::lock_guard<std::mutex> lock(shard.mutex);
    if (shard.map.size() >= perShard_) shard.map.clear();
    shard.map.emplace(key, value);
    return value;
  }

  void clear() {
    for (Shard& s : shards_) {
      std::lock_guard<std::mutex> lock(s.mutex);
      s.map.clear();
    }
  }
  uint64_t hits() const { return hits_.load(std::memory_order_relaxed); }
  uint64_t misses() const { return misses_.load(std::memory_order_relaxed); }
  size_t size() const {
    size_t n = 0;
    for (Shard& s : shards_) {
      std::lock_guard<std::mutex> lock(s.mutex);
      n += s.map.size();
    }
    return n;
  }

private:
  static constexpr size_t kShards = 64;
  struct Key {
    uint64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return static_cast<size_t>(mixBits(k.x ^ mixBits(k.y ^ mixBits(k.z))));
    }
  };
  static Key makeKey(const Eigen::Vector3d& x) {
    Key k{};
    std::memcpy(&k.x, &x[0], sizeof(double));
    std::memcpy(&k.y, &x[1], sizeof(double));
    std::memcpy(&k.z, &x[2], sizeof(double));
    return k;
  }
  struct Shard {
    std::mutex mutex;
    std::unordered_map<Key, Value, KeyHash> map;
  };
  size_t perShard_;
  mutable std::array<Shard, kShards> shards_;
  mutable std::atomic<uint64_t> hits_{0};
  mutable std::atomic<uint64_t> misses_{0};
};

}  // namespace zome::detail
