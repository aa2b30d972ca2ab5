#include "GLViewer.hh"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions>
#include <QOpenGLWindow>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "studio/common/ObjectStore.hh"
#include "studio/common/SurfaceObject.hh"

namespace studio {

QSurfaceFormat viewerSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 3);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  return f;
}

/// The native window the view draws in: GL calls go to the viewer, input events are the viewer's.
class GLViewer::ViewWindow : public QOpenGLWindow {
public:
  explicit ViewWindow(GLViewer* viewer) : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), viewer_(viewer) {
    setFormat(viewerSurfaceFormat());
  }

protected:
  void initializeGL() override { viewer_->initializeGL(); }
  void paintGL() override { viewer_->paintGL(); }
  void mousePressEvent(QMouseEvent* e) override { viewer_->mousePressEvent(e); }
  void mouseMoveEvent(QMouseEvent* e) override { viewer_->mouseMoveEvent(e); }
  void mouseReleaseEvent(QMouseEvent* e) override { viewer_->mouseReleaseEvent(e); }
  void mouseDoubleClickEvent(QMouseEvent* e) override { viewer_->mouseDoubleClickEvent(e); }
  void wheelEvent(QWheelEvent* e) override { viewer_->wheelEvent(e); }
  // Keys go to the widget (and from there up its parents), as a widget's would.
  void keyPressEvent(QKeyEvent* e) override { QCoreApplication::sendEvent(viewer_, e); }
  void keyReleaseEvent(QKeyEvent* e) override { QCoreApplication::sendEvent(viewer_, e); }

private:
  GLViewer* viewer_;
};

GLViewer::GLViewer(QWidget* parent) : QWidget(parent) {
  window_ = new ViewWindow(this);
  container_ = QWidget::createWindowContainer(window_, this);
  container_->setFocusPolicy(Qt::StrongFocus);
  container_->setMinimumSize(64, 48);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container_);
  setFocusProxy(container_);
  setMouseTracking(false);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(64, 48);
  camera_.setViewingDirection(QVector3D(0, 0, -1), QVector3D(0, 1, 0));
  frameTimer_.setSingleShot(true);
  connect(&frameTimer_, &QTimer::timeout, this, [this] { window_->update(); });
}

bool GLViewer::isValid() const { return window_->isValid(); }

QSize GLViewer::pixelSize() const {
  const qreal dpr = window_->devicePixelRatio();
  return {int(window_->width() * dpr), int(window_->height() * dpr)};
}

QWindow* GLViewer::viewWindow() const { return window_; }

GLViewer::~GLViewer() {
  if (frameStats_)
    std::fprintf(stderr, "viewer: %ld frames (%ld coarse), %.0f ms drawing; window: %ld repaints\n",
                 frames_, coarseFrames_, frameMsTotal_, windowRepaints_);
  destroyWidgetRenderer();
  if (offscreenContext_) {
    offscreenContext_->makeCurrent(offscreenSurface_.get());
    offscreenRenderer_.reset();
    offscreenContext_->doneCurrent();
  }
}

void GLViewer::destroyWidgetRenderer() {
  if (!widgetRenderer_) return;
  window_->makeCurrent();
  widgetRenderer_.reset();
  window_->doneCurrent();
}

void GLViewer::setObjectStore(ObjectStore* store) {
  if (store_) disconnect(store_, nullptr, this, nullptr);
  store_ = store;
  data_.clear();
  allDirty_ = true;
  if (store_) {
    connect(store_, &ObjectStore::objectAdded, this, [this](int id) {
      if (store_->size() == 1) viewAllPending_ = true;  // the first object: show it whole
      markDirty(id);
    });
    connect(store_, &ObjectStore::objectChanged, this, [this](int id) { markDirty(id); });
    connect(store_, &ObjectStore::objectRemoved, this, [this](int id) {
      data_.erase(id);
      dirty_.erase(id);
      scheduleFrame();
    });
    connect(store_, &ObjectStore::allCleared, this, [this] {
      data_.clear();
      dirty_.clear();
      scheduleFrame();
    });
    connect(store_, &QObject::destroyed, this, [this] {
      store_ = nullptr;
      data_.clear();
    });
  }
  scheduleFrame();
}

