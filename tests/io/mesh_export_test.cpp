#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "io/export_fixtures.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/mesh_export.hpp"
#include "zome/io/physical.hpp"
#include "zome/io/struts_export.hpp"

using namespace zome;
using namespace zome::io;

namespace {

struct ObjCounts {
  int vertices = 0, faces = 0;
  std::map<std::string, int> facesPerMaterial;
  std::string mtllib;
  std::vector<std::vector<int>> faceList;
  std::vector<Eigen::Vector3d> vertexList;
};

ObjCounts readObj(const std::string& text) {
  ObjCounts c;
  std::istringstream in(text);
  std::string line, material;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      l >> p.x() >> p.y() >> p.z();
      EXPECT_FALSE(l.fail()) << line;
      c.vertexList.push_back(p);
      ++c.vertices;
    } else if (tag == "f") {
      std::vector<int> f;
      int i;
      while (l >> i) {
        EXPECT_GE(i, 1);
        EXPECT_LE(i, c.vertices) << "face refers to a vertex not yet defined";
        f.push_back(i - 1);
      }
      EXPECT_GE(f.size(), 3u);
      c.faceList.push_back(f);
      ++c.faces;
      ++c.facesPerMaterial[material];
    } else if (tag == "usemtl") {
      l >> material;
    } else if (tag == "mtllib") {
      l >> c.mtllib;
    }
  }
  return c;
}

std::set<std::string> mtlNames(const std::string& text) {
  std::set<std::string> names;
  std::istringstream in(text);
  std::string tag, name;
  while (in >> tag)
    if (tag == "newmtl" && in >> name) names.insert(name);
  return names;
}

std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST(MeshExport, ObjAndMtlReadBack) {
  const ZomeModel m = fixture::twoPanelModel(true);
  const auto dir = freshDir("zome_obj_test");
  const std::string path = (dir / "model.obj").string();
  writeObj(m, path);
  const ObjCounts c = readObj(readFile(path));
  EXPECT_EQ(c.vertices, (int)m.nodes.size());
  EXPECT_EQ(c.faces, (int)m.panels.size());
  EXPECT_EQ(c.mtllib, "model.mtl");
  const std::set<std::string> names = mtlNames(readFile((dir / "model.mtl").string()));
  for (auto& [mat, n] : c.facesPerMaterial) EXPECT_TRUE(names.count(mat)) << mat;
  EXPECT_EQ(c.facesPerMaterial.size(), 2u);  // a triangle class and a quad class
  for (auto& [mat, n] : c.facesPerMaterial) EXPECT_TRUE(mat[0] == 'T' || mat[0] == 'Q') << mat;
  // Faces keep the model's corner order (CCW from the normal side).
  std::vector<std::vector<int>> panels = c.faceList;
  std::sort(panels.begin(), panels.end());
  std::vector<std::vector<int>> expected = m.panels;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(panels, expected);
  std::filesystem::remove_all(dir);
}

