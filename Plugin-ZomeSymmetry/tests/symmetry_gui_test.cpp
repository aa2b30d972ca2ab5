// Plugin-ZomeSymmetry in Zome Studio's window under Xvfb (tests/CMakeLists.txt: studio.symmetry.gui),
// driven like a user: the aligned Zome plane a symmetric model is grown in (its overlay's content
// and its pixels), and the "symmetryMove" drag mode (QTest mouse events on the viewer) that moves
// the plane along its normal and turns it about its in-plane axes, each step through setPlane.
#include <cmath>
#include <memory>

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QPushButton>
#include <QTest>
#include <QToolBox>
#include <Eigen/Geometry>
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
#include "zome/io/palette.hpp"
#include "zome/lattice.hpp"
#include "zome/symmetry.hpp"
#include "tests/studio/gui/window_fixture.hpp"

namespace {

using namespace window_test;

// A Zome colour shaded or not: compare directions in RGB (greys never match).
bool nearColor(QRgb p, zome::io::Rgb c, double maxDegrees = 12) {
  const double a[3] = {double(qRed(p)), double(qGreen(p)), double(qBlue(p))};
  const double b[3] = {double(c.r), double(c.g), double(c.b)};
  double dot = 0, na = 0, nb = 0;
  for (int i = 0; i < 3; ++i) dot += a[i] * b[i], na += a[i] * a[i], nb += b[i] * b[i];
  if (na < 400 || nb == 0) return false;
  if (std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]}) < 70) return false;
  return std::acos(std::min(1.0, dot / std::sqrt(na * nb))) * 180 / M_PI < maxDegrees;
}

struct PlaneJson {
  Eigen::Vector3d point, normal;
};
PlaneJson plane(int surfaceId) {
  const nlohmann::json j = nlohmann::json::parse(call<QString>("zomesymmetry", "plane", Q_ARG(int, surfaceId)).toStdString());
  EXPECT_TRUE(j["point"].is_array());
  if (!j["point"].is_array()) return {};
  const auto v = [](const nlohmann::json& a) {
    return Eigen::Vector3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  };
  return {v(j["point"]), v(j["normal"])};
}

// A left-button drag in the viewer from `from` by `by` pixels with `mods` held: press, one move
// (with the left button down, which QTest::mouseMove cannot say), release.
void drag(QPoint from, QPoint by, Qt::KeyboardModifiers mods) {
  QTest::mousePress(viewer(), Qt::LeftButton, mods, from);
  QMouseEvent move(QEvent::MouseMove, from + by, viewer()->mapToGlobal(from + by), Qt::NoButton, Qt::LeftButton, mods);
  QApplication::sendEvent(viewer(), &move);
  QTest::mouseRelease(viewer(), Qt::LeftButton, mods, from + by);
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
}

int surfaceId = -1;
int openHemisphere() {
  if (surfaceId < 0) {
    surfaceId = host().window()->openFile(ZOME_MESHES "/hemisphere_disk.obj");
    viewer()->setView(studio::GLViewer::ViewPreset::Front);  // along -z onto the pole
  }
  return surfaceId;
}

}  // namespace

