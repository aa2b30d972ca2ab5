// `--faces N` (faces_correction.hpp): a model whose count misses N by more than facesTolerance is
// grown once more at b0 · (faces / N)^(1 / facesExponent); the closer count is kept; the second
// model is the one `--scale` grows at the corrected b0; within the tolerance, for other scale
// requests and for runs stopped early nothing is grown again.
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "zome/faces_correction.hpp"
#include "zome/rationalize.hpp"
#include "zome/session.hpp"
#include "test_meshes.hpp"

using namespace zome;
using test::readDisk;

namespace {

constexpr double kFaces = 100;

RationalizeOptions facesRun(double tolerance) {
  RationalizeOptions o;
  o.faces = kFaces;
  o.tries = 1;
  o.facesTolerance = tolerance;
  return o;
}

long facesOf(const RationalizeResult& r) { return (long)r.model.panels.size(); }

bool sameModel(const RationalizeResult& a, const RationalizeResult& b) {
  return a.model.nodes == b.model.nodes && a.model.panels == b.model.panels &&
         a.model.transform.scale == b.model.transform.scale;
}

}  // namespace

TEST(FacesCorrection, AMissedCountIsGrownAgainAtTheCorrectedB0AndTheCloserCountKept) {
  const TriMesh disk = readDisk("hemisphere_disk.obj");
  const RationalizeResult off = rationalize(disk, facesRun(0));
  EXPECT_FALSE(off.facesCorrection.has_value());
  const long first = facesOf(off);
  // A tolerance the first count misses, whatever the build's floating point made of it.
  ASSERT_NE(first, (long)kFaces) << "pick another N: this one is hit exactly";
  const double tolerance = 0.5 * std::abs(first - kFaces) / kFaces;

  const RationalizeResult r = rationalize(disk, facesRun(tolerance));
  ASSERT_TRUE(r.facesCorrection.has_value());
  const FacesCorrection& c = *r.facesCorrection;
  EXPECT_EQ(c.targetFaces, kFaces);
  EXPECT_EQ(c.tolerance, tolerance);
  EXPECT_EQ(c.firstFaces, first);
  EXPECT_EQ(c.firstB0, off.b0World);
  EXPECT_DOUBLE_EQ(c.b0, off.b0World * std::pow(first / kFaces, 1 / 1.85));
  EXPECT_TRUE(c.secondFinished);

  // The second growth is the model --scale grows at the corrected b0.
  RationalizeOptions byScale;
  byScale.scale = c.b0;
  byScale.tries = 1;
  const RationalizeResult second = rationalize(disk, byScale);
  EXPECT_FALSE(second.facesCorrection.has_value());
  EXPECT_EQ(c.faces, facesOf(second));
  const bool closer = std::abs(c.faces - kFaces) < std::abs(first - kFaces);
  EXPECT_EQ(c.kept, closer ? 1 : 0);
  EXPECT_TRUE(sameModel(r, closer ? second : off));
  EXPECT_EQ(r.b0World, closer ? c.b0 : c.firstB0);

  // Recorded in the report (with the time of both runs) and in the model file (without).
  ASSERT_TRUE(r.report.contains("facesCorrection"));
  EXPECT_EQ(r.report["facesCorrection"]["kept"], closer ? "second" : "first");
  EXPECT_EQ(r.report["facesCorrection"]["firstFaces"].get<long>(), first);
  EXPECT_DOUBLE_EQ(r.report["seconds"].get<double>(), c.firstSeconds + c.secondSeconds);
  ASSERT_TRUE(r.model.extra.contains("facesCorrection"));
  EXPECT_FALSE(r.model.extra["facesCorrection"].contains("firstSeconds"));
  EXPECT_EQ(r.model.extra["parameters"]["facesTolerance"].get<double>(), tolerance);
}

TEST(FacesCorrection, NothingIsGrownAgainWithinTheTolerance) {
  const TriMesh disk = readDisk("hemisphere_disk.obj");
  const RationalizeResult off = rationalize(disk, facesRun(0));
  const RationalizeResult wide = rationalize(disk, facesRun(1));  // within 100 % of N
  EXPECT_FALSE(wide.facesCorrection.has_value());
  EXPECT_FALSE(wide.report.contains("facesCorrection"));
  EXPECT_FALSE(wide.model.extra.contains("facesCorrection"));
  EXPECT_TRUE(sameModel(off, wide));
}

