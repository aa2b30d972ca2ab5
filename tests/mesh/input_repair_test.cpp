// Input repairs (zome/input_repair.hpp): every documented step on a small case whose answer is
// known, the refusals, and the bundled non-disk surfaces opened or filled into disks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "zome/error.hpp"
#include "zome/input_repair.hpp"
#include "zome/mesh_io.hpp"

using namespace zome;

namespace {

std::string broken(const std::string& name) { return std::string(ZOME_TEST_DATA) + "/broken/" + name; }
std::string shared(const std::string& name) { return std::string(ZOME_MESHES) + "/" + name; }

PolygonSoup soupOf(std::vector<Eigen::Vector3d> points, std::vector<std::vector<int>> faces) {
  PolygonSoup s;
  s.file = "memory";
  s.format = "off";
  s.points = std::move(points);
  s.faces = std::move(faces);
  return s;
}

// The disk check of the result, on its own triangles (the same definitions as zome inspect).
MeshReport reportOf(const TriMesh& m) {
  PolygonSoup s;
  s.file = "result";
  for (auto v : m.vertices()) s.points.emplace_back(m.point(v)[0], m.point(v)[1], m.point(v)[2]);
  for (auto f : m.faces()) {
    std::vector<int> face;
    for (auto v : m.fv_range(f)) face.push_back(v.idx());
    s.faces.push_back(face);
  }
  return inspectPolygons(s);
}

bool mentions(const PreparedSurface& p, const std::string& what) {
  for (const auto& s : p.steps)
    if (s.find(what) != std::string::npos) return true;
  return false;
}

std::string errorOf(const PolygonSoup& soup, const PrepareOptions& o = {}) {
  try {
    prepareSurface(soup, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

PolygonSoup torus(int n, int m) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      pts.emplace_back((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return soupOf(pts, faces);
}

}  // namespace

TEST(InputRepair, AUsableDiskIsUsedAsItIs) {
  const PolygonSoup soup = readPolygonSoup(shared("nefertiti_disk.off"));
  const PreparedSurface p = prepareSurface(soup);
  EXPECT_TRUE(p.unchanged());
  EXPECT_EQ(p.mesh.n_vertices(), 299u);
  EXPECT_EQ(p.mesh.n_faces(), 562u);
  EXPECT_EQ(p.mesh.point(TriMesh::VertexHandle(17))[0], soup.points[17].x());  // file numbering kept
  EXPECT_TRUE(p.holes.empty());
}

TEST(InputRepair, WeldsVerticesWithIdenticalCoordinates) {
  // Two triangles of a unit square, each with its own three corners (as an STL-like export).
  const PolygonSoup s = soupOf({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {3, 4, 5}});
  const PreparedSurface p = prepareSurface(s);
  EXPECT_TRUE(mentions(p, "welded 2 vertices")) << p.steps.at(0);
  EXPECT_EQ(p.mesh.n_vertices(), 4u);
  EXPECT_TRUE(reportOf(p.mesh).isDisk());
  PrepareOptions strict;
  strict.strict = true;
  EXPECT_NE(errorOf(s, strict).find("repeat the coordinates"), std::string::npos);
}

TEST(InputRepair, DropsDegenerateAndDuplicateFacesAndUnusedVertices) {
  const PreparedSurface z = prepareSurface(readPolygonSoup(broken("zero_area.obj")));
  EXPECT_TRUE(mentions(z, "dropped 1 degenerate face")) << z.steps.at(0);
  EXPECT_TRUE(mentions(z, "first: face 2)"));
  EXPECT_TRUE(reportOf(z.mesh).isDisk());

  const PolygonSoup d = soupOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}}, {{0, 1, 2}, {1, 2, 0}, {2, 1, 0}});
  const PreparedSurface p = prepareSurface(d);
  EXPECT_TRUE(mentions(p, "dropped 2 duplicate faces"));
  EXPECT_TRUE(mentions(p, "dropped 1 vertex used by no"));
  EXPECT_EQ(p.mesh.n_faces(), 1u);
  EXPECT_EQ(p.mesh.n_vertices(), 3u);

  // A face repeated in reverse: dropped, and then its edge is no longer non-manifold (no split).
  const PreparedSurface twice = prepareSurface(readPolygonSoup(broken("duplicate_face.off")));
  ASSERT_EQ(twice.steps.size(), 1u) << twice.steps.back();
  EXPECT_TRUE(mentions(twice, "dropped 1 duplicate face"));
  EXPECT_TRUE(reportOf(twice.mesh).isDisk());

  const PreparedSurface iso = prepareSurface(readPolygonSoup(broken("isolated_vertex.obj")));
  EXPECT_TRUE(mentions(iso, "dropped 1 vertex"));
}

TEST(InputRepair, SplitsNonManifoldVerticesAndEdgesThenKeepsTheLargestComponent) {
  const PreparedSurface bow = prepareSurface(readPolygonSoup(broken("bowtie.off")));
  EXPECT_TRUE(mentions(bow, "split 1 non-manifold vertex apart")) << bow.steps.at(0);
  EXPECT_TRUE(mentions(bow, "kept the largest of 2 connected components"));
  EXPECT_EQ(bow.mesh.n_faces(), 1u);
  EXPECT_TRUE(reportOf(bow.mesh).isDisk());

  const PreparedSurface fin = prepareSurface(readPolygonSoup(broken("non_manifold_edge.off")));
  EXPECT_TRUE(mentions(fin, "1 non-manifold edge")) << fin.steps.at(0);
  EXPECT_TRUE(reportOf(fin.mesh).isDisk());
}

TEST(InputRepair, ReversesInconsistentFacesKeepingTheMajorityOrientation) {
  // A 2 × 1 strip of four triangles, all counter-clockwise seen from +z but the last.
  const PolygonSoup s = soupOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}},
                               {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 4, 5}});
  const PreparedSurface p = prepareSurface(s);
  EXPECT_TRUE(mentions(p, "reversed 1 face")) << (p.steps.empty() ? "" : p.steps[0]);
  TriMesh m = p.mesh;
  m.update_face_normals();
  for (auto f : m.faces()) EXPECT_GT(m.normal(f)[2], 0.99);
  EXPECT_TRUE(reportOf(m).isDisk());
}

