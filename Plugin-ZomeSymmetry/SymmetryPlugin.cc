#include "SymmetryPlugin.hh"

#include <cmath>
#include <exception>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <QWidget>
#include <nlohmann/json.hpp>

#include "studio/common/PluginFunctions.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/io/palette.hpp"
#include "zome/lattice.hpp"
#include "zome/surface.hpp"
#include "zome/symmetry.hpp"

namespace {

const char* kPickMode = "symmetry3";
const char* kMoveMode = "symmetryMove";  // drag: move the plane along its normal, Shift/Ctrl: turn it
const QString kPlaneOverlay = QStringLiteral("symmetry/plane");
const QString kChainOverlay = QStringLiteral("symmetry/chain");
const QString kZomePlaneOverlay = QStringLiteral("symmetry/zomeplane");
// The drag's gains: a pixel moves the plane by this fraction of the surface's bounding-box
// diagonal, or turns it by this angle (radians; 0.25°).
constexpr double kMovePerPixel = 1.0 / 500;
constexpr double kTurnPerPixel = 0.25 * M_PI / 180;

bool sameSegments(const studio::Overlay& a, const studio::Overlay& b) {
  if (a.segments.size() != b.segments.size()) return false;
  for (size_t i = 0; i < a.segments.size(); ++i)
    if (a.segments[i].from != b.segments[i].from || a.segments[i].to != b.segments[i].to) return false;
  return true;
}

Eigen::Vector3d toEigen(const zome::TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

}  // namespace

struct SymmetryPlugin::SurfaceState {
  std::unique_ptr<zome::Surface> surface;  // the AABB tree symmetryResidual projects onto
  double residual = -1;                    // of the stored plane; -1 = none measured
};

SymmetryPlugin::SymmetryPlugin() = default;
SymmetryPlugin::~SymmetryPlugin() = default;

void SymmetryPlugin::fail(const QString& message) { emit log(LOGERR, "zomesymmetry." + message); }

void SymmetryPlugin::initializePlugin() {}

void SymmetryPlugin::pluginsInitialized() {
  emit setSlotDescription("fitPlane(int)", "Fit the symmetry plane to the surface; returns its residual (-1 on error)",
                          {"surfaceId"}, {"id of a surface"});
  emit setSlotDescription("setPlane(int,double,double,double,double,double,double)",
                          "Set the symmetry plane through a point with a normal", {"surfaceId", "px", "py", "pz", "nx", "ny", "nz"},
                          {"id of a surface", "point x", "point y", "point z", "normal x", "normal y", "normal z"});
  emit setSlotDescription("plane(int)", "The surface's symmetry setting as JSON {point, normal, type, enabled, residual}",
                          {"surfaceId"}, {"id of a surface"});
  emit setSlotDescription("setPlaneType(int,int)", "Zome plane type aligned with the plane (1; 2 and 3 are refused)",
                          {"surfaceId", "type"}, {"id of a surface", "Zome plane type 1..6"});
  emit setSlotDescription("setEnabled(int,bool)", "Grow the surface in symmetry mode (an exactly mirror-symmetric model)",
                          {"surfaceId", "enabled"}, {"id of a surface", "true or false"});
  emit addPickMode(kPickMode);
  emit addPickMode(kMoveMode);
  // The toolbox needs a QApplication (the host always makes one; a QCoreApplication test does not).
  if (qobject_cast<QApplication*>(QCoreApplication::instance())) buildToolbox();
}

SymmetryPlugin::SurfaceState* SymmetryPlugin::state(int surfaceId, const char* call) {
  if (!PluginFunctions::surface(surfaceId)) {
    fail(QString("%1: no surface with id %2").arg(call).arg(surfaceId));
    return nullptr;
  }
  auto& s = surfaces_[surfaceId];
  if (!s) s = std::make_unique<SurfaceState>();
  return s.get();
}

const zome::Surface* SymmetryPlugin::query(int surfaceId, SurfaceState& s, const char* call) {
  if (!s.surface) {
    try {
      // The input itself, not a remeshed copy: the residual is about the surface as loaded.
      zome::SurfaceOptions options;
      options.allowRemesh = false;
      s.surface = std::make_unique<zome::Surface>(PluginFunctions::surface(surfaceId)->mesh, options);
    } catch (const std::exception& e) {
      fail(QString("%1: %2").arg(call, e.what()));
      return nullptr;
    }
  }
  return s.surface.get();
}

bool SymmetryPlugin::storePlane(int surfaceId, SurfaceState& s, const Eigen::Vector3d& point,
                                const Eigen::Vector3d& normal, const char* call) {
  if (!point.allFinite() || !normal.allFinite()) {
    fail(QString("%1: the point and the normal must be finite numbers").arg(call));
    return false;
  }
  if (!(normal.norm() > 1e-12)) {
    fail(QString("%1: the normal (%2, %3, %4) is zero").arg(call).arg(normal.x()).arg(normal.y()).arg(normal.z()));
    return false;
  }
  const zome::Surface* q = query(surfaceId, s, call);
  if (!q) return false;
  zome::SymmetryPlane p;
  p.point = point;
  p.normal = normal.normalized();
  studio::SurfaceObject* surface = PluginFunctions::surface(surfaceId);
  // The engine's rule (prepareSymmetry refuses the same plane with the same words at growth).
  const std::string problem = zome::symmetryPlaneProblem(surface->mesh, p);
  if (!problem.empty()) {
    fail(QString("%1: %2").arg(call, QString::fromStdString(problem)));
    return false;
  }
  try {
    s.residual = zome::symmetryResidual(surface->mesh, *q, p);
  } catch (const std::exception& e) {
    fail(QString("%1: %2").arg(call, e.what()));
    return false;
  }
  surface->symmetry.plane = p;
  drawPlane(surfaceId);
  return true;
}

// ---------------------------------------------------------------------------------------------
double SymmetryPlugin::fitPlane(int surfaceId) {
  SurfaceState* s = state(surfaceId, "fitPlane");
  if (!s) return -1;
  const zome::Surface* q = query(surfaceId, *s, "fitPlane");
  if (!q) return -1;
  studio::SurfaceObject* surface = PluginFunctions::surface(surfaceId);
  zome::SymmetryFit fit;
  try {
    fit = zome::fitSymmetryPlane(surface->mesh, *q);
  } catch (const std::exception& e) {
    fail(QString("fitPlane: %1").arg(e.what()));
    return -1;
  }
  surface->symmetry.plane = fit.plane;
  s->residual = fit.residual;
  drawPlane(surfaceId);
  emit log(LOGINFO, QString("zomesymmetry: fitted plane of surface %1, residual %2 (%3 evaluations)")
                        .arg(surfaceId).arg(fit.residual, 0, 'g', 4).arg(fit.evaluations));
  emit scriptInfo(QString("zomesymmetry.fitPlane(%1)").arg(surfaceId));
  updateToolbox();
  return fit.residual;
}

bool SymmetryPlugin::setPlane(int surfaceId, double px, double py, double pz, double nx, double ny, double nz) {
  SurfaceState* s = state(surfaceId, "setPlane");
  if (!s || !storePlane(surfaceId, *s, {px, py, pz}, {nx, ny, nz}, "setPlane")) return false;
  emit scriptInfo(QString("zomesymmetry.setPlane(%1, %2, %3, %4, %5, %6, %7)")
                      .arg(surfaceId).arg(px).arg(py).arg(pz).arg(nx).arg(ny).arg(nz));
  updateToolbox();
  return true;
}

QString SymmetryPlugin::plane(int surfaceId) {
  SurfaceState* s = state(surfaceId, "plane");
  if (!s) return QString();
  const zome::SymmetryOptions& o = PluginFunctions::surface(surfaceId)->symmetry;
  nlohmann::json j = {{"type", o.planeType}, {"enabled", o.enabled}, {"point", nullptr}, {"normal", nullptr},
                      {"residual", nullptr}};
  if (o.plane) {
    j["point"] = {o.plane->point.x(), o.plane->point.y(), o.plane->point.z()};
    j["normal"] = {o.plane->normal.x(), o.plane->normal.y(), o.plane->normal.z()};
    if (s->residual >= 0) j["residual"] = s->residual;
  }
  return QString::fromStdString(j.dump());
}

bool SymmetryPlugin::setPlaneType(int surfaceId, int type) {
  SurfaceState* s = state(surfaceId, "setPlaneType");
  if (!s) return false;
  std::string problem;
  try {
    problem = zome::mirrorPlaneTypeProblem(type);
  } catch (const std::exception& e) {
    problem = e.what();
  }
  if (!problem.empty()) {
    fail(QString("setPlaneType: plane type %1 refused: %2").arg(type).arg(QString::fromStdString(problem)));
    updateToolbox();  // the combo box goes back to the stored type
    return false;
  }
  PluginFunctions::surface(surfaceId)->symmetry.planeType = type;
  emit scriptInfo(QString("zomesymmetry.setPlaneType(%1, %2)").arg(surfaceId).arg(type));
  updateToolbox();
  return true;
}

bool SymmetryPlugin::setEnabled(int surfaceId, bool enabled) {
  SurfaceState* s = state(surfaceId, "setEnabled");
  if (!s) return false;
  PluginFunctions::surface(surfaceId)->symmetry.enabled = enabled;
  drawPlane(surfaceId);
  emit scriptInfo(QString("zomesymmetry.setEnabled(%1, %2)").arg(surfaceId).arg(enabled ? "true" : "false"));
  updateToolbox();
  return true;
}

// ---------------------------------------------------------------------------------------------
// The plane as a translucent quad over the surface's bounding box, and its section S ∩ Σ.
void SymmetryPlugin::drawPlane(int surfaceId) {
  studio::SurfaceObject* surface = PluginFunctions::surface(surfaceId);
  if (!surface) return;
  studio::Overlay& o = surface->overlays[kPlaneOverlay];
  o.clear();
  const zome::SymmetryOptions& sym = surface->symmetry;
  if (sym.plane && surface->mesh.n_vertices() > 0) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (auto v : surface->mesh.vertices()) {
      lo = lo.cwiseMin(toEigen(surface->mesh.point(v)));
      hi = hi.cwiseMax(toEigen(surface->mesh.point(v)));
    }
    const zome::SymmetryPlane& p = *sym.plane;
    const Eigen::Vector3d box = 0.5 * (lo + hi);
    const Eigen::Vector3d centre = box - p.signedDistance(box) * p.normal;  // the box centre's foot on Σ
    const double half = 0.6 * (hi - lo).norm();
    const Eigen::Vector3d u = p.normal.unitOrthogonal(), w = p.normal.cross(u);
    const studio::Rgba fill = sym.enabled ? studio::Rgba{0.95f, 0.75f, 0.1f, 0.25f} : studio::Rgba{0.6f, 0.6f, 0.6f, 0.2f};
    o.polygons.push_back({{centre - half * u - half * w, centre + half * u - half * w, centre + half * u + half * w,
                           centre - half * u + half * w},
                          fill});
    for (const auto& [a, b] : zome::planeSection(surface->mesh, p).segments)
      o.segments.push_back({a, b, 3, {0.9f, 0.2f, 0.6f, 1.0f}});
  }
  for (const Eigen::Vector3d& x : picked_) o.points.push_back({x, 9, {0.1f, 0.8f, 0.9f, 1.0f}});
  PluginFunctions::objectChanged(surfaceId);
  emit updateView();
}

