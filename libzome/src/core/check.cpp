#include "zome/check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>
#include <unordered_map>
#include <utility>

#include "zome/error.hpp"
#include "zome/intersect.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"

namespace zome {

void CheckOptions::validate() const {
  if (maxPerKind < 1) throw OptionsError("CheckOptions.maxPerKind must be at least 1 (got 0)");
}

size_t CheckReport::total() const {
  size_t n = 0;
  for (const auto& [kind, count] : counts) n += count;
  return n;
}

nlohmann::json CheckReport::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const Violation& v : violations)
    list.push_back({{"kind", v.kind}, {"message", v.message}, {"panels", v.panels}, {"nodes", v.nodes}});
  nlohmann::json c = nlohmann::json::object();
  for (const auto& [kind, count] : counts) c[kind] = count;
  return {{"valid", ok()},           {"violation_count", total()}, {"counts", c},
          {"violations", list},      {"statistics", stats.toJson()}, {"seconds", seconds}};
}

namespace {

using Edge = std::pair<int, int>;  // (min, max) node indices

Edge undirected(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

std::string joinInts(const std::vector<int>& v, const char* sep = ", ") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + std::to_string(v[i]);
  return s;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

// Axis-aligned box in doubles (broad phase only).
struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool overlaps(const Box& o, double margin) const {
    for (int k = 0; k < 3; ++k)
      if (hi[k] + margin < o.lo[k] || o.hi[k] + margin < lo[k]) return false;
    return true;
  }
};

// Uniform grid hash over boxes. Cells are as large as the largest box, so a box covers at most
// 2 × 2 × 2 cells and the grid never explodes, whatever the model.
class Grid {
public:
  Grid(double cell, double margin) : cell_(cell), margin_(margin) {}
  template <class F>
  void forCells(const Box& b, F&& f) const {
    std::array<int64_t, 3> lo, hi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = (int64_t)std::floor((b.lo[k] - margin_) / cell_);
      hi[k] = (int64_t)std::floor((b.hi[k] + margin_) / cell_);
    }
    for (int64_t x = lo[0]; x <= hi[0]; ++x)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t z = lo[2]; z <= hi[2]; ++z) f(Key{x, y, z});
  }
  void insert(const Box& b, int id) {
    forCells(b, [&](const Key& k) { cells_[k].push_back(id); });
  }
  struct Key {
    int64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return (size_t)(k.x * 73856093) ^ (size_t)(k.y * 19349663) ^ (size_t)(k.z * 83492791);
    }
  };
  const std::unordered_map<Key, std::vector<int>, KeyHash>& cells() const { return cells_; }
  const std::vector<int>* at(const Key& k) const {
    auto it = cells_.find(k);
    return it == cells_.end() ? nullptr : &it->second;
  }

private:
  double cell_, margin_;
  std::unordered_map<Key, std::vector<int>, KeyHash> cells_;
};

class Checker {
public:
  Checker(const ZomeModel& m, const CheckOptions& o, CheckReport& r) : model_(m), opt_(o), report_(r) {}

  void run() {
    if (model_.panels.empty()) add("empty", "the model has no panels", {}, {});
    checkPanelIndices();
    checkNodes();
    checkPanelShapes();
    checkTopology();
    checkSlots();
    checkNodesInStruts();
    checkIntersections();
  }

private:
  const ZomeModel& model_;
  const CheckOptions& opt_;
  CheckReport& report_;
  std::vector<char> usable_;     // panel has a valid size and distinct, valid indices
  std::vector<char> convex_;     // ... and is planar and strictly convex
  std::vector<Edge> edges_;      // unique undirected edges of usable panels (sorted)
  std::vector<char> edgeStrut_;  // per edges_ entry

  void add(const std::string& kind, const std::string& message, std::vector<int> panels, std::vector<int> nodes) {
    size_t& count = report_.counts[kind];
    ++count;
    if (count <= opt_.maxPerKind) report_.violations.push_back({kind, message, std::move(panels), std::move(nodes)});
  }

