#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "mesh/surface_fixtures.hpp"
#include "zome/error.hpp"
#include "zome/field.hpp"

namespace zome {
namespace {

using testing::gridDisk;

Eigen::Vector3d pos(const TriMesh& m, TriMesh::VertexHandle v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// Largest distance of the working copy's rim vertices from the original's rim polyline.
double rimDeviation(const Surface& s) {
  const TriMesh& o = s.original();
  const std::vector<int> loop = boundaryLoop(o);
  double worst = 0;
  for (int w : boundaryLoop(s.working())) {
    const Eigen::Vector3d p = pos(s.working(), TriMesh::VertexHandle(w));
    double best = 1e300;
    for (size_t i = 0; i < loop.size(); ++i)
      best = std::min(best, distanceToSegment(p, pos(o, TriMesh::VertexHandle(loop[i])),
                                              pos(o, TriMesh::VertexHandle(loop[(i + 1) % loop.size()]))));
    worst = std::max(worst, best);
  }
  return worst;
}

std::string messageOf(const TriMesh& m) {
  try {
    Surface s(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool sameBits(const SurfacePoint& a, const SurfacePoint& b) {
  return std::memcmp(a.point.data(), b.point.data(), sizeof(double) * 3) == 0 &&
         std::memcmp(a.normal.data(), b.normal.data(), sizeof(double) * 3) == 0 &&
         std::memcmp(&a.field, &b.field, sizeof(double)) == 0 &&
         std::memcmp(&a.distance, &b.distance, sizeof(double)) == 0 && a.onBoundary == b.onBoundary &&
         a.face == b.face;
}

TEST(Surface, RejectsNonDisksWithAClearMessage) {
  EXPECT_NE(messageOf(TriMesh()).find("no faces"), std::string::npos);
  EXPECT_NE(messageOf(testing::tetrahedron()).find("0 boundary loops"), std::string::npos) << messageOf(testing::tetrahedron());
  EXPECT_NE(messageOf(testing::annulus(16, 1, 2)).find("2 boundary loops"), std::string::npos);
  TriMesh two = gridDisk(3, 1.0);
  {
    const TriMesh other = gridDisk(3, 1.0, [](double, double) { return 5.0; });
    std::vector<TriMesh::VertexHandle> map;
    for (auto v : other.vertices()) map.push_back(two.add_vertex(other.point(v)));
    for (auto f : other.faces()) {
      std::vector<TriMesh::VertexHandle> fv;
      for (auto v : other.fv_range(f)) fv.push_back(map[v.idx()]);
      two.add_face(fv);
    }
  }
  EXPECT_NE(messageOf(two).find("2 connected components"), std::string::npos) << messageOf(two);
  TriMesh nan = gridDisk(3, 1.0);
  nan.set_point(TriMesh::VertexHandle(5), testing::P(NAN, 0, 0));
  EXPECT_NE(messageOf(nan).find("non-finite"), std::string::npos);
}

TEST(Surface, RejectsSharedNonDiskSurfaces) {
  for (const char* name : {"bunny_closed.obj", "head_3loops.off", "suzanne_head_2loops.obj"}) {
    const TriMesh m = testing::loadShared(name);
    if (m.n_faces() == 0) GTEST_SKIP() << "shared mesh not available";
    const std::string msg = messageOf(m);
    EXPECT_NE(msg.find("boundary loops"), std::string::npos) << name << ": " << msg;
  }
}

TEST(Surface, OptionsAreValidated) {
  SurfaceOptions o;
  o.remeshIterations = 0;
  EXPECT_THROW(o.validate(), OptionsError);
  o = {};
  o.sliverAngleDeg = 70;
  EXPECT_THROW(o.validate(), OptionsError);
  o = {};
  o.targetEdgeLength = NAN;
  EXPECT_THROW(Surface(gridDisk(4, 1.0), o), OptionsError);
  o = {};
  o.maxWorkingFaces = 3;
  try {
    o.validate();
    ADD_FAILURE();
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find("maxWorkingFaces"), std::string::npos);
  }
}

TEST(Surface, FineRegularInputIsUsedAsIs) {
  const TriMesh m = gridDisk(20, 2.0);
  SurfaceOptions o;
  o.targetEdgeLength = 0.1;  // the grid's edge length
  const Surface s(m, o);
  EXPECT_FALSE(s.wasRemeshed()) << s.preparation().reason;
  EXPECT_EQ(s.working().n_faces(), m.n_faces());
  EXPECT_NEAR(s.area(), 4.0, 1e-12);
  EXPECT_NEAR(s.bounds().sizes().x(), 2.0, 1e-12);
}

TEST(Surface, CoarseInputIsRemeshedKeepingTheRim) {
  const TriMesh m = gridDisk(4, 2.0, [](double x, double y) { return 0.3 * (x * x - y * y); });
  SurfaceOptions o;
  o.targetEdgeLength = 0.1;
  const Surface s(m, o);
  ASSERT_TRUE(s.wasRemeshed()) << s.preparation().reason;
  const SurfacePreparation& p = s.preparation();
  EXPECT_GT(p.workingFaces, 20 * p.inputFaces);
  EXPECT_EQ(p.workingFaces, static_cast<int>(s.working().n_faces()));
  EXPECT_NEAR(p.workingMeanEdge, 0.1, 0.03);
  EXPECT_EQ(s.original().n_faces(), m.n_faces());  // the original is kept
  // Still a disk, with its rim on the original rim.
  EXPECT_NO_THROW(boundaryLoop(s.working()));
  EXPECT_LT(rimDeviation(s), 1e-7);
  // Every working vertex lies on the original surface (to within the remesher's projection).
  const TriMesh orig = s.original();
  for (auto v : s.working().vertices()) {
    const Eigen::Vector3d q = pos(s.working(), v);
    EXPECT_LT(std::abs(q.z() - 0.3 * (q.x() * q.x() - q.y() * q.y())), 0.05);
  }
}

TEST(Surface, SliversAreRemeshed) {
  // Cells stretched 8:1 give triangles with a 7° angle.
  const TriMesh m = gridDisk(16, 1.0, nullptr, 8.0);
  SurfaceOptions o;
  o.targetEdgeLength = 0.4;
  const Surface s(m, o);
  EXPECT_TRUE(s.wasRemeshed());
  EXPECT_GT(s.preparation().inputSliverShare, 0.9);
  EXPECT_LT(s.preparation().inputMinAngleDeg, 8.0);
  EXPECT_GT(s.preparation().workingMinAngleDeg, 12.0);
  o.allowRemesh = false;
  EXPECT_FALSE(Surface(m, o).wasRemeshed());
}

TEST(Surface, WorkingCopySizeIsCapped) {
  SurfaceOptions o;
  o.targetEdgeLength = 1e-4;  // would be ~500 million faces on a 2 × 2 square
  o.maxWorkingFaces = 2000;
  const Surface s(gridDisk(4, 2.0), o);
  EXPECT_TRUE(s.wasRemeshed());
  EXPECT_LT(s.working().n_faces(), 4000u);
  EXPECT_FALSE(s.preparation().warnings.empty());
}

TEST(Surface, IsolatedVerticesAreDroppedFromTheWorkingCopy) {
  TriMesh m = gridDisk(6, 1.0);
  m.add_vertex(testing::P(3, 3, 3));
  SurfaceOptions o;
  o.targetEdgeLength = 1.0 / 6;
  const Surface s(m, o);
  EXPECT_EQ(s.working().n_vertices() + 1, m.n_vertices());
  EXPECT_EQ(s.original().n_vertices(), m.n_vertices());
  EXPECT_FALSE(s.preparation().warnings.empty());
}

TEST(Surface, ProjectionOnAPlane) {
  SurfaceOptions o;
  o.targetEdgeLength = 0.1;
  Surface s(gridDisk(20, 2.0), o);
  const SurfacePoint above = s.project({0.33, -0.21, 0.5});
  EXPECT_NEAR((above.point - Eigen::Vector3d(0.33, -0.21, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(above.distance, 0.5, 1e-12);
  EXPECT_NEAR(above.normal.z(), 1.0, 1e-12);
  EXPECT_FALSE(above.onBoundary);
  EXPECT_GE(above.face, 0);
  EXPECT_LT(above.face, static_cast<int>(s.working().n_faces()));
  EXPECT_EQ(above.field, 0.0);  // before setStart

  const SurfacePoint below = s.project({0.33, -0.21, -0.5});
  EXPECT_NEAR(below.normal.z(), 1.0, 1e-12);  // the surface's normal, not the side of x
  EXPECT_FALSE(below.onBoundary);

  // Beside the rim: the closest point is on the rim.
  const SurfacePoint past = s.project({1.4, 0.3, 0.2});
  EXPECT_TRUE(past.onBoundary);
  EXPECT_NEAR((past.point - Eigen::Vector3d(1.0, 0.3, 0)).norm(), 0.0, 1e-12);
  const SurfacePoint corner = s.project({1.5, 1.5, 0});
  EXPECT_TRUE(corner.onBoundary);
  EXPECT_NEAR((corner.point - Eigen::Vector3d(1, 1, 0)).norm(), 0.0, 1e-12);
  // Just inside the rim is not on it.
  EXPECT_FALSE(s.project({0.999, 0.3, 0.2}).onBoundary);

  EXPECT_THROW(s.project({NAN, 0, 0}), NumericError);
}

// The closest point of a triangle by its Voronoi regions (Ericson, Real-Time Collision
// Detection 5.1.5): the reference the AABB tree's answer is checked against.
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

TEST(Surface, ProjectionIsTheClosestPointOfAllTriangles) {
  // The AABB tree's traversal tests its boxes in plain doubles (projection_cache.cpp): it must
  // still find the closest point of the whole mesh. Checked against every triangle, for points
  // near a wavy disk (as the search's samples are), over it, beside its rim and far from it.
  SurfaceOptions o;
  o.targetEdgeLength = 0.1;
  const Surface s(gridDisk(24, 2.0, [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); }), o);
  const TriMesh& w = s.working();
  std::vector<std::array<Eigen::Vector3d, 3>> tris;
  for (auto f : w.faces()) {
    std::array<Eigen::Vector3d, 3> t;
    int k = 0;
    for (auto v : w.fv_range(f)) t[k++] = pos(w, v);
    tris.push_back(t);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.6, 1.6), h(-0.8, 0.8);
  int far = 0;
  for (int i = 0; i < 600; ++i) {
    const double scale = i % 10 == 0 ? 4.0 : 1.0;  // one in ten far away
    const Eigen::Vector3d x(scale * u(rng), scale * u(rng), scale * h(rng));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : tris) best = std::min(best, (closestOnTriangle(x, t[0], t[1], t[2]) - x).norm());
    const SurfacePoint p = s.projectUncached(x);
    EXPECT_NEAR(p.distance, best, 1e-12 * (1 + best)) << "query " << x.transpose();
    EXPECT_NEAR((p.point - x).norm(), p.distance, 1e-12 * (1 + best));
    far += best > 1.0;
  }
  EXPECT_GT(far, 20);
}

TEST(Surface, ProjectionWithinALimitIsTheProjectionOrSaysFar) {
  // projectWithin(x, L): within L of S the same projection as project(x), bit for bit (the
  // engine's models must not change); farther, a point marked far at distance >= about L from x
  // (so every distance rule below L refuses it), whatever side of the rim x lies on.
  SurfaceOptions o;
  o.targetEdgeLength = 0.1;
  o.cacheEntries = 0;
  Surface s(gridDisk(24, 2.0, [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); }), o);
  s.setStart({0, 0, 0});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.6, 1.6), h(-0.9, 0.9);
  const double limit = 0.35;
  int within = 0, far = 0, farBesideRim = 0;
  for (int i = 0; i < 800; ++i) {
    const Eigen::Vector3d x(u(rng), u(rng), h(rng));
    const SurfacePoint full = s.projectUncached(x);
    const SurfacePoint p = s.projectWithin(x, limit);
    if (full.distance <= limit) {
      ++within;
      EXPECT_FALSE(p.far) << x.transpose();
      EXPECT_TRUE(sameBits(p, full)) << x.transpose();
      EXPECT_EQ(p.rimDistance, full.rimDistance);
    } else if (p.far) {
      ++far;
      farBesideRim += full.onBoundary;
      EXPECT_NEAR(p.distance, limit, 1e-12);
      EXPECT_NEAR((p.point - x).norm(), p.distance, 1e-15);
      EXPECT_LT(p.distance, full.distance);  // never beyond the truth: a lower bound
    } else {
      EXPECT_TRUE(sameBits(p, full)) << "a far point without the mark is the projection " << x.transpose();
    }
  }
  EXPECT_GT(within, 100);
  EXPECT_GT(far, 100);
  EXPECT_GT(farBesideRim, 10);
  EXPECT_THROW(s.projectWithin({NAN, 0, 0}, limit), NumericError);
  // Limits that bound nothing: the full projection (an infinite or NaN limit, or one too small
  // to move the query's coordinate).
  const Eigen::Vector3d x(0.3, -0.2, 0.5);
  for (double none : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 1e-300})
    EXPECT_TRUE(sameBits(s.projectWithin(x, none), s.projectUncached(x))) << none;
}

TEST(Surface, NormalsAreInterpolated) {
  const TriMesh cap = testing::sphereCap(12, 32, 1.0, 70.0);
  SurfaceOptions o;
  o.allowRemesh = false;
  const Surface s(cap, o);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d x(u(rng), u(rng), 1.3);
    const SurfacePoint p = s.project(x);
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    // On a sphere the normal is the radial direction (to within the tessellation).
    EXPECT_GT(p.normal.dot(p.point.normalized()), 0.995);
  }
}

TEST(Surface, FieldAfterSetStart) {
  SurfaceOptions o;
  o.targetEdgeLength = 0.1;
  Surface s(gridDisk(20, 2.0, [](double x, double y) { return 0.2 * x * y; }), o);
  EXPECT_TRUE(s.field().empty());
  EXPECT_TRUE(s.startVertices().empty());
  const Eigen::Vector3d start(0.13, 0.07, 0.2 * 0.13 * 0.07);
  s.setStart(start);
  ASSERT_EQ(s.field().size(), s.working().n_vertices());
  ASSERT_EQ(s.startVertices().size(), 3u);  // the face holding π(start)
  EXPECT_NEAR(s.project(start).field, 0.0, 1e-15);
  EXPECT_NEAR(s.project({0.999, 0.5, 0.1}).field, 1.0, 0.02);
  double prev = 0;
  for (double x = 0.2; x < 1.0; x += 0.1) {  // arrival time grows towards the rim
    const double g = s.project({x, 0.07, 0.0}).field;
    EXPECT_GT(g, prev);
    EXPECT_LE(g, 1.0);
    prev = g;
  }
  s.setStartVertex(0);  // a corner of the original: the nearest interior vertex takes G = 0
  ASSERT_EQ(s.startVertices().size(), 1u);
  EXPECT_FALSE(s.working().is_boundary(TriMesh::VertexHandle(s.startVertices()[0])));
  EXPECT_THROW(s.setStartVertex(-1), InputError);
  EXPECT_THROW(s.setStartVertex(100000), InputError);
  EXPECT_THROW(s.setStart({NAN, 0, 0}), InputError);
}

TEST(Surface, HarmonicCentreOfASymmetricDisk) {
  SurfaceOptions o;
  o.targetEdgeLength = 0.1;
  const Surface s(gridDisk(20, 2.0), o);
  EXPECT_LT(s.harmonicCentre().norm(), 1e-12);
  EXPECT_EQ(s.harmonicCentre(), pos(s.working(), TriMesh::VertexHandle(s.harmonicCentreVertex())));
}

TEST(Surface, CacheNeverChangesResults) {
  SurfaceOptions o;
  o.targetEdgeLength = 0.07;
  Surface s(gridDisk(6, 2.0, [](double x, double y) { return 0.4 * std::sin(2 * x) * y; }), o);
  s.setStart({0, 0, 0});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  std::vector<Eigen::Vector3d> queries;
  for (int i = 0; i < 400; ++i) queries.emplace_back(u(rng), u(rng), 0.5 * u(rng));
  // Repeat every query (the engine's pattern), in a scrambled order, from several threads.
  std::vector<Eigen::Vector3d> all;
  for (int r = 0; r < 5; ++r) all.insert(all.end(), queries.begin(), queries.end());
  std::shuffle(all.begin(), all.end(), rng);
  const long n = static_cast<long>(all.size());
  std::vector<SurfacePoint> cached(n);
#pragma omp parallel for schedule(dynamic, 7)
  for (long i = 0; i < n; ++i) cached[i] = s.project(all[i]);
  for (long i = 0; i < n; ++i) ASSERT_TRUE(sameBits(cached[i], s.projectUncached(all[i]))) << i;
  const ProjectionCacheStats st = s.cacheStats();
  EXPECT_EQ(st.hits + st.misses, static_cast<uint64_t>(n));
  EXPECT_GE(st.hits, static_cast<uint64_t>(n) - 2 * queries.size());  // at most a race per first query
  EXPECT_LE(st.entries, queries.size());

  // A tiny cache (constantly emptied) and no cache give the same answers.
  o.cacheEntries = 64;
  Surface small(gridDisk(6, 2.0, [](double x, double y) { return 0.4 * std::sin(2 * x) * y; }), o);
  o.cacheEntries = 0;
  Surface none(gridDisk(6, 2.0, [](double x, double y) { return 0.4 * std::sin(2 * x) * y; }), o);
  small.setStart({0, 0, 0});
  none.setStart({0, 0, 0});
  for (long i = 0; i < n; ++i) {
    ASSERT_TRUE(sameBits(cached[i], small.project(all[i]))) << i;
    ASSERT_TRUE(sameBits(cached[i], none.project(all[i]))) << i;
  }
  EXPECT_LE(small.cacheStats().entries, 64u);
  EXPECT_EQ(none.cacheStats().hits, 0u);
}

TEST(Surface, SharedDiskSurfacesArePrepared) {
  // Every shared disk at the density of a ~150-panel model: a disk with the same rim, close to
  // the original (remeshing at b0/4 rounds sharp features off by a fraction of b0).
  for (const char* name : {"bunny_head_disk.obj", "cow_head_disk.obj", "hemisphere_disk.obj", "lion_head_disk.off",
                           "nefertiti_disk.off", "suzanne_face_disk.obj", "three_peaks_disk.off"}) {
    const TriMesh m = testing::loadShared(name);
    if (m.n_faces() == 0) GTEST_SKIP() << "shared mesh not available";
    double area = 0;
    for (auto f : m.faces()) area += m.calc_face_area(f);
    const double b0 = std::sqrt(area / (150 * 0.6));
    SurfaceOptions o;
    o.targetEdgeLength = b0 / 4;
    Surface s(m, o);
    EXPECT_NO_THROW(boundaryLoop(s.working())) << name;
    EXPECT_LT(rimDeviation(s), 1e-6 * b0) << name;
    EXPECT_GT(s.preparation().workingMinAngleDeg, s.wasRemeshed() ? 5.0 : 0.0) << name;
    s.setStart(s.harmonicCentre());
    EXPECT_NEAR(s.project(s.harmonicCentre()).field, 0.0, 1e-12) << name;
    // Original vertices are close to the working copy.
    double worst = 0;
    for (auto v : m.vertices()) worst = std::max(worst, s.project(pos(m, v)).distance);
    EXPECT_LT(worst, 0.5 * b0) << name;  // cow: 0.19 b0 (-O3), 0.33 b0 (-O1 sanitizer build)
    std::printf("%-24s b0 %.4g: %d -> %d faces, rim %.2g b0, original-to-working max %.3f b0\n", name, b0,
                s.preparation().inputFaces, s.preparation().workingFaces, rimDeviation(s) / b0, worst / b0);
  }
}

}  // namespace
}  // namespace zome
