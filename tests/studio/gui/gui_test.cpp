// Zome Studio's window under Xvfb, driven like a user (tests/studio/gui/CMakeLists.txt): the host
// with its plugins, a bundled surface, the Picking menu's "seed" mode, a QTest click at the pixel
// where the camera projects a chosen ORIGINAL vertex (the expectation never uses the picking code),
// the seed marker in the frame, then Grow / Pause / Step / Resume by their keyboard shortcuts while
// another toolbox page is showing, the model in the pixels, and the window's model equal to the CLI's.
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBox>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "Host.hh"
#include "MainWindow.hh"
#include "PluginManager.hh"
#include "studio/common/ObjectStore.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
#include "studio/viewer/GLViewer.hh"
#include "window_fixture.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/palette.hpp"

namespace {

using namespace window_test;

QWidget* rationalizeTabs() { return host().window()->findChild<QTabWidget*>("rationalizeTabs"); }

QPushButton* button(const QString& text) {
  for (QPushButton* b : rationalizeTabs()->findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

// Hides the store's visible objects (what earlier tests left) for the life of a test.
struct HiddenObjects {
  explicit HiddenObjects(studio::ObjectStore& s) : store(s) {
    for (int id : store.ids())
      if (store.get(id)->visible) {
        store.get(id)->visible = false;
        store.notifyChanged(id);
        ids.push_back(id);
      }
  }
  ~HiddenObjects() {
    for (int id : ids)
      if (store.get(id)) {
        store.get(id)->visible = true;
        store.notifyChanged(id);
      }
  }
  studio::ObjectStore& store;
  std::vector<int> ids;
};

// A clean frame for one test: the other objects hidden, a fresh hemisphere opened (surface <= 0
// if it failed).
struct HemisphereAlone {
  HemisphereAlone(studio::MainWindow& window, studio::ObjectStore& store)
      : hidden(store), surface(window.openFile(ZOME_MESHES "/hemisphere_disk.obj")) {}
  const HiddenObjects hidden;
  const int surface;
};

QVector3D point(const zome::TriMesh& m, zome::TriMesh::VertexHandle v) {
  const auto p = m.point(v);
  return {float(p[0]), float(p[1]), float(p[2])};
}

// The ORIGINAL vertex to click: facing the eye (on the hemisphere seen along -z every point is
// visible), nearest the `target` pixel, with all its neighbours at least 8 pixels away on screen
// (a click there can only mean that vertex).
int vertexNear(const zome::TriMesh& m, QPointF target) {
  int best = -1;
  double bestDistance = 1e30;
  for (auto v : m.vertices()) {
    if (m.is_boundary(v) || m.normal(v)[2] < 0.5) continue;
    const QPointF p = project(point(m, v));
    bool apart = true;
    for (auto w : m.vv_range(v)) apart = apart && QLineF(p, project(point(m, w))).length() >= 8;
    const double d = QLineF(p, target).length();
    if (apart && d < bestDistance) best = v.idx(), bestDistance = d;
  }
  return best;
}

bool seedRed(QRgb p) { return qRed(p) > 180 && qGreen(p) < 110 && qBlue(p) < 110; }

// The default surface colour shaded: green above red and blue, low saturation.
bool surfaceColored(QRgb p) {
  const int r = qRed(p), g = qGreen(p), b = qBlue(p);
  return g > r + 12 && g > b + 12 && g - std::min(r, b) < 70 && g > 60;
}

// A Zome colour shaded by the head light is k·c plus a little white: compare directions in RGB.
bool nearColor(QRgb p, zome::io::Rgb c, double maxDegrees = 12) {
  const double a[3] = {double(qRed(p)), double(qGreen(p)), double(qBlue(p))};
  const double b[3] = {double(c.r), double(c.g), double(c.b)};
  double dot = 0, na = 0, nb = 0;
  for (int i = 0; i < 3; ++i) dot += a[i] * b[i], na += a[i] * a[i], nb += b[i] * b[i];
  if (na < 400 || nb == 0) return false;
  const double spread = std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]});
  if (spread < 70) return false;  // greys are never strut colours
  return std::acos(std::min(1.0, dot / std::sqrt(na * nb))) * 180 / M_PI < maxDegrees;
}