TEST(InputRepair, ComponentChoice) {
  const PolygonSoup s = readPolygonSoup(broken("two_components.off"));
  PrepareOptions o;
  o.component = 1;
  const PreparedSurface p = prepareSurface(s, o);
  EXPECT_TRUE(mentions(p, "kept component 1"));
  EXPECT_EQ(p.mesh.n_faces(), 1u);
  o.component = 2;
  EXPECT_THROW(prepareSurface(s, o), OptionsError);
  PrepareOptions strict;
  strict.strict = true;
  EXPECT_NE(errorOf(s, strict).find("2 connected components"), std::string::npos);
}

TEST(InputRepair, RefusesAUsedNonFiniteVertexButDropsAnUnusedOne) {
  const std::string e = errorOf(readPolygonSoup(broken("nan_coordinate.obj")));
  EXPECT_NE(e.find("vertex 2 has a NaN or infinite coordinate and is used by face 0"), std::string::npos) << e;
  const PolygonSoup s = soupOf({{0, 0, 0}, {1, 0, 0}, {NAN, 0, 0}, {0, 1, 0}}, {{0, 1, 3}});
  const PreparedSurface p = prepareSurface(s);
  EXPECT_EQ(p.mesh.n_vertices(), 3u);
}

TEST(InputRepair, ClosedSurfaceNeedsACut) {
  const PolygonSoup tet = readPolygonSoup(broken("tetrahedron.off"));
  const std::string e = errorOf(tet);
  EXPECT_NE(e.find("closed surface"), std::string::npos) << e;
  EXPECT_NE(e.find("--cut auto"), std::string::npos) << e;
  PrepareOptions o;
  o.cut.mode = CutOptions::Mode::Auto;
  const PreparedSurface p = prepareSurface(tet, o);
  EXPECT_TRUE(reportOf(p.mesh).isDisk());
  EXPECT_TRUE(mentions(p, "cut off the bottom (-Y) 5%")) << p.steps.at(0);
  EXPECT_GT(p.removedArea, 0);
}