// The symmetry chain of a model grown in symmetry mode: its panel edges on the lattice mirror.
void SymmetryPlugin::drawChain(int modelId) {
  studio::ZomeModelObject* object = PluginFunctions::zomeModel(modelId);
  if (!object) return;
  const studio::SurfaceObject* source = PluginFunctions::surface(object->sourceSurfaceId);
  const bool symmetric = object->model.extra.contains("symmetry") || (source && source->symmetry.enabled);
  studio::Overlay chain;
  if (symmetric)
    for (const auto& [a, b] : zome::mirrorChainEdges(object->model))
      chain.segments.push_back({object->model.worldPosition(a), object->model.worldPosition(b), 5, {1.0f, 0.5f, 0.0f, 1.0f}});  // orange: not the section's magenta
  // The type-1 Zome plane the lattice is aligned to: its 12 in-plane slot directions (libzome's
  // mirrorPlaneDirections) from the lattice origin, the first node on Σ, each as long as a long
  // strut, in the strut colours.
  studio::Overlay plane;
  if (symmetric && !object->model.nodes.empty()) {
    const zome::Lattice& L = zome::Lattice::instance();
    const zome::Transform& t = object->model.transform;
    for (int d : zome::mirrorPlaneDirections()) {
      const zome::io::Rgb c = zome::io::strutColor(L.direction(d).color);
      plane.segments.push_back({t.apply(zome::GVec3{}), t.apply(L.strutVector(d, 2)), 4,
                                {c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.0f}});
    }
  }
  auto it = object->overlays.find(kChainOverlay);
  const size_t before = it == object->overlays.end() ? 0 : it->second.segments.size();
  auto ip = object->overlays.find(kZomePlaneOverlay);
  const bool planeChanged = ip == object->overlays.end() ? !plane.empty() : !sameSegments(ip->second, plane);
  if (chain.empty() && it == object->overlays.end() && !planeChanged) return;
  object->overlays[kChainOverlay] = chain;
  if (planeChanged) {
    const bool visible = ip == object->overlays.end() || ip->second.visible;  // a hidden overlay stays hidden
    object->overlays[kZomePlaneOverlay] = plane;
    object->overlays[kZomePlaneOverlay].visible = visible;
  }
  // Tell the viewer only when the chain grew or shrank or the orientation changed (this runs on
  // every change of the model).
  if (chain.segments.size() != before || planeChanged) PluginFunctions::objectChanged(modelId);
}

