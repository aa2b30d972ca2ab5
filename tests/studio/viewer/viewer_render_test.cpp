// GLViewer end to end: snapshots of a surface and of Zome models (pixel colours), picking,
// overlays, the instanced path on a large synthetic model. Runs under xvfb-run -a (Mesa).
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include <cmath>
#include <memory>
#include <set>

#include <QElapsedTimer>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include "studio/common/ObjectStore.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
#include "studio/viewer/GLViewer.hh"
#include "viewer_env.hh"
#include "zome/golden.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/model_json.hpp"
#include "zome/io/palette.hpp"
#include "zome/lattice.hpp"
#include "zome/mesh_io.hpp"

namespace {

constexpr int kW = 400, kH = 300;

struct Counts {
  int blue = 0, yellow = 0, red = 0, white = 0, surface = 0, background = 0;
};

// A Zome colour shaded by the head light is k·c plus a little white: compare directions in RGB.
bool nearColor(QRgb p, zome::io::Rgb c, double maxDegrees = 12) {
  const double a[3] = {double(qRed(p)), double(qGreen(p)), double(qBlue(p))};
  const double b[3] = {double(c.r), double(c.g), double(c.b)};
  double dot = 0, na = 0, nb = 0;
  for (int i = 0; i < 3; ++i) dot += a[i] * b[i], na += a[i] * a[i], nb += b[i] * b[i];
  if (na < 400 || nb == 0) return false;  // too dark to tell
  const double spread = std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]});
  if (spread < 70) return false;  // greys are never strut colours
  return std::acos(std::min(1.0, dot / std::sqrt(na * nb))) * 180 / M_PI < maxDegrees;
}

bool nearRgb(QRgb p, int r, int g, int b, int tol) {
  return std::abs(qRed(p) - r) <= tol && std::abs(qGreen(p) - g) <= tol && std::abs(qBlue(p) - b) <= tol;
}

// The default surface colour shaded: green above red and blue, low saturation.
bool surfaceColored(QRgb p) {
  const int r = qRed(p), g = qGreen(p), b = qBlue(p);
  return g > r + 12 && g > b + 12 && g - std::min(r, b) < 70 && g > 60;
}

bool backgroundAt(const QImage& img, int x, int y, const studio::Renderer::Style& style) {
  const double t = 1.0 - (y + 0.5) / img.height();  // 1 at the top
  const QVector3D c = style.backgroundBottom * float(1 - t) + style.backgroundTop * float(t);
  return nearRgb(img.pixel(x, y), int(c.x() * 255), int(c.y() * 255), int(c.z() * 255), 5);
}

Counts count(const QImage& img, const studio::Renderer::Style& style) {
  Counts n;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (backgroundAt(img, x, y, style)) ++n.background;
      else if (nearColor(p, zome::io::strutColor(zome::Color::Blue))) ++n.blue;
      else if (nearColor(p, zome::io::strutColor(zome::Color::Yellow))) ++n.yellow;
      else if (nearColor(p, zome::io::strutColor(zome::Color::Red))) ++n.red;
      else if (qRed(p) > 170 && std::abs(qRed(p) - qGreen(p)) < 12 && std::abs(qRed(p) - qBlue(p)) < 12) ++n.white;
      else if (surfaceColored(p)) ++n.surface;
    }
  return n;
}

// Pixel of a world point in a w × h snapshot of the viewer's camera.
QPointF project(const studio::GLViewer& v, const Eigen::Vector3d& p, int w, int h) {
  const QVector4D c = v.camera().projectionMatrix(float(w) / h) * v.camera().viewMatrix() *
                      QVector4D(float(p.x()), float(p.y()), float(p.z()), 1.f);
  return QPointF((c.x() / c.w() + 1) * 0.5 * w, (1 - c.y() / c.w()) * 0.5 * h);
}

std::string meshPath(const char* name) { return std::string(ZOME_MESHES) + "/" + name; }

class ViewerTest : public ::testing::Test {
protected:
  void SetUp() override {
    REQUIRE_DISPLAY();
    viewer = std::make_unique<studio::GLViewer>();
    viewer->resize(kW, kH);
    viewer->setObjectStore(&store);
  }
  void TearDown() override { viewer.reset(); }

