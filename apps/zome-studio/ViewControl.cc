#include "ViewControl.hh"

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "Logger.hh"
#include "studio/common/ObjectStore.hh"
#include "studio/common/SurfaceObject.hh"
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

const char* const kWireframe = "Wireframe";
const char* const kShaded = "Solid Smooth Shaded";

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

int ViewControl::setWireframe(ObjectStore& store, int id, bool on) {
  if (id != -1 && !store.get<SurfaceObject>(id)) return -1;
  int changed = 0;
  for (int i : id == -1 ? store.ids() : std::vector<int>{id}) {
    auto* s = store.get<SurfaceObject>(i);
    if (!s || s->wireframe == on) continue;
    s->wireframe = on;
    store.notifyChanged(i);
    ++changed;
  }
  return changed;
}

bool ViewControl::parseDrawMode(const QString& mode, const char* slot, bool& wireframe) {
  wireframe = false;
  const QStringList names = mode.split(QLatin1Char(';'), Qt::SkipEmptyParts);
  for (const QString& raw : names) {
    const QString n = raw.trimmed();
    if (n == kWireframe) wireframe = true;
    else if (n != kShaded) {
      hostLog(LOGERR, QString("viewcontrol.%1: draw mode '%2' is not drawn here (known: %3, %4)").arg(slot, n, kWireframe, kShaded));
      return false;
    }
  }
  if (names.isEmpty()) {
    hostLog(LOGERR, QString("viewcontrol.%1: no draw mode given (known: %2, %3)").arg(slot, kWireframe, kShaded));
    return false;
  }
  return true;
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

bool ViewControl::setDrawMode(QString mode) {
  bool wireframe = false;
  if (!store_ || !parseDrawMode(mode, "setDrawMode", wireframe)) return false;
  setWireframe(*store_, -1, wireframe);
  return true;
}

bool ViewControl::setObjectDrawMode(QString mode, int objectId) {
  bool wireframe = false;
  if (!store_ || !parseDrawMode(mode, "setObjectDrawMode", wireframe)) return false;
  if (setWireframe(*store_, objectId, wireframe) < 0) {
    hostLog(LOGERR, QString("viewcontrol.setObjectDrawMode: object %1 is not a surface").arg(objectId));
    return false;
  }
  return true;
}

QString ViewControl::objectDrawMode(int objectId) {
  const auto* s = store_ ? store_->get<SurfaceObject>(objectId) : nullptr;
  if (!s) return {};
  return s->wireframe ? QString("%1;%2").arg(kWireframe, kShaded) : QString(kShaded);
}

}  // namespace studio