void SymmetryPlugin::slotObjectUpdated(int id) {
  if (PluginFunctions::zomeModel(id)) drawChain(id);
}

void SymmetryPlugin::fileOpened(int id) {
  if (PluginFunctions::surface(id)) updateToolbox();
}

void SymmetryPlugin::objectDeleted(int id) {
  surfaces_.erase(id);
  if (id == pickedSurface_) {
    picked_.clear();
    pickedSurface_ = -1;
  }
  if (toolbox_) QMetaObject::invokeMethod(this, [this] { updateToolbox(); }, Qt::QueuedConnection);
}

void SymmetryPlugin::slotAllCleared() {
  surfaces_.clear();
  picked_.clear();
  pickedSurface_ = -1;
  updateToolbox();
}

// ---------------------------------------------------------------------------------------------
// "symmetry3": three clicked surface points define the plane.
void SymmetryPlugin::slotMouseEvent(QMouseEvent* event) {
  if (PluginFunctions::actionMode() != studio::ActionMode::Picking) return;
  if (PluginFunctions::pickMode() == kMoveMode) return dragPlane(event);
  if (PluginFunctions::pickMode() != kPickMode) return;
  if (event->type() != QEvent::MouseButtonPress || event->button() != Qt::LeftButton) return;
  const studio::PickResult hit = PluginFunctions::pick(event->pos());
  if (!hit.hit() || !PluginFunctions::surface(hit.objectId)) return;
  if (hit.objectId != pickedSurface_) {
    picked_.clear();
    pickedSurface_ = hit.objectId;
  }
  picked_.push_back(hit.worldPoint);
  if (picked_.size() < 3) {
    drawPlane(pickedSurface_);
    emit log(LOGINFO, QString("zomesymmetry: point %1 of 3 picked").arg(picked_.size()));
    return;
  }
  const Eigen::Vector3d n = (picked_[1] - picked_[0]).cross(picked_[2] - picked_[0]);
  const Eigen::Vector3d c = (picked_[0] + picked_[1] + picked_[2]) / 3.0;
  const int id = pickedSurface_;
  picked_.clear();
  pickedSurface_ = -1;
  if (!setPlane(id, c.x(), c.y(), c.z(), n.x(), n.y(), n.z())) drawPlane(id);  // collinear points: refused
}