  int addSurface(const char* name) {
    auto s = std::make_unique<studio::SurfaceObject>();
    s->mesh = zome::readSurface(meshPath(name));
    s->name = name;
    return store.add(std::move(s));
  }
  int addModel(const std::string& path) {
    auto m = std::make_unique<studio::ZomeModelObject>();
    m->model = zome::io::readModel(path);
    return store.add(std::move(m));
  }
  void save(const QImage& img, const char* name) { img.save(QString("/tmp/zome_viewer_%1.png").arg(name)); }

  studio::ObjectStore store;
  std::unique_ptr<studio::GLViewer> viewer;
};

std::set<zome::Color> strutColors(const zome::ZomeModel& model) {
  std::set<zome::Color> colors;
  for (const auto& s : zome::io::modelStruts(model)) colors.insert(zome::Lattice::instance().direction(s.strut.direction).color);
  return colors;
}

// A flat n × n grid of b0 squares in the xy-plane (blue struts only): the instanced-path load.
zome::ZomeModel gridModel(int n) {
  zome::ZomeModel m;
  const zome::Golden b0{2, 2};  // b0 along x is (2 + 2φ, 0, 0)
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.nodes.push_back({zome::Golden::integer(i) * b0, zome::Golden::integer(j) * b0, zome::Golden::integer(0)});
  auto node = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.panels.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  m.transform.scale = 0.1;
  return m;
}

}  // namespace

TEST_F(ViewerTest, SurfaceSnapshotShowsShadedSurfaceOnBackground) {
  const int id = addSurface("hemisphere_disk.obj");
  ASSERT_GT(id, 0);
  viewer->viewAll();
  const QImage img = viewer->snapshot(kW, kH);
  ASSERT_EQ(img.size(), QSize(kW, kH)) << viewer->lastError().toStdString();
  save(img, "surface");
  EXPECT_EQ(viewer->lastGlErrors(), 0u);
  EXPECT_TRUE(viewer->lastError().isEmpty()) << viewer->lastError().toStdString();
  for (QPoint corner : {QPoint(2, 2), QPoint(kW - 3, 2), QPoint(2, kH - 3), QPoint(kW - 3, kH - 3)})
    EXPECT_TRUE(backgroundAt(img, corner.x(), corner.y(), viewer->style())) << corner.x() << "," << corner.y();
  EXPECT_TRUE(surfaceColored(img.pixel(kW / 2, kH / 2))) << std::hex << img.pixel(kW / 2, kH / 2);
  const Counts n = count(img, viewer->style());
  EXPECT_GT(n.surface, kW * kH / 10);     // the hemisphere fills a good part of the view
  EXPECT_GT(n.background, kW * kH / 5);   // and leaves background around it
  EXPECT_EQ(n.blue + n.yellow + n.red, 0);
}

TEST_F(ViewerTest, ModelSnapshotShowsZomeColoursAndWhiteBalls) {
  const std::string path = std::string(ZOME_VIEWER_TEST_DATA) + "/hemisphere_small.zome.json";
  const int id = addModel(path);
  const auto* object = store.get<studio::ZomeModelObject>(id);
  ASSERT_NE(object, nullptr);
  const std::set<zome::Color> colors = strutColors(object->model);
  ASSERT_EQ(colors.size(), 3u) << "the test model should have blue, yellow and red struts";
  viewer->viewAll();
  const QImage img = viewer->snapshot(kW, kH);
  ASSERT_FALSE(img.isNull()) << viewer->lastError().toStdString();
  save(img, "model");
  EXPECT_EQ(viewer->lastGlErrors(), 0u);
  const Counts n = count(img, viewer->style());
  EXPECT_GT(n.blue, 200);
  EXPECT_GT(n.yellow, 200);
  EXPECT_GT(n.red, 100);
  EXPECT_GT(n.white, 200);  // the balls
  EXPECT_GT(n.background, kW * kH / 5);
  EXPECT_TRUE(backgroundAt(img, 2, 2, viewer->style()));
}

