// `--faces N` (faces_calibration.hpp): the calibration growth corrects the panel count law for the
// surface; the model is the one `--scale b0` grows with the b0 reported; the figures do not depend
// on the thread count; other scale requests are not calibrated.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "zome/error.hpp"
#include "zome/faces_calibration.hpp"
#include "zome/mesh_io.hpp"
#include "zome/rationalize.hpp"
#include "zome/session.hpp"
#include "test_meshes.hpp"

using namespace zome;
using test::readDisk;

namespace {

// The calibration is off by default (docs/engine.md, "Panel count"): these runs ask for it.
constexpr double kShare = 0.2;

RationalizeOptions facesRun(double faces) {
  RationalizeOptions o;
  o.faces = faces;
  o.tries = 1;
  o.facesCalibration = kShare;
  o.facesTolerance = 0;  // the calibration alone, without the second growth of faces_correction.hpp
  o.grow.alpha = 0.5;     // the counts below were measured under this energy (the default until 2026-12-24)
  o.facesSmoothness = 0;  // the law as fitted: Nefertiti's shortfall below is the calibration's to correct
  return o;
}

double facesError(const RationalizeResult& r, double faces) { return (double)r.model.panels.size() / faces - 1; }

// Nefertiti's face takes larger panels than the law's average surface at this scale: the law
// alone gives 355 panels for 400 (−11.3 %) in the release build and 348 (−13 %) in the sanitizer
// build (whose floating point differs), the calibration 413 (+3.3 %) in the release build. (Until
// 2026-12-24 the calibration grew on a working surface of b0/4 while the run grew on b0/3: 404
// here, and 346 for 300 faces where the law gave 287, an overshoot; docs/engine.md, "Panel count".
// The calibration scatters, so the test asks that it comes closer, not within 10 %.)
constexpr double kFaces = 400;

}  // namespace

TEST(FacesCalibration, ComesCloserWhereTheLawAloneGivesTooFew) {
  const TriMesh disk = readDisk("nefertiti_disk.off");
  RationalizeOptions lawOnly = facesRun(kFaces);
  lawOnly.facesCalibration = 0;
  const RationalizeResult law = rationalize(disk, lawOnly);
  EXPECT_FALSE(law.facesCalibration.has_value());
  EXPECT_FALSE(law.report.contains("facesCalibration"));
  // Too few by the law alone.
  EXPECT_LT(facesError(law, kFaces), -0.05) << law.model.panels.size() << " faces by the law alone";

  const RationalizeResult r = rationalize(disk, facesRun(kFaces));
  EXPECT_LT(std::abs(facesError(r, kFaces)), std::abs(facesError(law, kFaces)))
      << r.model.panels.size() << " faces after the calibration, " << law.model.panels.size() << " by the law";
  ASSERT_TRUE(r.facesCalibration.has_value());
  const FacesCalibration& c = *r.facesCalibration;
  EXPECT_EQ(c.targetFaces, kFaces);
  EXPECT_EQ(c.lawB0, law.b0World);  // the calibration grows at the law's b0
  EXPECT_EQ(c.b0, r.b0World);
  ASSERT_EQ((int)c.growths.size(), kCalibrationOrientations);
  for (const FacesCalibrationGrowth& g : c.growths) {
    EXPECT_GE(g.panels, kMinCalibrationPanels);
    EXPECT_LT(g.panels, (long)kFaces);  // a part of the model, not a second whole growth
    EXPECT_FALSE(g.wholeSurface);
    EXPECT_GT(g.panelArea, 0);
    EXPECT_GT(g.estimatedFaces, 0);
  }
  EXPECT_LT(c.estimatedFaces, kFaces);  // it saw that the law's b0 gives too few panels
  EXPECT_LT(c.b0, c.lawB0);  // and chose a smaller b0, for more panels
  // The report and the model file say how b0 was chosen (the file without the timing).
  ASSERT_TRUE(r.report.contains("facesCalibration"));
  EXPECT_EQ(r.report["facesCalibration"]["b0"].get<double>(), r.b0World);
  EXPECT_EQ(r.report["facesCalibration"]["growths"].size(), c.growths.size());
  EXPECT_TRUE(r.report["facesCalibration"].contains("seconds"));
  ASSERT_TRUE(r.model.extra.contains("facesCalibration"));
  EXPECT_FALSE(r.model.extra["facesCalibration"].contains("seconds"));
}

TEST(FacesCalibration, FacesGrowsTheModelOfScaleAtTheReportedB0) {
  const TriMesh disk = readDisk("nefertiti_disk.off");
  const RationalizeResult byFaces = rationalize(disk, facesRun(80));
  ASSERT_TRUE(byFaces.facesCalibration.has_value());
  RationalizeOptions byScaleOptions;
  byScaleOptions.scale = byFaces.b0World;
  byScaleOptions.tries = 1;
  byScaleOptions.grow.alpha = facesRun(80).grow.alpha;
  const RationalizeResult byScale = rationalize(disk, byScaleOptions);
  EXPECT_FALSE(byScale.facesCalibration.has_value());
  EXPECT_TRUE(byFaces.model.nodes == byScale.model.nodes);
  EXPECT_TRUE(byFaces.model.panels == byScale.model.panels);
  EXPECT_EQ(byFaces.model.transform.scale, byScale.model.transform.scale);
  EXPECT_EQ(byFaces.model.transform.translation, byScale.model.transform.translation);
}