// "symmetryMove": a left drag moves the plane along its normal (up = +normal), Shift-drag turns it
// about its first in-plane axis, Ctrl-drag about the second (right = positive angle). The drag is
// measured from the press, so going back restores the plane; every step goes through setPlane
// (a plane that would miss the surface is refused and the last one stays).
void SymmetryPlugin::dragPlane(QMouseEvent* event) {
  if (event->type() == QEvent::MouseButtonPress && event->button() == Qt::LeftButton) {
    const studio::PickResult hit = PluginFunctions::pick(event->pos());
    int id = hit.hit() && PluginFunctions::surface(hit.objectId) ? hit.objectId : -1;
    if (id < 0 || !PluginFunctions::surface(id)->symmetry.plane) id = toolboxSurface();
    const studio::SurfaceObject* surface = PluginFunctions::surface(id);
    SurfaceState* s = surface && surface->symmetry.plane ? state(id, "drag") : nullptr;
    if (!s || !query(id, *s, "drag")) {
      emit log(LOGINFO, "zomesymmetry: no plane to move: fit, set or pick one first");
      return;
    }
    drag_ = Drag{};
    drag_.surfaceId = id;
    drag_.press = event->pos();
    drag_.plane = *surface->symmetry.plane;
    drag_.kind = event->modifiers() & Qt::ShiftModifier     ? Drag::TurnU
                 : event->modifiers() & Qt::ControlModifier ? Drag::TurnW
                                                            : Drag::Move;
    drag_.length = s->surface->bounds().diagonal().norm();
    return;
  }
  if (drag_.surfaceId < 0) return;
  if (event->type() == QEvent::MouseButtonRelease && event->button() == Qt::LeftButton) {
    const studio::SurfaceObject* surface = PluginFunctions::surface(drag_.surfaceId);
    if (surface && surface->symmetry.plane) {
      const zome::SymmetryPlane& p = *surface->symmetry.plane;
      emit log(LOGINFO, QString("zomesymmetry: plane of surface %1 through (%2, %3, %4), normal (%5, %6, %7)")
                            .arg(drag_.surfaceId).arg(p.point.x()).arg(p.point.y()).arg(p.point.z())
                            .arg(p.normal.x()).arg(p.normal.y()).arg(p.normal.z()));
    }
    drag_ = Drag{};
    return;
  }
  if (event->type() != QEvent::MouseMove) return;
  const QPoint d = event->pos() - drag_.press;
  const auto [u, w] = drag_.plane.inPlaneAxes();
  const zome::SymmetryPlane p = drag_.kind == Drag::Move    ? drag_.plane.translated(-d.y() * kMovePerPixel * drag_.length)
                                : drag_.kind == Drag::TurnU ? drag_.plane.turned(u, d.x() * kTurnPerPixel)
                                                            : drag_.plane.turned(w, d.x() * kTurnPerPixel);
  setPlane(drag_.surfaceId, p.point.x(), p.point.y(), p.point.z(), p.normal.x(), p.normal.y(), p.normal.z());
}