TEST_F(ViewerTest, CheckedModelsRenderTheirStrutColours) {
  for (const char* file : {"/check/valid_disk.zome.json", "/export/grid3x2.zome.json"}) {
    store.clear();
    const int id = addModel(std::string(ZOME_TEST_DATA) + file);
    const std::set<zome::Color> colors = strutColors(store.get<studio::ZomeModelObject>(id)->model);
    viewer->viewAll();
    const QImage img = viewer->snapshot(kW, kH);
    ASSERT_FALSE(img.isNull());
    const Counts n = count(img, viewer->style());
    EXPECT_EQ(n.blue > 50, colors.count(zome::Color::Blue) == 1) << file << " blue " << n.blue;
    EXPECT_EQ(n.yellow > 50, colors.count(zome::Color::Yellow) == 1) << file << " yellow " << n.yellow;
    EXPECT_EQ(n.red > 50, colors.count(zome::Color::Red) == 1) << file << " red " << n.red;
    EXPECT_GT(n.white, 50) << file;
  }
}

TEST_F(ViewerTest, PickAtCentreHitsSurfaceVertexNearCentre) {
  const int id = addSurface("hemisphere_disk.obj");
  viewer->viewAll();
  const studio::PickResult r = viewer->pick(QPoint(kW / 2, kH / 2));
  ASSERT_EQ(r.kind, studio::PickKind::SurfaceVertex) << viewer->lastError().toStdString();
  EXPECT_EQ(r.objectId, id);
  const auto& mesh = store.get<studio::SurfaceObject>(id)->mesh;
  ASSERT_GE(r.index, 0);
  ASSERT_LT(r.index, int(mesh.n_vertices()));
  const auto p = mesh.point(mesh.vertex_handle(r.index));
  const QPointF px = project(*viewer, Eigen::Vector3d(p[0], p[1], p[2]), kW, kH);
  EXPECT_LT(std::hypot(px.x() - kW / 2, px.y() - kH / 2), 20.0) << px.x() << "," << px.y();
  // The world point is on the surface under the centre pixel.
  const QPointF hit = project(*viewer, r.worldPoint, kW, kH);
  EXPECT_LT(std::hypot(hit.x() - kW / 2, hit.y() - kH / 2), 1.5);
  EXPECT_LT((r.worldPoint - Eigen::Vector3d(p[0], p[1], p[2])).norm(), 0.3);

  const studio::PickResult face = viewer->pick(QPoint(kW / 2, kH / 2), studio::PickKind::SurfaceFace);
  ASSERT_EQ(face.kind, studio::PickKind::SurfaceFace);
  ASSERT_GE(face.index, 0);
  bool faceHasVertex = false;
  for (auto vh : mesh.fv_range(mesh.face_handle(face.index))) faceHasVertex |= vh.idx() == r.index;
  EXPECT_TRUE(faceHasVertex);

  EXPECT_EQ(viewer->pick(QPoint(3, 3)).kind, studio::PickKind::None);
  EXPECT_FALSE(viewer->pick(QPoint(3, 3)).hit());
}

TEST_F(ViewerTest, PickModelBallStrutAndPanel) {
  const int id = addModel(std::string(ZOME_TEST_DATA) + "/export/grid3x2.zome.json");
  const zome::ZomeModel& model = store.get<studio::ZomeModelObject>(id)->model;
  viewer->viewAll();
  // Ball 5 is inside the grid; strut 0 runs from node 0 to node 1; panel 4's centre is open.
  const QPointF ball = project(*viewer, model.worldPosition(5), kW, kH);
  studio::PickResult r = viewer->pick(ball.toPoint());
  EXPECT_EQ(r.kind, studio::PickKind::ModelBall);
  EXPECT_EQ(r.objectId, id);
  EXPECT_EQ(r.index, 5);

  const auto struts = zome::io::modelStruts(model);
  const Eigen::Vector3d mid = 0.5 * (model.worldPosition(struts[0].from) + model.worldPosition(struts[0].to));
  r = viewer->pick(project(*viewer, mid, kW, kH).toPoint());
  EXPECT_EQ(r.kind, studio::PickKind::ModelStrut);
  EXPECT_EQ(r.index, 0);

  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int n : model.panels[4]) centre += model.worldPosition(n) / 4;
  r = viewer->pick(project(*viewer, centre, kW, kH).toPoint());
  EXPECT_EQ(r.kind, studio::PickKind::ModelPanel);
  EXPECT_EQ(r.index, 4);
}

