// Huge inputs: a surface far denser than the target edge length needs is simplified by edge
// collapse before remeshing (docs/surface.md §2), with its rim kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "zome/mesh_io.hpp"
#include "zome/surface.hpp"

using namespace zome;

namespace {

// Splits every triangle into four at its edge midpoints, `levels` times.
PolygonSoup subdivided(PolygonSoup soup, int levels) {
  for (; levels > 0; --levels) {
    std::map<std::pair<int, int>, int> mid;
    auto at = [&](int a, int b) {
      auto [it, fresh] = mid.emplace(std::minmax(a, b), (int)soup.points.size());
      if (fresh) soup.points.push_back(0.5 * (soup.points[(size_t)a] + soup.points[(size_t)b]));
      return it->second;
    };
    std::vector<std::vector<int>> faces;
    for (const auto& f : soup.faces) {
      const int ab = at(f[0], f[1]), bc = at(f[1], f[2]), ca = at(f[2], f[0]);
      faces.push_back({f[0], ab, ca});
      faces.push_back({ab, f[1], bc});
      faces.push_back({ca, bc, f[2]});
      faces.push_back({ab, bc, ca});
    }
    soup.faces = std::move(faces);
  }
  return soup;
}

double rimLength(const TriMesh& m) {
  double len = 0;
  for (auto h : m.halfedges())
    if (m.is_boundary(h)) len += (m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h))).norm();
  return len;
}

}  // namespace

TEST(HugeInput, ADenseDiskIsSimplifiedBeforeRemeshingAndKeepsItsRim) {
  const PolygonSoup hemi = readPolygonSoup(std::string(ZOME_MESHES) + "/hemisphere_disk.obj");
  const TriMesh dense = surfaceFromPolygons(subdivided(hemi, 2));  // 828 × 16 = 13 248 faces
  ASSERT_EQ(dense.n_faces(), 13248u);
  SurfaceOptions o;
  // An equilateral mesh of edge 0.15 over the hemisphere (area ≈ 2π) has ~645 faces: the input
  // has more than 4 × that, so it is collapsed to ~1 290 faces, then remeshed.
  o.targetEdgeLength = 0.15;
  const Surface s(dense, o);
  const SurfacePreparation& p = s.preparation();
  EXPECT_TRUE(p.simplified) << p.reason;
  EXPECT_TRUE(p.remeshed);
  EXPECT_NE(p.reason.find("edge collapse"), std::string::npos) << p.reason;
  EXPECT_LE(p.simplifiedFaces, 1400);
  EXPECT_GE(p.simplifiedFaces, 1100);
  EXPECT_LT(p.workingFaces, 2000);
  // The rim polyline is kept: the same length (remeshing only splits and collapses along it).
  EXPECT_NEAR(rimLength(s.working()), rimLength(dense), 0.01 * rimLength(dense));
  EXPECT_NEAR(s.area(), 2 * M_PI, 0.05);

  // The same surface at its own density is not simplified.
  const Surface plain(surfaceFromPolygons(hemi), o);
  EXPECT_FALSE(plain.preparation().simplified);
}