TEST(MeshExport, ObjUsesWorldCoordinates) {
  ZomeModel m = fixture::gridModel(1, 1);
  m.transform.scale = 0.5;
  m.transform.translation = {1, 2, 3};
  const ObjCounts c = readObj(objText(m, {}, ""));
  ASSERT_EQ(c.vertexList.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR((c.vertexList[i] - m.worldPosition((int)i)).norm(), 0, 1e-9);
  MeshExportOptions lattice;
  lattice.world = false;
  lattice.coloring = PanelColoring::ByShape;
  const ObjCounts l = readObj(objText(m, lattice, ""));
  EXPECT_NEAR((l.vertexList[1] - m.nodes[1].toDouble()).norm(), 0, 1e-9);
  EXPECT_EQ(l.facesPerMaterial.count("quad"), 1u);
}

TEST(MeshExport, PlyReadsBackWithFaceColours) {
  const ZomeModel m = fixture::gridModel(3, 2);
  std::istringstream in(plyText(m, {}));
  std::string line;
  int vertices = -1, faces = -1;
  bool colours = false;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream l(line);
    std::string a, b;
    int n;
    l >> a >> b;
    if (a == "element" && b == "vertex" && l >> n) vertices = n;
    if (a == "element" && b == "face" && l >> n) faces = n;
    if (line == "property uchar red") colours = true;
  }
  EXPECT_EQ(vertices, (int)m.nodes.size());
  EXPECT_EQ(faces, (int)m.panels.size());
  EXPECT_TRUE(colours);
  for (int i = 0; i < vertices; ++i) {
    double x, y, z;
    ASSERT_TRUE(in >> x >> y >> z);
  }
  for (int f = 0; f < faces; ++f) {
    int n;
    ASSERT_TRUE(in >> n);
    EXPECT_EQ(n, 4);
    for (int i = 0; i < n; ++i) {
      int v;
      ASSERT_TRUE(in >> v);
      EXPECT_EQ(v, m.panels[f][i]);
    }
    int r, g, b;
    ASSERT_TRUE(in >> r >> g >> b);
    EXPECT_TRUE(r >= 0 && r <= 255 && g >= 0 && g <= 255 && b >= 0 && b <= 255);
  }
  std::string rest;
  EXPECT_FALSE(in >> rest) << "trailing data: " << rest;
}

TEST(MeshExport, OffReadsBackWithFaceColours) {
  const ZomeModel m = fixture::twoPanelModel(false);
  std::istringstream in(offText(m, {}));
  std::string magic;
  int v, f, e;
  in >> magic >> v >> f >> e;
  EXPECT_EQ(magic, "OFF");
  EXPECT_EQ(v, (int)m.nodes.size());
  EXPECT_EQ(f, (int)m.panels.size());
  for (int i = 0; i < 3 * v; ++i) {
    double x;
    ASSERT_TRUE(in >> x);
  }
  for (int i = 0; i < f; ++i) {
    int n;
    ASSERT_TRUE(in >> n);
    EXPECT_EQ(n, (int)m.panels[i].size());
    for (int k = 0; k < n + 3; ++k) {
      int x;
      ASSERT_TRUE(in >> x);
    }
  }
}

