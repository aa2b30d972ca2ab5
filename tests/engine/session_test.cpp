// Session and Growth (session.hpp): the surface is prepared once and reused across seeds; a model
// grown in one go, step by step, or by the CLI is the same; the snapshot another thread reads
// while the model grows is always a valid model; the start event comes first.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "cli/run_zome.hpp"
#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/io/model_json.hpp"
#include "zome/mesh_io.hpp"
#include "zome/prepare_input.hpp"
#include "zome/session.hpp"
#include "zome/surface.hpp"
#include "test_meshes.hpp"

using namespace zome;
using test::meshPath;
using test::readDisk;

namespace {


// One growth per run: a Session's growth is one; the second growth of a faces correction is
// driven by rationalize() and the studio (tests/engine/faces_correction_test.cpp), so the runs
// compared here (and the CLI's, with --faces-tolerance 0) leave it out.
RationalizeOptions small(double faces, int tries = 1) {
  RationalizeOptions o;
  o.faces = faces;
  o.tries = tries;
  o.facesTolerance = 0;
  return o;
}

void expectSameModel(const ZomeModel& a, const ZomeModel& b, const std::string& what) {
  EXPECT_TRUE(a.nodes == b.nodes) << what;
  EXPECT_TRUE(a.panels == b.panels) << what;
  EXPECT_EQ(a.transform.scale, b.transform.scale) << what;
  EXPECT_EQ(a.transform.rotation, b.transform.rotation) << what;
  EXPECT_EQ(a.transform.translation, b.transform.translation) << what;
  EXPECT_EQ(a.extra.dump(), b.extra.dump()) << what;
}

// Records the order of events and the start event.
struct Recorder : Observer {
  std::vector<std::string> events;
  StartEvent start;
  void started(const StartEvent& e) override {
    events.push_back("started");
    start = e;
  }
  void fillCommitted(const FillEvent& e) override { events.push_back(e.initial ? "initial" : "fill"); }
  void finished(const ProgressEvent&, const std::string& reason) override { events.push_back("finished " + reason); }
};

}  // namespace

TEST(Session, ReusesTheSurfaceAcrossSeeds) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  // The law's b0: the input is used as it is there, so the harmonic centre is one of its vertices
  // (the calibrated b0 is 5 % smaller and remeshes the hemisphere).
  RationalizeOptions o = small(60);
  o.facesCalibration = 0;
  Session s(input, o);
  const Surface* surface = &s.surface();
  const SurfacePreparation prep = surface->preparation();
  const std::vector<double> g0 = s.field();
  ASSERT_EQ(g0.size(), input.n_vertices());
  EXPECT_EQ(s.seedKind(), SeedKind::Centre);
  EXPECT_EQ(s.seedVertex(), -1);
  // At the harmonic centre G is (about) 0, on the rim 1.
  EXPECT_LT(g0[s.harmonicCentreVertex()], 0.05);

  const long v = 7;
  s.setSeedVertex(v);
  EXPECT_EQ(&s.surface(), surface);  // the same prepared surface object ...
  EXPECT_EQ(s.surface().preparation().workingFaces, prep.workingFaces);  // ... not prepared again
  const std::vector<double> g1 = s.field();
  EXPECT_LT(g1[v], 0.05);
  double differs = 0;
  for (size_t i = 0; i < g0.size(); ++i) differs = std::max(differs, std::fabs(g0[i] - g1[i]));
  EXPECT_GT(differs, 0.1);  // the field follows the seed
  EXPECT_EQ(s.seedVertex(), v);
  EXPECT_THROW(s.setSeedVertex((long)input.n_vertices()), OptionsError);
  EXPECT_EQ(s.nearestVertex(Eigen::Vector3d(input.point(TriMesh::VertexHandle(12))[0],
                                            input.point(TriMesh::VertexHandle(12))[1],
                                            input.point(TriMesh::VertexHandle(12))[2])),
            12);

  // The model for this seed equals a fresh rationalize() with the same seed.
  const RationalizeResult fromSession = s.start(o)->finish();
  RationalizeOptions fresh = o;
  fresh.seedVertex = v;
  expectSameModel(fromSession.model, rationalize(input, fresh).model, "session vs rationalize");
  EXPECT_EQ(fromSession.report["parameters"]["seedVertex"].get<long>(), v);
  s.setSeedCentre();
  EXPECT_EQ(s.seedKind(), SeedKind::Centre);
  EXPECT_EQ(s.field(), g0);  // back to the first field, still on the same surface
}