TEST(FacesCalibration, TheSameB0WhateverTheThreadCount) {
  const TriMesh disk = readDisk("suzanne_face_disk.obj");
  RationalizeOptions one = facesRun(120), two = facesRun(120);
  one.grow.threads = 1;
  two.grow.threads = 2;
  const Session a(disk, one), b(disk, two);
  ASSERT_NE(a.facesCalibration(), nullptr);
  ASSERT_NE(b.facesCalibration(), nullptr);
  EXPECT_EQ(a.b0World(), b.b0World());
  EXPECT_EQ(a.facesCalibration()->toJson(false).dump(), b.facesCalibration()->toJson(false).dump());
}

TEST(FacesCalibration, OnlyFacesIsCalibrated) {
  const TriMesh disk = readDisk("nefertiti_disk.off");
  RationalizeOptions scale;
  scale.scale = 0.3;
  const Session s(disk, scale);
  EXPECT_EQ(s.facesCalibration(), nullptr);
  EXPECT_EQ(s.b0World(), 0.3);
  RationalizeOptions height;
  height.heightMetres = 1.2;
  EXPECT_EQ(Session(disk, height).facesCalibration(), nullptr);
  // facesCalibration 0: the law alone.
  RationalizeOptions law = facesRun(100);
  law.facesCalibration = 0;
  const Session l(disk, law);
  EXPECT_EQ(l.facesCalibration(), nullptr);
  EXPECT_NEAR(l.b0World(),
              std::sqrt(l.area()) * std::pow(l.facesLawShare() * law.facesScale / 100, 1 / law.facesExponent), 1e-12);
  // The option is checked against its range.
  law.facesCalibration = 0.8;
  EXPECT_THROW(law.validate(), OptionsError);
}

// The law's shape term (RationalizeOptions::facesSmoothness): a smooth surface gets a smaller b0
// for the same count where its panels bend little, a bumpy one the law as fitted.
TEST(FacesLaw, ASmoothSurfaceGetsASmallerB0AndABumpyOneTheLawAsFitted) {
  RationalizeOptions on;
  on.faces = 500;
  RationalizeOptions off = on;
  off.facesSmoothness = 0;
  const TriMesh hemisphere = readDisk("hemisphere_disk.obj");
  const Session smooth(hemisphere, on), plain(hemisphere, off);
  EXPECT_NEAR(smooth.surfaceCurvature(), std::sqrt(2 * M_PI), 0.05);  // a hemisphere: ∫|H| dA / √area = √(2π)
  EXPECT_NEAR(smooth.facesLawShare(), 1 - on.facesSmoothness * std::log(8 / smooth.surfaceCurvature()), 1e-12);
  EXPECT_LT(smooth.facesLawShare(), 0.85);
  EXPECT_EQ(plain.facesLawShare(), 1.0);
  EXPECT_NEAR(smooth.b0World() / plain.b0World(), std::pow(smooth.facesLawShare(), 1 / on.facesExponent), 1e-12);
  // The report says how b0 was chosen (a run of one step is enough).
  RationalizeOptions brief = on;
  brief.tries = 1;
  brief.limits.maxSteps = 1;
  const RationalizeResult r = rationalize(hemisphere, brief);
  EXPECT_EQ(r.report["surfaceCurvature"].get<double>(), smooth.surfaceCurvature());
  EXPECT_EQ(r.report["facesLawShare"].get<double>(), smooth.facesLawShare());
  EXPECT_EQ(r.b0World, smooth.b0World());
  // At 150 faces a panel bends over a fifth of the hemisphere's radius or more: the law as fitted.
  RationalizeOptions coarse = on;
  coarse.faces = 150;
  EXPECT_EQ(Session(hemisphere, coarse).facesLawShare(), 1.0);
  // The lion's head bends and folds at every scale (M ≈ 16): the law as it was fitted.
  const TriMesh lion = readDisk("lion_head_disk.off");
  const Session bumpy(lion, on), bumpyPlain(lion, off);
  EXPECT_GT(bumpy.surfaceCurvature(), 12.0);
  EXPECT_EQ(bumpy.facesLawShare(), 1.0);
  EXPECT_EQ(bumpy.b0World(), bumpyPlain.b0World());
  // Another share is another scale: the session refuses to grow it.
  EXPECT_FALSE(smooth.sameScale(off));
  EXPECT_TRUE(smooth.sameScale(on));
  off.facesSmoothness = 1.5;
  EXPECT_THROW(off.validate(), OptionsError);
}

TEST(FacesCalibration, EngineParametersArePartOfTheScaleOfAFacesSession) {
  const TriMesh disk = readDisk("nefertiti_disk.off");
  RationalizeOptions faces = facesRun(60);
  Session s(disk, faces);
  RationalizeOptions other = faces;
  other.grow.threads = 2;  // never changes a model
  EXPECT_TRUE(s.sameScale(other));
  other.grow.alpha = 0.3;  // the calibration grew with alpha 0.5: another b0 may follow
  EXPECT_FALSE(s.sameScale(other));
  EXPECT_THROW(s.start(other), OptionsError);
  // A given scale is not calibrated: the engine parameters may change under it.
  RationalizeOptions scale;
  scale.scale = 0.3;
  const Session t(disk, scale);
  RationalizeOptions otherScale = scale;
  otherScale.grow.alpha = 0.5;  // not the default
  EXPECT_TRUE(t.sameScale(otherScale));
}
