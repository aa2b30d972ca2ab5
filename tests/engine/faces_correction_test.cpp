// `--faces N` (faces_correction.hpp): a model whose count misses N by more than facesTolerance is
// grown again at b0 · (faces / N)^(1 / facesExponent), then (if that misses too) along the line
// through both counts; the closest count is kept; each model is the one `--scale` grows at its b0;
// within the tolerance, for other scale requests and for runs stopped early nothing is grown again.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "zome/faces_correction.hpp"
#include "zome/rationalize.hpp"
#include "zome/session.hpp"
#include "zome/surface.hpp"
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
  o.grow.alpha = 0.5;  // the counts these tests need were found under this energy, in both builds (the default until 2026-12-24)
  o.facesSmoothness = 0;  // and under the law without its shape term (until 2026-12-24)
  return o;
}

long facesOf(const RationalizeResult& r) { return (long)r.model.panels.size(); }

FacesGrowth growthRecord(double b0, long faces, bool finished) {
  FacesGrowth g;
  g.b0 = b0;
  g.faces = faces;
  g.finished = finished;
  return g;
}

RationalizeResult byScale(const TriMesh& disk, double b0) {
  RationalizeOptions o;
  o.scale = b0;
  o.tries = 1;
  o.grow.alpha = facesRun(0).grow.alpha;
  return rationalize(disk, o);
}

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
  ASSERT_GE(c.growths.size(), 2u);
  EXPECT_EQ(c.first().faces, first);
  EXPECT_EQ(c.first().b0, off.b0World);
  EXPECT_DOUBLE_EQ(c.growths[1].b0, off.b0World * std::pow(first / kFaces, 1 / 1.85));
  for (const FacesGrowth& g : c.growths) EXPECT_TRUE(g.finished);

  // The second growth is the model --scale grows at the corrected b0.
  const RationalizeResult second = byScale(disk, c.growths[1].b0);
  EXPECT_FALSE(second.facesCorrection.has_value());
  EXPECT_EQ(c.growths[1].faces, facesOf(second));
  const bool closer = std::abs(c.growths[1].faces - kFaces) < std::abs(first - kFaces);
  if (c.growths.size() == 2) {
    EXPECT_EQ(c.kept, closer ? 1 : 0);
    EXPECT_TRUE(sameModel(r, closer ? second : off));
  }
  EXPECT_EQ(r.b0World, c.growths[c.kept].b0);
  EXPECT_EQ(facesOf(r), c.growths[c.kept].faces);

  // Recorded in the report (with the time of every run) and in the model file (without).
  ASSERT_TRUE(r.report.contains("facesCorrection"));
  const nlohmann::json& j = r.report["facesCorrection"];
  EXPECT_EQ(j["kept"], c.kept == 0 ? "first" : c.kept == 1 ? "second" : "third");
  EXPECT_EQ(j["firstFaces"].get<long>(), first);
  EXPECT_EQ(j["faces"].get<long>(), c.growths[1].faces);
  EXPECT_EQ(j["growths"].size(), c.growths.size());
  EXPECT_EQ(j["growths"][0]["steps"].get<long>(), off.stats.steps);
  double seconds = 0;
  for (const FacesGrowth& g : c.growths) seconds += g.seconds;
  EXPECT_DOUBLE_EQ(r.report["seconds"].get<double>(), seconds);
  ASSERT_TRUE(r.model.extra.contains("facesCorrection"));
  EXPECT_FALSE(r.model.extra["facesCorrection"].contains("firstSeconds"));
  EXPECT_FALSE(r.model.extra["facesCorrection"]["growths"][0].contains("seconds"));
  EXPECT_EQ(r.model.extra["parameters"]["facesTolerance"].get<double>(), tolerance);
}