TEST_F(ViewerTest, OverlaysAreDrawnOverTheSurface) {
  const int id = addSurface("hemisphere_disk.obj");
  viewer->viewAll();
  studio::BaseObject* object = store.get(id);
  studio::Overlay overlay;
  const studio::PickResult r = viewer->pick(QPoint(kW / 2, kH / 2));
  ASSERT_TRUE(r.hit());
  overlay.points.push_back({r.worldPoint, 14.f, {1.f, 0.f, 1.f, 1.f}});
  // A segment across the view, 5 px wide, cyan.
  const Eigen::Vector3d right(viewer->camera().right().x(), viewer->camera().right().y(), viewer->camera().right().z());
  overlay.segments.push_back({r.worldPoint - 0.3 * right, r.worldPoint + 0.3 * right, 5.f, {0.f, 1.f, 1.f, 1.f}});
  object->overlays["test/marker"] = overlay;
  store.notifyChanged(id);
  const QImage img = viewer->snapshot(kW, kH);
  save(img, "overlay");
  EXPECT_TRUE(nearRgb(img.pixel(kW / 2, kH / 2), 255, 0, 255, 10)) << std::hex << img.pixel(kW / 2, kH / 2);
  const QPointF end = project(*viewer, r.worldPoint + 0.2 * right, kW, kH);
  EXPECT_TRUE(nearRgb(img.pixel(end.toPoint()), 0, 255, 255, 10)) << std::hex << img.pixel(end.toPoint());
  EXPECT_TRUE(nearRgb(img.pixel(end.toPoint() + QPoint(0, 1)), 0, 255, 255, 10));  // 5 px wide

  object->overlays["test/marker"].visible = false;
  store.notifyChanged(id);
  EXPECT_TRUE(surfaceColored(viewer->snapshot(kW, kH).pixel(kW / 2, kH / 2)));
}

TEST_F(ViewerTest, VertexColorsAndPanelHighlightsAreUsed) {
  const int sid = addSurface("hemisphere_disk.obj");
  auto* surface = store.get<studio::SurfaceObject>(sid);
  surface->vertexColors.assign(surface->mesh.n_vertices(), studio::Rgba{0.9f, 0.1f, 0.6f, 1.f});
  store.notifyChanged(sid);
  viewer->viewAll();
  QImage img = viewer->snapshot(kW, kH);
  const QRgb c = img.pixel(kW / 2, kH / 2);
  EXPECT_GT(qRed(c), qGreen(c) + 80) << std::hex << c;  // magenta-ish, not the default green
  EXPECT_GT(qBlue(c), qGreen(c) + 30);

  store.clear();
  const int mid = addModel(std::string(ZOME_TEST_DATA) + "/export/grid3x2.zome.json");
  auto* model = store.get<studio::ZomeModelObject>(mid);
  model->panelHighlight[4] = studio::Rgba{0.f, 0.8f, 0.f, 1.f};  // opaque green
  store.notifyChanged(mid);
  viewer->viewAll();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int n : model->model.panels[4]) centre += model->model.worldPosition(n) / 4;
  img = viewer->snapshot(kW, kH);
  save(img, "highlight");
  const QRgb h = img.pixel(project(*viewer, centre, kW, kH).toPoint());
  EXPECT_GT(qGreen(h), qRed(h) + 80) << std::hex << h;
  EXPECT_GT(qGreen(h), qBlue(h) + 80);
}

