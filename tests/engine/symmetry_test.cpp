// Symmetry mode (docs/symmetry.md): which Zome planes are mirrors of the system (exact), the plane
// fit and its residual, and end to end: the symmetric shared surfaces give valid, exactly
// mirror-symmetric models; an asymmetric surface, a plane that misses the surface and plane types
// 2 and 3 are refused with a clear message.
#include <set>
#include <string>
#include <unordered_set>

#include <gtest/gtest.h>

#include "model_checks.hpp"
#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/lattice.hpp"
#include "zome/mesh_io.hpp"
#include "zome/planes.hpp"
#include "zome/rationalize.hpp"
#include "zome/session.hpp"
#include "zome/surface.hpp"
#include "zome/symmetry.hpp"
#include "test_meshes.hpp"

using namespace zome;
using test::readDisk;

namespace {


// The message of the exception of type E that f throws ("" if it throws none or another type).
template <class E>
std::string thrown(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (...) {
  }
  return "";
}

}  // namespace

TEST(SymmetryLattice, TheLatticeMirrorMapsSlotsAndStrutsOntoThemselves) {
  const Lattice& L = Lattice::instance();
  std::unordered_set<GVec3> struts;
  for (int s = 0; s < kNumStruts; ++s) struts.insert(L.strutVector(Strut::fromId(s)));
  for (int s = 0; s < kNumStruts; ++s) {
    const GVec3 v = L.strutVector(Strut::fromId(s));
    ASSERT_TRUE(struts.count(mirrored(v))) << "strut " << s;
    const auto m = L.strutFor(mirrored(v));
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->length, s % kNumLengths);                                      // same length
    EXPECT_EQ(L.direction(m->direction).color, L.direction(s / kNumLengths).color);  // same colour
  }
  // x = 0 is the type-1 plane normal to the blue axis (1, 0, 0), with 12 in-plane slots.
  const int p = PlaneSet::instance().planeOfNormal(GVec3{{1, 0}, {0, 0}, {0, 0}});
  ASSERT_GE(p, 0);
  EXPECT_EQ(PlaneSet::instance().plane(p).type, 1);
  int inPlane = 0;
  for (const Direction& d : L.directions()) inPlane += onMirror(d.vector0);
  EXPECT_EQ(inPlane, 12);
}

TEST(SymmetryLattice, OnlyTypeOnePlanesAreMirrorsOfTheSystem) {
  // Decided exactly for every one of the 121 planes: the 15 type-1 planes (normal along a blue,
  // 2-fold axis) are mirrors, no plane of another type is.
  std::array<int, 6> mirrors{}, total{};
  for (const Plane& p : PlaneSet::instance().planes()) {
    ++total[p.type - 1];
    mirrors[p.type - 1] += reflectionPreservesSlots(p.normal);
  }
  EXPECT_EQ(mirrors[0], 15);
  EXPECT_EQ(total[0], 15);
  for (int t = 1; t < 6; ++t) EXPECT_EQ(mirrors[t], 0) << "type " << t + 1;
  EXPECT_EQ(mirrorPlaneTypeProblem(1), "");
  for (int t : {2, 3}) {
    const std::string why = mirrorPlaneTypeProblem(t);
    EXPECT_NE(why.find("no symmetry of the Zome system"), std::string::npos) << why;
    EXPECT_EQ(why.find('\n'), std::string::npos);
  }
}

TEST(SymmetryLattice, AlignedRotationMapsTheLatticeMirrorOntoThePlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double a : {0.0, 0.4, 2.0}) {
    const Eigen::Matrix3d R = mirrorAlignedRotation(n, a);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1, 1e-12);
    EXPECT_NEAR((R.col(0) - n).norm(), 0, 1e-12);
    // The world image of a mirrored lattice point is the reflection across Σ of its image.
    Transform t;
    t.rotation = R;
    t.translation = {1, 2, 3};
    t.scale = 0.1;
    const SymmetryPlane plane{t.translation, n};
    const GVec3 p{{3, 1}, {-2, 5}, {7, -1}};
    EXPECT_NEAR((t.apply(mirrored(p)) - plane.reflect(t.apply(p))).norm(), 0, 1e-12);
  }
}