bool ballWhite(QRgb p) {
  const int lo = std::min({qRed(p), qGreen(p), qBlue(p)}), hi = std::max({qRed(p), qGreen(p), qBlue(p)});
  return lo > 185 && hi - lo < 22;
}

struct Counts {
  int seed = 0, seedElsewhere = 0, silhouette = 0, blue = 0, yellow = 0, red = 0, white = 0;
  int struts() const { return blue + yellow + red; }
};

// Pixels of `img` inside `region` (the surface's pixels of the frame before growing), the seed
// marker's red counted within 7 pixels of `seed` and elsewhere; struts and balls outside that disc.
Counts count(const QImage& img, const QImage& region, QPointF seed) {
  Counts c;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      const bool nearSeed = QLineF(QPointF(x + 0.5, y + 0.5), seed).length() <= 7;
      if (seedRed(p)) ++(nearSeed ? c.seed : c.seedElsewhere);
      if (nearSeed || !surfaceColored(region.pixel(x, y))) continue;
      ++c.silhouette;
      if (nearColor(p, zome::io::strutColor(zome::Color::Blue))) ++c.blue;
      else if (nearColor(p, zome::io::strutColor(zome::Color::Yellow))) ++c.yellow;
      else if (nearColor(p, zome::io::strutColor(zome::Color::Red))) ++c.red;
      else if (ballWhite(p)) ++c.white;
    }
  return c;
}

int modelPanels(int id) {
  auto* m = PluginFunctions::zomeModel(id);
  return m ? (int)m->model.panels.size() : -1;
}

// One try at `faces` for the life of a test; the tries before are set again after it, also when
// an assertion ends the test early.
struct OneTryAtFaces {
  explicit OneTryAtFaces(int faces) : tries(call<double>("zomerationalize", "parameter", Q_ARG(QString, "tries"))) {
    ok = call<bool>("zomerationalize", "setFaces", Q_ARG(int, faces)) &&
         call<bool>("zomerationalize", "setParameter", Q_ARG(QString, "tries"), Q_ARG(double, 1));
  }
  ~OneTryAtFaces() { call<bool>("zomerationalize", "setParameter", Q_ARG(QString, "tries"), Q_ARG(double, tries)); }
  const double tries;
  bool ok = false;
};

// The model file `zome rationalize IN -o M --quiet ARGS` writes (call through ASSERT_NO_FATAL_FAILURE).
void cliModel(const QString& input, const QStringList& args, std::string* model) {
  QTemporaryDir dir;
  const QString path = dir.filePath("cli.zome.json");
  QProcess cli;
  cli.start(ZOME_CLI, QStringList{"rationalize", input, "-o", path, "--quiet"} + args);
  ASSERT_TRUE(cli.waitForFinished(120000));
  ASSERT_EQ(cli.exitCode(), 0) << cli.readAllStandardError().toStdString();
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  *model = f.readAll().toStdString();
}

}  // namespace

TEST(StudioWindow, ToolboxesAndPickModesOfThePluginsAreInTheWindow) {
  REQUIRE_DISPLAY();
  auto* toolbox = host().window()->findChild<QToolBox*>();
  ASSERT_NE(toolbox, nullptr);
  QStringList pages;
  for (int i = 0; i < toolbox->count(); ++i) pages << toolbox->itemText(i);
  EXPECT_TRUE(pages.contains("Rationalize")) << pages.join(", ").toStdString();
  EXPECT_TRUE(pages.contains("Zome symmetry")) << pages.join(", ").toStdString();
  EXPECT_NE(rationalizeTabs(), nullptr);
  EXPECT_NE(host().window()->findChild<QAction*>("pickMode:seed"), nullptr) << "Picking > seed";
}

