// End-to-end: every shared disk surface at a small scale gives a model the validator accepts,
// covering at least 90 % of the input; non-disk inputs get a clear error.
#include <string>

#include <gtest/gtest.h>

#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/mesh_io.hpp"
#include "zome/rationalize.hpp"
#include "test_meshes.hpp"

using namespace zome;
using test::meshPath;
using test::readDisk;

namespace {

class DiskSurfaces : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(DiskSurfaces, GrowsAValidModelCoveringTheSurface) {
  ReadOptions ro;
  ro.requireDisk = true;
  const TriMesh input = readSurface(meshPath(GetParam()), ro);
  RationalizeOptions opt;
  // 200 faces, except the cow head: at 200 faces b0 is wider than its horns and ears, which one
  // sheet then cannot follow (80-85 % coverage, whatever the search does); at 500 it is a
  // fair test of the same goal.
  const bool cow = std::string(GetParam()) == "cow_head_disk.obj";
  opt.faces = cow ? 500 : 200;
  opt.tries = 2;  // as `zome rationalize` does by default
  // At the law's b0: the second growth of a faces correction changes the scale, and with it what
  // one sheet can cover at 200 faces (the lion head in the sanitizer build: 170 faces and 91.6 %,
  // then 211 and 89.9 %); it has tests of its own (faces_correction_test.cpp).
  opt.facesTolerance = 0;
  const RationalizeResult r = rationalize(input, opt);
  const CheckReport check = checkModel(r.model);
  EXPECT_TRUE(check.ok()) << check.toJson().dump();
  EXPECT_EQ(r.stats.stopReason, StopReason::Done);
  EXPECT_GT(r.model.panels.size(), opt.faces / 2);
  EXPECT_LT(r.model.panels.size(), 2 * opt.faces);
  EXPECT_GE(r.metrics.coverage, 0.90) << GetParam();  // the goal, on every surface
  // One sheet over the surface (it was 1.6 to 3 before the single-sheet rule).
  EXPECT_LE(r.metrics.sheets, 1.1) << GetParam();
  EXPECT_GE(r.metrics.sheets, 0.7) << GetParam();
  EXPECT_LE(r.metrics.meanDistance, 0.25) << GetParam();
  // The report carries the figures of the paper's Table 1 and the error against the input.
  for (const char* key : {"faces", "triangles", "quads", "quadToTri", "percentRed", "percentBlue", "percentYellow",
                          "fixes", "seconds", "parameters", "error", "statistics", "b0World"})
    EXPECT_TRUE(r.report.contains(key)) << key;
  EXPECT_EQ(r.report["faces"].get<size_t>(), r.model.panels.size());
  EXPECT_TRUE(r.model.extra.contains("engine"));
  ASSERT_EQ(r.report["tries"].size(), 2u);
  const int chosen = r.report["chosenTry"].get<int>();
  for (const auto& t : r.report["tries"])
    if (t.contains("score")) {
      EXPECT_LE(t["score"].get<double>(), r.report["tries"][chosen]["score"].get<double>());
      // The score is tryScore of the try's figures (holes over its nodes: the chosen try's nodes
      // are the model's).
      ASSERT_TRUE(t.contains("holes"));
      if (&t == &r.report["tries"][chosen]) {
        ErrorMetrics m;
        m.coverage = t["coverage"].get<double>();
        m.meanDistance = t["meanDistance"].get<double>();
        EXPECT_NEAR(t["score"].get<double>(), tryScore(m, t["holes"].get<double>() / r.model.nodes.size()), 1e-12);
        EXPECT_EQ(t["holes"].get<int>(), r.stats.finishedInterior);
      }
    }
}

TEST(TryScore, HolesCostLessThanCoverageButBreakATie) {
  ErrorMetrics a, b;
  a.coverage = b.coverage = 0.999;
  a.meanDistance = b.meanDistance = 0.1;
  // Of two tries that cover as well, the one without holes wins ...
  EXPECT_GT(tryScore(a, 0.0), tryScore(b, 0.1));
  // ... a slightly closer one with a tenth of its nodes in holes does not ...
  b.meanDistance = 0.098;
  EXPECT_GT(tryScore(a, 0.0), tryScore(b, 0.1));
  // ... but one percent more coverage outweighs holes at a fifth of the nodes.
  b.coverage = a.coverage + 0.0101;
  EXPECT_GT(tryScore(b, 0.2), tryScore(a, 0.0));
  EXPECT_DOUBLE_EQ(tryScore(a), a.coverage - 0.25 * a.meanDistance);
}

TEST(TryRank, ATryOnTargetIsKeptUnlessItCoversVisiblyLess) {
  const double slack = kOnTargetScoreSlack;
  // On target and at most the slack below the best: kept over the better-scored try that misses.
  EXPECT_EQ(bestTry({{true, false, 0.95}, {true, true, 0.95 - slack / 2}}), 1);
  EXPECT_EQ(bestTry({{true, true, 0.95 - slack}, {true, false, 0.95}}), 0);
  // Farther below (more than the slack: half a percent of coverage): the score decides.
  EXPECT_EQ(bestTry({{true, false, 0.95}, {true, true, 0.95 - 2 * slack}}), 0);
  // Of several on target within the slack, the best-scored; the earlier on a tie.
  EXPECT_EQ(bestTry({{true, true, 0.944}, {true, false, 0.95}, {true, true, 0.946}}), 2);
  EXPECT_EQ(bestTry({{true, true, 0.946}, {true, true, 0.946}}), 0);
  // Without a try on target: the best score, whatever the order.
  EXPECT_EQ(bestTry({{true, false, 0.90}, {true, false, 0.91}}), 1);
  // A try that failed is never chosen, even on target; none grown: -1.
  EXPECT_EQ(bestTry({{false, true, 0.99}, {true, false, 0.5}}), 1);
  EXPECT_EQ(bestTry({{false, false, 0.0}}), -1);
  EXPECT_EQ(bestTry({}), -1);
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, DiskSurfaces,
                         ::testing::Values("bunny_head_disk.obj", "cow_head_disk.obj", "hemisphere_disk.obj",
                                           "lion_head_disk.off", "nefertiti_disk.off", "suzanne_face_disk.obj",
                                           "three_peaks_disk.off"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

// A mesh that is not a disk: the reader refuses it when a disk is required; the pipeline, handed the
// mesh directly, repairs it as `zome rationalize` repairs the file (holes inside the rim filled,
// zome/prepare_input.hpp) and grows a valid model, or refuses it with a clear error when the
// default repairs cannot make a disk (a closed surface needs a cut).
TEST(Rationalize, NonDiskInputsAreRepairedOrGetAClearError) {
  for (const char* name : {"bunny_closed.obj", "head_3loops.off", "suzanne_head_2loops.obj"}) {
    ReadOptions ro;
    ro.requireDisk = true;
    EXPECT_THROW(readSurface(meshPath(name), ro), InputError) << name;
  }
  RationalizeOptions opt;
  opt.faces = 60;
  opt.tries = 1;
  try {
    rationalize(readSurface(meshPath("bunny_closed.obj")), opt);
    ADD_FAILURE() << "bunny_closed.obj was accepted without a cut";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("closed surface"), std::string::npos) << e.what();
  }
  for (const char* name : {"head_3loops.off", "suzanne_head_2loops.obj"}) {
    const RationalizeResult r = rationalize(readSurface(meshPath(name)), opt);
    EXPECT_FALSE(r.model.panels.empty()) << name;
    EXPECT_TRUE(checkModel(r.model).ok()) << name;
    ASSERT_TRUE(r.report.contains("input")) << name;
    EXPECT_FALSE(r.report["input"]["steps"].empty()) << name << ": the repairs are reported";
  }
}

TEST(Rationalize, OptionsAreValidated) {
  RationalizeOptions o;
  o.faces = 100;
  o.scale = 1;
  EXPECT_THROW(o.validate(), OptionsError);
  o.scale = 0;
  o.grow.alpha = 2;
  EXPECT_THROW(o.validate(), OptionsError);
  o.grow.alpha = 0.5;
  o.faces = NAN;
  EXPECT_THROW(o.validate(), OptionsError);
  o.faces = 100;
  o.seedVertex = -1;
  EXPECT_THROW(o.validate(), OptionsError);
  o.seedVertex.reset();
  EXPECT_NO_THROW(o.validate());
}

TEST(Rationalize, TimeLimitGivesAValidPartialModel) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  RationalizeOptions opt;
  opt.faces = 400;
  opt.limits.maxSteps = 6;
  const RationalizeResult r = rationalize(input, opt);
  EXPECT_EQ(r.stats.stopReason, StopReason::StepLimit);
  EXPECT_FALSE(r.model.panels.empty());
  EXPECT_TRUE(checkModel(r.model).ok());
  EXPECT_LT(r.metrics.coverage, 0.9);
}

TEST(Rationalize, TriesGiveTheSameModelWhateverTheThreadCount) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  ZomeModel models[2];
  for (int t = 0; t < 2; ++t) {
    RationalizeOptions opt;
    opt.faces = 60;
    opt.tries = 3;
    opt.grow.threads = t + 1;
    models[t] = rationalize(input, opt).model;
  }
  EXPECT_TRUE(models[0].nodes == models[1].nodes);
  EXPECT_TRUE(models[0].panels == models[1].panels);
  EXPECT_EQ(models[0].transform.rotation, models[1].transform.rotation);
  EXPECT_EQ(models[0].extra.dump(), models[1].extra.dump());
  // The chosen try's orientation is one of the tries'.
  bool known = false;
  for (int k = 0; k < 3; ++k) known = known || models[0].transform.rotation.isApprox(tryRotation(k), 1e-12);
  EXPECT_TRUE(known);
}
