#include "ViewControl.hh"

#include <cmath>

#include <Eigen/Geometry>

#include "Logger.hh"
#include "studio/common/ViewerProxy.hh"
#ifdef ZOME_STUDIO_HAVE_VIEWER
#include "studio/viewer/GLViewer.hh"
#endif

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

QVariantList toList(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

const QStringList& ViewControl::viewPresetNames() {
  static const QStringList names{"front", "back", "left", "right", "top", "bottom"};
  return names;
}

bool ViewControl::showViewPreset(ViewerProxy* viewer, const QString& name) {
  const int i = viewPresetNames().indexOf(name.toLower());
  if (i < 0) {
    hostLog(LOGERR, "viewcontrol.setViewPreset: unknown view '" + name + "' (known: " + viewPresetNames().join(", ") + ")");
    return false;
  }
#ifdef ZOME_STUDIO_HAVE_VIEWER
  // The order of viewPresetNames() is GLViewer::ViewPreset's.
  if (auto* glViewer = dynamic_cast<GLViewer*>(viewer)) {
    glViewer->setView(static_cast<GLViewer::ViewPreset>(i));
    return true;
  }
#else
  (void)viewer;
#endif
  return false;
}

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

bool ViewControl::setViewPreset(QString name) {
  ViewerProxy* v = viewPresetNames().contains(name.toLower()) ? viewer() : nullptr;
  return showViewPreset(v, name);
}

QVariantList ViewControl::viewingDirection() {
#ifdef ZOME_STUDIO_HAVE_VIEWER
  if (auto* v = dynamic_cast<GLViewer*>(viewer())) {
    const QVector3D d = v->camera().viewDirection();
    return toList({d.x(), d.y(), d.z()});
  }
#endif
  return {};
}

QVariantList ViewControl::upVector() {
#ifdef ZOME_STUDIO_HAVE_VIEWER
  if (auto* v = dynamic_cast<GLViewer*>(viewer())) {
    const QVector3D u = v->camera().up();
    return toList({u.x(), u.y(), u.z()});
  }
#endif
  return {};
}

}  // namespace studio