TEST(StudioWindow, ClickPicksTheVertexUnderThePixelThenShortcutsGrowPauseStepResume) {
  REQUIRE_DISPLAY();
  studio::MainWindow& window = *host().window();
  const int s = window.openFile(ZOME_MESHES "/hemisphere_disk.obj");  // the first object: viewAll
  ASSERT_GT(s, 0);
  viewer()->setView(studio::GLViewer::ViewPreset::Front);  // along -z onto the pole
  auto* surface = PluginFunctions::surface(s);
  ASSERT_NE(surface, nullptr);
  zome::TriMesh& mesh = surface->mesh;
  mesh.request_face_normals();
  mesh.request_vertex_normals();
  mesh.update_normals();
  const QImage before = frame();
  ASSERT_EQ(before.size(), viewer()->size());

  // Picking > seed, from the menu.
  QAction* seedMode = window.findChild<QAction*>("pickMode:seed");
  ASSERT_NE(seedMode, nullptr);
  seedMode->trigger();
  EXPECT_EQ(PluginFunctions::actionMode(), studio::ActionMode::Picking);
  EXPECT_EQ(PluginFunctions::pickMode(), "seed");
  ASSERT_NE(button("Pick seed"), nullptr);
  EXPECT_TRUE(button("Pick seed")->isChecked()) << "the toolbox follows the pick mode";

  // Two clicks, at the pixels of two chosen vertices: each becomes the seed.
  const QSize size = viewer()->size();
  int seed = -1;
  QPointF seedPixel;
  for (QPointF target : {QPointF(0.62 * size.width(), 0.40 * size.height()), QPointF(0.42 * size.width(), 0.58 * size.height())}) {
    const int v = vertexNear(mesh, target);
    ASSERT_GE(v, 0);
    const QPointF p = project(point(mesh, mesh.vertex_handle(v)));
    ASSERT_LT(QLineF(p, target).length(), 40) << "a vertex near the target pixel";
    // The first click is sent to the viewer widget, the second to the native window the GL view
    // draws in (where a person's click arrives).
    if (seed < 0) QTest::mouseClick(viewer(), Qt::LeftButton, Qt::NoModifier, QPoint(int(p.x()), int(p.y())));
    else QTest::mouseClick(viewer()->viewWindow(), Qt::LeftButton, Qt::NoModifier, QPoint(int(p.x()), int(p.y())));
    EXPECT_EQ(call<int>("zomerationalize", "seedVertex", Q_ARG(int, s)), v) << "clicked at " << p.x() << "," << p.y();
    seed = v;
    seedPixel = p;
  }
  // The marker: red under the click, nowhere else; not there before.
  const QImage marked = frame();
  const Counts m = count(marked, before, seedPixel);
  EXPECT_GE(m.seed, 60) << "the red seed marker (11 px) at the click";
  EXPECT_LE(m.seedElsewhere, 5);
  EXPECT_EQ(count(before, before, seedPixel).seed, 0);
  // A click on the background leaves the seed alone; the camera did not move in pick mode.
  QTest::mouseClick(viewer(), Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
  EXPECT_EQ(call<int>("zomerationalize", "seedVertex", Q_ARG(int, s)), seed);
  EXPECT_LT(QLineF(project(point(mesh, mesh.vertex_handle(seed))), seedPixel).length(), 0.01);

  // The shortcuts work whatever toolbox page shows: show the Symmetry page.
  auto* toolbox = window.findChild<QToolBox*>();
  for (int i = 0; i < toolbox->count(); ++i)
    if (toolbox->itemText(i) == "Zome symmetry") toolbox->setCurrentIndex(i);
  ASSERT_TRUE(call<bool>("zomerationalize", "setFaces", Q_ARG(int, 120)));

  // Ctrl+G grows (the call returns when the growth is done); a 10 ms poll inside its event loop
  // presses Ctrl+P once the growth shows its first panel, checks the pause holds, presses Ctrl+. until a
  // fill is committed, then Ctrl+R.
  QPushButton *pauseB = button("Pause"), *resumeB = button("Resume");
  ASSERT_TRUE(pauseB && resumeB);
  int stage = 0, model = -1, heldPanels = -1, stepsPressed = 0, steppedPanels = -1;
  bool pauseHeld = false, statusPaused = false;
  QElapsedTimer clock;
  QSignalSpy frames(viewer(), &studio::GLViewer::frameRendered);
  QTimer poll;
  poll.setInterval(10);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    if (stage == 0 && pauseB->isEnabled() && modelPanels(host().store().ids().back()) > 0) {
      model = host().store().ids().back();
      QTest::keyClick(&window, Qt::Key_P, Qt::ControlModifier);
      stage = 1;
      clock.start();
    } else if (stage == 1 && resumeB->isEnabled() && !pauseB->isEnabled() && clock.elapsed() > 300) {
      // The pause holds from the end of the step that was running (a fill takes milliseconds).
      heldPanels = modelPanels(model);
      for (QLabel* l : rationalizeTabs()->findChildren<QLabel*>()) statusPaused = statusPaused || l->text().startsWith("paused:");
      stage = 2;
      clock.start();
    } else if (stage == 2 && clock.elapsed() > 400) {
      pauseHeld = modelPanels(model) == heldPanels;
      stage = 3;
    } else if (stage == 3 && stepsPressed < 20) {
      if (modelPanels(model) > heldPanels) {
        steppedPanels = modelPanels(model);
        QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier);
        stage = 4;
      } else if (clock.elapsed() > 200 * stepsPressed) {
        QTest::keyClick(&window, Qt::Key_Period, Qt::ControlModifier);
        ++stepsPressed;
      }
    } else if (stage == 3) {
      QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier);  // give up stepping; let it end
      stage = 5;
    }
  });
  poll.start();
  QTest::keyClick(&window, Qt::Key_G, Qt::ControlModifier);
  poll.stop();
  ASSERT_GE(stage, 1) << "Ctrl+G started a live growth (Pause enabled while it ran)";
  EXPECT_TRUE(statusPaused) << "Ctrl+P paused it: the status says so";
  EXPECT_TRUE(pauseHeld) << "no panel was committed while paused";
  EXPECT_EQ(stage, 4) << "Ctrl+. let a fill through while paused (" << stepsPressed << " presses)";
  EXPECT_GT(steppedPanels, heldPanels);
  ASSERT_GT(model, s);
  EXPECT_FALSE(pauseB->isEnabled()) << "the growth ended";
  std::printf("[gui] seed %d at (%.1f, %.1f); paused at %d panels, %d Step presses -> %d panels\n", seed,
              seedPixel.x(), seedPixel.y(), heldPanels, stepsPressed, steppedPanels);

  // The model in the pixels: strut colours and white balls over the surface, none before.
  const QImage grown = frame();
  const Counts b = count(before, before, seedPixel), a = count(grown, before, seedPixel);
  const zome::ZomeModel& result = PluginFunctions::zomeModel(model)->model;
  double strutPixels = 0;  // the struts' projected lengths: each strut is at least a pixel wide
  for (const zome::io::ModelStrut& st : zome::io::modelStruts(result)) {
    const Eigen::Vector3d p = result.transform.apply(result.nodes[st.from]), q = result.transform.apply(result.nodes[st.to]);
    strutPixels += QLineF(project(QVector3D(p.x(), p.y(), p.z())), project(QVector3D(q.x(), q.y(), q.z()))).length();
  }
  std::printf("[gui] silhouette %d px; before: struts %d, white %d; after: blue %d, yellow %d, red %d, white %d; "
              "projected strut length %.0f px\n",
              b.silhouette, b.struts(), b.white, a.blue, a.yellow, a.red, a.white, strutPixels);
  EXPECT_LE(b.struts() + b.white, b.silhouette / 1000) << "the bare surface has no Zome colours";
  // A strut's two ends lie under its balls, and the nearer struts hide some behind them: 0.52 of
  // the length showed on the model of 2026-12-24, 0.42 on the one grown since the triangle merge
  // (another count, so another b0 after the faces correction).
  EXPECT_GE(a.struts(), 0.35 * strutPixels) << "at least a third of the struts' length shows, a pixel wide";
  EXPECT_GE(a.white, 10 * (int)result.nodes.size()) << "a ball is a few pixels across";
  EXPECT_GE(a.struts() + a.white, b.silhouette / 20) << "the model covers part of the surface";

  // ZOME_WRITE_DOCS_IMAGES=1: the whole window (docs/images/studio_window.png), the Rationalize
  // toolbox showing the figures of this growth.
  if (qgetenv("ZOME_WRITE_DOCS_IMAGES") == "1") {
    for (int i = 0; i < toolbox->count(); ++i)
      if (toolbox->itemText(i) == "Rationalize") toolbox->setCurrentIndex(i);
    qobject_cast<QTabWidget*>(rationalizeTabs())->setCurrentIndex(0);
    QTest::qWait(200);
    EXPECT_TRUE(windowImage(window).save(ZOME_SOURCE_DIR "/docs/images/studio_window.png"));
  }

  // The window's paused, stepped and resumed model equals the CLI's for the same seed and faces.
  std::string cli;
  ASSERT_NO_FATAL_FAILURE(
      cliModel(ZOME_MESHES "/hemisphere_disk.obj", {"--faces", "120", "--seed-vertex", QString::number(seed)}, &cli));
  EXPECT_EQ(call<QString>("zomerationalize", "modelJson", Q_ARG(int, model)).toStdString(), cli);
  const QString report = call<QString>("zomerationalize", "report", Q_ARG(int, model));
  EXPECT_TRUE(report.contains(QString("\"seedVertex\": %1").arg(seed))) << "grown from the clicked seed";

  // The live view's refresh rate, counted from the first panel to the end of a growth long
  // enough to hold several frames: 400 faces, about a second here. (The growth above lasts
  // about 0.1 s after its resume since the projections got faster, too short to count over; its
  // 120 faces keep the picture above clear enough for the strut-pixel check.)
  ASSERT_TRUE(call<bool>("zomerationalize", "setFaces", Q_ARG(int, 400)));
  const int before400 = host().store().ids().back();
  QElapsedTimer sinceFirstPanel;
  QTimer watch;
  watch.setInterval(5);
  QObject::connect(&watch, &QTimer::timeout, [&] {
    const int id = host().store().ids().back();
    if (!sinceFirstPanel.isValid() && id != before400 && modelPanels(id) > 0) {
      frames.clear();
      sinceFirstPanel.start();
    }
  });
  watch.start();
  QTest::keyClick(&window, Qt::Key_G, Qt::ControlModifier);
  watch.stop();
  ASSERT_TRUE(sinceFirstPanel.isValid()) << "the 400-face growth showed a panel while it ran";
  const double grewMs = (double)sinceFirstPanel.elapsed();
  const int grewFrames = (int)frames.count();
  std::printf("[gui] 400 faces: %d frames in %.0f ms after the first panel\n", grewFrames, grewMs);
  EXPECT_GT(grewMs, 300) << "too short a growth to measure the refresh rate";
  EXPECT_GE(grewFrames, 3) << "too few frames to measure the refresh rate";
  EXPECT_GE(grewFrames * 1000.0 / std::max(grewMs, 1.0), 10.0) << "the live view refreshes >= 10 Hz";
}

