#include "studio/common/Picking.hh"

namespace studio {

const char* pickKindName(PickKind kind) {
  switch (kind) {
    case PickKind::None: return "none";
    case PickKind::SurfaceVertex: return "surface vertex";
    case PickKind::SurfaceFace: return "surface face";
    case PickKind::ModelBall: return "ball";
    case PickKind::ModelStrut: return "strut";
    case PickKind::ModelPanel: return "panel";
  }
  return "none";
}

}  // namespace studio