void GLViewer::markDirty(int id) {
  dirty_.insert(id);
  scheduleFrame();
}

std::vector<const draw::ObjectData*> GLViewer::visibleObjects() {
  std::vector<const draw::ObjectData*> out;
  if (!store_) return out;
  for (int id : store_->ids()) {
    const BaseObject* object = store_->get(id);
    if (!object) continue;
    auto it = data_.find(id);
    if (it == data_.end() || allDirty_ || dirty_.count(id)) {
      std::string warning;
      auto d = std::make_unique<draw::ObjectData>(draw::objectData(*object, nextGeneration_++, &warning));
      if (!warning.empty()) lastError_ = QString::fromStdString(warning);
      it = data_.insert_or_assign(id, std::move(d)).first;
    }
    if (object->visible) out.push_back(it->second.get());
  }
  dirty_.clear();
  allDirty_ = false;
  Bounds b;
  for (const draw::ObjectData* d : out) b.add(d->bounds);
  camera_.setSceneBounds(b);
  if (viewAllPending_ && !b.empty()) {
    camera_.viewAll(float(width()) / std::max(height(), 1));
    viewAllPending_ = false;
  }
  return out;
}

Bounds GLViewer::sceneBounds() {
  visibleObjects();
  Bounds b;
  if (!store_) return b;
  for (int id : store_->ids()) {
    const BaseObject* object = store_->get(id);
    auto it = data_.find(id);
    if (object && object->visible && it != data_.end()) b.add(it->second->bounds);
  }
  return b;
}

void GLViewer::initializeGL() {
  widgetRenderer_ = std::make_unique<Renderer>();
  std::string error;
  if (!widgetRenderer_->initialize(&error)) {
    lastError_ = QString::fromStdString(error);
    widgetRenderer_.reset();
    return;
  }
  glInfo_ = QString::fromStdString(Renderer::glDescription());
  // The widget's context dies with its window (reparenting, closing): free our GL objects first.
  // (A new context each time: the connection dies with it.)
  connect(window_->context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { destroyWidgetRenderer(); });
}

bool GLViewer::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::UpdateRequest) ++windowRepaints_;  // one repaint of the window's widgets
  return QWidget::eventFilter(watched, event);
}

void GLViewer::scheduleFrame() {
  const qint64 since = lastFrame_.isValid() ? lastFrame_.elapsed() : kMaxFrameGapMs;
  const int gap = frameGapMs();
  if (since >= gap) window_->update();
  else if (!frameTimer_.isActive()) frameTimer_.start(int(gap - since));
}

void GLViewer::setLiveAnimation(bool on) {
  if (live_ == on) return;
  live_ = on;
  if (!on && coarseFrame_) window_->update();  // the last live frame was coarse: draw it whole
}

int GLViewer::frameGapMs() const {
  // A live animation is paced by its own refresh (liveRefreshIntervalMs): a frame deferred past
  // it would only arrive late, beside the next refresh's.
  if (live_) return 0;
  // Drawing may take about a quarter of the time between frames (it shares the cores with the
  // growth), but frames never come less often than every kMaxFrameGapMs (the live view refreshes
  // at least 12 times a second). A fast GPU (a few ms per frame) is not throttled at all.
  return std::min(kMaxFrameGapMs, int(std::ceil(4.0 * lastFrameMs_)));
}

void GLViewer::drawFrame(unsigned fbo, int w, int h) {
  const auto objects = visibleObjects();
  // Live animation frames that are slow whole (software GL) draw every ball and strut coarse:
  // their vertices are most of such a frame's cost. (Drawing at a fraction of the resolution and
  // scaling up cost as much, the scaling pass alone 4-8 ms, and looked blocky.)
  coarseFrame_ = live_ && fullFrameMs_ > kSlowFrameMs;
  widgetRenderer_->render(objects, camera_, w, h, fbo, style_, coarseFrame_);
  widgetRenderer_->forgetOthers(objects);
}