// The View menu reaches the viewer: the standard views (View > Standard views, Ctrl+1 .. Ctrl+6)
// turn the camera, and View > Wireframe (Ctrl+Shift+W) draws the surfaces' edges into the frame.
TEST(StudioWindow, ViewMenuTurnsTheCameraAndTogglesTheWireframe) {
  REQUIRE_DISPLAY();
  studio::MainWindow& window = *host().window();
  studio::ObjectStore& store = host().store();
  const HemisphereAlone scene(window, store);
  const int s = scene.surface;
  ASSERT_GT(s, 0);

  QAction* top = window.findChild<QAction*>("view:top");
  ASSERT_NE(top, nullptr);
  top->trigger();
  EXPECT_LT((viewer()->camera().viewDirection() - QVector3D(0, -1, 0)).length(), 1e-5f) << "top looks down";
  QTest::keyClick(&window, Qt::Key_6, Qt::ControlModifier);  // bottom
  EXPECT_LT((viewer()->camera().viewDirection() - QVector3D(0, 1, 0)).length(), 1e-5f) << "Ctrl+6: bottom";
  QTest::keyClick(&window, Qt::Key_3, Qt::ControlModifier);  // left
  EXPECT_LT((viewer()->camera().viewDirection() - QVector3D(1, 0, 0)).length(), 1e-5f) << "Ctrl+3: left";
  // The shortcuts also work while the GL view's own native window has the keyboard.
  QTest::keyClick(viewer()->viewWindow(), Qt::Key_5, Qt::ControlModifier);  // top
  EXPECT_LT((viewer()->camera().viewDirection() - QVector3D(0, -1, 0)).length(), 1e-5f) << "Ctrl+5 in the view: top";
  QTest::keyClick(&window, Qt::Key_1, Qt::ControlModifier);  // front: along -z onto the pole
  EXPECT_LT((viewer()->camera().viewDirection() - QVector3D(0, 0, -1)).length(), 1e-5f) << "Ctrl+1: front";

  const QImage shaded = frame();
  ASSERT_NE(window.findChild<QAction*>("view:wireframe"), nullptr);
  QTest::keyClick(&window, Qt::Key_W, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_TRUE(PluginFunctions::surface(s)->wireframe);
  const QImage wired = frame();
  QTest::keyClick(&window, Qt::Key_W, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_FALSE(PluginFunctions::surface(s)->wireframe);
  const QImage back = frame();
  // The dark edges over the lit surface: many pixels darker with the wireframe, none without.
  int darkened = 0, darkenedBack = 0;
  for (int y = 0; y < shaded.height(); ++y)
    for (int x = 0; x < shaded.width(); ++x) {
      const int g = qGreen(shaded.pixel(x, y));
      darkened += g - qGreen(wired.pixel(x, y)) > 40;
      darkenedBack += g - qGreen(back.pixel(x, y)) > 40;
    }
  EXPECT_GT(darkened, 1000);
  EXPECT_EQ(darkenedBack, 0);

  store.remove(s);
}

// The Debugger tab inside the window, clicked like a user: its history has one row per fill of the
// trace, the search tree of a clicked fill has one row per candidate, filtered group and cut group
// of that fill's record, each candidate's row says what the record says, and a click on a
// candidate that overlapped a panel ghosts it (and the panel it hit) in the view.
TEST(StudioWindow, DebuggerRowsAreTheTraceAndAClickedCandidateIsGhostedInTheView) {
  REQUIRE_DISPLAY();
  studio::MainWindow& window = *host().window();
  studio::ObjectStore& store = host().store();
  const HemisphereAlone scene(window, store);
  const int s = scene.surface;
  ASSERT_GT(s, 0);
  const OneTryAtFaces options(60);
  ASSERT_TRUE(options.ok);
  ASSERT_TRUE(call<bool>("zomerationalize", "setTrace", Q_ARG(bool, true)));
  const int m = call<int>("zomerationalize", "grow", Q_ARG(int, s));
  call<bool>("zomerationalize", "setTrace", Q_ARG(bool, false));
  ASSERT_GT(m, s);
  ASSERT_EQ(call<int>("zomerationalize", "debugModel"), m);

  // The Rationalize page, its Debugger tab.
  auto* toolbox = window.findChild<QToolBox*>();
  for (int i = 0; i < toolbox->count(); ++i)
    if (toolbox->itemText(i) == "Rationalize") toolbox->setCurrentIndex(i);
  auto* tabs = qobject_cast<QTabWidget*>(rationalizeTabs());
  for (int i = 0; i < tabs->count(); ++i)
    if (tabs->tabText(i) == "Debugger") tabs->setCurrentIndex(i);
  auto* history = window.findChild<QListWidget*>("debuggerHistory");
  auto* tree = window.findChild<QTreeWidget*>("debuggerSearchTree");
  ASSERT_TRUE(history && tree);
  QTest::qWait(50);
  ASSERT_TRUE(history->isVisible() && tree->isVisible());

  // The trace's fills, and the first one with a candidate pruned as an overlap with a panel.
  std::vector<nlohmann::json> fills;
  for (int k = 0;; ++k) {
    const QString text = call<QString>("zomerationalize", "fillTrace", Q_ARG(int, m), Q_ARG(int, k));
    if (text.isEmpty()) break;
    fills.push_back(nlohmann::json::parse(text.toStdString()));
  }
  ASSERT_GE(fills.size(), 5u);
  EXPECT_EQ(history->count(), int(fills.size())) << "one history row per fill";
  int k = -1;
  nlohmann::json picked;
  for (size_t i = 0; i < fills.size() && k < 0; ++i)
    for (const nlohmann::json& c : fills[i]["candidates"])
      if (c["reason"] == "overlap" && c["collidedWith"].is_object() && c["collidedWith"].value("kind", "") == "panel") {
        k = int(i);
        picked = c;
        break;
      }
  ASSERT_GE(k, 0) << "some fill's search met a panel it would overlap";

  // Click fill k's history row: the tree shows that fill.
  QListWidgetItem* row = history->item(k);
  history->scrollToItem(row);
  QTest::mouseClick(history->viewport(), Qt::LeftButton, Qt::NoModifier, history->visualItemRect(row).center());
  ASSERT_EQ(history->currentRow(), k);
  const nlohmann::json& fill = fills[size_t(k)];
  size_t groups = fill.value("filtered", nlohmann::json::array()).size();
  for (auto c = fill["cuts"].begin(); c != fill["cuts"].end(); ++c) groups += c.value().get<long>() > 0;
  int rows = 0;
  std::map<long, QTreeWidgetItem*> byId;
  for (QTreeWidgetItemIterator it(tree); *it; ++it, ++rows) {
    bool isNumber = false;
    const long id = (*it)->text(0).toLong(&isNumber);
    if (isNumber) byId[id] = *it;
  }
  EXPECT_EQ(rows, int(fill["candidates"].size() + groups)) << "a row per candidate and per counted group";
  ASSERT_EQ(byId.size(), fill["candidates"].size());
  for (const nlohmann::json& c : fill["candidates"]) {
    QTreeWidgetItem* item = byId[c["id"].get<long>()];
    ASSERT_NE(item, nullptr);
    EXPECT_EQ(item->text(1).toInt(), c["depth"].get<int>());
    EXPECT_EQ(item->text(5).toStdString(), c["reason"].get<std::string>());
    const long parent = c["parent"].get<long>();
    if (parent >= 0 && byId.count(parent)) {
      EXPECT_EQ(item->parent(), byId[parent]) << "under its parent";
    }
  }

  // Click the picked candidate's row: its ghost and the panel it hit, in the view.
  viewer()->setView(studio::GLViewer::ViewPreset::Front);  // the first fills lie around the pole
  QTreeWidgetItem* item = byId[picked["id"].get<long>()];
  for (QTreeWidgetItem* p = item->parent(); p; p = p->parent()) p->setExpanded(true);
  tree->scrollToItem(item);
  // A deep row can be wider than the viewport: click the middle of the part that shows.
  const QRect rowRect = tree->visualItemRect(item);
  const int clickX = (rowRect.left() + std::min(rowRect.right(), tree->viewport()->width() - 1)) / 2;
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(clickX, rowRect.center().y()));
  EXPECT_TRUE(item->isSelected());
  EXPECT_FALSE(item->text(6).isEmpty()) << "the row names what it collided with";
  auto* model = PluginFunctions::zomeModel(m);
  ASSERT_NE(model, nullptr);
  auto ghost = model->overlays.find("rationalize/ghost");
  ASSERT_NE(ghost, model->overlays.end());
  ASSERT_GE(ghost->second.polygons.size(), 2u) << "the candidate and the panel it hit";
  EXPECT_EQ(ghost->second.polygons[0].corners.size(), picked["corners"].size());
  const QImage shown = frame();
  ghost->second.visible = false;
  store.notifyChanged(m);
  const QImage without = frame();
  int changed = 0;
  for (int y = 0; y < shown.height(); ++y)
    for (int x = 0; x < shown.width(); ++x) {
      const QRgb a = shown.pixel(x, y), b = without.pixel(x, y);
      changed += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b)) > 60;
    }
  EXPECT_GT(changed, 300) << "the ghost shows in the frame";
  // The script slot does what the clicks did, and refuses what is not there.
  const QString again = call<QString>("zomerationalize", "inspectCandidate", Q_ARG(int, k), Q_ARG(int, picked["id"].get<int>()));
  EXPECT_EQ(nlohmann::json::parse(again.toStdString()), picked);
  EXPECT_TRUE(call<QString>("zomerationalize", "inspectCandidate", Q_ARG(int, 100000), Q_ARG(int, 0)).isEmpty());
  EXPECT_TRUE(call<QString>("zomerationalize", "inspectCandidate", Q_ARG(int, k), Q_ARG(int, -5)).isEmpty());
  std::printf("[gui] debugger: %zu fills; fill %d: %d rows, candidate %ld (overlap) ghosted over %d pixels\n",
              fills.size(), k, rows, picked["id"].get<long>(), changed);

  store.remove(m);
  store.remove(s);
}