TEST_F(ViewerTest, LargeModelRendersInstancedWithoutGlErrors) {
  auto m = std::make_unique<studio::ZomeModelObject>();
  m->model = gridModel(80);  // 6400 panels, 6561 balls, 12960 struts
  ASSERT_EQ(zome::io::modelStruts(m->model).size(), 12960u);
  QElapsedTimer build;
  build.start();
  const studio::draw::ModelData data = studio::draw::modelData(m->model, {});
  std::printf("6400-panel model: draw data built in %.0f ms\n", build.nsecsElapsed() / 1e6);
  EXPECT_EQ(data.balls.size(), 6561u);
  EXPECT_EQ(data.struts.size(), 12960u);
  EXPECT_EQ(data.panelOfVertex.size(), 6400u * 6);
  store.add(std::move(m));
  viewer->setViewingDirection(QVector3D(0.3f, -0.4f, -1.f), QVector3D(0, 1, 0));
  viewer->viewAll();
  QElapsedTimer first;
  first.start();
  QImage img = viewer->snapshot(kW, kH);  // the whole model: squares of a few pixels
  ASSERT_FALSE(img.isNull());
  EXPECT_EQ(viewer->lastGlErrors(), 0u);
  EXPECT_LT(count(img, viewer->style()).background, kW * kH * 3 / 4);
  std::printf("6400-panel model: first snapshot (draw data, upload, draw) %.0f ms\n", first.nsecsElapsed() / 1e6);
  viewer->camera().zoom(24);  // close enough that struts and balls are several pixels wide
  QElapsedTimer timer;
  timer.start();
  img = viewer->snapshot(kW, kH);
  const double ms = timer.nsecsElapsed() / 1e6;
  ASSERT_FALSE(img.isNull());
  save(img, "large");
  EXPECT_EQ(viewer->lastGlErrors(), 0u);
  const Counts n = count(img, viewer->style());
  EXPECT_GT(n.blue, 2000);
  EXPECT_GT(n.white, 500);
  std::printf("6400-panel model: one snapshot %.0f ms\n", ms);
}

TEST_F(ViewerTest, ShownWidgetPaintsAndReportsFrameTime) {
  addModel(std::string(ZOME_TEST_DATA) + "/export/grid3x2.zome.json");
  QSignalSpy frames(viewer.get(), &studio::GLViewer::frameRendered);
  viewer->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(viewer.get()));
  viewer->updateView();
  for (int i = 0; i < 50 && frames.isEmpty(); ++i) QTest::qWait(20);
  ASSERT_FALSE(frames.isEmpty()) << viewer->lastError().toStdString();
  EXPECT_GT(frames.first().at(0).toDouble(), 0.0);
  EXPECT_FALSE(viewer->glInfo().isEmpty());
  EXPECT_EQ(viewer->lastGlErrors(), 0u);
  // The widget's own context now serves snapshots and picks.
  const QImage img = viewer->snapshot(kW, kH);
  ASSERT_FALSE(img.isNull());
  EXPECT_GT(count(img, viewer->style()).blue, 50);
  const QImage grabbed = viewer->grabFramebuffer();
  EXPECT_GT(count(grabbed, viewer->style()).blue, 50);
}

TEST_F(ViewerTest, LiveAnimationFramesAreCoarseOnlyWhenSlowAndOnlyWhileLive) {
  addSurface("hemisphere_disk.obj");
  addModel(std::string(ZOME_TEST_DATA) + "/export/grid3x2.zome.json");
  viewer->resize(1000, 800);  // software GL: a full frame of this size takes well over 10 ms
  std::vector<double> ms;
  QObject::connect(viewer.get(), &studio::GLViewer::frameRendered, [&](double t) { ms.push_back(t); });
  viewer->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(viewer.get()));
  auto frame = [&] {
    const size_t n = ms.size();
    viewer->updateView();
    for (int i = 0; i < 100 && ms.size() == n; ++i) QTest::qWait(10);
    return ms.size() > n;
  };
  ASSERT_TRUE(frame());
  ASSERT_TRUE(frame());  // the second: shaders compiled
  EXPECT_FALSE(viewer->lastFrameCoarse()) << "not live: whole frames";
  const QImage whole = viewer->grabFramebuffer();
  const double full = ms.back();
  std::printf("whole frame at 1000 x 800: %.1f ms\n", full);
  EXPECT_GE(viewer->liveRefreshIntervalMs(), 50);
  EXPECT_LE(viewer->liveRefreshIntervalMs(), 100) << "at least 10 refreshes a second";
  viewer->setLiveAnimation(true);
  ASSERT_TRUE(frame());
  if (full > 10) {
    EXPECT_TRUE(viewer->lastFrameCoarse()) << "a slow live frame (" << full << " ms whole) is coarse";
    EXPECT_EQ(viewer->liveRefreshIntervalMs(), 66);
    const QImage live = viewer->grabFramebuffer();
    EXPECT_EQ(live.size(), whole.size()) << "at the view's full resolution";
    const Counts a = count(whole, viewer->style()), b = count(live, viewer->style());
    EXPECT_GT(b.blue, 50) << "the model is still there";
    EXPECT_GT(b.blue, a.blue / 2) << "its struts show about as much as in a whole frame";
    EXPECT_NEAR(b.surface, a.surface, a.surface / 20 + 50) << "the surface is drawn the same";
  } else {
    EXPECT_FALSE(viewer->lastFrameCoarse()) << "a fast frame stays whole";
  }
  EXPECT_EQ(viewer->lastGlErrors(), 0u);
  viewer->setLiveAnimation(false);
  for (int i = 0; i < 100 && viewer->lastFrameCoarse(); ++i) QTest::qWait(10);
  EXPECT_FALSE(viewer->lastFrameCoarse()) << "the end of the animation draws a whole frame";
}