void GLViewer::paintGL() {
  if (!widgetRenderer_) return;
  QElapsedTimer timer;
  timer.start();
  const QSize size = pixelSize();
  drawFrame(window_->defaultFramebufferObject(), size.width(), size.height());
  window_->context()->functions()->glFinish();  // the frame time covers the GL work, not just its submission
  lastGlErrors_ = widgetRenderer_->takeGlErrors();
  lastFrameMs_ = timer.nsecsElapsed() / 1e6;
  if (!coarseFrame_) fullFrameMs_ = lastFrameMs_;
  lastFrame_.start();
  ++frames_;
  if (coarseFrame_) ++coarseFrames_;
  frameMsTotal_ += lastFrameMs_;
  if (frameStats_ && !watchedWindow_ && window() != this) {  // counting the window's repaints costs a filter
    watchedWindow_ = true;
    window()->installEventFilter(this);
  }
  emit frameRendered(lastFrameMs_);
}

QImage GLViewer::grabFramebuffer() {
  if (!isValid() || !widgetRenderer_) return QImage();
  window_->makeCurrent();
  const int w = pixelSize().width(), h = pixelSize().height();
  QImage image;
  {
    QOpenGLFramebufferObject fbo(w, h, QOpenGLFramebufferObject::CombinedDepthStencil);
    if (fbo.isValid()) {
      const bool coarse = coarseFrame_;
      drawFrame(fbo.handle(), w, h);
      coarseFrame_ = coarse;  // a grab is not a frame of the view's
      image = fbo.toImage().convertToFormat(QImage::Format_RGB32);
    }
    lastGlErrors_ = widgetRenderer_->takeGlErrors();
  }
  window_->doneCurrent();
  return image;
}

Renderer* GLViewer::makeAnyContextCurrent(bool* widgetContext) {
  *widgetContext = false;
  if (isValid() && widgetRenderer_) {
    window_->makeCurrent();
    *widgetContext = true;
    return widgetRenderer_.get();
  }
  if (!offscreenContext_) {
    offscreenContext_ = std::make_unique<QOpenGLContext>();
    offscreenContext_->setFormat(viewerSurfaceFormat());
    if (!offscreenContext_->create()) {
      lastError_ = "cannot create an OpenGL context (is there a display? try xvfb-run -a)";
      offscreenContext_.reset();
      return nullptr;
    }
    offscreenSurface_ = std::make_unique<QOffscreenSurface>();
    offscreenSurface_->setFormat(offscreenContext_->format());
    offscreenSurface_->create();
  }
  if (!offscreenContext_->makeCurrent(offscreenSurface_.get())) {
    lastError_ = "cannot make the offscreen OpenGL context current";
    return nullptr;
  }
  if (!offscreenRenderer_) {
    auto renderer = std::make_unique<Renderer>();
    std::string error;
    if (!renderer->initialize(&error)) {
      lastError_ = QString::fromStdString(error);
      offscreenContext_->doneCurrent();
      return nullptr;
    }
    offscreenRenderer_ = std::move(renderer);
    if (glInfo_.isEmpty()) glInfo_ = QString::fromStdString(Renderer::glDescription());
  }
  return offscreenRenderer_.get();
}

void GLViewer::releaseContext(bool widgetContext) {
  if (widgetContext) window_->doneCurrent();
  else if (offscreenContext_) offscreenContext_->doneCurrent();
}

