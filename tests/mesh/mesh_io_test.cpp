// Reading surfaces: every format, the shared real meshes, and hand-made broken files.
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include <gtest/gtest.h>


#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "zome/error.hpp"
#include "zome/mesh_io.hpp"

namespace fs = std::filesystem;
using namespace zome;

namespace {

std::string shared(const std::string& name) { return std::string(ZOME_MESHES) + "/" + name; }
std::string broken(const std::string& name) { return std::string(ZOME_TEST_DATA) + "/broken/" + name; }

/// A scratch folder per test process, removed at exit.
class Scratch {
public:
  Scratch() : dir_(fs::temp_directory_path() / ("zome_mesh_io_test_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream out(path(name), std::ios::binary);
    out << content;
    return path(name);
  }

private:
  fs::path dir_;
};

const Scratch& scratch() {
  static Scratch s;
  return s;
}

/// The message of the InputError that `f` throws ("" if it throws none).
template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// An open pyramid: apex over a square, four triangles (a disk), written by OpenMesh's writers.
TriMesh pyramid() {
  TriMesh m;
  auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({1, 1, 0}),
       d = m.add_vertex({0, 1, 0}), e = m.add_vertex({0.5, 0.5, 0.75});
  m.add_face(a, b, e);
  m.add_face(b, c, e);
  m.add_face(c, d, e);
  m.add_face(d, a, e);
  return m;
}

}  // namespace

// --- The shared real surfaces: counts and topology as their README states. -----------------

struct SharedMesh {
  const char* file;
  size_t vertices, faces, loops;
  bool disk;
};

class SharedMeshes : public ::testing::TestWithParam<SharedMesh> {};

TEST_P(SharedMeshes, LoadWithTheStatedCountsAndTopology) {
  const SharedMesh& s = GetParam();
  MeshReport report;
  const TriMesh mesh = readSurface(shared(s.file), {}, &report);
  EXPECT_EQ(report.vertices, s.vertices);
  EXPECT_EQ(report.faces, s.faces);
  EXPECT_EQ(mesh.n_vertices(), s.vertices);
  EXPECT_EQ(mesh.n_faces(), s.faces);
  EXPECT_EQ(report.boundaryLoops, s.loops);
  EXPECT_EQ(report.components, 1u);
  EXPECT_EQ(report.genus, 0);
  EXPECT_TRUE(report.isManifold()) << report.diskProblem();
  EXPECT_EQ(report.isDisk(), s.disk) << report.diskProblem();
  EXPECT_EQ(report.diskProblem().empty(), s.disk);
  EXPECT_EQ(report.eulerCharacteristic, 2 - (long)s.loops);
  EXPECT_GT(report.area, 0.0);
  if (s.disk) {
    EXPECT_NO_THROW(readSurface(shared(s.file), {true}));
  } else {
    const std::string msg = inputError([&] { readSurface(shared(s.file), {true}); });
    EXPECT_NE(msg.find(s.file), std::string::npos) << msg;
    EXPECT_NE(msg.find("not a usable disk"), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Readme, SharedMeshes,
    ::testing::Values(SharedMesh{"bunny_closed.obj", 1839, 3674, 0, false}, SharedMesh{"bunny_head_disk.obj", 560, 1071, 1, true},
                      SharedMesh{"cow_head_disk.obj", 1116, 2181, 1, true}, SharedMesh{"head_3loops.off", 1487, 2918, 3, false},
                      SharedMesh{"hemisphere_disk.obj", 442, 828, 1, true}, SharedMesh{"lion_head_disk.off", 8356, 16674, 1, true},
                      SharedMesh{"nefertiti_disk.off", 299, 562, 1, true}, SharedMesh{"suzanne_face_disk.obj", 1154, 2246, 1, true},
                      SharedMesh{"suzanne_head_2loops.obj", 1754, 3456, 2, false},
                      SharedMesh{"three_peaks_disk.off", 1907, 3671, 1, true}),
    [](const auto& info) {
      std::string name = info.param.file;
      for (char& c : name)
        if (!std::isalnum((unsigned char)c)) c = '_';
      return name;
    });

TEST(MeshIo, AgreesWithOpenMeshReaderOnWellFormedFiles) {
  // On well-formed input our strict parser and OpenMesh's reader must see the same mesh.
  for (const char* name : {"nefertiti_disk.off", "hemisphere_disk.obj"}) {
    const TriMesh ours = readSurface(shared(name));
    TriMesh theirs;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(theirs, shared(name)));
    ASSERT_EQ(ours.n_vertices(), theirs.n_vertices()) << name;
    ASSERT_EQ(ours.n_faces(), theirs.n_faces()) << name;
    for (auto v : ours.vertices())
      EXPECT_LT((ours.point(v) - theirs.point(TriMesh::VertexHandle(v.idx()))).norm(), 1e-5) << name;
  }
}

TEST(MeshIo, KeepsFileVertexOrderAndComputesNormals) {
  const PolygonSoup soup = readPolygonSoup(shared("nefertiti_disk.off"));
  const TriMesh mesh = readSurface(shared("nefertiti_disk.off"));
  ASSERT_EQ(soup.points.size(), mesh.n_vertices());
  for (size_t i = 0; i < soup.points.size(); ++i) {
    const auto p = mesh.point(TriMesh::VertexHandle((int)i));
    EXPECT_EQ(p[0], soup.points[i].x());
    EXPECT_EQ(p[1], soup.points[i].y());
    EXPECT_EQ(p[2], soup.points[i].z());
  }
  for (auto f : mesh.faces()) EXPECT_NEAR(mesh.normal(f).norm(), 1.0, 1e-9);
}

// --- Every format, ascii and binary. ------------------------------------------------------

TEST(MeshIo, ReadsEveryFormatWrittenByOpenMesh) {
  const TriMesh source = pyramid();
  omlog().disable();  // OpenMesh's writers log to the console
  struct Case {
    const char* name;
    bool binary;
    const char* encoding;
  };
  for (const Case& c : {Case{"p.obj", false, "ascii"}, Case{"p.off", false, "ascii"}, Case{"p_ascii.ply", false, "ascii"},
                        Case{"p_binary.ply", true, "binary_little_endian"}, Case{"p_ascii.stl", false, "ascii"},
                        Case{"p_binary.stl", true, "binary_little_endian"}}) {
    OpenMesh::IO::Options opt = c.binary ? OpenMesh::IO::Options::Binary : OpenMesh::IO::Options::Default;
    const std::string path = scratch().path(c.name);
    ASSERT_TRUE(OpenMesh::IO::write_mesh(source, path, opt)) << c.name;
    MeshReport report;
    const TriMesh mesh = readSurface(path, {true}, &report);
    EXPECT_EQ(report.encoding, c.encoding) << c.name;
    EXPECT_EQ(mesh.n_vertices(), 5u) << c.name;  // STL corners are welded back into 5 vertices
    EXPECT_EQ(mesh.n_faces(), 4u) << c.name;
    EXPECT_TRUE(report.isDisk()) << c.name << ": " << report.diskProblem();
    EXPECT_NEAR(report.area, 2 * std::sqrt(0.25 + 0.5625), 1e-6) << c.name;
    EXPECT_NEAR(report.bounds.max().z(), 0.75, 1e-7) << c.name;
  }
}

TEST(MeshIo, ReadsOffWithCommentsAndHeaderVariants) {
  // OpenMesh 9 returns an empty mesh for the first file; it is common in the wild.
  const std::string commented = scratch().write(
      "commented.off", "OFF\n# made by hand\n4 2 0 # counts\n0 0 0\n1 0 0\n# a comment between vertices\n1 1 0\n0 1 0\n"
                       "3 0 1 2\n3 0 2 3 # trailing comment\n");
  MeshReport r;
  EXPECT_EQ(readSurface(commented, {true}, &r).n_faces(), 2u);
  EXPECT_EQ(r.vertices, 4u);
  EXPECT_DOUBLE_EQ(r.area, 1.0);

  const std::string inlineCounts = scratch().write("inline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(readSurface(inlineCounts).n_faces(), 1u);

  // COFF: colours after the coordinates and after the face indices are ignored.
  const std::string coff = scratch().write(
      "colour.off", "COFF\n4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n4 0 1 2 3 1 0 0\n");
  MeshReport rc;
  const TriMesh quad = readSurface(coff, {true}, &rc);
  EXPECT_EQ(rc.faces, 1u);
  EXPECT_EQ(rc.nonTriangleFaces, 1u);
  EXPECT_EQ(quad.n_faces(), 2u);  // the quad is triangulated

  const std::string binaryOff = scratch().write("binary.off", "OFF BINARY\n");
  EXPECT_NE(inputError([&] { readPolygonSoup(binaryOff); }).find("binary OFF is not supported"), std::string::npos);
}

TEST(MeshIo, ReadsObjCornerSyntaxAndNegativeIndices) {
  const std::string obj = scratch().write(
      "corners.obj",
      "# corners with texture and normal indices\nmtllib x.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvn 0 0 1\nusemtl red\ns off\nf 1/1/1 2/1/1 3//1\nf -4 -2 -1\n");
  const PolygonSoup soup = readPolygonSoup(obj);
  ASSERT_EQ(soup.faces.size(), 2u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(soup.faces[1], (std::vector<int>{0, 2, 3}));
  EXPECT_TRUE(inspectPolygons(soup).isDisk());
}

TEST(MeshIo, TriangulatesNonConvexPolygonsInsideTheirOutline) {
  // An L-shaped hexagon (area 3): a fan from corner 0 would leave the outline; ear clipping does not.
  const std::string obj = scratch().write("ell.obj", "v 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4 5 6\n");
  MeshReport r;
  const TriMesh mesh = readSurface(obj, {true}, &r);
  EXPECT_EQ(mesh.n_faces(), 4u);
  EXPECT_DOUBLE_EQ(r.area, 3.0);
  double area = 0;
  for (auto f : mesh.faces()) {
    EXPECT_GT(mesh.normal(f)[2], 0.99);  // every triangle keeps the polygon's orientation
    area += mesh.calc_face_area(f);
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

namespace {
std::string le32(uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }
std::string be(const void* p, size_t n) {
  std::string s(static_cast<const char*>(p), n);
  return std::string(s.rbegin(), s.rend());
}
}  // namespace

TEST(MeshIo, ReadsBigEndianPlyWithExtraPropertiesAndElements) {
  std::string ply =
      "ply\nformat binary_big_endian 1.0\ncomment hand-made\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nproperty uchar red\nelement face 1\nproperty list uchar uint vertex_indices\nproperty float quality\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const double coords[3][3] = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0.5}};
  for (const auto& p : coords) {
    for (double c : p) ply += be(&c, 8);
    ply += '\x07';
  }
  ply += '\x03';
  for (uint32_t i : {0u, 1u, 2u}) ply += be(&i, 4);
  const float q = 1.5f;
  ply += be(&q, 4);
  for (int32_t i : {0, 1}) ply += be(&i, 4);
  const PolygonSoup soup = readPolygonSoup(scratch().write("big.ply", ply));
  EXPECT_EQ(soup.encoding, "binary_big_endian");
  ASSERT_EQ(soup.points.size(), 3u);
  EXPECT_EQ(soup.points[2], Eigen::Vector3d(0, 1, 0.5));
  ASSERT_EQ(soup.faces.size(), 1u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2}));

  ply.resize(ply.size() - 6);  // cut into the last records
  EXPECT_NE(inputError([&] { readPolygonSoup(scratch().write("big_cut.ply", ply)); }).find("truncated"), std::string::npos);
}

TEST(MeshIo, WeldsStlCornersExactly) {
  // Binary STL by hand: two triangles of a unit square share two corners.
  std::string stl(80, ' ');
  stl += le32(2);
  auto tri = [&](std::initializer_list<float> v) {
    const float normal[3] = {0, 0, 1};
    stl.append(reinterpret_cast<const char*>(normal), 12);
    for (float x : v) stl.append(reinterpret_cast<const char*>(&x), 4);
    stl += std::string(2, '\0');
  };
  tri({0, 0, 0, 1, 0, 0, 1, 1, 0});
  tri({0, 0, 0, 1, 1, 0, 0, 1, -0.0f});  // −0 welds with +0
  const PolygonSoup soup = readPolygonSoup(scratch().write("square.stl", stl));
  EXPECT_EQ(soup.points.size(), 4u);
  EXPECT_TRUE(inspectPolygons(soup).isDisk());
}

// --- Broken files: a clear one-line error naming the file, never a crash. -----------------

struct BrokenCase {
  const char* file;
  const char* expected;  // part of the message
};

class BrokenFiles : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenFiles, ThrowOneLineInputErrorNamingFileAndProblem) {
  const std::string path = broken(GetParam().file);
  const std::string msg = inputError([&] { readSurface(path); });
  ASSERT_FALSE(msg.empty()) << GetParam().file << " was accepted";
  EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(GetParam().expected), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    HandMade, BrokenFiles,
    ::testing::Values(BrokenCase{"empty.off", "empty file"}, BrokenCase{"garbage.obj", "unknown OBJ statement 'hello'"},
                      BrokenCase{"truncated.off", "truncated"}, BrokenCase{"truncated.ply", "truncated"},
                      BrokenCase{"truncated.stl", "bytes (truncated?)"}, BrokenCase{"no_faces.off", "no faces"},
                      BrokenCase{"index_out_of_range.off", "face 1 refers to vertex 17, but the file has 4 vertices"},
                      BrokenCase{"nan_coordinate.obj", "vertex 2 has a non-finite coordinate"},
                      BrokenCase{"non_manifold_edge.off", "non-manifold, shared by more than two faces"},
                      BrokenCase{"bowtie.off", "bow-tie"}, BrokenCase{"flipped_face.off", "inconsistently oriented"}),
    [](const auto& info) {
      std::string name = info.param.file;
      for (char& c : name)
        if (!std::isalnum((unsigned char)c)) c = '_';
      return name;
    });

TEST(MeshIo, RequireDiskRejectsEveryNonDisk) {
  const struct {
    const char* file;
    const char* expected;
  } cases[] = {{"tetrahedron.off", "closed surface"},         {"two_components.off", "2 connected components"},
               {"annulus.off", "2 boundary loops"},           {"zero_area.obj", "degenerate"},
               {"isolated_vertex.obj", "isolated"}};
  for (const auto& c : cases) {
    const std::string path = broken(c.file);
    EXPECT_NO_THROW(readSurface(path)) << c.file << " is readable as a mesh";
    MeshReport report;
    const std::string msg = inputError([&] { readSurface(path, {true}, &report); });
    EXPECT_EQ(msg.rfind(path + ": not a usable disk: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
    EXPECT_EQ(report.file, path);  // the report is filled before the throw
    EXPECT_FALSE(report.isDisk());
  }
}

TEST(MeshIo, RejectsMissingFilesAndUnknownExtensions) {
  EXPECT_NE(inputError([] { readSurface(broken("does_not_exist.obj")); }).find("cannot open file"), std::string::npos);
  const std::string xyz = scratch().write("points.xyz", "0 0 0\n");
  EXPECT_NE(inputError([&] { readSurface(xyz); }).find("unsupported file type '.xyz'"), std::string::npos);
  const std::string bad = scratch().write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n");
  EXPECT_NE(inputError([&] { readSurface(bad); }).find("line 4: face corner 'x'"), std::string::npos);
  const std::string zero = scratch().write("zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_NE(inputError([&] { readSurface(zero); }).find("is not a vertex index"), std::string::npos);
  const std::string huge = scratch().write("huge.off", "OFF\n999999999 999999999 0\n0 0 0\n");
  EXPECT_NE(inputError([&] { readSurface(huge); }).find("truncated"), std::string::npos);
  const std::string noPly = scratch().write("not.ply", "plyx\n");
  EXPECT_NE(inputError([&] { readSurface(noPly); }).find("not a PLY file"), std::string::npos);
  const std::string badStl = scratch().write("bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n");
  EXPECT_NE(inputError([&] { readSurface(badStl); }).find("missing values after 'vertex'"), std::string::npos);
}

TEST(MeshIo, HugeNumbersInPlyAreErrorsNotUndefinedBehaviour) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string hugeIndex = scratch().write("huge_index.ply", head + "3 0 1 1e30\n");
  EXPECT_NE(inputError([&] { readSurface(hugeIndex); }).find("face 0 refers to a vertex index beyond the 64-bit range"),
            std::string::npos);
  const std::string bigIndex = scratch().write("big_index.ply", head + "3 0 1 4000000000\n");
  EXPECT_NE(inputError([&] { readSurface(bigIndex); }).find("refers to vertex 4000000000"), std::string::npos);
  const std::string hugeList = scratch().write("huge_list.ply", head + "100000000000000000000 0 1 2\n");
  EXPECT_NE(inputError([&] { readSurface(hugeList); }).find("larger than the file"), std::string::npos);
  const std::string negative = scratch().write("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n");
  EXPECT_NE(inputError([&] { readSurface(negative); }).find("refers to vertex -1"), std::string::npos);
}

TEST(MeshIo, LargePolygonIsTriangulatedQuickly) {
  // A 2000-gon (a circle): fan triangulation above the ear-clipping limit, still a disk of the right area.
  std::string obj;
  const int n = 2000;
  for (int i = 0; i < n; ++i)
    obj += "v " + std::to_string(std::cos(2 * M_PI * i / n)) + " " + std::to_string(std::sin(2 * M_PI * i / n)) + " 0\n";
  obj += "f";
  for (int i = 1; i <= n; ++i) obj += " " + std::to_string(i);
  obj += "\n";
  MeshReport r;
  const TriMesh mesh = readSurface(scratch().write("circle.obj", obj), {true}, &r);
  EXPECT_EQ(mesh.n_faces(), (size_t)n - 2);
  EXPECT_NEAR(r.area, M_PI, 1e-3);
}
