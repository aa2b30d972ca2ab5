#include "ViewControl.hh"

#include <cmath>

#include <Eigen/Geometry>

#include "Logger.hh"
#include "studio/common/ViewerProxy.hh"

namespace studio {

namespace {

// [x, y, z], or {x, y, z}; false if it is neither or a coordinate is not a finite number.
bool toVector(const QJSValue& v, Eigen::Vector3d& out) {
  if (v.isArray()) {
    if (v.property("length").toInt() != 3) return false;
    for (int i = 0; i < 3; ++i) {
      const QJSValue c = v.property(quint32(i));
      if (!c.isNumber()) return false;
      out[i] = c.toNumber();
    }
  } else if (v.isObject() && v.hasProperty("x") && v.hasProperty("y") && v.hasProperty("z")) {
    out = {v.property("x").toNumber(), v.property("y").toNumber(), v.property("z").toNumber()};
  } else {
    return false;
  }
  return std::isfinite(out.x()) && std::isfinite(out.y()) && std::isfinite(out.z());
}

}  // namespace

ViewerProxy* ViewControl::viewer() {
  ViewerProxy* v = viewer_ ? viewer_() : nullptr;
  if (!v) hostLog(LOGWARN, "viewcontrol: no viewer in this session");
  return v;
}

void ViewControl::viewAll() {
  if (ViewerProxy* v = viewer()) v->viewAll();
}

void ViewControl::viewHome() {
  if (ViewerProxy* v = viewer()) v->viewHome();
}

void ViewControl::setViewingDirection(QJSValue direction, QJSValue up) {
  Eigen::Vector3d d, u;
  if (!toVector(direction, d) || !toVector(up, u)) {
    hostLog(LOGERR, "viewcontrol.setViewingDirection: expects two vectors [x, y, z] (e.g. Vector(0, 0, -1))");
    return;
  }
  if (d.norm() == 0 || u.norm() == 0 || d.cross(u).norm() < 1e-9 * d.norm() * u.norm()) {
    hostLog(LOGERR, "viewcontrol.setViewingDirection: the direction and up vectors must be non-zero and not parallel");
    return;
  }
  if (ViewerProxy* v = viewer()) v->setViewingDirection(d, u);
}

}  // namespace studio