QImage GLViewer::snapshot(int w, int h) {
  if (w <= 0) w = width();
  if (h <= 0) h = height();
  bool widgetContext = false;
  Renderer* renderer = makeAnyContextCurrent(&widgetContext);
  if (!renderer) return QImage();
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setSamples(4);
  auto fbo = std::make_unique<QOpenGLFramebufferObject>(w, h, format);
  if (!fbo->isValid()) {
    format.setSamples(0);
    fbo = std::make_unique<QOpenGLFramebufferObject>(w, h, format);
  }
  QImage image;
  if (fbo->isValid()) {
    const auto objects = visibleObjects();
    renderer->render(objects, camera_, w, h, fbo->handle(), style_);
    lastGlErrors_ = renderer->takeGlErrors();
    image = fbo->toImage();  // flipped to raster order (top row first)
    image = image.convertToFormat(QImage::Format_RGB32);
  } else {
    lastError_ = QString("cannot create a %1 x %2 framebuffer").arg(w).arg(h);
  }
  fbo.reset();
  releaseContext(widgetContext);
  return image;
}

PickResult GLViewer::pick(const QPoint& point) { return pick(point, PickKind::SurfaceVertex); }

PickResult GLViewer::pick(const QPoint& point, PickKind surfaceKind, DataType types) {
  PickResult result;
  bool widgetContext = false;
  Renderer* renderer = makeAnyContextCurrent(&widgetContext);
  if (!renderer) return result;
  const qreal dpr = widgetContext ? window_->devicePixelRatio() : 1.0;
  auto objects = visibleObjects();
  if (types != DATA_ALL)
    objects.erase(std::remove_if(objects.begin(), objects.end(),
                                 [&](const draw::ObjectData* d) {
                                   const BaseObject* o = store_ ? store_->get(d->id) : nullptr;
                                   return !o || !o->dataType(types);
                                 }),
                  objects.end());
  const Renderer::Hit hit = renderer->pick(objects, camera_, int(width() * dpr), int(height() * dpr),
                                           int(point.x() * dpr), int(point.y() * dpr), 4);
  lastGlErrors_ = renderer->takeGlErrors();
  releaseContext(widgetContext);
  if (hit.part == Renderer::Hit::Part::None) return result;

  result.objectId = hit.objectId;
  result.index = hit.primitive;
  result.worldPoint = Eigen::Vector3d(hit.worldPoint.x(), hit.worldPoint.y(), hit.worldPoint.z());
  switch (hit.part) {
    case Renderer::Hit::Part::ModelBall: result.kind = PickKind::ModelBall; break;
    case Renderer::Hit::Part::ModelStrut: result.kind = PickKind::ModelStrut; break;
    case Renderer::Hit::Part::ModelPanel: result.kind = PickKind::ModelPanel; break;
    case Renderer::Hit::Part::SurfaceTriangle: {
      const auto it = data_.find(hit.objectId);
      const SurfaceObject* surface = store_ ? store_->get<SurfaceObject>(hit.objectId) : nullptr;
      if (it == data_.end() || !surface || hit.primitive < 0 ||
          size_t(hit.primitive) >= it->second->surface.faceOfTriangle.size())
        return PickResult();
      const draw::SurfaceData& s = it->second->surface;
      if (surfaceKind == PickKind::SurfaceFace) {
        result.kind = PickKind::SurfaceFace;
        result.index = s.faceOfTriangle[size_t(hit.primitive)];
        break;
      }
      // The ORIGINAL mesh vertex of the hit face nearest the hit point.
      result.kind = PickKind::SurfaceVertex;
      double best = 1e300;
      for (int k = 0; k < 3; ++k) {
        const int v = int(s.triangles[3 * size_t(hit.primitive) + size_t(k)]);
        const auto& p = surface->mesh.point(surface->mesh.vertex_handle(v));
        const double d = (Eigen::Vector3d(p[0], p[1], p[2]) - result.worldPoint).squaredNorm();
        if (d < best) best = d, result.index = v;
      }
      break;
    }
    case Renderer::Hit::Part::None: break;
  }
  return result;
}

void GLViewer::updateView() { scheduleFrame(); }

void GLViewer::viewAll() {
  visibleObjects();
  camera_.viewAll(float(width()) / std::max(height(), 1));
  viewAllPending_ = false;
  scheduleFrame();
}