TEST(MeshExport, InvalidModelLeavesNoFile) {
  ZomeModel bad = fixture::gridModel(2, 1);
  bad.panels.push_back({0, 1, 99});
  const auto dir = freshDir("zome_mesh_bad");
  EXPECT_THROW(writeObj(bad, (dir / "m.obj").string()), InputError);
  EXPECT_THROW(writePly(bad, (dir / "m.ply").string()), InputError);
  EXPECT_THROW(writeOff(bad, (dir / "m.off").string()), InputError);
  EXPECT_THROW(writeStrutsObj(bad, (dir / "s.obj").string()), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  MeshExportOptions o;
  o.precision = 1;
  EXPECT_THROW(writePly(fixture::gridModel(1, 1), (dir / "m.ply").string(), o), OptionsError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(StrutsExport, BallIsTheZomeBall) {
  const BallPolyhedron& ball = ballPolyhedron();
  ASSERT_EQ(ball.vertices.size(), 60u);
  ASSERT_EQ(ball.faces.size(), 62u);
  std::map<size_t, int> bySize;
  const Lattice& lat = Lattice::instance();
  std::map<std::pair<int, int>, int> halfEdges;
  for (size_t f = 0; f < ball.faces.size(); ++f) {
    const auto& face = ball.faces[f];
    ++bySize[face.size()];
    const Color c = lat.direction(ball.faceDirection[f]).color;
    EXPECT_EQ(face.size(), c == Color::Blue ? 4u : c == Color::Yellow ? 3u : 5u);
    // Counter-clockwise seen from outside: the polygon normal points along the slot direction.
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < face.size(); ++i) n += ball.vertices[face[i]].cross(ball.vertices[face[(i + 1) % face.size()]]);
    EXPECT_GT(n.dot(lat.direction(ball.faceDirection[f]).unit), 0);
    for (size_t i = 0; i < face.size(); ++i) ++halfEdges[{face[i], face[(i + 1) % face.size()]}];
  }
  EXPECT_EQ(bySize[4], 30);
  EXPECT_EQ(bySize[3], 20);
  EXPECT_EQ(bySize[5], 12);
  // Closed and consistently oriented: every half-edge once, its twin once.
  EXPECT_EQ(halfEdges.size(), 240u);  // 120 edges
  for (auto& [e, n] : halfEdges) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(halfEdges.count({e.second, e.first}), 1u);
  }
  // Blue holes sit 1 lattice unit from the centre: the ball is 17.673 mm across blue holes.
  for (size_t f = 0; f < ball.faces.size(); ++f)
    if (lat.direction(ball.faceDirection[f]).color == Color::Blue) {
      EXPECT_NEAR(2 * ball.faceDistance[f] * kMmPerLatticeUnit, 17.673, 1e-9);
    }
  // A uniform small rhombicosidodecahedron: all edges the same length.
  double lo = 1e9, hi = 0;
  for (auto& [e, n] : halfEdges) {
    const double l = (ball.vertices[e.first] - ball.vertices[e.second]).norm();
    lo = std::min(lo, l), hi = std::max(hi, l);
  }
  EXPECT_NEAR(lo, hi, 1e-9);
}

TEST(StrutsExport, SolidsCountAndRealSize) {
  const ZomeModel m = fixture::twoPanelModel(true);
  const auto struts = modelStruts(m);
  StrutSolidOptions mm;
  mm.units = SolidUnits::Millimetres;
  const ObjCounts c = readObj(strutsObjText(m, mm, ""));
  const Lattice& lat = Lattice::instance();
  int expectedFaces = (int)m.nodes.size() * 62, expectedVertices = (int)m.nodes.size() * 60;
  for (const ModelStrut& s : struts) {
    const Color col = lat.direction(s.strut.direction).color;
    const int sides = col == Color::Blue ? 4 : col == Color::Yellow ? 3 : 5;
    expectedFaces += sides + 2;
    expectedVertices += 2 * sides;
  }
  EXPECT_EQ(c.faces, expectedFaces);
  EXPECT_EQ(c.vertices, expectedVertices);
  EXPECT_EQ(c.facesPerMaterial.at("ball"), (int)m.nodes.size() * 62);
  // Ball 0's vertices are within the real ball radius of node 0's real position (mm).
  const Eigen::Vector3d centre = m.nodes[0].toDouble() * kMmPerLatticeUnit;
  for (int i = 0; i < 60; ++i) {
    const double r = (c.vertexList[i] - centre).norm();
    EXPECT_GT(r, 17.673 / 2 - 1e-9);
    EXPECT_LT(r, 11.0);
  }
  StrutSolidOptions bad;
  bad.crossSection = 0;
  EXPECT_THROW(strutsObjText(m, bad, ""), OptionsError);
  StrutSolidOptions ballsOnly;
  ballsOnly.struts = false;
  EXPECT_EQ(readObj(strutsObjText(m, ballsOnly, "")).faces, (int)m.nodes.size() * 62);
}

TEST(StrutsExport, WritesObjAndMtl) {
  const auto dir = freshDir("zome_struts_obj");
  writeStrutsObj(fixture::gridModel(1, 1), (dir / "s.obj").string());
  const ObjCounts c = readObj(readFile((dir / "s.obj").string()));
  EXPECT_EQ(c.mtllib, "s.mtl");
  const auto names = mtlNames(readFile((dir / "s.mtl").string()));
  for (auto& [mat, n] : c.facesPerMaterial) EXPECT_TRUE(names.count(mat)) << mat;
  EXPECT_EQ(c.facesPerMaterial.at("blue"), 4 * 6);
  std::filesystem::remove_all(dir);
}