void SymmetryPlugin::slotPickModeChanged(const std::string& mode) {
  const bool picking = PluginFunctions::actionMode() == studio::ActionMode::Picking;
  if (pickButton_) pickButton_->setChecked(mode == kPickMode && picking);
  if (moveButton_) moveButton_->setChecked(mode == kMoveMode && picking);
  if (mode != kMoveMode) drag_ = Drag{};
}

// ---------------------------------------------------------------------------------------------
// Toolbox: every widget calls a script slot (one code path).
void SymmetryPlugin::buildToolbox() {
  toolbox_ = new QWidget;
  auto* layout = new QVBoxLayout(toolbox_);
  surfaceBox_ = new QComboBox;
  layout->addWidget(surfaceBox_);
  auto* fit = new QPushButton("Fit plane");
  pickButton_ = new QPushButton("Pick 3 points");
  pickButton_->setCheckable(true);
  moveButton_ = new QPushButton("Move / turn");
  moveButton_->setCheckable(true);
  moveButton_->setToolTip("Drag in the viewer: up/down moves the plane along its normal; Shift-drag and "
                          "Ctrl-drag left/right turn it about its two in-plane axes");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(fit);
  buttons->addWidget(pickButton_);
  buttons->addWidget(moveButton_);
  layout->addLayout(buttons);
  enabledBox_ = new QCheckBox("Symmetry mode (grow one half and mirror it)");
  layout->addWidget(enabledBox_);
  typeBox_ = new QComboBox;
  for (int t = 1; t <= 3; ++t) typeBox_->addItem(QString("Zome plane type %1").arg(t), t);
  auto* form = new QFormLayout;
  form->addRow("Plane type", typeBox_);
  const char* names[6] = {"Point x", "Point y", "Point z", "Normal x", "Normal y", "Normal z"};
  for (int k = 0; k < 6; ++k) {
    spin_[k] = new QDoubleSpinBox;
    spin_[k]->setRange(-1e6, 1e6);
    spin_[k]->setDecimals(4);
    spin_[k]->setSingleStep(k < 3 ? 0.01 : 0.05);
    form->addRow(names[k], spin_[k]);
  }
  layout->addLayout(form);
  residualLabel_ = new QLabel("residual: –");
  layout->addWidget(residualLabel_);
  layout->addStretch();

  connect(surfaceBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
    if (!updatingToolbox_) updateToolbox();
  });
  connect(fit, &QPushButton::clicked, this, [this] { fitPlane(toolboxSurface()); });
  // A checkable button that enters its pick mode, and leaves it (back to Move) when unchecked.
  auto pickModeButton = [this](QPushButton* button, const char* mode) {
    connect(button, &QPushButton::toggled, this, [this, mode](bool on) {
      if (updatingToolbox_) return;
      if (on) {
        PluginFunctions::setActionMode(studio::ActionMode::Picking);
        PluginFunctions::setPickMode(mode);
      } else if (PluginFunctions::pickMode() == mode) {
        PluginFunctions::setActionMode(studio::ActionMode::Move);
      }
    });
  };
  pickModeButton(pickButton_, kPickMode);
  pickModeButton(moveButton_, kMoveMode);
  connect(enabledBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (!updatingToolbox_) setEnabled(toolboxSurface(), on);
  });
  connect(typeBox_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
    if (!updatingToolbox_) setPlaneType(toolboxSurface(), typeBox_->currentData().toInt());
  });
  for (QDoubleSpinBox* spin : spin_)
    connect(spin, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
      if (updatingToolbox_) return;
      setPlane(toolboxSurface(), spin_[0]->value(), spin_[1]->value(), spin_[2]->value(), spin_[3]->value(),
               spin_[4]->value(), spin_[5]->value());
    });
  emit addToolbox(QStringLiteral("Zome symmetry"), toolbox_);
  updateToolbox();
}

