// The inspection report: every count on small hand-made cases whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "zome/error.hpp"
#include "zome/inspect.hpp"
#include "zome/mesh_io.hpp"

using namespace zome;

namespace {

std::string broken(const std::string& name) { return std::string(ZOME_TEST_DATA) + "/broken/" + name; }

PolygonSoup soupOf(std::vector<Eigen::Vector3d> points, std::vector<std::vector<int>> faces) {
  PolygonSoup s;
  s.file = "memory";
  s.format = "off";
  s.points = std::move(points);
  s.faces = std::move(faces);
  return s;
}

/// An n × m grid torus: every quad split into two triangles. χ = 0, genus 1, closed.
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

TEST(Inspect, NonManifoldEdge) {
  const MeshReport r = inspectSurface(broken("non_manifold_edge.off"));
  EXPECT_EQ(r.vertices, 5u);
  EXPECT_EQ(r.faces, 3u);
  EXPECT_EQ(r.nonManifoldEdges, 1u);
  EXPECT_EQ(r.firstNonManifoldEdge, (std::array<long, 2>{0, 1}));
  EXPECT_FALSE(r.isManifold());
  EXPECT_EQ(r.genus, -1);
  EXPECT_NE(r.diskProblem().find("edge (0, 1)"), std::string::npos) << r.diskProblem();
}

TEST(Inspect, BowTieVertex) {
  const MeshReport r = inspectSurface(broken("bowtie.off"));
  EXPECT_EQ(r.nonManifoldEdges, 0u);
  EXPECT_EQ(r.nonManifoldVertices, 1u);
  EXPECT_EQ(r.firstNonManifoldVertex, 0);
  EXPECT_EQ(r.components, 1u);  // connected through the shared vertex
  EXPECT_FALSE(r.isManifold());
  EXPECT_NE(r.diskProblem().find("vertex 0"), std::string::npos);
}

TEST(Inspect, ClosedTetrahedron) {
  const MeshReport r = inspectSurface(broken("tetrahedron.off"));
  EXPECT_EQ(r.vertices, 4u);
  EXPECT_EQ(r.edges, 6u);
  EXPECT_EQ(r.boundaryLoops, 0u);
  EXPECT_EQ(r.boundaryEdges, 0u);
  EXPECT_EQ(r.eulerCharacteristic, 2);
  EXPECT_EQ(r.genus, 0);
  EXPECT_TRUE(r.isManifold());
  EXPECT_FALSE(r.isDisk());
  EXPECT_NE(r.diskProblem().find("closed surface"), std::string::npos);
  EXPECT_DOUBLE_EQ(r.area, 1.5 + std::sqrt(3.0) / 2);
}

TEST(Inspect, TwoComponentsAndAnnulus) {
  const MeshReport two = inspectSurface(broken("two_components.off"));
  EXPECT_EQ(two.components, 2u);
  EXPECT_EQ(two.boundaryLoops, 2u);
  EXPECT_EQ(two.eulerCharacteristic, 2);
  EXPECT_EQ(two.genus, 0);
  EXPECT_NE(two.diskProblem().find("2 connected components"), std::string::npos);

  const MeshReport ring = inspectSurface(broken("annulus.off"));
  EXPECT_EQ(ring.components, 1u);
  EXPECT_EQ(ring.boundaryLoops, 2u);
  EXPECT_EQ(ring.boundaryEdges, 8u);
  EXPECT_EQ(ring.eulerCharacteristic, 0);
  EXPECT_EQ(ring.genus, 0);
  EXPECT_DOUBLE_EQ(ring.area, 8.0);
  EXPECT_NE(ring.diskProblem().find("2 boundary loops"), std::string::npos);
}

TEST(Inspect, ZeroAreaFaceIsDegenerateAndLeftOutOfTopology) {
  const MeshReport r = inspectSurface(broken("zero_area.obj"));
  EXPECT_EQ(r.degenerateFaces, 1u);
  EXPECT_EQ(r.firstDegenerateFace, 2);
  EXPECT_EQ(r.isolatedVertices, 0u);  // vertex 4 is used, by the degenerate face
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.eulerCharacteristic, 1);  // the rest is a disk
  EXPECT_FALSE(r.isManifold());
  EXPECT_NE(r.diskProblem().find("degenerate"), std::string::npos);
}

TEST(Inspect, NanIsolatedAndFlipped) {
  const MeshReport nan = inspectSurface(broken("nan_coordinate.obj"));
  EXPECT_EQ(nan.nonFiniteCoordinates, 1u);
  EXPECT_EQ(nan.firstNonFiniteVertex, 2);
  EXPECT_EQ(nan.faces, 2u);
  EXPECT_NE(nan.diskProblem().find("NaN or infinite"), std::string::npos);
  EXPECT_TRUE(std::isfinite(nan.area));

  const MeshReport iso = inspectSurface(broken("isolated_vertex.obj"));
  EXPECT_EQ(iso.isolatedVertices, 1u);
  EXPECT_EQ(iso.firstIsolatedVertex, 3);
  EXPECT_TRUE(iso.isManifold());
  EXPECT_FALSE(iso.isDisk());
  EXPECT_EQ(iso.eulerCharacteristic, 1);  // over the used vertices

  const MeshReport flip = inspectSurface(broken("flipped_face.off"));
  EXPECT_EQ(flip.inconsistentOrientation, 1u);
  EXPECT_EQ(flip.firstInconsistentEdge, (std::array<long, 2>{0, 2}));
  EXPECT_EQ(flip.genus, -1);
  EXPECT_FALSE(flip.isManifold());
}