// A second growth that misses too: a third along the line through both counts, the closest of
// the three kept. A tolerance no count but N meets makes every run grow three times.
TEST(FacesCorrection, ASecondMissIsGrownOnceMoreAlongTheLineThroughBothCounts) {
  const TriMesh disk = readDisk("hemisphere_disk.obj");
  const RationalizeResult r = rationalize(disk, facesRun(1e-9));
  ASSERT_TRUE(r.facesCorrection.has_value());
  const FacesCorrection& c = *r.facesCorrection;
  ASSERT_EQ(c.growths.size(), (size_t)kMaxFacesGrowths) << "a count hit N exactly: choose another N";
  const FacesGrowth &a = c.growths[0], &b = c.growths[1], &third = c.growths[2];
  // The line through the first two counts in log b0 / log faces, its slope held within [1, 4],
  // from the closer of the two.
  const double slope = std::clamp(std::log((double)a.faces / b.faces) / std::log(b.b0 / a.b0), 1.0, 4.0);
  const FacesGrowth& closer = std::abs(b.faces - kFaces) < std::abs(a.faces - kFaces) ? b : a;
  EXPECT_NEAR(third.b0, closer.b0 * std::pow(closer.faces / kFaces, 1 / slope), 1e-12 * closer.b0);
  // Each model is the one its scale grows; the closest count is kept (the earlier on a tie).
  const RationalizeResult grown = byScale(disk, third.b0);
  EXPECT_EQ(third.faces, facesOf(grown));
  int best = 0;
  for (int k = 1; k < (int)c.growths.size(); ++k)
    if (std::abs(c.growths[k].faces - kFaces) < std::abs(c.growths[best].faces - kFaces)) best = k;
  EXPECT_EQ(c.kept, best);
  EXPECT_EQ(r.b0World, c.growths[best].b0);
  if (best == 2) {
    EXPECT_TRUE(sameModel(r, grown));
  }
  EXPECT_EQ(r.report["facesCorrection"]["growths"].size(), 3u);
  EXPECT_FALSE(nextFacesB0(facesRun(1e-9), c).has_value()) << "three growths at most";
}

// With two tries the later growths grow the first growth's winning orientation alone (its count
// is what was measured): each is the model of one try at its b0 under that orientation.
TEST(FacesCorrection, TheLaterGrowthsGrowTheWinningOrientationAlone) {
  const TriMesh disk = readDisk("hemisphere_disk.obj");
  RationalizeOptions o = facesRun(0);
  o.tries = 2;
  const RationalizeResult first = rationalize(disk, o);
  EXPECT_EQ(first.model.transform.rotation, tryRotation(first.chosenTry));
  o.facesTolerance = 1e-9;  // every count but N misses
  const RationalizeResult r = rationalize(disk, o);
  ASSERT_TRUE(r.facesCorrection.has_value());
  const FacesCorrection& c = *r.facesCorrection;
  EXPECT_EQ(c.orientation, first.chosenTry);
  EXPECT_EQ(r.report["facesCorrection"]["orientation"], first.chosenTry);
  for (size_t k = 1; k < c.growths.size(); ++k) {
    RationalizeOptions alone;
    alone.grow.alpha = o.grow.alpha;
    alone.scale = c.growths[k].b0;
    alone.tries = 1;
    alone.orientation = c.orientation;
    const RationalizeResult g = rationalize(disk, alone);
    EXPECT_EQ(g.model.transform.rotation, tryRotation(c.orientation));
    EXPECT_EQ(facesOf(g), c.growths[k].faces) << "growth " << k;
    if ((int)k == c.kept) {
      EXPECT_TRUE(sameModel(r, g));
      EXPECT_EQ(r.report["parameters"]["tries"], 1);
      EXPECT_EQ(r.report["parameters"]["orientation"], c.orientation);
    }
  }
  // The orientation option itself: try k of a run grows under orientation + k.
  RationalizeOptions turned = facesRun(0);
  turned.tries = 2;
  turned.orientation = 3;
  const RationalizeResult t = rationalize(disk, turned);
  EXPECT_TRUE(t.model.transform.rotation.isApprox(tryRotation(3 + t.chosenTry), 1e-12));
}