int SymmetryPlugin::toolboxSurface() const {
  return surfaceBox_ && surfaceBox_->currentIndex() >= 0 ? surfaceBox_->currentData().toInt() : -1;
}

void SymmetryPlugin::updateToolbox() {
  if (!toolbox_ || updatingToolbox_) return;
  updatingToolbox_ = true;
  const int current = toolboxSurface();
  surfaceBox_->clear();
  for (int id : PluginFunctions::objectIds(DATA_SURFACE))
    surfaceBox_->addItem(QString("%1: %2").arg(id).arg(PluginFunctions::getObject(id)->name), id);
  const int index = surfaceBox_->findData(current);
  if (index >= 0) surfaceBox_->setCurrentIndex(index);
  const studio::SurfaceObject* surface = PluginFunctions::surface(toolboxSurface());
  for (QWidget* w : std::initializer_list<QWidget*>{enabledBox_, typeBox_, spin_[0], spin_[1], spin_[2], spin_[3],
                                                    spin_[4], spin_[5]})
    w->setEnabled(surface != nullptr);
  if (surface) {
    enabledBox_->setChecked(surface->symmetry.enabled);
    typeBox_->setCurrentIndex(typeBox_->findData(surface->symmetry.planeType));
    if (surface->symmetry.plane) {
      const zome::SymmetryPlane& p = *surface->symmetry.plane;
      for (int k = 0; k < 3; ++k) spin_[k]->setValue(p.point[k]), spin_[k + 3]->setValue(p.normal[k]);
    }
    auto it = surfaces_.find(toolboxSurface());
    const double r = it != surfaces_.end() && surface->symmetry.plane ? it->second->residual : -1;
    residualLabel_->setText(r >= 0 ? QString("residual: %1 %").arg(100 * r, 0, 'f', 3)
                                   : QString("residual: – (no plane: growth fits one)"));
  }
  updatingToolbox_ = false;
}
