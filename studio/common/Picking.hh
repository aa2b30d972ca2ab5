#pragma once
/// @file Picking.hh
/// What the viewer reports under the cursor, and its action modes (shared by the viewer, the host
/// and the plugins' MouseInterface handlers).
#include <Eigen/Core>

namespace studio {

/// The viewer's mouse mode (OpenFlipper: Viewer::ActionMode ExamineMode / PickingMode /
/// LightMode / QuestionMode). Move orbits/pans/zooms; Picking hands mouse events to the plugins.
enum class ActionMode { Move, Picking, Light, Info };

/// What kind of element a pick hit.
enum class PickKind { None, SurfaceVertex, SurfaceFace, ModelBall, ModelStrut, ModelPanel };
const char* pickKindName(PickKind kind);  ///< "none", "surface vertex", ...

/// The element under a screen point.
struct PickResult {
  int objectId = -1;                 ///< id in the ObjectStore, -1 when nothing was hit
  PickKind kind = PickKind::None;
  int index = -1;                    ///< vertex/face index of the ORIGINAL surface, node (ball), strut or panel index of the model
  Eigen::Vector3d worldPoint = Eigen::Vector3d::Zero();  ///< the hit point on the element (world)
  bool hit() const { return kind != PickKind::None && objectId > 0; }
};

}  // namespace studio