// With a target face count, a model whose count misses it by more than facesTolerance (10 %) is
// grown again at a corrected b0, live in the same model object, and the closest count is kept,
// as `zome rationalize` does (docs/engine.md, "Panel count"): the hemisphere at 220 faces, one try,
// gives 265 (+20 %) with the law's b0.
TEST(StudioWindow, AMissedFaceCountIsGrownAgainLiveInTheSameModel) {
  REQUIRE_DISPLAY();
  studio::MainWindow& window = *host().window();
  studio::ObjectStore& store = host().store();
  const HemisphereAlone scene(window, store);
  const int s = scene.surface;
  ASSERT_GT(s, 0);
  const OneTryAtFaces options(220);
  ASSERT_TRUE(options.ok);
  // While it grows: the newest object's panel count; a fall to less than half of the most it had
  // is the second growth starting over in the same object.
  int model = -1, most = 0;
  bool restarted = false;
  QTimer poll;
  poll.setInterval(10);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    const int id = store.ids().back();
    if (id <= s) return;
    model = id;
    const int n = modelPanels(id);
    if (n > most) most = n;
    else if (most > 100 && n < most / 2) restarted = true;
  });
  poll.start();
  const int m = call<int>("zomerationalize", "grow", Q_ARG(int, s));
  poll.stop();
  ASSERT_GT(m, s);
  EXPECT_EQ(model, m) << "the second growth was shown in the same model object";
  const nlohmann::json report =
      nlohmann::json::parse(call<QString>("zomerationalize", "report", Q_ARG(int, m)).toStdString());
  ASSERT_TRUE(report.contains("facesCorrection")) << report["faces"] << " faces: within 10 % of 220, choose another N";
  const nlohmann::json& c = report["facesCorrection"];
  EXPECT_TRUE(restarted) << "the second growth shown live: the count fell from " << most;
  EXPECT_EQ(modelPanels(m), report["faces"].get<int>());
  const std::vector<std::string> ordinals = {"first", "second", "third"};
  const auto kept = std::find(ordinals.begin(), ordinals.end(), c["kept"].get<std::string>());
  ASSERT_NE(kept, ordinals.end());
  ASSERT_LT(size_t(kept - ordinals.begin()), c["growths"].size());
  EXPECT_EQ(report["faces"], c["growths"][kept - ordinals.begin()]["faces"]);
  // The figures line gives every count.
  QString counts = QString("%1 faces of 220 at first").arg(c["firstFaces"].get<int>());
  for (size_t k = 1; k < c["growths"].size(); ++k)
    counts += QString(".*: %1 faces").arg(c["growths"][k]["faces"].get<int>());
  const QRegularExpression told(counts);
  bool said = false;
  for (QLabel* l : rationalizeTabs()->findChildren<QLabel*>()) said = said || told.match(l->text()).hasMatch();
  EXPECT_TRUE(said) << "the figures line tells of every growth: " << counts.toStdString();
  std::printf("[gui] faces correction: %d then %d faces (%zu growths, kept the %s), shown live: %s\n",
              c["firstFaces"].get<int>(), c["faces"].get<int>(), c["growths"].size(),
              c["kept"].get<std::string>().c_str(), restarted ? "yes" : "no");

  // The CLI grows the same model from the same options.
  std::string cli;
  ASSERT_NO_FATAL_FAILURE(cliModel(ZOME_MESHES "/hemisphere_disk.obj", {"--faces", "220", "--tries", "1"}, &cli));
  EXPECT_EQ(call<QString>("zomerationalize", "modelJson", Q_ARG(int, m)).toStdString(), cli);

  store.remove(m);
  store.remove(s);
}