TEST(FacesCorrection, TheThirdB0FollowsTheTwoCountsWithinTheSlopeBounds) {
  const RationalizeOptions o = facesRun(0.1);
  FacesCorrection c;
  c.targetFaces = kFaces;
  c.tolerance = 0.1;
  c.growths = {growthRecord(1.0, 80, true)};
  // One growth: the law's exponent.
  ASSERT_TRUE(nextFacesB0(o, c).has_value());
  EXPECT_DOUBLE_EQ(*nextFacesB0(o, c), std::pow(0.8, 1 / 1.85));
  // Two that bracket N: between them, on the line through both (slope 2 here).
  c.growths.push_back(growthRecord(0.8, 125, true));
  c.kept = 0;  // |80 − 100| < |125 − 100|
  const double slope = std::log(125.0 / 80) / std::log(1 / 0.8);
  ASSERT_NEAR(slope, 2, 1e-12);
  EXPECT_NEAR(*nextFacesB0(o, c), std::pow(0.8, 1 / slope), 1e-12);
  EXPECT_LT(*nextFacesB0(o, c), 1.0);
  EXPECT_GT(*nextFacesB0(o, c), 0.8);
  // A count that rose with b0 (chaos): the slope is held at 1, from the closer count.
  c.growths[1] = growthRecord(0.9, 70, true);
  EXPECT_NEAR(*nextFacesB0(o, c), 1.0 * std::pow(0.8, 1.0), 1e-12);
  // A very steep line: held at 4.
  c.growths[1] = growthRecord(0.99, 120, true);
  EXPECT_NEAR(*nextFacesB0(o, c), std::pow(0.8, 1 / 4.0), 1e-12);
  // A count far off (a growth stopped at a feature): b0 changes by at most a factor 2.
  c.growths = {growthRecord(1.0, 5, true)};
  c.kept = 0;
  EXPECT_DOUBLE_EQ(*nextFacesB0(o, c), 0.5);
  c.growths = {growthRecord(1.0, 5000, true)};
  EXPECT_DOUBLE_EQ(*nextFacesB0(o, c), 2.0);
  c.growths = {growthRecord(1.0, 80, true), growthRecord(0.9, 85, true)};
  // The kept count within the tolerance, a last growth stopped early, three growths: nothing.
  c.growths[1] = growthRecord(0.9, 95, true);
  c.kept = 1;
  EXPECT_FALSE(nextFacesB0(o, c).has_value());
  c.growths[1] = growthRecord(0.9, 85, false);
  c.kept = 0;
  EXPECT_FALSE(nextFacesB0(o, c).has_value());
  c.growths[1].finished = true;
  c.growths.push_back(growthRecord(0.95, 88, true));
  EXPECT_FALSE(nextFacesB0(o, c).has_value());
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

// Of the tries of one growth, one whose count is on target is kept over a better-scored one that
// misses, unless its score is more than kOnTargetScoreSlack lower: the run then needs no second
// growth. Checked on the report's tries at small counts (since the working surface of b0/3,
// in both builds: Nefertiti at 60 faces, 61 faces at score 0.9709 against 50 at 0.9756, kept;
// the hemisphere at 100, both tries on target; the cow head at 60 needs a second growth). The
// rule is asserted wherever the figures fall, and a try on target must have been kept over a
// better score at least once.
TEST(FacesCorrection, ATryOnTargetIsKeptOverAHardlyBetterTryThatMisses) {
  const std::pair<const char*, double> cases[] = {
      {"nefertiti_disk.off", 60}, {"hemisphere_disk.obj", 100}, {"cow_head_disk.obj", 60}};
  int decided = 0;
  for (const auto& [name, faces] : cases) {
    const TriMesh disk = readDisk(name);
    RationalizeOptions o;
    o.faces = faces;
    o.tries = 2;
    o.facesTolerance = 0.1;
    o.facesSmoothness = 0;  // the cases above were found under the law without its shape term
    const RationalizeResult r = rationalize(disk, o);
    // The report's tries are the first growth's when it was kept, which is what is checked here.
    if (r.facesCorrection.has_value() && r.facesCorrection->kept != 0) continue;
    const nlohmann::json& tries = r.report["tries"];
    ASSERT_EQ(tries.size(), 2u) << name;
    std::vector<TryRank> ranks;
    for (const auto& t : tries) {
      const long n = t["faces"].get<long>();
      EXPECT_EQ(t["onTarget"].get<bool>(), std::abs(n - faces) <= 0.1 * faces) << name;
      ranks.push_back({true, t["onTarget"].get<bool>(), t["score"].get<double>()});
    }
    EXPECT_EQ(r.chosenTry, bestTry(ranks)) << name;
    const TryRank& kept = ranks[r.chosenTry];
    const TryRank& other = ranks[1 - r.chosenTry];
    if (kept.onTarget && !other.onTarget && other.score > kept.score) {
      ++decided;
      EXPECT_GE(kept.score, other.score - kOnTargetScoreSlack) << name;
      // The count was on target: no second growth.
      EXPECT_FALSE(r.facesCorrection.has_value()) << name;
      EXPECT_EQ(facesOf(r), tries[r.chosenTry]["faces"].get<long>()) << name;
      // Without the tolerance the score alone chooses: the other try.
      o.facesTolerance = 0;
      EXPECT_EQ(rationalize(disk, o).chosenTry, 1 - r.chosenTry) << name;
    }
  }
  EXPECT_GE(decided, 1) << "no case kept a try on target over a better score";
}

TEST(FacesCorrection, OnlyAFinishedGrowthChosenByFacesIsGrownAgain) {
  const TriMesh disk = readDisk("hemisphere_disk.obj");
  // A tolerance no count meets but N itself: every first growth misses it unless it hits N.
  RationalizeOptions o = facesRun(1e-9);
  Session session(disk, o);
  const RationalizeResult grown = session.start(o, nullptr, false)->finish();
  ASSERT_NE(facesOf(grown), (long)kFaces);
  const FacesCorrection c = startFacesCorrection(o, grown);
  ASSERT_EQ(c.growths.size(), 1u);
  EXPECT_EQ(c.first().b0, session.b0World());
  EXPECT_TRUE(nextFacesB0(o, c).has_value());
  const std::unique_ptr<Session> again = session.facesCorrection(c, o);
  ASSERT_NE(again, nullptr);
  EXPECT_DOUBLE_EQ(again->b0World(), *nextFacesB0(o, c));
  // The same seed: each session starts at the harmonic centre of its own working surface.
  EXPECT_EQ(again->seedKind(), session.seedKind());
  EXPECT_EQ(again->startPoint(), again->surface().project(again->harmonicCentre()).point);
  EXPECT_EQ(again->area(), session.area());
  // The run's options decide (a session keeps the tolerance it was prepared with).
  RationalizeOptions off = o;
  off.facesTolerance = 0;
  EXPECT_EQ(session.facesCorrection(c, off), nullptr);

  // Another scale request: the count is what that scale gives.
  RationalizeOptions scale = o;
  scale.faces = 0;
  scale.scale = session.b0World();
  EXPECT_FALSE(nextFacesB0(scale, c).has_value());
  // Stopped early (here by a step limit): a partial model says nothing of the count.
  RationalizeResult partial = grown;
  partial.stats.stopReason = StopReason::StepLimit;
  EXPECT_FALSE(nextFacesB0(o, startFacesCorrection(o, partial)).has_value());
  // With a checkpoint each further growth keeps its own, named by its b0, and a resume continues
  // it only where it exists.
  RationalizeOptions kept = o;
  kept.checkpoint.path = "run.ckpt";
  kept.checkpoint.resumeFrom = "no such file.ckpt";
  kept.checkpoint.inputIdentity = "input";
  const RationalizeOptions second = *facesCorrectionOptions(kept, c, again->b0World());
  EXPECT_EQ(second.checkpoint.path, "run.ckpt.growth1");
  EXPECT_EQ(second.checkpoint.resumeFrom, "");
  EXPECT_NE(second.checkpoint.inputIdentity.find("faces correction 1, b0"), std::string::npos);
  FacesCorrection two = c;
  two.growths.push_back(growthRecord(again->b0World(), facesOf(grown) + 1, true));
  const RationalizeOptions third = *facesCorrectionOptions(kept, two, 0.5);
  EXPECT_EQ(third.checkpoint.path, "run.ckpt.growth2");
  EXPECT_NE(third.checkpoint.inputIdentity.find("faces correction 2, b0"), std::string::npos);
  // A spent time limit leaves no time for another growth; what is left is shared.
  RationalizeOptions timed = o;
  timed.limits.timeLimitSeconds = grown.report["seconds"].get<double>() / 2;
  EXPECT_FALSE(facesCorrectionOptions(timed, c, again->b0World()).has_value());
  timed.limits.timeLimitSeconds = grown.report["seconds"].get<double>() + 100;
  ASSERT_TRUE(facesCorrectionOptions(timed, c, again->b0World()).has_value());
  EXPECT_NEAR(facesCorrectionOptions(timed, c, again->b0World())->limits.timeLimitSeconds, 100, 1e-9);
  two.growths[1].seconds = 40;
  EXPECT_NEAR(facesCorrectionOptions(timed, two, 0.5)->limits.timeLimitSeconds, 60, 1e-9);
}

TEST(FacesCorrection, APartialGrowthNeverReplacesAWholeOne) {
  const RationalizeOptions o = facesRun(0.01);
  RationalizeResult first, next;
  first.model.panels.resize(150);
  first.stats.stopReason = StopReason::Done;
  next.model.panels.resize(101);
  next.stats.stopReason = StopReason::TimeLimit;
  FacesCorrection c = startFacesCorrection(o, first);
  EXPECT_FALSE(c.add(next));
  EXPECT_EQ(c.kept, 0);
  EXPECT_FALSE(c.growths[1].finished);
  EXPECT_TRUE(c.stopped());
  next.stats.stopReason = StopReason::Done;
  c = startFacesCorrection(o, first);
  EXPECT_TRUE(c.add(next));
  EXPECT_EQ(c.kept, 1);
  EXPECT_TRUE(c.growths[1].finished);
  EXPECT_FALSE(c.stopped());
  next.model.panels.resize(50);  // as far off as the first: a tie keeps the earlier
  c = startFacesCorrection(o, first);
  EXPECT_FALSE(c.add(next));
  EXPECT_EQ(c.kept, 0);
  next.model.panels.resize(99);  // a third, closer than both
  EXPECT_TRUE(c.add(next));
  EXPECT_EQ(c.kept, 2);
  EXPECT_EQ(c.toJson(false)["kept"], "third");
  // The one line the CLI and the studio give: every count, and which was kept.
  const std::string line = c.summary();
  EXPECT_EQ(line.find("150 faces of 100 at first (+50.0 %"), 0u) << line;
  EXPECT_NE(line.find(", grown again at b0 "), std::string::npos) << line;
  EXPECT_NE(line.find(": 50 faces (-50.0 %)"), std::string::npos) << line;
  EXPECT_NE(line.find(": 99 faces (-1.0 %); kept the third"), std::string::npos) << line;
  c.addFailure(0.5, "no Zome panel fits");
  EXPECT_NE(c.summary().find("then at b0 0.5: could not grow (no Zome panel fits)"), std::string::npos) << c.summary();
}
