#include "zome/repair.hpp"

#include <algorithm>
#include <limits>

namespace zome {

std::vector<RemovedPanel> peelAround(FrontMesh& Z, const std::vector<GVec3>& centres, double radius, int maxPanels) {
  // Deletion set: the panels lying within the radius, i.e. every corner within `radius` of one of
  // the centres (doubles: the radius is a heuristic, not a validity decision; every removal itself
  // is checked exactly by peelable()). Selecting panels that merely touch the ball removed a ring
  // of long panels reaching far beyond it (84 panels for two repairs on a 100-panel model).
  auto inside = [&](const Eigen::Vector3d& p) {
    for (const GVec3& c : centres)
      if ((p - c.toDouble()).norm() <= radius) return true;
    return false;
  };
  std::vector<int> set;
  for (const GVec3& c : centres) {
    const Eigen::Vector3d cd = c.toDouble();
    const Eigen::AlignedBox3d box(cd.array() - radius, cd.array() + radius);
    for (int p : Z.panelsNear(box)) {
      const FrontPanel& f = Z.panel(p);
      bool all = true;
      for (int i = 0; i < f.n && all; ++i) all = inside(Z.position(f.v[i]).toDouble());
      if (all) set.push_back(p);
    }
  }
  std::sort(set.begin(), set.end());
  set.erase(std::unique(set.begin(), set.end()), set.end());
  // Nearest first (by the centroid's distance to the closest centre, then id): each pass peels
  // the nearest panel that can be peeled, so a capped removal is the bite closest to the segment.
  std::vector<std::pair<double, int>> order;
  for (int p : set) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    const std::vector<GVec3> q = Z.corners(p);
    for (const GVec3& c : q) m += c.toDouble();
    m /= (double)q.size();
    double d = std::numeric_limits<double>::infinity();
    for (const GVec3& c : centres) d = std::min(d, (m - c.toDouble()).norm());
    order.emplace_back(d, p);
  }
  std::sort(order.begin(), order.end());
  std::vector<RemovedPanel> removed;
  bool changed = true;
  while (changed && (maxPanels <= 0 || (int)removed.size() < maxPanels)) {
    changed = false;
    for (const auto& e : order) {
      const int p = e.second;
      if (!Z.panel(p).alive || !Z.peelable(p)) continue;
      removed.push_back({p, Z.corners(p)});
      Z.removePanel(p);
      changed = true;
      break;
    }
  }
  return removed;
}

}  // namespace zome