TEST(SymmetryLattice, MirrorPlaneDirectionsAreTheTwelveInPlaneSlotsOfTheAlignedPlane) {
  // What the studio draws as the aligned Zome plane: 2 blue, 2 yellow and 2 red axes in x = 0.
  const Lattice& L = Lattice::instance();
  const std::vector<int>& dirs = mirrorPlaneDirections();
  ASSERT_EQ(dirs.size(), 12u);
  int perColour[3] = {0, 0, 0};
  const std::set<int> set(dirs.begin(), dirs.end());
  for (int d : dirs) {
    EXPECT_TRUE(L.direction(d).vector0.x.isZero()) << d;
    EXPECT_TRUE(set.count(L.direction(d).opposite)) << "both senses of an axis";
    ++perColour[(int)L.direction(d).color];
  }
  EXPECT_EQ(perColour[0], 4);
  EXPECT_EQ(perColour[1], 4);
  EXPECT_EQ(perColour[2], 4);
  int others = 0;
  for (const Direction& d : L.directions()) others += d.vector0.x.isZero() ? 0 : 1;
  EXPECT_EQ(others, kNumDirections - 12) << "every in-plane slot is listed";
  // Through the aligned rotation they lie in Σ.
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, 0.9, -0.4).normalized();
  const Eigen::Matrix3d R = mirrorAlignedRotation(n, 0.7);
  for (int d : dirs) EXPECT_NEAR(n.dot(R * L.direction(d).unit), 0, 1e-12);
}

TEST(SymmetryPlaneMotion, TranslatesAlongTheNormalAndTurnsAboutAnInPlaneAxis) {
  const SymmetryPlane p{{1, 2, 3}, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()};
  const auto [u, w] = p.inPlaneAxes();
  EXPECT_NEAR(u.norm(), 1, 1e-12);
  EXPECT_NEAR(u.dot(p.normal), 0, 1e-12);
  EXPECT_NEAR((u.cross(w) - p.normal).norm(), 0, 1e-12);
  const SymmetryPlane t = p.translated(0.25);
  EXPECT_NEAR(p.signedDistance(t.point), 0.25, 1e-12);
  EXPECT_EQ(t.normal, p.normal);
  const SymmetryPlane r = p.turned(u, 0.1);
  EXPECT_EQ(r.point, p.point);
  EXPECT_NEAR(std::acos(r.normal.dot(p.normal)), 0.1, 1e-9);
  EXPECT_NEAR(r.normal.dot(u), 0, 1e-12) << "the axis stays in the plane";
  EXPECT_NEAR((r.turned(u, -0.1).normal - p.normal).norm(), 0, 1e-12);
}

TEST(SymmetryFitTest, FindsTheMirrorPlaneOfASymmetricSurfaceAndMeasuresAnAsymmetricOne) {
  const TriMesh hemi = readDisk("hemisphere_disk.obj");
  Surface s(hemi);
  const SymmetryFit fit = fitSymmetryPlane(hemi, s);
  EXPECT_LT(fit.residual, 0.002);
  // A hemisphere has many mirror planes, all through its axis: the fitted one contains the pole.
  const PlaneSection section = planeSection(hemi, fit.plane);
  EXPECT_GT(section.length(), 0);

  const TriMesh bunny = readDisk("bunny_head_disk.obj");
  Surface sb(bunny);
  EXPECT_GT(fitSymmetryPlane(bunny, sb).residual, 0.02);
}