TEST(Session, NoSeedChangeWhileAGrowthIsUnfinishedAndScaleMustMatch) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  Session s(input, small(40));
  {
    auto g = s.start(small(40));
    g->step(2);
    EXPECT_THROW(s.setSeedVertex(3), OptionsError);
  }
  EXPECT_NO_THROW(s.setSeedVertex(3));  // the growth is gone
  EXPECT_THROW(s.start(small(80)), OptionsError);  // another scale needs another session
  RationalizeOptions h;
  h.heightMetres = 0.2;
  EXPECT_THROW(s.start(h), OptionsError);
}

TEST(Session, StepwiseGrowthEqualsOneGoAndTheCli) {
  const TriMesh input = readDisk("nefertiti_disk.off");
  const RationalizeOptions o = small(60);
  Session s(input, o);
  const RationalizeResult oneGo = s.start(o)->finish();

  auto g = s.start(o);
  EXPECT_EQ(g->snapshot().model.panels.size(), 0u);  // prepared and empty
  EXPECT_TRUE(g->step());
  EXPECT_EQ(g->snapshot().model.panels.size(), 1u);  // the initial panel
  long made = g->step(5);
  EXPECT_EQ(made, 5);
  RunLimits l;
  l.maxSteps = 12;
  g->run(l);
  EXPECT_EQ(g->stats().stopReason, StopReason::StepLimit);
  while (g->step()) {
  }
  EXPECT_TRUE(g->done());
  const RationalizeResult stepped = g->finish();
  expectSameModel(stepped.model, oneGo.model, "stepped vs one go");
  EXPECT_EQ(stepped.stats.stopReason, StopReason::Done);

  // The CLI writes the same model, byte for byte.
  const std::string file = (std::filesystem::temp_directory_path() / "session_cli.zome.json").string();
  const clitest::CliRun r =
      clitest::runZome("rationalize '" + meshPath("nefertiti_disk.off") + "' -o '" + file + "' --faces 60 --faces-tolerance 0 --tries 1 --quiet");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(clitest::slurpFile(file), io::modelToText(oneGo.model));
}

TEST(Session, StartEventComesFirst) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  Session s(input, small(40));
  s.setSeedVertex(5);
  Recorder rec;
  auto g = s.start(small(40, 2), &rec);
  ASSERT_EQ(rec.events.size(), 1u);
  EXPECT_EQ(rec.events[0], "started");
  EXPECT_EQ(rec.start.seedVertex, 5);
  EXPECT_EQ(rec.start.tries, 2);
  EXPECT_EQ(rec.start.tryIndex, 0);
  EXPECT_EQ(rec.start.b0World, s.b0World());
  EXPECT_EQ(rec.start.start, s.startPoint());
  EXPECT_EQ(rec.start.transform.translation, s.startPoint());
  const RationalizeResult r = g->finish();
  ASSERT_GE(rec.events.size(), 3u);
  EXPECT_EQ(rec.events[1], "initial");
  EXPECT_EQ(rec.events.back(), "finished done");
  // The report says which try won, and the model is that try's.
  EXPECT_EQ(r.report["chosenTry"].get<int>(), g->chosenTry());
  EXPECT_EQ(r.chosenTry, g->chosenTry());
  EXPECT_TRUE(r.model.transform.rotation.isApprox(tryRotation(g->chosenTry()), 1e-12));
  EXPECT_EQ(r.report["tries"].size(), 2u);
}