TEST(Inspect, DuplicateAndRepeatedCornerFaces) {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const MeshReport dup = inspectPolygons(soupOf(pts, {{0, 1, 2}, {0, 2, 3}, {2, 0, 1}}));
  EXPECT_EQ(dup.duplicateFaces, 1u);
  EXPECT_EQ(dup.firstDuplicateFace, 2);
  EXPECT_GT(dup.inconsistentOrientation + dup.nonManifoldEdges, 0u);
  EXPECT_NE(dup.diskProblem().find("repeats the vertices"), std::string::npos);

  const MeshReport rep = inspectPolygons(soupOf(pts, {{0, 1, 2}, {0, 2, 3}, {0, 0, 1}}));
  EXPECT_EQ(rep.degenerateFaces, 1u);
  EXPECT_EQ(rep.firstDegenerateFace, 2);
  try {
    surfaceFromPolygons(soupOf(pts, {{0, 1, 2}, {0, 2, 3}, {0, 0, 1}}));
    ADD_FAILURE() << "a face with a repeated corner was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("face 2 uses a vertex twice"), std::string::npos) << e.what();
  }
}

TEST(Inspect, TorusHasGenusOne) {
  const MeshReport r = inspectPolygons(torus(8, 6));
  EXPECT_EQ(r.eulerCharacteristic, 0);
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.boundaryLoops, 0u);
  EXPECT_TRUE(r.isManifold());
  EXPECT_EQ(r.edges, 3u * 48);
  // A disk cut from it: drop one vertex's six triangles → one hole, but still a handle.
  PolygonSoup cut = torus(8, 6);
  std::vector<std::vector<int>> kept;
  for (const auto& f : cut.faces)
    if (std::find(f.begin(), f.end(), 0) == f.end()) kept.push_back(f);
  cut.faces = kept;
  const MeshReport h = inspectPolygons(cut);
  EXPECT_EQ(h.boundaryLoops, 1u);
  EXPECT_EQ(h.genus, 1);
  EXPECT_EQ(h.eulerCharacteristic, -1);
  EXPECT_EQ(h.isolatedVertices, 1u);
}

TEST(Inspect, PolygonsCountedAsWritten) {
  // A quad and a pentagon sharing an edge: topology of the polygons, not of a triangulation.
  const MeshReport r = inspectPolygons(
      soupOf({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2.5, 0.5, 0}, {2, 1, 0}}, {{0, 1, 2, 3}, {1, 4, 5, 6, 2}}));
  EXPECT_EQ(r.faces, 2u);
  EXPECT_EQ(r.nonTriangleFaces, 2u);
  EXPECT_EQ(r.edges, 8u);
  EXPECT_EQ(r.eulerCharacteristic, 1);
  EXPECT_TRUE(r.isDisk());
  EXPECT_DOUBLE_EQ(r.area, 2.25);
  EXPECT_DOUBLE_EQ(r.minEdgeLength, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(r.maxEdgeLength, 1.0);
  EXPECT_EQ(r.bounds.max(), Eigen::Vector3d(2.5, 1, 0));
}

TEST(Inspect, JsonAndTextOfADisk) {
  const MeshReport r = inspectSurface(std::string(ZOME_MESHES) + "/hemisphere_disk.obj");
  ASSERT_TRUE(r.isDisk()) << r.diskProblem();
  const nlohmann::json j = r.toJson();
  EXPECT_EQ(j["format"], "obj");
  EXPECT_EQ(j["vertices"], 442);
  EXPECT_EQ(j["faces"], 828);
  EXPECT_EQ(j["boundary_loops"], 1);
  EXPECT_EQ(j["euler_characteristic"], 1);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["disk"], true);
  EXPECT_EQ(j["disk_problem"], "");
  EXPECT_TRUE(j["first_defect_at"].empty());
  EXPECT_NEAR(j["bounds"]["size"][0].get<double>(), 2.0, 0.01);
  const std::string text = r.toText();
  EXPECT_NE(text.find("vertices             442"), std::string::npos) << text;
  EXPECT_NE(text.find("usable disk: yes"), std::string::npos) << text;

  const MeshReport t = inspectSurface(broken("tetrahedron.off"));
  EXPECT_NE(t.toText().find("usable disk: no: closed surface"), std::string::npos);
  EXPECT_EQ(t.toJson()["disk"], false);
}

TEST(Inspect, ThrowsOnlyForUnreadableFiles) {
  EXPECT_THROW(inspectSurface(broken("garbage.obj")), InputError);
  EXPECT_THROW(inspectSurface(broken("empty.off")), InputError);
  EXPECT_NO_THROW(inspectSurface(broken("non_manifold_edge.off")));
  EXPECT_NO_THROW(inspectSurface(broken("nan_coordinate.obj")));
}
