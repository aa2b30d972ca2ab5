#pragma once
/// @file front.hpp
/// The engine's exact working state Z: nodes (GVec3, hashed by position), panels (CCW seen from the
/// surface's normal side), directed half-edges, the slot each strut uses at its two nodes, and the
/// front ∂Z as the loop of boundary half-edges with Z on their left (see docs/engine.md).
/// Everything here is exact; the only doubles are bounding boxes used to gather candidates for
/// exact tests (a spatial hash of panels and of nodes).
///
/// FrontMesh keeps Z a topological disk only if its callers do: addPanel() accepts a panel only on
/// the front (the fills guarantee the topology), and removePeelable() removes only panels whose
/// removal keeps Z a disk.
#include <array>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "zome/gvec.hpp"
#include "zome/lattice.hpp"
#include "zome/stable_hash_map.hpp"

namespace zome {

struct FrontPanel {
  std::array<int, 4> v{{-1, -1, -1, -1}};  ///< node ids, CCW
  int n = 0;                               ///< 3 or 4
  int panelClass = -1;
  bool alive = false;
  Eigen::AlignedBox3d box;                 ///< lattice-space bounding box (for gathering only)
};

class FrontMesh {
public:
  FrontMesh();

  // ---- nodes
  int nodeCount() const { return (int)pos_.size(); }  ///< including dead nodes (ids are stable)
  const GVec3& position(int v) const { return pos_[v]; }
  bool nodeAlive(int v) const { return alive_[v]; }
  /// Id of the live node at p, or -1.
  int findNode(const GVec3& p) const;
  /// Node ids of live nodes whose position lies in `box` (lattice space, conservative).
  std::vector<int> nodesIn(const Eigen::AlignedBox3d& box) const;

  // ---- panels
  int panelCount() const { return (int)panels_.size(); }  ///< including removed panels
  int livePanels() const { return live_; }
  const FrontPanel& panel(int p) const { return panels_[p]; }
  std::vector<GVec3> corners(int p) const;
  /// Live panels whose bounding box meets `box` (lattice space, conservative), ascending ids.
  std::vector<int> panelsNear(const Eigen::AlignedBox3d& box) const;
  /// Live panels incident to node v.
  std::vector<int> panelsAt(int v) const;

  /// Adds a panel over the given positions (CCW). Nodes not yet present are created (in corner
  /// order). Returns the panel id. @pre every edge is a strut, the panel is attached along the front
  /// or is the first panel, and no slot is used twice (the fill search guarantees these).
  int addPanel(const std::vector<GVec3>& corners, int panelClass, std::vector<int>* createdNodes = nullptr);

  // ---- edges and slots
  /// Panel holding half-edge a→b, or -1.
  int halfedgePanel(int a, int b) const;
  bool hasEdge(int a, int b) const { return halfedgePanel(a, b) >= 0 || halfedgePanel(b, a) >= 0; }
  /// The node connected to v through slot d (0..61), or -1 if the slot is free.
  int slotNeighbour(int v, int d) const;
  /// Struts (node pairs a < b) whose bounding box meets `box`.
  std::vector<std::pair<int, int>> strutsNear(const Eigen::AlignedBox3d& box) const;

  // ---- front
  /// True iff v is a live node on ∂Z.
  bool onFront(int v) const { return v >= 0 && v < nodeCount() && alive_[v] && next_[v] >= 0; }
  int frontNext(int v) const { return next_[v]; }  ///< v → next is a boundary half-edge (Z on its left)
  int frontPrev(int v) const { return prev_[v]; }
  /// The front loop starting at `from` (or at the smallest front node id), in front order.
  std::vector<int> frontLoop(int from = -1) const;
  int frontSize() const;

  /// Exact topology check: Z non-empty, connected through edges, every edge in ≤ 2 panels with
  /// opposite orientations, every node manifold, one boundary loop and Euler characteristic 1.
  bool isDisk() const;

  // ---- removal (deadlock repair)
  /// True iff removing live panel p keeps Z a disk: its boundary edges form one non-empty run
  /// that is not the whole panel, and its corners off that run are interior nodes.
  bool peelable(int p) const;
  /// Removes panel p (must be peelable) and the nodes left without panels.
  void removePanel(int p);

  // ---- merging (after the growth)
  /// The quad that triangles p and q would make without their shared edge: its corners (CCW, the
  /// triangles' winding) a, d, b, c for p = (a, b, c) and q = (b, a, d). Empty if p and q are not
  /// two live triangles sharing an edge.
  std::vector<GVec3> mergedQuad(int p, int q) const;
  /// Replaces triangles p and q by the quad mergedQuad(p, q) of class `panelClass` (their shared
  /// strut goes, every node and every other strut stays, Z stays a disk). Returns the quad's id.
  /// @pre mergedQuad(p, q) is not empty.
  int mergeTriangles(int p, int q, int panelClass);

private:
  struct Half {
    int to;
    int panel;
  };
  using CellKey = std::array<int64_t, 3>;
  struct CellHash {
    size_t operator()(const CellKey& k) const noexcept {
      return (size_t)(k[0] * 73856093) ^ (size_t)(k[1] * 19349663) ^ (size_t)(k[2] * 83492791);
    }
  };
  int createNode(const GVec3& p);
  void detachPanel(int p);  // a panel's half-edges, slots and cells go; its nodes stay
  void refreshFront(int v);
  void setSlot(int a, int b, bool used);
  CellKey cellOf(const Eigen::Vector3d& x) const;
  void forCells(const Eigen::AlignedBox3d& box, const std::function<void(const CellKey&)>& f) const;

  std::vector<GVec3> pos_;
  std::vector<Eigen::Vector3d> posD_;
  std::vector<bool> alive_;
  std::vector<std::vector<Half>> out_;            // outgoing half-edges with a panel
  std::vector<std::array<int, kNumDirections>> slot_;
  std::vector<int> next_, prev_;
  StableHashMap<GVec3, int, std::hash<GVec3>> index_;
  std::vector<FrontPanel> panels_;
  int live_ = 0;
  double cell_ = 1.0;
  std::unordered_map<CellKey, std::vector<int>, CellHash> panelCells_, nodeCells_;
};

}  // namespace zome