TEST(Session, SnapshotProgressGrowsWithThePanelAreaAndIsOneWhenDone) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  const RationalizeOptions o = small(100, 1);
  Session s(input, o);
  auto g = s.start(o);
  g->snapshotInterval = 0;
  std::vector<double> seen;
  while (g->step()) {
    const GrowthSnapshot snap = g->snapshot();
    if (snap.done) break;
    // The model's panel area (a fan per planar convex panel) over the input's.
    double area = 0;
    for (const auto& p : snap.model.panels)
      for (size_t i = 1; i + 1 < p.size(); ++i)
        area += 0.5 * (snap.model.worldPosition(p[i]) - snap.model.worldPosition(p[0]))
                          .cross(snap.model.worldPosition(p[i + 1]) - snap.model.worldPosition(p[0]))
                          .norm();
    EXPECT_NEAR(snap.progress, std::min(1.0, area / s.area()), 1e-9);
    seen.push_back(snap.progress);
  }
  ASSERT_GE(seen.size(), 5u);
  EXPECT_GT(seen.front(), 0.0);
  EXPECT_LT(seen.front(), 0.2) << "the first panels cover a small part of the surface";
  EXPECT_GT(seen.back(), 0.8) << "the last steps' model covers most of it";
  EXPECT_LE(*std::max_element(seen.begin(), seen.end()), 1.0);
  g->finish();
  EXPECT_EQ(g->snapshot().progress, 1.0);
}

TEST(Session, SnapshotFromAnotherThreadIsAlwaysAValidModel) {
  const TriMesh input = readDisk("nefertiti_disk.off");
  const RationalizeOptions o = small(100, 2);
  Session s(input, o);
  auto g = s.start(o);
  g->snapshotInterval = 0;  // a copy after every committed fill: the hardest case for the reader
  std::atomic<bool> stop{false};
  int checked = 0, invalid = 0;
  long lastVersion = -1;
  std::string firstProblem;
  std::thread reader([&] {
    while (!stop.load()) {
      const GrowthSnapshot snap = g->snapshot();
      if (snap.version == lastVersion) {
        std::this_thread::yield();
        continue;
      }
      lastVersion = snap.version;
      if (snap.model.panels.empty()) continue;
      const CheckReport c = checkModel(snap.model);
      // The front is a closed loop of model nodes.
      if (snap.front.size() < 3) ++invalid;
      ++checked;
      if (!c.ok()) {
        ++invalid;
        if (firstProblem.empty()) firstProblem = c.violations.front().message;
      }
    }
  });
  const RationalizeResult r = g->finish();
  stop.store(true);
  reader.join();
  EXPECT_EQ(invalid, 0) << firstProblem;
  EXPECT_GE(checked, 3);
  const GrowthSnapshot last = g->snapshot();
  EXPECT_TRUE(last.done);
  EXPECT_EQ(last.stats.stopReason, StopReason::Done);
  // The last snapshot is the observed try's final model.
  if (r.chosenTry == 0) {
    EXPECT_TRUE(last.model.panels == r.model.panels);
  }
}

TEST(Session, CancelStopsAtAValidModel) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  Session s(input, small(200, 2));
  auto g = s.start(small(200, 2));
  g->step(4);
  g->cancel();
  const RationalizeResult r = g->finish();
  EXPECT_EQ(r.stats.stopReason, StopReason::Cancelled);
  EXPECT_FALSE(r.model.panels.empty());
  EXPECT_TRUE(checkModel(r.model).ok());
}

TEST(Session, RealHeightSetsB0) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  RationalizeOptions h;
  h.heightMetres = 0.2;
  Session a(input, h);
  RationalizeOptions w;
  w.widthMetres = 0.2;
  Session b(input, w);
  // b0 / extent = real b0 / target size, whichever axis gives the extent.
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (auto v : input.vertices())
    for (int axis = 0; axis < 2; ++axis) {
      lo[axis] = std::min(lo[axis], (double)input.point(v)[axis]);
      hi[axis] = std::max(hi[axis], (double)input.point(v)[axis]);
    }
  EXPECT_NEAR(a.b0World() / (hi[1] - lo[1]), b.b0World() / (hi[0] - lo[0]), 1e-12);
  EXPECT_GT(a.b0World(), 0);
}

