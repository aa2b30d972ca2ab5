#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/surface_fixtures.hpp"
#include "zome/error.hpp"

namespace zome {
namespace {

using testing::gridDisk;
using testing::polarDisk;

Eigen::Vector3d pos(const TriMesh& m, int v) {
  const auto& p = m.point(TriMesh::VertexHandle(v));
  return {p[0], p[1], p[2]};
}

int nearestVertex(const TriMesh& m, const Eigen::Vector3d& x) {
  int best = 0;
  for (auto v : m.vertices())
    if ((pos(m, v.idx()) - x).norm() < (pos(m, best) - x).norm()) best = v.idx();
  return best;
}

TEST(HarmonicField, ZeroAtSourceOneOnBoundaryInUnitInterval) {
  const TriMesh m = gridDisk(16, 2.0, [](double x, double y) { return 0.3 * x * y; });
  const int src = nearestVertex(m, {0.25, -0.125, 0});
  const std::vector<double> g = harmonicField(m, {src});
  ASSERT_EQ(g.size(), m.n_vertices());
  EXPECT_EQ(g[src], 0.0);
  for (auto v : m.vertices()) {
    EXPECT_GE(g[v.idx()], 0.0);
    EXPECT_LE(g[v.idx()], 1.0);
    if (m.is_boundary(v)) {
      EXPECT_EQ(g[v.idx()], 1.0) << v.idx();
    }
    if (!m.is_boundary(v) && v.idx() != src) {
      EXPECT_GT(g[v.idx()], 0.0);
      EXPECT_LT(g[v.idx()], 1.0);
    }
  }
}

TEST(HarmonicField, MaximumPrincipleAndNoInteriorExtrema) {
  // An irregular mesh: a polar disk with a lifted, sheared embedding (connectivity decides G).
  const TriMesh m = polarDisk(9, 23, 1.0, [](double x, double y) { return testing::P(x + 0.2 * y, y, x * x); });
  const int src = nearestVertex(m, {0.3, 0.2, 0.09});
  const std::vector<double> g = harmonicField(m, {src});
  for (auto v : m.vertices()) {
    if (m.is_boundary(v) || v.idx() == src) continue;
    double lo = 2, hi = -1, sum = 0;
    int deg = 0;
    for (auto w : m.vv_range(v)) lo = std::min(lo, g[w.idx()]), hi = std::max(hi, g[w.idx()]), sum += g[w.idx()], ++deg;
    // Harmonic: the value is the mean of the neighbours, hence strictly between min and max
    // unless they are all equal: no interior local extremum.
    EXPECT_NEAR(g[v.idx()], sum / deg, 1e-9);
    EXPECT_GE(g[v.idx()], lo - 1e-12);
    EXPECT_LE(g[v.idx()], hi + 1e-12);
    EXPECT_LT(lo, hi);
  }
}

TEST(HarmonicField, SeveralSources) {
  const TriMesh m = gridDisk(12, 1.0);
  const int a = nearestVertex(m, {-0.2, 0, 0}), b = nearestVertex(m, {0.2, 0, 0});
  const std::vector<double> g = harmonicField(m, {a, b, a});
  EXPECT_EQ(g[a], 0.0);
  EXPECT_EQ(g[b], 0.0);
  // The symmetric configuration gives a symmetric field.
  const int c = nearestVertex(m, {0, 0.25, 0}), d = nearestVertex(m, {0, -0.25, 0});
  EXPECT_NEAR(g[c], g[d], 1e-9);
  EXPECT_GT(g[c], 0.0);
}

TEST(HarmonicField, RejectsBadSourcesAndDomains) {
  const TriMesh m = gridDisk(4, 1.0);
  EXPECT_THROW(harmonicField(m, {}), InputError);
  EXPECT_THROW(harmonicField(m, {-1}), InputError);
  EXPECT_THROW(harmonicField(m, {static_cast<int>(m.n_vertices())}), InputError);
  EXPECT_THROW(harmonicField(m, {0}), InputError);  // a corner: on the boundary
  try {
    harmonicField(m, {0});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boundary"), std::string::npos) << e.what();
  }
  EXPECT_THROW(harmonicField(testing::tetrahedron(), {0}), InputError);  // closed: no rim

  TriMesh withIsolated = gridDisk(4, 1.0);
  withIsolated.add_vertex(testing::P(5, 5, 5));
  const int centre = nearestVertex(withIsolated, {0, 0, 0});
  try {
    harmonicField(withIsolated, {centre});
    ADD_FAILURE() << "an isolated vertex must be reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("isolated"), std::string::npos) << e.what();
  }
}

TEST(DiscParametrization, BoundaryOnCircleInteriorHarmonic) {
  const TriMesh m = gridDisk(10, 3.0, [](double x, double y) { return std::sin(x) * y; }, 1.7);
  const std::vector<Eigen::Vector2d> uv = harmonicDiscParametrization(m);
  const std::vector<int> loop = boundaryLoop(m);
  EXPECT_EQ(loop.size(), 40u);
  std::vector<char> onLoop(m.n_vertices(), 0);
  for (int v : loop) {
    onLoop[v] = 1;
    EXPECT_NEAR(uv[v].norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(uv[loop[0]].x(), 1.0, 1e-12);
  for (auto v : m.vertices()) {
    if (onLoop[v.idx()]) continue;
    EXPECT_LT(uv[v.idx()].norm(), 1.0);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    int deg = 0;
    for (auto w : m.vv_range(v)) mean += uv[w.idx()], ++deg;
    EXPECT_LT((uv[v.idx()] - mean / deg).norm(), 1e-9);
  }
}

TEST(DiscParametrization, RejectsNonDisks) {
  try {
    boundaryLoop(testing::annulus(12, 1.0, 2.0));
    ADD_FAILURE() << "two loops must be rejected";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 boundary loops"), std::string::npos) << e.what();
  }
  EXPECT_THROW(harmonicDiscParametrization(testing::tetrahedron()), InputError);
  EXPECT_THROW(harmonicCentreVertex(testing::annulus(12, 1.0, 2.0)), InputError);
}

TEST(HarmonicCentre, SymmetricDisksCentreInTheMiddle) {
  // Rotationally symmetric: exactly the centre vertex.
  const TriMesh polar = polarDisk(6, 16, 1.0);
  EXPECT_EQ(harmonicCentreVertex(polar), 0);
  // Union-jack grid, odd and even resolutions, stretched into a rectangle: the middle vertex.
  for (int n : {8, 14}) {
    const TriMesh g = gridDisk(n, 2.0, nullptr, 1.5);
    const int c = harmonicCentreVertex(g);
    EXPECT_LT(pos(g, c).norm(), 1e-12) << "n = " << n;
  }
  // A cap of a sphere: the pole.
  const TriMesh cap = testing::sphereCap(8, 20, 2.0);
  EXPECT_EQ(harmonicCentreVertex(cap), 0);
}

TEST(HarmonicCentre, InteriorVertexOfATrapezoid) {
  // No symmetry across y: the centre is an interior vertex, off the middle towards the wide side.
  const TriMesh g = gridDisk(12, 1.0, nullptr);
  TriMesh t = g;
  for (auto v : t.vertices()) {
    auto p = t.point(v);
    p[0] *= 1.0 + 1.2 * (p[1] + 0.5);
    t.set_point(v, p);
  }
  const int c = harmonicCentreVertex(t);
  EXPECT_FALSE(t.is_boundary(TriMesh::VertexHandle(c)));
  EXPECT_EQ(harmonicCentreVertex(t), c);
  EXPECT_NEAR(pos(t, c).x(), 0.0, 1e-12);  // still symmetric in x
  EXPECT_GT(pos(t, c).y(), -0.01);
}

TEST(HarmonicCentre, RealHemisphereCentreNearThePole) {
  const TriMesh m = testing::loadShared("hemisphere_disk.obj");
  if (m.n_vertices() == 0) GTEST_SKIP() << "shared mesh not available";
  const Eigen::Vector3d c = pos(m, harmonicCentreVertex(m));
  double zmin = 1e9, zmax = -1e9;
  for (auto v : m.vertices()) zmin = std::min(zmin, pos(m, v.idx()).z()), zmax = std::max(zmax, pos(m, v.idx()).z());
  // The pole is the highest point; the centre lies in the top tenth of the height.
  EXPECT_GT(c.z(), zmax - 0.1 * (zmax - zmin));
}

TEST(HarmonicField, LargeMeshSolves) {
  // About 20k vertices (the working-copy size of a 1500-panel model); see docs for timings.
  const TriMesh m = gridDisk(140, 1.0, [](double x, double y) { return 0.2 * std::sin(3 * x) * std::cos(2 * y); });
  ASSERT_GT(m.n_vertices(), 19000u);
  const int src = nearestVertex(m, {0, 0, 0});
  const std::vector<double> g = harmonicField(m, {src});
  // Radially increasing on a ray from the source.
  double prev = -1;
  for (double x = 0.0; x <= 0.5; x += 0.05) {
    const double gx = g[nearestVertex(m, {x, 0, 0.2 * std::sin(3 * x)})];
    EXPECT_GE(gx, prev);
    prev = gx;
  }
  EXPECT_EQ(prev, 1.0);
}

}  // namespace
}  // namespace zome