TEST_F(ViewerTest, ViewPresetsLookAlongTheAxes) {
  addSurface("hemisphere_disk.obj");
  viewer->setView(studio::GLViewer::ViewPreset::Top);
  EXPECT_NEAR(viewer->camera().viewDirection().y(), -1.f, 1e-5);
  viewer->setView(studio::GLViewer::ViewPreset::Left);
  EXPECT_NEAR(viewer->camera().viewDirection().x(), 1.f, 1e-5);
  viewer->setView(studio::GLViewer::ViewPreset::Front);
  const QImage front = viewer->snapshot(kW, kH);
  viewer->setView(studio::GLViewer::ViewPreset::Back);
  EXPECT_NEAR(viewer->camera().viewDirection().z(), 1.f, 1e-5);
  viewer->setHome();
  viewer->setView(studio::GLViewer::ViewPreset::Right);
  viewer->viewHome();
  EXPECT_NEAR(viewer->camera().viewDirection().z(), 1.f, 1e-5);
  EXPECT_GT(count(front, viewer->style()).surface, kW * kH / 10);
}

TEST_F(ViewerTest, PickingModeGivesLeftClicksToPlugins) {
  addSurface("hemisphere_disk.obj");
  viewer->viewAll();
  int mouse = 0;
  QObject::connect(viewer.get(), &studio::GLViewer::mouseEvent, [&](QMouseEvent*) { ++mouse; });
  const QQuaternion before = viewer->camera().orientation();
  QTest::mousePress(viewer.get(), Qt::LeftButton, {}, QPoint(100, 100));
  QMouseEvent move(QEvent::MouseMove, QPointF(150, 120), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(viewer.get(), &move);
  QTest::mouseRelease(viewer.get(), Qt::LeftButton, {}, QPoint(150, 120));
  EXPECT_EQ(mouse, 0);  // Move mode: the camera orbits, plugins hear nothing
  EXPECT_FALSE(qFuzzyCompare(before, viewer->camera().orientation()));

  viewer->setActionMode(studio::ActionMode::Picking);
  const QQuaternion picking = viewer->camera().orientation();
  QTest::mousePress(viewer.get(), Qt::LeftButton, {}, QPoint(100, 100));
  QApplication::sendEvent(viewer.get(), &move);
  QTest::mouseRelease(viewer.get(), Qt::LeftButton, {}, QPoint(150, 120));
  EXPECT_EQ(mouse, 3);
  EXPECT_TRUE(qFuzzyCompare(picking, viewer->camera().orientation()));
}

TEST_F(ViewerTest, ReparentingRecreatesTheContextAndKeepsDrawing) {
  addModel(std::string(ZOME_TEST_DATA) + "/export/grid3x2.zome.json");
  int frames = 0;
  QObject::connect(viewer.get(), &studio::GLViewer::frameRendered, [&](double) { ++frames; });
  viewer->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(viewer.get()));
  for (int i = 0; i < 50 && frames == 0; ++i) QTest::qWait(20);
  ASSERT_GT(frames, 0);
  // Into another window (as a main window's central widget): Qt makes a new context.
  QWidget window;
  window.resize(kW, kH);
  viewer->setParent(&window);
  viewer->resize(kW, kH);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  frames = 0;
  viewer->updateView();
  for (int i = 0; i < 50 && frames == 0; ++i) QTest::qWait(20);
  EXPECT_GT(frames, 0);
  EXPECT_EQ(viewer->lastGlErrors(), 0u);
  EXPECT_GT(count(viewer->grabFramebuffer(), viewer->style()).blue, 50);
  viewer->setParent(nullptr);  // the fixture deletes it
}