TEST(Session, PausedStepsAndResumedGrowthEqualsOneGo) {
  const TriMesh input = readDisk("hemisphere_disk.obj");
  const RationalizeOptions o = small(40);
  Session s(input, o);
  const ZomeModel oneGo = s.start(o)->finish().model;
  auto g = s.start(o);
  g->pause();
  EXPECT_TRUE(g->paused());
  std::thread driver([&] { g->finish(); });
  // Paused before the first step: nothing grows until steps are allowed.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(g->snapshot().stats.steps, 0);
  EXPECT_EQ(g->snapshot().model.panels.size(), 0u);
  g->allowSteps(3);  // the initial panel and two segment fills
  for (int i = 0; i < 500 && g->snapshot().stats.steps < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const GrowthSnapshot mid = g->snapshot();
  EXPECT_EQ(mid.stats.steps, 2);  // GrowStats::steps counts segment attempts, not the initial panel
  EXPECT_FALSE(mid.done);
  EXPECT_TRUE(checkModel(mid.model).ok());
  g->resume();
  driver.join();
  expectSameModel(g->result().model, oneGo, "paused, stepped, resumed vs one go");
}

// An input that is not a disk (the studio hands the Session the surface as read) is repaired as
// `zome rationalize` repairs the file: both grow the same model and report the same repairs.
TEST(Session, RepairsANonDiskAsTheCliDoes) {
  const TriMesh input = readSurface(meshPath("head_3loops.off"));
  const RationalizeOptions o = small(60);
  Session s(input, o);
  ASSERT_NE(s.repairs(), nullptr) << "head_3loops.off has three boundary loops";
  EXPECT_FALSE(s.repairs()->prepared.steps.empty());
  EXPECT_FALSE(s.repairs()->filledHoles.empty());
  EXPECT_EQ(s.input().n_vertices(), input.n_vertices());  // seeds and the field stay on the ORIGINAL
  EXPECT_EQ(s.field().size(), input.n_vertices());
  const RationalizeResult r = s.start(o)->finish();
  ASSERT_FALSE(r.model.panels.empty());
  EXPECT_TRUE(checkModel(r.model).ok());

  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string file = dir + "/session_repaired_cli.zome.json", report = dir + "/session_repaired_cli.json";
  const clitest::CliRun cli = clitest::runZome("rationalize '" + meshPath("head_3loops.off") + "' -o '" + file +
                                               "' --report '" + report + "' --faces 60 --faces-tolerance 0 --tries 1 --quiet");
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  EXPECT_EQ(clitest::slurpFile(file), io::modelToText(r.model));
  const nlohmann::json cliReport = nlohmann::json::parse(clitest::slurpFile(report));
  EXPECT_EQ(cliReport["input"].dump(), r.report["input"].dump());
  EXPECT_EQ(cliReport["error"].dump(), r.report["error"].dump());  // measured on the same (repaired) mesh

  // A seed at a vertex of the file: the CLI's --seed-vertex on the repaired mesh.
  s.setSeedVertex(5);
  EXPECT_EQ(s.seedVertex(), 5);
  const RationalizeResult seeded = s.start(o)->finish();
  const clitest::CliRun cliSeeded = clitest::runZome("rationalize '" + meshPath("head_3loops.off") + "' -o '" + file +
                                                     "' --faces 60 --faces-tolerance 0 --tries 1 --seed-vertex 5 --quiet");
  ASSERT_EQ(cliSeeded.exitCode, 0) << cliSeeded.err;
  EXPECT_EQ(clitest::slurpFile(file), io::modelToText(seeded.model));

  // A disk needs no repair.
  EXPECT_EQ(Session(readDisk("nefertiti_disk.off"), o).repairs(), nullptr);
}