TEST(SymmetryWindow, TheGrownModelShowsTheAlignedZomePlaneInStrutColours) {
  REQUIRE_DISPLAY();
  const int s = openHemisphere();
  ASSERT_GT(s, 0);
  const double r = call<double>("zomesymmetry", "fitPlane", Q_ARG(int, s));
  ASSERT_GE(r, 0);
  ASSERT_TRUE(call<bool>("zomesymmetry", "setEnabled", Q_ARG(int, s), Q_ARG(bool, true)));
  ASSERT_TRUE(call<bool>("zomerationalize", "setFaces", Q_ARG(int, 40)));
  const int m = call<int>("zomerationalize", "grow", Q_ARG(int, s));
  ASSERT_GT(m, s);
  ASSERT_TRUE(call<bool>("zomesymmetry", "setEnabled", Q_ARG(int, s), Q_ARG(bool, false)));
  studio::ZomeModelObject* model = PluginFunctions::zomeModel(m);
  ASSERT_NE(model, nullptr);
  const PlaneJson sigma = plane(s);

  // The overlay: the 12 in-plane slot directions of the aligned type-1 plane, from the first node
  // (on Σ), in Σ, in both senses, 4 per strut colour, each as long as a long strut.
  ASSERT_TRUE(model->overlays.count("symmetry/zomeplane"));
  const studio::Overlay& o = model->overlays.at("symmetry/zomeplane");
  ASSERT_EQ(o.segments.size(), 12u);
  const zome::Transform& t = model->model.transform;
  const Eigen::Vector3d origin = t.apply(zome::GVec3{});
  EXPECT_NEAR(sigma.normal.dot(origin - sigma.point), 0, 1e-9) << "the lattice origin lies on Σ";
  const double longest = t.scale * zome::Lattice::instance().strutLength({0, 2});
  int colours[3] = {0, 0, 0};
  for (const studio::Overlay::Segment& seg : o.segments) {
    EXPECT_NEAR((seg.from - origin).norm(), 0, 1e-12);
    const Eigen::Vector3d d = seg.to - seg.from;
    EXPECT_NEAR(sigma.normal.dot(d) / d.norm(), 0, 1e-9) << "in Σ";
    bool opposite = false;
    for (const studio::Overlay::Segment& other : o.segments)
      opposite = opposite || ((other.to - other.from).normalized() + d.normalized()).norm() < 1e-9;
    EXPECT_TRUE(opposite) << "both senses of each axis";
    for (int c = 0; c < 3; ++c) {
      const zome::io::Rgb z = zome::io::strutColor(zome::Color(c));
      if (std::abs(seg.color.r - z.r / 255.f) < 1e-6 && std::abs(seg.color.g - z.g / 255.f) < 1e-6 &&
          std::abs(seg.color.b - z.b / 255.f) < 1e-6) {
        ++colours[c];
        const int firstOfColour = c == 0 ? 0 : c == 1 ? 30 : 50;  // blue 0..29, yellow 30..49, red 50..61
        EXPECT_NEAR(d.norm(), t.scale * zome::Lattice::instance().strutLength({firstOfColour, 2}), 1e-9 * longest)
            << "a long strut of its colour";
      }
    }
  }
  EXPECT_EQ(colours[0], 4) << "blue";
  EXPECT_EQ(colours[1], 4) << "yellow";
  EXPECT_EQ(colours[2], 4) << "red";

  // In the pixels: hiding the overlay takes strut-coloured pixels away around the origin.
  const QImage shown = frame();
  model->overlays["symmetry/zomeplane"].visible = false;
  PluginFunctions::objectChanged(m);
  const QImage hidden = frame();
  model->overlays["symmetry/zomeplane"].visible = true;
  PluginFunctions::objectChanged(m);
  EXPECT_EQ(frame(), shown) << "shown again, the same frame";
  const QPointF centre = project(origin);
  double reach = 0;  // the overlay's projected extent
  for (const studio::Overlay::Segment& seg : o.segments) reach = std::max(reach, QLineF(centre, project(seg.to)).length());
  int changed = 0, coloured = 0, far = 0;
  for (int y = 0; y < shown.height(); ++y)
    for (int x = 0; x < shown.width(); ++x) {
      if (shown.pixel(x, y) == hidden.pixel(x, y)) continue;
      ++changed;
      if (QLineF(QPointF(x + 0.5, y + 0.5), centre).length() > reach + 4) ++far;
      for (int c = 0; c < 3; ++c) coloured += nearColor(shown.pixel(x, y), zome::io::strutColor(zome::Color(c))) ? 1 : 0;
    }
  std::printf("[symmetry gui] Zome plane overlay: %d pixels change, %d in strut colours, %d beyond its reach "
              "(%.0f px)\n",
              changed, coloured, far, reach);
  EXPECT_GE(reach, 20) << "the overlay is more than a dot on screen";
  EXPECT_GE(coloured, 2 * reach) << "several segments show, a few pixels wide";
  EXPECT_EQ(far, 0) << "only around the first node";
}

