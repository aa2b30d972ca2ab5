#pragma once
/// @file repair.hpp
/// Deadlock repair [Zimmer et al. 2014, §3.6]: delete the panels around a segment that cannot be
/// filled so that the ordinary growth re-fills the gap. Deletion never breaks the disk: panels are
/// peeled off the front one at a time, each only when its removal keeps Z a disk
/// (FrontMesh::peelable), until no panel of the deletion set can be peeled any more.
#include <vector>

#include "zome/front.hpp"

namespace zome {

/// Largest deletion of one deadlock repair, per level (a bite, not a clearing: a refill that
/// fails again leaves what was removed uncovered; docs/engine.md).
constexpr int kRepairPanelsPerLevel = 8;

struct RemovedPanel {
  int id = -1;
  std::vector<GVec3> corners;
};

/// Removes (by peeling) the live panels lying within `radius` (lattice units) of `centres` (each
/// corner within `radius` of one of them), one at a time, nearest to a centre first, until nothing
/// more can be peeled. Returns what was removed, in removal order. `maxPanels` > 0
/// stops after that many. Z stays a disk with at least one panel.
std::vector<RemovedPanel> peelAround(FrontMesh& Z, const std::vector<GVec3>& centres, double radius,
                                     int maxPanels = 0);

}  // namespace zome