TEST(SymmetryMirror, MergesAHalfModelAlongTheChainWithReversedPanels) {
  // Half: a triangle and a quad beside the mirror plane sharing the chain 0-1 (x = 0).
  const Lattice& L = Lattice::instance();
  const GVec3 o{};
  GVec3 up, side;
  for (const Direction& d : L.directions()) {
    if (d.color == Color::Blue && onMirror(d.vector0) && up.isZero()) up = d.vector0;
  }
  ASSERT_FALSE(up.isZero());
  ZomeModel half;
  half.nodes = {o, up};
  // Any triangle of P on the strut o → up with its third corner at x > 0.
  for (const Placement& pl : PanelTable::instance().placements(*L.strutFor(up))) {
    if (pl.corners == 3 && mirrorSide(pl.offset[2]) > 0) {
      side = pl.offset[2];
      break;
    }
  }
  ASSERT_FALSE(side.isZero());
  half.nodes.push_back(side);
  half.panels = {{0, 1, 2}};
  const ZomeModel full = mirrorHalfModel(half);
  EXPECT_EQ(full.nodes.size(), 4u);
  ASSERT_EQ(full.panels.size(), 2u);
  EXPECT_EQ(full.panels[1], (std::vector<int>{3, 1, 0}));
  EXPECT_TRUE(nodeSetIsMirrorSymmetric(full));
  EXPECT_TRUE(checkModel(full).ok()) << checkModel(full).toJson().dump();
  // The chain: the shared edge 0-1 once (both panels hold it), not the edges off the plane.
  EXPECT_EQ(mirrorChainEdges(full), (std::vector<std::pair<int, int>>{{0, 1}}));
  EXPECT_TRUE(mirrorChainEdges(ZomeModel{}).empty());
  // A node on the wrong side is an internal error, not a silent mirror.
  half.nodes[2] = mirrored(side);
  EXPECT_THROW(mirrorHalfModel(half), Error);
}

TEST(SymmetryMirror, ATriangleMergedAcrossThePlaneBecomesOneQuadWithItsImage) {
  // A triangle on a strut in the plane, perpendicular to it (normal x = 0), whose union with its
  // mirror image is a quad of P: (a, b, c) and (c', b, a) are the quad (a, c', b, c).
  const Lattice& L = Lattice::instance();
  const PanelTable& T = PanelTable::instance();
  ZomeModel half;
  for (const Direction& d : L.directions()) {
    if (!onMirror(d.vector0) || !half.panels.empty()) continue;
    for (const Placement& pl : T.placements(*L.strutFor(d.vector0))) {
      if (pl.corners != 3 || mirrorSide(pl.offset[2]) <= 0) continue;
      if (T.classify({pl.offset[0], mirrored(pl.offset[2]), pl.offset[1], pl.offset[2]}) < 0) continue;
      half.nodes = {pl.offset[0], pl.offset[1], pl.offset[2]};
      half.panels = {{0, 1, 2}};
      break;
    }
  }
  ASSERT_EQ(half.panels.size(), 1u);
  const ZomeModel full = mirrorHalfModel(half, {0});
  EXPECT_EQ(full.nodes.size(), 4u);
  ASSERT_EQ(full.panels.size(), 1u);
  EXPECT_EQ(full.panels[0], (std::vector<int>{0, 3, 1, 2}));
  EXPECT_TRUE(nodeSetIsMirrorSymmetric(full));
  EXPECT_TRUE(checkModel(full).ok()) << checkModel(full).toJson().dump();
  // Only a triangle with an edge on the plane can be merged so.
  ZomeModel off = half;
  off.nodes = {half.nodes[2], half.nodes[2] + (half.nodes[1] - half.nodes[0]), half.nodes[2] + half.nodes[2]};
  EXPECT_THROW(mirrorHalfModel(off, {0}), Error);
}