TEST(SymmetryWindow, DragInSymmetryMoveModeMovesAndTurnsThePlaneThroughSetPlane) {
  REQUIRE_DISPLAY();
  const int s = openHemisphere();
  ASSERT_GT(s, 0);
  ASSERT_GE(call<double>("zomesymmetry", "fitPlane", Q_ARG(int, s)), 0);
  const zome::TriMesh& mesh = PluginFunctions::surface(s)->mesh;
  Eigen::AlignedBox3d box;
  for (auto v : mesh.vertices()) box.extend(Eigen::Vector3d(mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2]));
  const double diagonal = box.diagonal().norm();

  // The toolbox's button enters the mode (Picking > symmetryMove); the menu has it too.
  EXPECT_NE(host().window()->findChild<QAction*>("pickMode:symmetryMove"), nullptr);
  QPushButton* move = nullptr;
  for (QPushButton* b : host().window()->findChildren<QPushButton*>())
    if (b->text() == "Move / turn") move = b;
  ASSERT_NE(move, nullptr);
  move->click();
  EXPECT_EQ(PluginFunctions::actionMode(), studio::ActionMode::Picking);
  EXPECT_EQ(PluginFunctions::pickMode(), "symmetryMove");
  EXPECT_TRUE(move->isChecked());

  const QPointF pole = project(Eigen::Vector3d(0, 0, 1));
  const QPoint at(int(pole.x()), int(pole.y()));
  const QPointF cameraBefore = project(Eigen::Vector3d(0.5, 0.3, 0.2));
  const PlaneJson p0 = plane(s);

  // A plain drag 50 px up moves Σ by 50/500 of the diagonal along its normal.
  drag(at, {0, -50}, Qt::NoModifier);
  const PlaneJson p1 = plane(s);
  EXPECT_NEAR(p0.normal.dot(p1.point - p0.point), 0.1 * diagonal, 1e-9);
  EXPECT_NEAR((p1.point - p0.point - 0.1 * diagonal * p0.normal).norm(), 0, 1e-9) << "along the normal only";
  EXPECT_NEAR((p1.normal - p0.normal).norm(), 0, 1e-12);
  // Down again: back where it was.
  drag(at, {0, 50}, Qt::NoModifier);
  EXPECT_NEAR((plane(s).point - p0.point).norm(), 0, 1e-9);

  // Shift-drag 40 px right turns the normal by 10° about the first in-plane axis, Ctrl-drag 40 px
  // left by −10° about the second; the point stays.
  zome::SymmetryPlane sp{p0.point, p0.normal};
  const Eigen::Vector3d u = sp.inPlaneAxes().first;
  drag(at, {40, 0}, Qt::ShiftModifier);
  const PlaneJson p2 = plane(s);
  EXPECT_NEAR(angleDeg(p2.normal, p0.normal), 10, 1e-6);
  EXPECT_NEAR(p2.normal.dot(u), 0, 1e-9) << "turned about u";
  EXPECT_NEAR((p2.point - p0.point).norm(), 0, 1e-12);
  const auto [u2, w2] = zome::SymmetryPlane{p2.point, p2.normal}.inPlaneAxes();
  drag(at, {-40, 0}, Qt::ControlModifier);
  const PlaneJson p3 = plane(s);
  EXPECT_NEAR(angleDeg(p3.normal, p2.normal), 10, 1e-6);
  EXPECT_NEAR(p3.normal.dot(w2), 0, 1e-9) << "turned about the turned plane's second axis";
  EXPECT_NEAR(u2.dot(p2.normal), 0, 1e-12);

  // A drag that would take Σ off the surface (600 px down: 1.2 diagonals) is refused by setPlane:
  // the plane stays as it was at the press.
  drag(at, {0, 600}, Qt::NoModifier);
  const PlaneJson p4 = plane(s);
  EXPECT_NEAR((p4.point - p3.point).norm(), 0, 1e-12);
  EXPECT_NEAR((p4.normal - p3.normal).norm(), 0, 1e-12);

  // The camera did not move in the mode; the button leaves it.
  EXPECT_LT(QLineF(project(Eigen::Vector3d(0.5, 0.3, 0.2)), cameraBefore).length(), 1e-3);
  move->click();
  EXPECT_EQ(PluginFunctions::actionMode(), studio::ActionMode::Move);
  EXPECT_FALSE(move->isChecked());
}