TEST(FacesCorrection, OnlyAFinishedGrowthChosenByFacesIsGrownAgain) {
  const TriMesh disk = readDisk("hemisphere_disk.obj");
  // A tolerance no count meets but N itself: every first growth misses it unless it hits N.
  RationalizeOptions o = facesRun(1e-9);
  Session session(disk, o);
  const RationalizeResult grown = session.start(o, nullptr, false)->finish();
  ASSERT_NE(facesOf(grown), (long)kFaces);
  EXPECT_TRUE(facesCorrectionB0(o, grown, session.b0World()).has_value());
  const std::unique_ptr<Session> again = session.facesCorrection(grown, o);
  ASSERT_NE(again, nullptr);
  EXPECT_DOUBLE_EQ(again->b0World(), *facesCorrectionB0(o, grown, session.b0World()));
  EXPECT_EQ(again->startPoint(), session.startPoint());  // the same seed
  EXPECT_EQ(again->area(), session.area());
  // The run's options decide (a session keeps the tolerance it was prepared with).
  RationalizeOptions off = o;
  off.facesTolerance = 0;
  EXPECT_EQ(session.facesCorrection(grown, off), nullptr);

  // Another scale request: the count is what that scale gives.
  RationalizeOptions scale = o;
  scale.faces = 0;
  scale.scale = session.b0World();
  EXPECT_FALSE(facesCorrectionB0(scale, grown, session.b0World()).has_value());
  // Stopped early (here by a step limit): a partial model says nothing of the count.
  RationalizeResult partial = grown;
  partial.stats.stopReason = StopReason::StepLimit;
  EXPECT_FALSE(facesCorrectionB0(o, partial, session.b0World()).has_value());
  // With a checkpoint the second growth keeps its own, named by the corrected b0, and a resume
  // continues it only where it exists.
  RationalizeOptions kept = o;
  kept.checkpoint.path = "run.ckpt";
  kept.checkpoint.resumeFrom = "no such file.ckpt";
  kept.checkpoint.inputIdentity = "input";
  ASSERT_TRUE(facesCorrectionB0(kept, grown, session.b0World()).has_value());
  const RationalizeOptions second = *facesCorrectionOptions(kept, grown, again->b0World());
  EXPECT_EQ(second.checkpoint.path, std::string("run.ckpt") + kSecondGrowthCheckpointSuffix);
  EXPECT_EQ(second.checkpoint.resumeFrom, "");
  EXPECT_NE(second.checkpoint.inputIdentity.find("faces correction, b0"), std::string::npos);
  // A spent time limit leaves no time for the second growth.
  RationalizeOptions timed = o;
  timed.limits.timeLimitSeconds = grown.report["seconds"].get<double>() / 2;
  EXPECT_FALSE(facesCorrectionOptions(timed, grown, again->b0World()).has_value());
  timed.limits.timeLimitSeconds = grown.report["seconds"].get<double>() + 100;
  ASSERT_TRUE(facesCorrectionOptions(timed, grown, again->b0World()).has_value());
  EXPECT_NEAR(facesCorrectionOptions(timed, grown, again->b0World())->limits.timeLimitSeconds, 100, 1e-9);
}

TEST(FacesCorrection, APartialSecondGrowthNeverReplacesAWholeOne) {
  const TriMesh disk = readDisk("hemisphere_disk.obj");
  const RationalizeOptions o = facesRun(0.01);
  RationalizeResult first, second;
  first.model.panels.resize(150);
  first.stats.stopReason = StopReason::Done;
  second.model.panels.resize(101);
  second.stats.stopReason = StopReason::TimeLimit;
  EXPECT_EQ(chooseFacesCorrection(o, first, second).kept, 0);
  second.stats.stopReason = StopReason::Done;
  EXPECT_EQ(chooseFacesCorrection(o, first, second).kept, 1);
  second.model.panels.resize(50);  // as far off as the first: a tie keeps the first
  EXPECT_EQ(chooseFacesCorrection(o, first, second).kept, 0);
}