TEST(SymmetryOptionsTest, SameRequestComparesWhatMovesTheStart) {
  SymmetryOptions off, on;
  on.enabled = true;
  EXPECT_TRUE(sameSymmetryRequest(off, off));
  EXPECT_FALSE(sameSymmetryRequest(off, on));
  SymmetryOptions offWithPlane = off;  // a plane set while off asks for nothing yet
  offWithPlane.plane = SymmetryPlane{};
  EXPECT_TRUE(sameSymmetryRequest(off, offWithPlane));
  SymmetryOptions given = on;
  given.plane = SymmetryPlane{};
  EXPECT_FALSE(sameSymmetryRequest(on, given));  // fitted vs given
  SymmetryOptions moved = given;
  moved.plane->point.x() = 0.5;
  EXPECT_FALSE(sameSymmetryRequest(given, moved));
  EXPECT_TRUE(sameSymmetryRequest(moved, moved));
  SymmetryOptions looser = on;
  looser.maxResidual = 0.02;
  EXPECT_FALSE(sameSymmetryRequest(on, looser));
}

namespace {
class SymmetricSurfaces : public ::testing::TestWithParam<const char*> {};
}  // namespace

TEST_P(SymmetricSurfaces, GrowAValidExactlyMirrorSymmetricModel) {
  const TriMesh input = readDisk(GetParam());
  RationalizeOptions opt;
  opt.faces = 90;
  opt.tries = 1;
  opt.grow.threads = 1;
  opt.symmetry.enabled = true;  // plane fitted (auto)
  const RationalizeResult r = rationalize(input, opt);
  const CheckReport check = checkModel(r.model);
  EXPECT_TRUE(check.ok()) << check.toJson().dump();
  EXPECT_EQ(r.stats.stopReason, StopReason::Done);
  EXPECT_GT(r.model.panels.size(), 40u);
  EXPECT_TRUE(test::validateModel(r.model).empty()) << test::validateModel(r.model);
  // Exact symmetry: the node set is its own mirror image, and so is the panel set (as node sets).
  ASSERT_TRUE(nodeSetIsMirrorSymmetric(r.model));
  std::set<std::set<GVec3>> panels;
  for (const auto& p : r.model.panels) {
    std::set<GVec3> c;
    for (int v : p) c.insert(r.model.nodes[v]);
    panels.insert(c);
  }
  for (const auto& p : r.model.panels) {
    std::set<GVec3> c;
    for (int v : p) c.insert(mirrored(r.model.nodes[v]));
    EXPECT_TRUE(panels.count(c));
  }
  // The world model is symmetric about the fitted plane, and the chain follows S ∩ Σ.
  const auto& s = r.report.at("symmetry");
  const Eigen::Vector3d n(s["plane"]["normal"][0], s["plane"]["normal"][1], s["plane"]["normal"][2]);
  EXPECT_NEAR((r.model.transform.rotation.col(0) - n).norm(), 0, 1e-9);
  EXPECT_EQ(s["planeType"].get<int>(), 1);
  EXPECT_TRUE(s["fitted"].get<bool>());
  EXPECT_LT(s["residual"].get<double>(), 0.01);
  EXPECT_GE(s["chainNodes"].get<int>(), 3);
  EXPECT_LE(s["chainDistanceMean"].get<double>(), 0.35);
  EXPECT_TRUE(s["exactlySymmetric"].get<bool>());
  EXPECT_GE(r.metrics.coverage, 0.85) << GetParam();
  EXPECT_TRUE(r.model.extra.contains("symmetry"));
  // The quads with corners on both sides of the plane are the triangles merged with their image.
  int across = 0;
  for (const auto& p : r.model.panels) {
    bool left = false, right = false;
    for (int v : p) {
      left = left || mirrorSide(r.model.nodes[v]) < 0;
      right = right || mirrorSide(r.model.nodes[v]) > 0;
    }
    across += left && right;
  }
  EXPECT_EQ(across, r.stats.trianglesMergedAcrossPlane) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, SymmetricSurfaces,
                         ::testing::Values("suzanne_face_disk.obj", "nefertiti_disk.off", "hemisphere_disk.obj"));