void GLViewer::viewHome() {
  if (hasHome_) {
    camera_ = home_;
  } else {
    camera_.setViewingDirection(QVector3D(0, 0, -1), QVector3D(0, 1, 0));
    visibleObjects();
    camera_.viewAll(float(width()) / std::max(height(), 1));
  }
  scheduleFrame();
}

void GLViewer::setHome() {
  home_ = camera_;
  hasHome_ = true;
}

void GLViewer::setViewingDirection(const QVector3D& direction, const QVector3D& up) {
  camera_.setViewingDirection(direction, up);
  scheduleFrame();
}

void GLViewer::setViewingDirection(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
  setViewingDirection(QVector3D(float(direction.x()), float(direction.y()), float(direction.z())),
                      QVector3D(float(up.x()), float(up.y()), float(up.z())));
}

void GLViewer::setView(ViewPreset preset) {
  // Direction from the eye into the scene and screen up; +y is up in the surfaces' frame.
  switch (preset) {
    case ViewPreset::Front: camera_.setViewingDirection({0, 0, -1}, {0, 1, 0}); break;
    case ViewPreset::Back: camera_.setViewingDirection({0, 0, 1}, {0, 1, 0}); break;
    case ViewPreset::Left: camera_.setViewingDirection({1, 0, 0}, {0, 1, 0}); break;
    case ViewPreset::Right: camera_.setViewingDirection({-1, 0, 0}, {0, 1, 0}); break;
    case ViewPreset::Top: camera_.setViewingDirection({0, -1, 0}, {0, 0, -1}); break;
    case ViewPreset::Bottom: camera_.setViewingDirection({0, 1, 0}, {0, 0, 1}); break;
  }
  viewAll();
}

void GLViewer::setActionMode(ActionMode mode) {
  if (mode == actionMode_) return;
  actionMode_ = mode;
  drag_ = Drag::None;
  const Qt::CursorShape cursor = mode == ActionMode::Picking ? Qt::CrossCursor : Qt::ArrowCursor;
  setCursor(cursor);
  window_->setCursor(cursor);
  emit actionModeChanged(mode);
}

void GLViewer::setPickMode(const std::string& mode) {
  if (mode == pickMode_) return;
  pickMode_ = mode;
  emit pickModeChanged(mode);
}

void GLViewer::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->pos();
  const bool picking = actionMode_ == ActionMode::Picking;
  if (picking) emit mouseEvent(event);
  const Qt::MouseButton b = event->button();
  if (b == Qt::MiddleButton || (b == Qt::LeftButton && !picking && (event->modifiers() & Qt::ShiftModifier)))
    drag_ = Drag::Pan;
  else if (b == Qt::LeftButton && !picking)
    drag_ = Drag::Orbit;
  else if (b == Qt::RightButton && !picking)
    drag_ = Drag::Zoom;
  event->accept();
}

void GLViewer::mouseMoveEvent(QMouseEvent* event) {
  if (actionMode_ == ActionMode::Picking) emit mouseEvent(event);
  const QPoint d = event->pos() - lastMouse_;
  lastMouse_ = event->pos();
  switch (drag_) {
    case Drag::Orbit: camera_.orbit(float(d.x()), float(d.y()), height()); break;
    case Drag::Pan: camera_.pan(float(d.x()), float(d.y()), height()); break;
    case Drag::Zoom: camera_.zoom(-d.y() / 20.f); break;
    case Drag::None: return;
  }
  scheduleFrame();
}

void GLViewer::mouseReleaseEvent(QMouseEvent* event) {
  if (actionMode_ == ActionMode::Picking) emit mouseEvent(event);
  drag_ = Drag::None;
}

void GLViewer::mouseDoubleClickEvent(QMouseEvent* event) {
  if (actionMode_ == ActionMode::Picking) emit mouseEvent(event);
}

void GLViewer::wheelEvent(QWheelEvent* event) {
  emit mouseWheelEvent(event);
  camera_.zoom(event->angleDelta().y() / 120.f);
  scheduleFrame();
  event->accept();
}

}  // namespace studio
