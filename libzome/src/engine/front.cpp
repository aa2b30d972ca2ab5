#include "zome/front.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "zome/error.hpp"

namespace zome {

FrontMesh::FrontMesh() { cell_ = Lattice::instance().longestStrut(); }

int FrontMesh::findNode(const GVec3& p) const {
  const int* id = index_.find(p);
  return id ? *id : -1;
}

FrontMesh::CellKey FrontMesh::cellOf(const Eigen::Vector3d& x) const {
  return {(int64_t)std::floor(x.x() / cell_), (int64_t)std::floor(x.y() / cell_), (int64_t)std::floor(x.z() / cell_)};
}

void FrontMesh::forCells(const Eigen::AlignedBox3d& box, const std::function<void(const CellKey&)>& f) const {
  const CellKey lo = cellOf(box.min()), hi = cellOf(box.max());
  for (int64_t i = lo[0]; i <= hi[0]; ++i)
    for (int64_t j = lo[1]; j <= hi[1]; ++j)
      for (int64_t k = lo[2]; k <= hi[2]; ++k) f({i, j, k});
}

int FrontMesh::createNode(const GVec3& p) {
  const int id = (int)pos_.size();
  pos_.push_back(p);
  posD_.push_back(p.toDouble());
  alive_.push_back(true);
  out_.emplace_back();
  std::array<int, kNumDirections> free;
  free.fill(-1);
  slot_.push_back(free);
  next_.push_back(-1);
  prev_.push_back(-1);
  index_.emplace(p, id);
  nodeCells_[cellOf(posD_[id])].push_back(id);
  return id;
}

std::vector<int> FrontMesh::nodesIn(const Eigen::AlignedBox3d& box) const {
  std::vector<int> out;
  const Eigen::AlignedBox3d grown(box.min().array() - 1e-7, box.max().array() + 1e-7);
  forCells(grown, [&](const CellKey& key) {
    auto it = nodeCells_.find(key);
    if (it == nodeCells_.end()) return;
    for (int v : it->second)
      if (alive_[v] && grown.contains(posD_[v])) out.push_back(v);
  });
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<GVec3> FrontMesh::corners(int p) const {
  const FrontPanel& f = panels_[p];
  std::vector<GVec3> c;
  for (int i = 0; i < f.n; ++i) c.push_back(pos_[f.v[i]]);
  return c;
}

std::vector<int> FrontMesh::panelsNear(const Eigen::AlignedBox3d& box) const {
  std::vector<int> out;
  const Eigen::AlignedBox3d grown(box.min().array() - 1e-7, box.max().array() + 1e-7);
  forCells(grown, [&](const CellKey& key) {
    auto it = panelCells_.find(key);
    if (it == panelCells_.end()) return;
    for (int p : it->second)
      if (panels_[p].alive && panels_[p].box.intersects(grown)) out.push_back(p);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> FrontMesh::panelsAt(int v) const {
  std::vector<int> out;
  for (const Half& h : out_[v]) out.push_back(h.panel);
  std::sort(out.begin(), out.end());
  return out;
}

int FrontMesh::halfedgePanel(int a, int b) const {
  if (a < 0 || a >= nodeCount()) return -1;
  for (const Half& h : out_[a])
    if (h.to == b) return h.panel;
  return -1;
}

int FrontMesh::slotNeighbour(int v, int d) const { return slot_[v][d]; }

void FrontMesh::setSlot(int a, int b, bool used) {
  const auto s = Lattice::instance().strutFor(pos_[b] - pos_[a]);
  ZOME_ASSERT(s.has_value(), "panel edge is not a Zome strut");
  const int d = s->direction, o = Lattice::instance().direction(d).opposite;
  if (used) {
    ZOME_ASSERT(slot_[a][d] < 0 || slot_[a][d] == b, "slot used twice at a node");
    ZOME_ASSERT(slot_[b][o] < 0 || slot_[b][o] == a, "slot used twice at a node");
    slot_[a][d] = b;
    slot_[b][o] = a;
  } else {
    if (slot_[a][d] == b) slot_[a][d] = -1;
    if (slot_[b][o] == a) slot_[b][o] = -1;
  }
}

std::vector<std::pair<int, int>> FrontMesh::strutsNear(const Eigen::AlignedBox3d& box) const {
  const double L = cell_;
  const Eigen::AlignedBox3d grown(box.min().array() - L, box.max().array() + L);
  const Eigen::AlignedBox3d tight(box.min().array() - 1e-7, box.max().array() + 1e-7);
  std::vector<std::pair<int, int>> out;
  for (int a : nodesIn(grown))
    for (int d = 0; d < kNumDirections; ++d) {
      const int b = slot_[a][d];
      if (b <= a) continue;
      Eigen::AlignedBox3d e(posD_[a]);
      e.extend(posD_[b]);
      if (e.intersects(tight)) out.emplace_back(a, b);
    }
  return out;
}

void FrontMesh::refreshFront(int v) {
  // next: the outgoing half-edge whose twin has no panel. prev: the neighbour u with u→v and no v→u.
  next_[v] = -1;
  prev_[v] = -1;
  if (!alive_[v]) return;
  for (const Half& h : out_[v])
    if (halfedgePanel(h.to, v) < 0) {
      ZOME_ASSERT(next_[v] < 0, "front touches itself at a node (non-manifold)");
      next_[v] = h.to;
    }
  for (int d = 0; d < kNumDirections; ++d) {
    const int u = slot_[v][d];
    if (u >= 0 && halfedgePanel(u, v) >= 0 && halfedgePanel(v, u) < 0) prev_[v] = u;
  }
}

int FrontMesh::addPanel(const std::vector<GVec3>& corners, int panelClass, std::vector<int>* createdNodes) {
  ZOME_ASSERT(corners.size() == 3 || corners.size() == 4, "a panel has 3 or 4 corners");
  FrontPanel f;
  f.n = (int)corners.size();
  f.panelClass = panelClass;
  f.alive = true;
  for (int i = 0; i < f.n; ++i) {
    int v = findNode(corners[i]);
    if (v < 0) {
      v = createNode(corners[i]);
      if (createdNodes) createdNodes->push_back(v);
    }
    f.v[i] = v;
    f.box.extend(posD_[v]);
  }
  const int id = (int)panels_.size();
  for (int i = 0; i < f.n; ++i) {
    const int a = f.v[i], b = f.v[(i + 1) % f.n];
    ZOME_ASSERT(halfedgePanel(a, b) < 0, "half-edge used by two panels");
    out_[a].push_back({b, id});
    setSlot(a, b, true);
  }
  panels_.push_back(f);
  ++live_;
  forCells(f.box, [&](const CellKey& key) { panelCells_[key].push_back(id); });
  for (int i = 0; i < f.n; ++i) refreshFront(f.v[i]);
  return id;
}

std::vector<int> FrontMesh::frontLoop(int from) const {
  std::vector<int> loop;
  if (from < 0)
    for (int v = 0; v < nodeCount(); ++v)
      if (onFront(v)) {
        from = v;
        break;
      }
  if (from < 0 || !onFront(from)) return loop;
  int v = from;
  do {
    loop.push_back(v);
    v = next_[v];
    if ((int)loop.size() > nodeCount()) throw Error("internal error: front is not a simple loop");
  } while (v != from && v >= 0);
  return loop;
}

int FrontMesh::frontSize() const {
  int n = 0;
  for (int v = 0; v < nodeCount(); ++v) n += onFront(v);
  return n;
}

bool FrontMesh::isDisk() const {
  if (live_ == 0) return false;
  long V = 0, E = 0, F = live_;
  for (int v = 0; v < nodeCount(); ++v) {
    if (!alive_[v]) continue;
    ++V;
    int boundaryOut = 0;
    for (const Half& h : out_[v]) {
      if (halfedgePanel(h.to, v) < 0) ++boundaryOut;
      if (h.to > v || halfedgePanel(h.to, v) < 0) ++E;  // count each undirected edge once
    }
    if (boundaryOut > 1) return false;
    // The panels around v must form one fan (one cycle for interior nodes).
    const std::vector<int> around = panelsAt(v);
    if (around.empty()) return false;
    int start = -1;
    for (const Half& h : out_[v])
      if (halfedgePanel(h.to, v) < 0) start = h.panel;
    const bool interior = start < 0;
    if (interior) start = around.front();
    int p = start, visited = 0;
    do {
      ++visited;
      const FrontPanel& f = panels_[p];
      int i = 0;
      while (f.v[i] != v) ++i;
      const int before = f.v[(i + f.n - 1) % f.n];  // half-edge before → v in p; twin v → before
      p = halfedgePanel(v, before);
      if (visited > (int)around.size()) return false;
    } while (p >= 0 && p != start);
    if (interior && p != start) return false;
    if (visited != (int)around.size()) return false;
  }
  // Connectivity through panels.
  std::vector<int> comp(panels_.size(), -1);
  int first = -1;
  for (int p = 0; p < panelCount(); ++p)
    if (panels_[p].alive) {
      first = p;
      break;
    }
  std::vector<int> stack{first};
  comp[first] = 0;
  long reached = 0;
  while (!stack.empty()) {
    const int p = stack.back();
    stack.pop_back();
    ++reached;
    const FrontPanel& f = panels_[p];
    for (int i = 0; i < f.n; ++i) {
      const int q = halfedgePanel(f.v[(i + 1) % f.n], f.v[i]);
      if (q >= 0 && comp[q] < 0) {
        comp[q] = 0;
        stack.push_back(q);
      }
    }
  }
  if (reached != F) return false;
  if (V - E + F != 1) return false;
  return (int)frontLoop().size() == frontSize();
}

bool FrontMesh::peelable(int p) const {
  if (p < 0 || p >= panelCount() || !panels_[p].alive || live_ <= 1) return false;
  const FrontPanel& f = panels_[p];
  std::array<bool, 4> bnd{};
  int count = 0;
  for (int i = 0; i < f.n; ++i) {
    bnd[i] = halfedgePanel(f.v[(i + 1) % f.n], f.v[i]) < 0;
    count += bnd[i];
  }
  if (count == 0 || count == f.n) return false;
  int starts = 0;  // number of runs = number of boundary edges whose predecessor is not boundary
  for (int i = 0; i < f.n; ++i)
    if (bnd[i] && !bnd[(i + f.n - 1) % f.n]) ++starts;
  if (starts != 1) return false;
  for (int i = 0; i < f.n; ++i) {
    const bool touchesRun = bnd[i] || bnd[(i + f.n - 1) % f.n];
    if (!touchesRun && onFront(f.v[i])) return false;
  }
  return true;
}

void FrontMesh::detachPanel(int p) {
  FrontPanel& f = panels_[p];
  for (int i = 0; i < f.n; ++i) {
    const int a = f.v[i], b = f.v[(i + 1) % f.n];
    auto& o = out_[a];
    o.erase(std::remove_if(o.begin(), o.end(), [&](const Half& h) { return h.to == b && h.panel == p; }), o.end());
    if (!hasEdge(a, b)) setSlot(a, b, false);
  }
  f.alive = false;
  --live_;
  forCells(f.box, [&](const CellKey& key) {
    auto& cell = panelCells_[key];
    cell.erase(std::remove(cell.begin(), cell.end(), p), cell.end());
  });
}

void FrontMesh::removePanel(int p) {
  ZOME_ASSERT(peelable(p), "removing this panel would break the disk");
  detachPanel(p);
  const FrontPanel& f = panels_[p];
  for (int i = 0; i < f.n; ++i) {
    const int v = f.v[i];
    if (out_[v].empty()) {
      bool any = false;
      for (int d = 0; d < kNumDirections && !any; ++d) any = slot_[v][d] >= 0;
      if (!any) {
        alive_[v] = false;
        index_.erase(pos_[v]);
        auto& cell = nodeCells_[cellOf(posD_[v])];
        cell.erase(std::remove(cell.begin(), cell.end(), v), cell.end());
      }
    }
  }
  for (int i = 0; i < f.n; ++i) refreshFront(f.v[i]);
}

std::vector<GVec3> FrontMesh::mergedQuad(int p, int q) const {
  if (p < 0 || q < 0 || p >= panelCount() || q >= panelCount() || p == q) return {};
  const FrontPanel &f = panels_[p], &g = panels_[q];
  if (!f.alive || !g.alive || f.n != 3 || g.n != 3) return {};
  for (int i = 0; i < 3; ++i) {
    const int a = f.v[i], b = f.v[(i + 1) % 3], c = f.v[(i + 2) % 3];
    if (halfedgePanel(b, a) != q) continue;
    int d = -1;
    for (int j = 0; j < 3; ++j)
      if (g.v[j] != a && g.v[j] != b) d = g.v[j];
    return {pos_[a], pos_[d], pos_[b], pos_[c]};
  }
  return {};
}

int FrontMesh::mergeTriangles(int p, int q, int panelClass) {
  const std::vector<GVec3> quad = mergedQuad(p, q);
  ZOME_ASSERT(!quad.empty(), "only two triangles that share an edge merge");
  // The shared edge's two half-edges go with p and q (so does its slot); every other edge and
  // every node is the quad's, which addPanel attaches again (no node is created).
  detachPanel(p);
  detachPanel(q);
  return addPanel(quad, panelClass);  // refreshes the front at its corners, i.e. at every node of p and q
}

}  // namespace zome