TEST_F(ViewerTest, WireframeDrawsDarkEdgesAndPolygonsBlend) {
  const int id = addSurface("hemisphere_disk.obj");
  viewer->viewAll();
  const QImage plain = viewer->snapshot(kW, kH);
  store.get<studio::SurfaceObject>(id)->wireframe = true;
  store.notifyChanged(id);
  const QImage wire = viewer->snapshot(kW, kH);
  save(wire, "wireframe");
  // Edge pixels are the dark wire colour where the plain surface was lit.
  int darkened = 0, brightened = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int d = qGreen(plain.pixel(x, y)) - qGreen(wire.pixel(x, y));
      darkened += d > 40;
      brightened += d < -40;
    }
  EXPECT_GT(darkened, 2000);  // 828 faces' edges, one pixel wide
  EXPECT_EQ(brightened, 0);

  // A translucent red square in front of the surface centre tints it (blended, not opaque).
  store.get<studio::SurfaceObject>(id)->wireframe = false;
  const studio::PickResult r = viewer->pick(QPoint(kW / 2, kH / 2));
  ASSERT_TRUE(r.hit());
  const QVector3D rq = viewer->camera().right(), uq = viewer->camera().up();
  const Eigen::Vector3d right(rq.x(), rq.y(), rq.z()), up(uq.x(), uq.y(), uq.z());
  studio::Overlay overlay;
  const Eigen::Vector3d c = r.worldPoint - 0.05 * Eigen::Vector3d(viewer->camera().viewDirection().x(),
                                                                  viewer->camera().viewDirection().y(),
                                                                  viewer->camera().viewDirection().z());
  overlay.polygons.push_back({{c - 0.2 * right - 0.2 * up, c + 0.2 * right - 0.2 * up, c + 0.2 * right + 0.2 * up,
                               c - 0.2 * right + 0.2 * up},
                              {1.f, 0.f, 0.f, 0.5f}});
  store.get(id)->overlays["test/square"] = overlay;
  store.notifyChanged(id);
  const QRgb before = plain.pixel(kW / 2, kH / 2), after = viewer->snapshot(kW, kH).pixel(kW / 2, kH / 2);
  EXPECT_NEAR(qRed(after), (qRed(before) + 255) / 2, 6) << std::hex << before << " " << after;
  EXPECT_NEAR(qGreen(after), qGreen(before) / 2, 6);
}

TEST_F(ViewerTest, PickCanBeLimitedToSurfacesThroughAModel) {
  const int sid = addSurface("hemisphere_disk.obj");
  const int mid = addModel(std::string(ZOME_VIEWER_TEST_DATA) + "/hemisphere_small.zome.json");
  viewer->viewAll();
  // The model was grown on this surface at its scale: it lies over the surface around the centre.
  bool modelInFront = false;
  for (int dx = -40; dx <= 40 && !modelInFront; dx += 4) {
    const studio::PickResult any = viewer->pick(QPoint(kW / 2 + dx, kH / 2), studio::PickKind::SurfaceVertex);
    modelInFront = any.objectId == mid;
    if (modelInFront) {
      const studio::PickResult surface =
          viewer->pick(QPoint(kW / 2 + dx, kH / 2), studio::PickKind::SurfaceVertex, DATA_SURFACE);
      EXPECT_EQ(surface.objectId, sid);
      EXPECT_EQ(surface.kind, studio::PickKind::SurfaceVertex);
      const studio::PickResult model =
          viewer->pick(QPoint(kW / 2 + dx, kH / 2), studio::PickKind::SurfaceVertex, DATA_ZOME_MODEL);
      EXPECT_EQ(model.objectId, mid);
    }
  }
  EXPECT_TRUE(modelInFront);
}
