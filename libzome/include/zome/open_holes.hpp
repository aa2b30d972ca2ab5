#pragma once
/// @file open_holes.hpp
/// Holes of the input larger than a panel, left open in the model after growing (issue: "leave
/// them open where they are larger than a panel, the paper's TRAINSTATION"). The surface is grown
/// with every hole filled (input_repair.hpp), so the front passes over it; afterwards the panels
/// that lie entirely over the patch of a filled hole whose area exceeds b0² are removed: every
/// corner and the centroid of the panel project onto the patch's faces (a quad of two such
/// triangles, one of them over the patch, is split back along its strut diagonal first). The model then has one
/// boundary loop more per opened hole and says so in extra.openHoles, which the validator reads
/// (check.hpp: "boundary-loops", "euler"). A hole is opened only if the result passes checkModel
/// (e.g. the removed panels must not pinch a node between two loops, join the hole to the rim or
/// split the model); otherwise it stays covered and the result says why.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "zome/model.hpp"
#include "zome/trimesh.hpp"

namespace zome {

struct HoleOpening {
  int hole = -1;            ///< index into the patches given
  double area = 0;          ///< patch area, world units²
  bool largerThanAPanel = false;  ///< area > b0²
  bool opened = false;
  int panelsRemoved = 0;
  std::string why;          ///< what was done, one phrase
};

struct OpenHolesResult {
  std::vector<HoleOpening> holes;
  int opened = 0;
  /// Quads split into their two triangles (along a strut diagonal) so that the half over an
  /// opened hole could be removed (the growth merges such pairs: GrowOptions::mergeTriangles).
  int quadsSplit = 0;
  /// The surface without the patches of the opened holes (the model's error is measured against it).
  TriMesh surfaceWithoutOpened;
  nlohmann::json toJson() const;
};

/// Opens, in `model`, the holes whose patch (face indices of `surface`, PreparedSurface's
/// FilledHole::patch) is larger than a panel. Panels, their classes (extra.panel_classes) and
/// nodes no panel uses any more are removed; extra.openHoles counts the opened holes.
OpenHolesResult openLargeHoles(ZomeModel& model, const TriMesh& surface, const std::vector<std::vector<int>>& patches,
                               double b0World);

}  // namespace zome
