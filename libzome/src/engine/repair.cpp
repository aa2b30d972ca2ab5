#include "zome/repair.hpp"

#include <algorithm>

namespace zome {

std::vector<RemovedPanel> peelAround(FrontMesh& Z, const std::vector<GVec3>& centres, double radius) {
  // Deletion set: panels with a corner within the radius (doubles: the radius is a heuristic, not
  // a validity decision; every removal itself is checked exactly by peelable()).
  std::vector<int> set;
  for (const GVec3& c : centres) {
    const Eigen::Vector3d cd = c.toDouble();
    const Eigen::AlignedBox3d box(cd.array() - radius, cd.array() + radius);
    for (int p : Z.panelsNear(box)) {
      const FrontPanel& f = Z.panel(p);
      for (int i = 0; i < f.n; ++i)
        if ((Z.position(f.v[i]).toDouble() - cd).norm() <= radius) {
          set.push_back(p);
          break;
        }
    }
  }
  std::sort(set.begin(), set.end());
  set.erase(std::unique(set.begin(), set.end()), set.end());
  std::vector<RemovedPanel> removed;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int p : set) {
      if (!Z.panel(p).alive || !Z.peelable(p)) continue;
      removed.push_back({p, Z.corners(p)});
      Z.removePanel(p);
      changed = true;
    }
  }
  return removed;
}

}  // namespace zome
