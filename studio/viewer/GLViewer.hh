#pragma once
/// @file GLViewer.hh
/// Zome Studio's 3D view (OpenFlipper's examiner widget, reduced): draws every visible object of
/// an ObjectStore with its overlays (OpenGL 3.3 core, GLEW, shaders; instanced Zome balls and
/// struts), orbits/pans/zooms, picks with an ID pass, and renders snapshots into an offscreen
/// framebuffer even while the widget is hidden (batch scripts).
///
/// The GL view is a native child window (a QOpenGLWindow in a window container), not a
/// QOpenGLWidget: a QOpenGLWidget makes Qt recompose the WHOLE top-level window through OpenGL at
/// every repaint of any widget in it, which on a software rasteriser cost a live growth more CPU
/// than drawing its frames (docs/studio.md, "Measured: studio vs CLI"). Mouse events of the
/// native window are handled as the widget's own, so synthetic events sent to the widget and real
/// ones take the same path.
///
/// Mouse (Move mode): left drag orbits, middle or shift+left drag pans, wheel or right drag zooms.
/// Picking mode: every mouse event goes to the plugins (signal mouseEvent) and the left button
/// leaves the camera alone; middle still pans and the wheel still zooms.
#include <map>
#include <memory>
#include <set>
#include <string>

#include <QElapsedTimer>
#include <QImage>
#include <QPoint>
#include <QSize>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVector3D>
#include <QWidget>

#include "Camera.hh"
#include "DrawData.hh"
#include "Renderer.hh"
#include "studio/common/DataTypes.hh"
#include "studio/common/Picking.hh"
#include "studio/common/ViewerProxy.hh"

class QOffscreenSurface;
class QOpenGLFramebufferObject;
class QOpenGLContext;
class QWindow;

namespace studio {

class ObjectStore;

class GLViewer : public QWidget, public ViewerProxy {
  Q_OBJECT
public:
  /// The six standard views (OpenFlipper's Plugin-ViewControl: front, back, left, right, top, bottom).
  enum class ViewPreset { Front, Back, Left, Right, Top, Bottom };

  explicit GLViewer(QWidget* parent = nullptr);
  ~GLViewer() override;

  /// Draws the store's visible objects from now on and repaints on its signals (nullptr = nothing).
  void setObjectStore(ObjectStore* store);
  ObjectStore* objectStore() const { return store_; }

  ActionMode actionMode() const override { return actionMode_; }
  void setActionMode(ActionMode mode) override;
  std::string pickMode() const override { return pickMode_; }
  void setPickMode(const std::string& mode) override;

  /// The element under widget point `point` (origin top left, logical pixels): a surface vertex
  /// (the ORIGINAL mesh vertex of the hit face nearest the hit point), a ball, strut or panel of a
  /// model, or None on the background. Also works while the widget is hidden.
  PickResult pick(const QPoint& point) override;
  /// As pick(point), with `surfaceKind` SurfaceFace to get the face index instead of the vertex,
  /// and only objects of `types` taking part (e.g. DATA_SURFACE: a seed pick through a model's panels).
  PickResult pick(const QPoint& point, PickKind surfaceKind, DataType types = DATA_ALL);
  /// The scene rendered offscreen at width × height pixels (0 = the widget's size), 4× multisampled.
  QImage snapshot(int width = 0, int height = 0) override;
  /// 50 ms (20 Hz) while a full frame is cheap; 66 ms (15 Hz: 10 Hz held with a margin under load)
  /// when it is slow (software GL), where every refresh's frame takes CPU from the growth.
  int liveRefreshIntervalMs() const override { return fullFrameMs_ > kSlowFrameMs ? 66 : 50; }