  // extra.openHoles: input holes left open in the model (0 when absent); a bad value is a violation.
  long openHoles() {
    if (!model_.extra.is_object() || !model_.extra.contains("openHoles")) return 0;
    const nlohmann::json& v = model_.extra["openHoles"];
    if (v.is_number_integer() && v.get<long>() >= 0 && v.get<long>() <= (long)model_.panels.size()) return v.get<long>();
    add("open-holes", "extra.openHoles must be the number of holes left open (an integer from 0 to the panel count), "
                      "got " + v.dump(), {}, {});
    return 0;
  }

  const GVec3& node(int i) const { return model_.nodes[i]; }
  std::vector<GVec3> corners(int p) const {
    std::vector<GVec3> c;
    for (int i : model_.panels[p]) c.push_back(node(i));
    return c;
  }

  void checkPanelIndices() {
    const int n = (int)model_.nodes.size();
    usable_.assign(model_.panels.size(), 0);
    for (size_t p = 0; p < model_.panels.size(); ++p) {
      const auto& panel = model_.panels[p];
      const int pi = (int)p;
      if (panel.size() != 3 && panel.size() != 4) {
        add("panel-size", "panel " + std::to_string(p) + " has " + std::to_string(panel.size()) +
                              " corners (a panel is a triangle or a quad)", {pi}, {});
        continue;
      }
      bool ok = true;
      for (size_t k = 0; k < panel.size(); ++k)
        if (panel[k] < 0 || panel[k] >= n) {
          add("bad-index", "panel " + std::to_string(p) + " corner " + std::to_string(k) + " is node " +
                               std::to_string(panel[k]) + ", but there are " + std::to_string(n) + " nodes",
              {pi}, {});
          ok = false;
        }
      if (!ok) continue;
      std::vector<int> sorted = panel;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        add("repeated-corner", "panel " + std::to_string(p) + " lists a node twice (" + joinInts(panel, " ") + ")",
            {pi}, panel);
        continue;
      }
      usable_[p] = 1;
    }
    std::set<Edge> edges;
    for (size_t p = 0; p < model_.panels.size(); ++p) {
      if (!usable_[p]) continue;
      const auto& panel = model_.panels[p];
      for (size_t k = 0; k < panel.size(); ++k) edges.insert(undirected(panel[k], panel[(k + 1) % panel.size()]));
    }
    edges_.assign(edges.begin(), edges.end());
  }

  void checkNodes() {
    std::unordered_map<GVec3, int> first;
    for (size_t i = 0; i < model_.nodes.size(); ++i) {
      auto [it, fresh] = first.emplace(model_.nodes[i], (int)i);
      if (!fresh)
        add("duplicate-node", "nodes " + std::to_string(it->second) + " and " + std::to_string(i) +
                                  " are both at (" + model_.nodes[i].toString() + ")",
            {}, {it->second, (int)i});
    }
    std::vector<char> used(model_.nodes.size(), 0);
    for (size_t p = 0; p < model_.panels.size(); ++p)
      if (usable_[p])
        for (int i : model_.panels[p]) used[i] = 1;
    for (size_t i = 0; i < used.size(); ++i)
      if (!used[i]) add("unused-node", "node " + std::to_string(i) + " is in no panel", {}, {(int)i});
  }

  void checkPanelShapes() {
    const Lattice& L = Lattice::instance();
    edgeStrut_.assign(edges_.size(), 0);
    for (size_t e = 0; e < edges_.size(); ++e) {
      const auto [a, b] = edges_[e];
      if (L.strutFor(node(b) - node(a))) {
        edgeStrut_[e] = 1;
        continue;
      }
      add("non-strut-edge", "edge " + std::to_string(a) + "-" + std::to_string(b) + " (vector " +
                                (node(b) - node(a)).toString() + ") is not a Zome strut",
          {}, {a, b});
    }
    const PanelTable* table = opt_.requirePanelSet ? &PanelTable::instance() : nullptr;
    convex_.assign(model_.panels.size(), 0);
    for (size_t p = 0; p < model_.panels.size(); ++p) {
      if (!usable_[p]) continue;
      const int pi = (int)p;
      const auto& panel = model_.panels[p];
      const std::string name = "panel " + std::to_string(p) + " (nodes " + joinInts(panel, " ") + ")";
      try {
        const std::vector<GVec3> c = corners(pi);
        if (!coplanar(c)) {
          add("non-planar", name + " is not planar", {pi}, panel);
          continue;
        }
        if (!strictlyConvexPlanar(c)) {
          add("non-convex", name + " is not strictly convex (reflex or straight corner, or self-crossing)", {pi},
              panel);
          continue;
        }
        convex_[p] = 1;
        bool allStruts = true;
        for (size_t k = 0; k < panel.size(); ++k) {
          const Edge e = undirected(panel[k], panel[(k + 1) % panel.size()]);
          allStruts &= edgeStrut_[std::lower_bound(edges_.begin(), edges_.end(), e) - edges_.begin()] != 0;
        }
        if (table && allStruts && table->classify(c) < 0)
          add("not-in-panel-set", name + " is not one of the 29 triangles and 118 quads of the panel set", {pi},
              panel);
      } catch (const NumericError&) {
        add("overflow", name + ": exact shape test overflowed 64-bit coefficients (coordinates too large)", {pi},
            panel);
        convex_[p] = 0;
      }
    }
  }

  void checkTopology() {
    // Each undirected edge: the panels using it and in which direction.
    struct Use {
      int panel;
      bool forward;  // panel runs min -> max
    };
    std::map<Edge, std::vector<Use>> uses;
    std::vector<std::vector<int>> nodePanels(model_.nodes.size());
    size_t faces = 0;
    for (size_t p = 0; p < model_.panels.size(); ++p) {
      if (!usable_[p]) continue;
      ++faces;
      const auto& panel = model_.panels[p];
      for (size_t k = 0; k < panel.size(); ++k) {
        const int a = panel[k], b = panel[(k + 1) % panel.size()];
        uses[undirected(a, b)].push_back({(int)p, a < b});
        nodePanels[a].push_back((int)p);
      }
    }
    if (faces == 0) return;
    UnionFind pieces(model_.panels.size());
    std::vector<Edge> boundary;
    for (const auto& [e, list] : uses) {
      const std::string name = "edge " + std::to_string(e.first) + "-" + std::to_string(e.second);
      if (list.size() == 1) boundary.push_back(e);
      if (list.size() > 2) {
        std::vector<int> ps;
        for (const Use& u : list) ps.push_back(u.panel);
        add("non-manifold-edge", name + " is shared by " + std::to_string(list.size()) + " panels (" +
                                     joinInts(ps) + ")",
            ps, {e.first, e.second});
      }
      if (list.size() == 2 && list[0].forward == list[1].forward)
        add("orientation", "panels " + std::to_string(list[0].panel) + " and " + std::to_string(list[1].panel) +
                               " both run " + name + " the same way (flipped orientation)",
            {list[0].panel, list[1].panel}, {e.first, e.second});
      for (size_t k = 1; k < list.size(); ++k) pieces.unite(list[0].panel, list[k].panel);
    }
    // Non-manifold vertices: the panels around a node must form one fan, linked through the
    // edges at that node that two panels share.
    std::map<int, int> local;
    for (size_t v = 0; v < nodePanels.size(); ++v) {
      const auto& ps = nodePanels[v];
      if (ps.size() < 2) continue;
      local.clear();
      for (int p : ps) local.emplace(p, (int)local.size());
      UnionFind fan(local.size());
      for (int p : ps) {
        const auto& panel = model_.panels[p];
        for (size_t k = 0; k < panel.size(); ++k) {
          const int a = panel[k], b = panel[(k + 1) % panel.size()];
          if (a != (int)v && b != (int)v) continue;
          for (const Use& u : uses[undirected(a, b)]) fan.unite(local[p], local[u.panel]);
        }
      }
      std::set<int> roots;
      for (size_t i = 0; i < local.size(); ++i) roots.insert(fan.find((int)i));
      if (roots.size() > 1)
        add("non-manifold-vertex", "node " + std::to_string(v) + " joins " + std::to_string(roots.size()) +
                                       " separate fans of panels (" + joinInts(ps) + ")",
            ps, {(int)v});
    }
    std::set<int> roots;
    for (size_t p = 0; p < model_.panels.size(); ++p)
      if (usable_[p]) roots.insert(pieces.find((int)p));
    if (roots.size() > 1)
      add("disconnected", "the panels form " + std::to_string(roots.size()) + " separate pieces (a disk is one)", {},
          {});
    // Boundary loops: connected components of the boundary edges.
    UnionFind loops(model_.nodes.size());
    for (const Edge& e : boundary) loops.unite(e.first, e.second);
    std::set<int> loopRoots;
    for (const Edge& e : boundary) loopRoots.insert(loops.find(e.first));
    // A model whose input holes larger than a panel were left open (open_holes.hpp) says how many
    // in extra.openHoles: it has that many loops more than a disk, and its Euler characteristic
    // is that much less.
    const long open = openHoles();
    if ((long)loopRoots.size() != 1 + open)
      add("boundary-loops", "the boundary has " + std::to_string(loopRoots.size()) + " loops (" +
                                (open == 0 ? std::string("a disk has exactly one")
                                           : "a disk with " + std::to_string(open) + " holes left open has " +
                                                 std::to_string(1 + open)) +
                                ")",
          {}, {});
    std::set<int> usedNodes;
    for (size_t p = 0; p < model_.panels.size(); ++p)
      if (usable_[p]) usedNodes.insert(model_.panels[p].begin(), model_.panels[p].end());
    const long chi = (long)usedNodes.size() - (long)uses.size() + (long)faces;
    if (chi != 1 - open)
      add("euler", "V - E + F = " + std::to_string(usedNodes.size()) + " - " + std::to_string(uses.size()) + " + " +
                       std::to_string(faces) + " = " + std::to_string(chi) +
                       (open == 0 ? std::string(" (a disk has 1)")
                                  : " (a disk with " + std::to_string(open) + " holes left open has " +
                                        std::to_string(1 - open) + ")"),
          {}, {});
  }

  void checkSlots() {
    // Per node: the slot of each strut leaving it; two different struts in one slot conflict.
    std::vector<std::vector<std::pair<int, int>>> slots(model_.nodes.size());  // (slot, other node)
    for (const Edge& e : edges_) {
      try {
        const int s = slotOf(node(e.first), node(e.second));
        if (s < 0) continue;  // not along any slot axis: already a non-strut edge
        slots[e.first].push_back({s, e.second});
        slots[e.second].push_back({Lattice::instance().direction(s).opposite, e.first});
      } catch (const NumericError&) {
        add("overflow", "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                            ": exact slot test overflowed 64-bit coefficients",
            {}, {e.first, e.second});
      }
    }
    for (size_t v = 0; v < slots.size(); ++v) {
      auto& list = slots[v];
      std::sort(list.begin(), list.end());
      for (size_t k = 1; k < list.size(); ++k) {
        if (list[k].first != list[k - 1].first) continue;
        const int a = list[k - 1].second, b = list[k].second;
        if (node(a) == node(b)) continue;  // two copies of one node: a duplicate-node violation
        add("slot-conflict", "node " + std::to_string(v) + " has two struts in slot " +
                                 std::to_string(list[k].first) + " (to nodes " + std::to_string(a) + " and " +
                                 std::to_string(b) + ")",
            {}, {(int)v, a, b});
      }
    }
  }

  double cellSize(const std::vector<Box>& boxes) const {
    double cell = 0;
    for (const Box& b : boxes)
      if (b.lo[0] <= b.hi[0]) cell = std::max(cell, (b.hi - b.lo).maxCoeff());
    return std::max(cell, 1.0);
  }

  void checkNodesInStruts() {
    if (edges_.empty()) return;
    std::vector<Box> boxes(edges_.size());
    for (size_t e = 0; e < edges_.size(); ++e) {
      boxes[e].add(node(edges_[e].first).toDouble());
      boxes[e].add(node(edges_[e].second).toDouble());
    }
    const double cell = cellSize(boxes), margin = 1e-6 * cell;
    Grid grid(cell, margin);
    for (size_t i = 0; i < model_.nodes.size(); ++i) {
      Box b;
      b.add(node((int)i).toDouble());
      grid.insert(b, (int)i);
    }
    for (size_t e = 0; e < edges_.size(); ++e) {
      // Plain copies, not a structured binding: the lambda below captures them (C++17 clang refuses that).
      const int a = edges_[e].first, b = edges_[e].second;
      std::set<int> seen;
      grid.forCells(boxes[e], [&](const Grid::Key& k) {
        const std::vector<int>* ids = grid.at(k);
        if (!ids) return;
        for (int i : *ids) {
          if (!seen.insert(i).second) continue;
          Box p;
          p.add(node(i).toDouble());
          if (!boxes[e].overlaps(p, margin)) continue;
          try {
            if (strutThroughNode(node(a), node(b), node(i)))
              add("node-in-strut", "node " + std::to_string(i) + " lies inside strut " + std::to_string(a) + "-" +
                                       std::to_string(b),
                  {}, {i, a, b});
          } catch (const NumericError&) {
            add("overflow", "node " + std::to_string(i) + " against strut " + std::to_string(a) + "-" +
                                std::to_string(b) + ": exact test overflowed 64-bit coefficients",
                {}, {i, a, b});
          }
        }
      });
    }
  }

  void checkIntersections() {
    std::vector<int> ids;
    for (size_t p = 0; p < model_.panels.size(); ++p)
      if (convex_[p]) ids.push_back((int)p);
    if (ids.size() < 2) return;
    std::vector<Box> boxes(model_.panels.size());
    std::vector<Box> used;
    for (int p : ids) {
      for (int i : model_.panels[p]) boxes[p].add(node(i).toDouble());
      used.push_back(boxes[p]);
    }
    const double cell = cellSize(used), margin = 1e-6 * cell;
    Grid grid(cell, margin);
    for (int p : ids) grid.insert(boxes[p], p);
    std::vector<std::pair<int, int>> pairs;
    for (const auto& [key, list] : grid.cells())
      for (size_t i = 0; i < list.size(); ++i)
        for (size_t j = i + 1; j < list.size(); ++j) {
          const int p = std::min(list[i], list[j]), q = std::max(list[i], list[j]);
          if (boxes[p].overlaps(boxes[q], margin)) pairs.push_back({p, q});
        }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (const auto& [p, q] : pairs) {
      const auto cp = corners(p), cq = corners(q);
      try {
        if (!panelsIntersect(cp, cq)) continue;
      } catch (const NumericError&) {
        add("overflow", "panels " + std::to_string(p) + " and " + std::to_string(q) +
                            ": exact intersection test overflowed 64-bit coefficients",
            {p, q}, {});
        continue;
      }
      std::vector<int> shared;
      for (int i : model_.panels[p])
        for (int j : model_.panels[q])
          if (node(i) == node(j)) shared.push_back(i);
      std::string how = shared.empty() ? "no shared node"
                                       : (shared.size() == 1 ? "sharing node " : "sharing nodes ") + joinInts(shared);
      add("intersection", "panels " + std::to_string(p) + " and " + std::to_string(q) + " intersect (" + how + ")",
          {p, q}, shared);
    }
  }
};

}  // namespace

CheckReport checkModel(const ZomeModel& model, const CheckOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  CheckReport report;
  report.stats = computeStatistics(model);
  Checker(model, options, report).run();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace zome