TEST(InputRepair, CutsTheClosedBunnyIntoADisk) {
  const PolygonSoup bunny = readPolygonSoup(shared("bunny_closed.obj"));
  PrepareOptions o;
  o.cut.mode = CutOptions::Mode::Auto;
  const PreparedSurface a = prepareSurface(bunny, o);
  EXPECT_TRUE(reportOf(a.mesh).isDisk());
  EXPECT_GT(a.removedArea, 0);
  EXPECT_LT(a.removedArea, 0.5 * a.input.area);

  // An explicit plane: keep the upper half (the normal points to the kept side).
  o.cut.mode = CutOptions::Mode::Plane;
  const double midY = 0.5 * (a.input.bounds.min().y() + a.input.bounds.max().y());
  o.cut.planePoint = {0, midY, 0};
  o.cut.planeNormal = {0, 1, 0};
  const PreparedSurface top = prepareSurface(bunny, o);
  for (auto v : top.mesh.vertices()) EXPECT_GE(top.mesh.point(v)[1], midY - 1e-6);
  EXPECT_TRUE(reportOf(top.mesh).isDisk()) << reportOf(top.mesh).diskProblem();

  // The geodesic disk around a vertex keeps about 90 % of the area.
  o.cut.mode = CutOptions::Mode::Vertex;
  o.cut.vertex = 0;
  const PreparedSurface geo = prepareSurface(bunny, o);
  EXPECT_TRUE(reportOf(geo.mesh).isDisk()) << reportOf(geo.mesh).diskProblem();
  EXPECT_NEAR(geo.removedArea / geo.input.area, 0.10, 0.03);
  o.cut.vertex = 1839;
  EXPECT_THROW(prepareSurface(bunny, o), OptionsError);
}

TEST(InputRepair, RefusesHandles) {
  PrepareOptions o;
  o.cut.mode = CutOptions::Mode::Vertex;
  o.cut.vertex = 0;
  const std::string e = errorOf(torus(24, 12), o);
  EXPECT_NE(e.find("Euler characteristic -1"), std::string::npos) << e;
  EXPECT_NE(e.find("handles"), std::string::npos) << e;
}

TEST(InputRepair, FillsTheHolesInsideTheRim) {
  const PreparedSurface ring = prepareSurface(readPolygonSoup(broken("annulus.off")));
  ASSERT_EQ(ring.holes.size(), 1u);
  EXPECT_NEAR(ring.holes[0].perimeter, 4.0, 1e-9);  // the inner square; the outer (12) stays the rim
  EXPECT_TRUE(reportOf(ring.mesh).isDisk());

  const PreparedSurface head = prepareSurface(readPolygonSoup(shared("head_3loops.off")));
  ASSERT_EQ(head.holes.size(), 2u);  // the eyes; the neck is the rim
  for (const FilledHole& h : head.holes) {
    EXPECT_GT(h.patchFaces, 0);
    EXPECT_LT(h.perimeter, 10.0);
  }
  EXPECT_TRUE(reportOf(head.mesh).isDisk());
  EXPECT_NEAR(reportOf(head.mesh).area, head.input.area, 0.05 * head.input.area);

  PrepareOptions off;
  off.fillHoles = false;
  EXPECT_NE(errorOf(readPolygonSoup(shared("suzanne_head_2loops.obj")), off).find("2 boundary loops"), std::string::npos);
}