  Camera& camera() { return camera_; }
  const Camera& camera() const { return camera_; }
  Renderer::Style& style() { return style_; }
  /// "OpenGL <version>, <renderer>" once a context was made ("" before).
  QString glInfo() const { return glInfo_; }
  /// The first error met when a context was set up or drawn into ("" = none).
  QString lastError() const { return lastError_; }
  /// GL errors (glGetError) of the last frame, snapshot or pick; 0 = none.
  unsigned lastGlErrors() const { return lastGlErrors_; }
  /// The last frame drawn in the view was a live animation's coarse one (slow GL: balls and
  /// struts coarse); otherwise it was whole.
  bool lastFrameCoarse() const { return coarseFrame_; }
  /// A live growth is being drawn (on: its frames may be reduced; off: the next frame is whole).
  void setLiveAnimation(bool on) override;
  /// Bounds of every visible object (what viewAll frames).
  Bounds sceneBounds();
  /// The view's own GL context exists (it was shown once and is alive).
  bool isValid() const;
  /// What the view shows: its current frame (reduced during a slow live animation, as drawn)
  /// rendered again into an image of the view's size. Null before the view has a context.
  QImage grabFramebuffer();
  /// The native window the GL view draws in (real mouse and key events arrive there).
  QWindow* viewWindow() const;

public slots:
  void updateView() override;
  void viewAll() override;
  /// The home view (setHome's, or the front view of the whole scene when none was set).
  void viewHome() override;
  /// Remembers the current view as home.
  void setHome();
  void setViewingDirection(const QVector3D& direction, const QVector3D& up);
  void setViewingDirection(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) override;
  /// One of the six standard views of the whole scene.
  void setView(ViewPreset preset);

signals:
  /// Mouse events for MouseInterface plugins (in Picking mode; see the file comment).
  void mouseEvent(QMouseEvent* event);
  /// Every wheel event, before the viewer zooms.
  void mouseWheelEvent(QWheelEvent* event);
  /// A frame was drawn in the widget, taking `ms` milliseconds (GL work finished).
  void frameRendered(double ms);
  void actionModeChanged(studio::ActionMode mode);
  void pickModeChanged(const std::string& mode);

protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  class ViewWindow;
  friend class ViewWindow;
  void initializeGL();
  void paintGL();
  /// Draws the frame the view shows into framebuffer `fbo` of w × h pixels (the view's context current).
  void drawFrame(unsigned fbo, int w, int h);
  /// The view's size in device pixels (what its frames are drawn at).
  QSize pixelSize() const;
  /// Makes a context current (the widget's when it exists, else a private offscreen one) and
  /// returns its renderer; nullptr (lastError_ set) when no GL 3.3 context can be had.
  Renderer* makeAnyContextCurrent(bool* widgetContext);
  void releaseContext(bool widgetContext);
  /// Refreshes the draw data of changed objects; the visible ones, for the renderer.
  std::vector<const draw::ObjectData*> visibleObjects();
  void markDirty(int id);
  void destroyWidgetRenderer();
  /// Asks for a frame, paced by the cost of the last one (see frameGapMs).
  void scheduleFrame();
  int frameGapMs() const;

  ViewWindow* window_ = nullptr;  // owned by its container, a child widget
  QWidget* container_ = nullptr;
  ObjectStore* store_ = nullptr;
  std::map<int, std::unique_ptr<draw::ObjectData>> data_;
  std::set<int> dirty_;
  bool allDirty_ = true;
  uint64_t nextGeneration_ = 1;
  bool viewAllPending_ = false;

  Camera camera_;
  bool hasHome_ = false;
  Camera home_;
  Renderer::Style style_;
  ActionMode actionMode_ = ActionMode::Move;
  std::string pickMode_;

  std::unique_ptr<Renderer> widgetRenderer_;
  std::unique_ptr<QOpenGLContext> offscreenContext_;
  std::unique_ptr<QOffscreenSurface> offscreenSurface_;
  std::unique_ptr<Renderer> offscreenRenderer_;

  // Frame pacing: a frame at most every frameGapMs(). While a live animation runs, frames that
  // take over kSlowFrameMs whole are drawn coarse.
  static constexpr int kMaxFrameGapMs = 80;
  static constexpr double kSlowFrameMs = 10;
  QTimer frameTimer_;
  QElapsedTimer lastFrame_;
  double lastFrameMs_ = 0, fullFrameMs_ = 0;
  bool live_ = false;
  bool coarseFrame_ = false;
  // Frame statistics (printed at exit when ZOME_STUDIO_FRAME_STATS is set; bench/studio_vs_cli.sh).
  long frames_ = 0, coarseFrames_ = 0, windowRepaints_ = 0;
  double frameMsTotal_ = 0;
  bool watchedWindow_ = false;
  const bool frameStats_ = qEnvironmentVariableIsSet("ZOME_STUDIO_FRAME_STATS");

  QPoint lastMouse_;
  enum class Drag { None, Orbit, Pan, Zoom } drag_ = Drag::None;
  QString glInfo_, lastError_;
  unsigned lastGlErrors_ = 0;
};

/// The surface format the viewer asks for: OpenGL 3.3 core, 24-bit depth.
QSurfaceFormat viewerSurfaceFormat();

}  // namespace studio