TEST(SymmetryErrors, AnAsymmetricSurfaceIsRefusedNamingTheResidual) {
  // The shared three peaks are symmetric about x = 0; sheared, they are not.
  TriMesh sheared = readDisk("three_peaks_disk.off");
  for (auto v : sheared.vertices()) {
    auto p = sheared.point(v);
    p[0] += 0.6 * p[1] + 0.02 * p[1] * p[1];
    sheared.set_point(v, p);
  }
  RationalizeOptions opt;
  opt.faces = 60;
  opt.symmetry.enabled = true;
  const std::string what = thrown<InputError>([&] { rationalize(sheared, opt); });
  EXPECT_NE(what.find("not mirror symmetric enough"), std::string::npos) << what;
  EXPECT_NE(what.find("residual"), std::string::npos) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos);
  // (bunny_head_disk, a real asymmetric surface, measures above 2 %: SymmetryFitTest.)
}

TEST(SymmetryErrors, APlaneThatMissesTheSurfaceAndPlaneTypesTwoAndThreeAreRefused) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  RationalizeOptions opt;
  opt.faces = 60;
  opt.symmetry.enabled = true;
  opt.symmetry.plane = SymmetryPlane{{100, 0, 0}, {1, 0, 0}};
  const std::string what = thrown<InputError>([&] { rationalize(input, opt); });
  EXPECT_NE(what.find("misses the surface"), std::string::npos) << what;
  EXPECT_EQ(symmetryPlaneProblem(input, *opt.symmetry.plane), what) << "the rule the studio's setPlane uses";
  EXPECT_EQ(symmetryPlaneProblem(input, SymmetryPlane{{0, 0, 0}, {1, 0, 0}}), "");

  opt.symmetry.plane = SymmetryPlane{{0, 0, 0}, {1, 0, 0}};
  opt.symmetry.planeType = 2;
  EXPECT_THROW(rationalize(input, opt), OptionsError);
  opt.symmetry.planeType = 3;
  EXPECT_NE(thrown<OptionsError>([&] { rationalize(input, opt); }).find("no symmetry of the Zome system"),
            std::string::npos);
  opt.symmetry.planeType = 4;
  EXPECT_THROW(rationalize(input, opt), OptionsError);
  opt.symmetry.planeType = 1;
  opt.symmetry.plane = SymmetryPlane{{0, 0, 0}, {0, 0, 0}};
  EXPECT_THROW(rationalize(input, opt), OptionsError);
}

namespace {
struct ChainWatcher : Observer {
  int events = 0;
  size_t lastChain = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  void symmetryChain(const SymmetryEvent& e) override {
    ++events;
    lastChain = e.chain.size();
    normal = e.planeNormal;
    for (const GVec3& p : e.positions) EXPECT_TRUE(onMirror(p));
  }
};
}  // namespace

TEST(SymmetrySession, LiveGrowthShowsTheMirroredModelAndReportsTheChain) {
  // The studio's path: a Session, a Growth stepped by hand, snapshots read meanwhile.
  RationalizeOptions opt;
  opt.faces = 60;
  opt.tries = 1;
  opt.symmetry.enabled = true;
  opt.symmetry.plane = SymmetryPlane{{0, 0, 0}, {1, 0, 0}};
  Session session(readDisk("hemisphere_disk.obj"), opt);
  EXPECT_NEAR(session.startPoint().x(), 0, 1e-9);  // the start lies on Σ
  ChainWatcher watch;
  auto growth = session.start(opt, &watch);
  growth->step(15);
  const GrowthSnapshot snap = growth->snapshot();
  ASSERT_FALSE(snap.model.panels.empty());
  EXPECT_TRUE(nodeSetIsMirrorSymmetric(snap.model));
  EXPECT_TRUE(checkModel(snap.model).ok());
  EXPECT_GE(watch.events, 1);
  EXPECT_GE(watch.lastChain, 2u);
  EXPECT_NEAR((watch.normal - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  const RationalizeResult& r = growth->finish();
  EXPECT_TRUE(checkModel(r.model).ok());
  EXPECT_TRUE(nodeSetIsMirrorSymmetric(r.model));
  EXPECT_TRUE(r.report.contains("symmetry"));
}
