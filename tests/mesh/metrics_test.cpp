#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/surface_fixtures.hpp"
#include "zome/error.hpp"
#include "zome/lattice.hpp"

namespace zome {
namespace {

// b0 along x and y: 2φ² = 2 + 2φ.
const Golden kB{2, 2};
const Golden kZero{0, 0};

/// A square b0 × b0 panel of four blue b0 struts in the plane z = 0 (CCW seen from +z), its
/// middle at the world origin, lattice scaled by `scale`.
ZomeModel squareModel(double scale, double lift = 0.0, bool flip = false) {
  ZomeModel m;
  m.transform.scale = scale;
  const double b0 = scale * Lattice::b0Length();
  m.transform.translation = {-b0 / 2, -b0 / 2, lift};
  m.nodes = {GVec3{kZero, kZero, kZero}, GVec3{kB, kZero, kZero}, GVec3{kB, kB, kZero}, GVec3{kZero, kB, kZero}};
  m.panels = {flip ? std::vector<int>{0, 3, 2, 1} : std::vector<int>{0, 1, 2, 3}};
  return m;
}

double dilatedSquareArea(double side, double r) { return side * side + 4 * side * r + M_PI * r * r; }

// The distance map of the studio: each surface vertex to the nearest panel point, against the
// closed form for a square panel (distance to a square in its plane, plus the lift).
TEST(SurfaceToModelDistances, MatchesTheDistanceToASquare) {
  const double scale = 0.1, lift = 0.03;
  const double b0 = scale * Lattice::b0Length();
  const ZomeModel model = squareModel(scale, lift);
  const TriMesh plane = testing::gridDisk(16, 4 * b0);
  const std::vector<double> d = surfaceToModelDistances(plane, model);
  ASSERT_EQ(d.size(), plane.n_vertices());
  for (auto v : plane.vertices()) {
    const auto p = plane.point(v);
    const double dx = std::max(0.0, std::fabs(p[0]) - b0 / 2), dy = std::max(0.0, std::fabs(p[1]) - b0 / 2);
    EXPECT_NEAR(d[v.idx()], std::sqrt(dx * dx + dy * dy + lift * lift), 1e-12) << v.idx();
  }
  ZomeModel empty;
  for (double x : surfaceToModelDistances(plane, empty)) EXPECT_TRUE(std::isinf(x));
  ZomeModel bad = model;
  bad.panels = {{0, 1, 7}};
  EXPECT_THROW(surfaceToModelDistances(plane, bad), InputError);
}

TEST(ErrorMetrics, FlatPanelOnAPlane) {
  const double scale = 0.1;
  const double b0 = scale * Lattice::b0Length();
  const ZomeModel model = squareModel(scale);
  const TriMesh plane = testing::gridDisk(32, 4 * b0);  // side 4·b0, centred on the panel
  const ErrorMetrics e = measureModel(model, plane, b0);
  EXPECT_NEAR(e.meanDistance, 0.0, 1e-12);
  EXPECT_NEAR(e.rmsDistance, 0.0, 1e-12);
  EXPECT_NEAR(e.maxDistance, 0.0, 1e-12);
  EXPECT_NEAR(e.meanNormalDeviationDeg, 0.0, 1e-5);
  EXPECT_NEAR(e.modelArea, b0 * b0, 1e-12);
  EXPECT_NEAR(e.surfaceArea, 16 * b0 * b0, 1e-12);
  EXPECT_EQ(e.panelSamples, 25);
  // Covered: the square dilated by b0/2 (a rounded square), of the 16 b0² plane.
  EXPECT_NEAR(e.coverage, dilatedSquareArea(1, 0.5) / 16, 0.01);
}

TEST(ErrorMetrics, LiftedPanel) {
  const double scale = 0.1;
  const double b0 = scale * Lattice::b0Length();
  const ZomeModel model = squareModel(scale, 0.25 * b0);
  const ErrorMetrics e = measureModel(model, testing::gridDisk(32, 4 * b0), b0);
  EXPECT_NEAR(e.meanDistance, 0.25, 1e-12);
  EXPECT_NEAR(e.rmsDistance, 0.25, 1e-12);
  EXPECT_NEAR(e.maxDistance, 0.25, 1e-12);
  // Within b0/2 of a square at height b0/4: the square dilated by √(0.5² − 0.25²) b0.
  EXPECT_NEAR(e.coverage, dilatedSquareArea(1, std::sqrt(0.25 - 0.0625)) / 16, 0.01);
}

TEST(ErrorMetrics, FullCoverageAndNormalDeviation) {
  const double scale = 0.1;
  const double b0 = scale * Lattice::b0Length();
  // The plane is exactly the panel: full coverage.
  const ErrorMetrics e = measureModel(squareModel(scale), testing::gridDisk(8, b0), b0);
  EXPECT_NEAR(e.coverage, 1.0, 1e-12);
  // Wound the other way: the panel faces away from the surface normal.
  const ErrorMetrics f = measureModel(squareModel(scale, 0.0, true), testing::gridDisk(8, b0), b0);
  EXPECT_NEAR(f.meanNormalDeviationDeg, 180.0, 1e-6);
  EXPECT_NEAR(f.maxNormalDeviationDeg, 180.0, 1e-6);
  // A tilted surface z = x·tan 10°: the flat panel deviates by 10°.
  const double t = std::tan(10 * M_PI / 180);
  const ErrorMetrics g = measureModel(squareModel(scale), testing::gridDisk(8, 3 * b0, [&](double x, double) { return t * x; }), b0);
  EXPECT_NEAR(g.meanNormalDeviationDeg, 10.0, 1e-6);
  // Distance of the panel's samples to the tilted plane: |x sin 10°| averaged over the samples.
  EXPECT_GT(g.meanDistance, 0.0);
  EXPECT_NEAR(g.maxDistance, 0.5 * std::sin(10 * M_PI / 180), 1e-9);
}

TEST(ErrorMetrics, SheetsCountHowOftenTheModelLiesOverTheSurface) {
  const double scale = 0.1;
  const double b0 = scale * Lattice::b0Length();
  const TriMesh plane = testing::gridDisk(8, b0);  // exactly under the square
  const ErrorMetrics one = measureModel(squareModel(scale), plane, b0);
  EXPECT_NEAR(one.projectedArea, b0 * b0, 1e-9);
  EXPECT_NEAR(one.sheets, 1.0, 1e-9);
  // A second square b0/5 above the first (the model grew over itself without intersecting).
  ZomeModel two = squareModel(scale);
  const ZomeModel upper = squareModel(scale);
  for (const GVec3& n : upper.nodes) two.nodes.push_back(n + GVec3{kZero, kZero, Golden(1, 0)});
  two.panels.push_back({4, 5, 6, 7});
  const ErrorMetrics e = measureModel(two, plane, b0);
  EXPECT_NEAR(e.coverage, 1.0, 1e-12);
  EXPECT_NEAR(e.sheets, 2.0, 1e-9);
  // A panel wound the other way counts against the sheets (its projection is negative).
  const ErrorMetrics f = measureModel(squareModel(scale, 0.0, true), plane, b0);
  EXPECT_NEAR(f.sheets, -1.0, 1e-9);
}

TEST(ErrorMetrics, RealSurfaceSampledFinely) {
  // A coarse input (two triangles per 2·b0 cell) is subdivided for coverage: the estimate matches
  // the one of a fine tessellation of the same plane.
  const double scale = 0.1;
  const double b0 = scale * Lattice::b0Length();
  const ErrorMetrics coarse = measureModel(squareModel(scale), testing::gridDisk(2, 4 * b0), b0);
  const ErrorMetrics fine = measureModel(squareModel(scale), testing::gridDisk(64, 4 * b0), b0);
  EXPECT_NEAR(coarse.coverage, fine.coverage, 0.01);
  EXPECT_GT(coarse.surfaceSamples, 500);
}

TEST(ErrorMetrics, SampleBudgetIsRespected) {
  const double scale = 0.1;
  const double b0 = scale * Lattice::b0Length();
  MetricsOptions o;
  o.maxSurfaceSamples = 20000;  // 1/8 b0 spacing would need ~200000 samples on this 40 b0 square
  const ErrorMetrics e = measureModel(squareModel(scale), testing::gridDisk(4, 40 * b0), b0, o);
  EXPECT_LE(e.surfaceSamples, 20000);
  EXPECT_GT(e.surfaceSamples, 5000);
  EXPECT_NEAR(e.coverage, dilatedSquareArea(1, 0.5) / 1600, 0.001);
}

TEST(ErrorMetrics, EmptyModelAndBadInput) {
  const TriMesh plane = testing::gridDisk(4, 1.0);
  const ErrorMetrics e = measureModel(ZomeModel{}, plane, 1.0);
  EXPECT_EQ(e.coverage, 0.0);
  EXPECT_EQ(e.panelSamples, 0);
  EXPECT_NEAR(e.surfaceArea, 1.0, 1e-12);

  ZomeModel bad = squareModel(0.1);
  EXPECT_THROW(measureModel(bad, plane, 0.0), OptionsError);
  bad.panels[0][2] = 7;
  try {
    measureModel(bad, plane, 1.0);
    ADD_FAILURE();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("node 7"), std::string::npos) << err.what();
  }
  bad.panels[0] = {0, 1};
  EXPECT_THROW(measureModel(bad, plane, 1.0), InputError);
  EXPECT_THROW(measureModel(squareModel(0.1), TriMesh(), 1.0), InputError);
  MetricsOptions o;
  o.coverageRadius = -1;
  EXPECT_THROW(measureModel(squareModel(0.1), plane, 1.0, o), OptionsError);
}

TEST(ErrorMetrics, JsonHasEveryFigure) {
  const double b0 = 0.1 * Lattice::b0Length();
  const nlohmann::json j = measureModel(squareModel(0.1), testing::gridDisk(8, 2 * b0), b0).toJson();
  for (const char* key : {"meanDistance", "rmsDistance", "maxDistance", "meanNormalDeviationDeg",
                          "maxNormalDeviationDeg", "coverage", "modelArea", "projectedArea", "sheets", "surfaceArea",
                          "panelSamples", "surfaceSamples"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["coverage"].get<double>(), 0.5);
}

// The panel count law's shape term (RationalizeOptions::facesSmoothness): ∫|H| dA from the
// dihedral angles, against closed forms (the shared hemisphere's √(2π) is checked in FacesLaw).
TEST(TotalMeanCurvature, IsZeroOnAPlaneAndTheTurningTimesTheLengthOnACylinder) {
  EXPECT_NEAR(totalMeanCurvature(testing::gridDisk(8, 2.0)), 0.0, 1e-6);
  // A strip of a cylinder (radius 2, axis y, x in [−1, 1], length 2) as a grid of 40 × 40 planar
  // cells: the bending sits on the edges along y, and the sum is ½ · length · the turning between
  // the normals of the first and the last column of cells. A cell's normal is its chord's, whose
  // angle is the mean of its ends' asin(x / r): the first cell spans x = −1 … −(1 − 2/40).
  const double r = 2.0;
  const TriMesh strip = testing::gridDisk(40, 2.0, [r](double x, double) { return r - std::sqrt(r * r - x * x); });
  EXPECT_NEAR(totalMeanCurvature(strip), 0.5 * 2.0 * (std::asin(1.0 / r) + std::asin((1.0 - 2.0 / 40) / r)),
              1e-5);  // the planar cells' diagonals add acos(1 − ε) of rounding each
  // Scale-free over √area: the same strip twice as large.
  TriMesh large = strip;
  for (auto v : large.vertices()) large.point(v) *= 2.0;
  EXPECT_NEAR(totalMeanCurvature(large) / std::sqrt(meshArea(large)),
              totalMeanCurvature(strip) / std::sqrt(meshArea(strip)), 1e-9);
}

}  // namespace
}  // namespace zome
