// `zome rationalize --checkpoint / --resume`: a run stopped after k steps (the deterministic
// --max-steps, or --time-limit) and resumed from its checkpoint writes the byte-identical model
// of an uninterrupted run, with the same report figures apart from timings and cache-miss counts;
// a checkpoint of another input or other options, or a damaged one, is refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/run_zome.hpp"

namespace {

using clitest::CliRun;
using clitest::slurpFile;

CliRun zome(const std::string& args) { return clitest::runZome(args); }
std::string shared(const std::string& name) { return "'" + std::string(ZOME_MESHES) + "/" + name + "'"; }
std::string tmp(const std::string& name) { return ::testing::TempDir() + "/resume_cli_" + name; }
std::string q(const std::string& path) { return "'" + path + "'"; }

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The report without what depends on the process rather than on the model: timings, and the
// cache-miss counters (a resumed run starts with empty caches).
nlohmann::json withoutTimings(nlohmann::json r) {
  r.erase("seconds");
  r.erase("growSeconds");
  r["check"].erase("seconds");
  if (r.contains("facesCalibration")) r["facesCalibration"].erase("seconds");
  if (r.contains("facesCorrection")) {
    for (const char* k : {"firstSeconds", "secondSeconds"}) r["facesCorrection"].erase(k);
    for (auto& g : r["facesCorrection"]["growths"]) g.erase("seconds");
  }
  for (const char* k : {"seconds", "projections", "costEvaluations"}) r["engine"].erase(k);
  return r;
}

struct Outcome {
  std::string model;
  nlohmann::json report;
};

Outcome uninterrupted(const std::string& input, const std::string& flags, const std::string& name) {
  const std::string m = tmp(name + "_full.zome.json"), rp = tmp(name + "_full.json");
  const CliRun r = zome("rationalize " + shared(input) + " -o " + q(m) + " --report " + q(rp) + " --quiet " + flags);
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  return {slurpFile(m), readJson(rp)};
}

// Stops after `steps` steps with a checkpoint (exit 5, the partial model written), then resumes.
// A faces correction's growth checkpoint left by another run (FILE.growth1) is removed by the
// fresh run, so the resume never continues it.
Outcome stoppedAndResumed(const std::string& input, const std::string& flags, const std::string& name, long steps) {
  const std::string ck = tmp(name + ".ckpt"), part = tmp(name + "_part.zome.json");
  const std::string m = tmp(name + "_resumed.zome.json"), rp = tmp(name + "_resumed.json");
  std::remove(ck.c_str());
  std::remove(rp.c_str());
  std::ofstream(ck + ".growth1") << "{\"stale\": \"a checkpoint of another run\"}\n";
  const CliRun a = zome("rationalize " + shared(input) + " -o " + q(part) + " --quiet --checkpoint " + q(ck) +
                        " --max-steps " + std::to_string(steps) + " " + flags);
  EXPECT_EQ(a.exitCode, 5) << a.out << a.err;
  EXPECT_NE(a.out.find("(stopped: step limit)"), std::string::npos) << a.out;
  const CliRun b = zome("rationalize " + shared(input) + " -o " + q(m) + " --report " + q(rp) + " --quiet --resume " +
                        q(ck) + " " + flags);
  EXPECT_EQ(b.exitCode, 0) << b.out << b.err;
  return {slurpFile(m), readJson(rp)};
}

// A faces correction stopped by a step limit (which holds per growth) in its growth `growth`
// (exit 5: a cut later growth is a stopped run, whose checkpoint is FILE.growthK), then resumed.
Outcome stoppedInGrowthAndResumed(const std::string& input, const std::string& flags, const std::string& name,
                                  long steps, int growth) {
  const std::string ck = tmp(name + ".ckpt"), m = tmp(name + "_resumed.zome.json"), rp = tmp(name + "_resumed.json");
  for (const std::string& f : {ck, ck + ".growth1", ck + ".growth2", rp}) std::remove(f.c_str());
  const CliRun a = zome("rationalize " + shared(input) + " -o " + q(m) + " --quiet --checkpoint " + q(ck) +
                        " --max-steps " + std::to_string(steps) + " " + flags);
  EXPECT_EQ(a.exitCode, 5) << "a cut growth " << growth << " is a stopped run\n" << a.out << a.err;
  EXPECT_TRUE(std::ifstream(ck + ".growth" + std::to_string(growth)).good());
  const CliRun b = zome("rationalize " + shared(input) + " -o " + q(m) + " --report " + q(rp) + " --quiet --resume " +
                        q(ck) + " " + flags);
  EXPECT_EQ(b.exitCode, 0) << b.out << b.err;
  return {slurpFile(m), readJson(rp)};
}

void expectSame(const Outcome& full, const Outcome& resumed) {
  ASSERT_FALSE(full.model.empty());
  EXPECT_TRUE(full.model == resumed.model) << "the resumed model differs from the uninterrupted one";
  EXPECT_EQ(withoutTimings(full.report).dump(1), withoutTimings(resumed.report).dump(1));
  EXPECT_TRUE(full.report["check"]["valid"].get<bool>());
}

const std::string kHemisphere = "hemisphere_disk.obj";
const std::string kSmall = "--faces 40 --tries 1";

}  // namespace

TEST(ResumeCli, HemisphereOneTryResumedEqualsUninterrupted) {
  const Outcome full = uninterrupted(kHemisphere, kSmall, "hemi1");
  expectSame(full, stoppedAndResumed(kHemisphere, kSmall, "hemi1", 15));
}

TEST(ResumeCli, NefertitiTwoTriesResumedEqualsUninterrupted) {
  // Both tries stop at the step limit; the checkpoint holds both logs, each is replayed (one
  // growth: a faces correction's later growths are one try).
  const std::string flags = "--faces 40 --tries 2 --faces-tolerance 0";
  const Outcome full = uninterrupted("nefertiti_disk.off", flags, "nef2");
  const Outcome resumed = stoppedAndResumed("nefertiti_disk.off", flags, "nef2", 20);
  expectSame(full, resumed);
  EXPECT_EQ(full.report["tries"].size(), 2u);
}

TEST(ResumeCli, SymmetryModeResumedEqualsUninterrupted) {
  // The chain-end steps of the symmetry mode are logged as markers and searched again on resume.
  const std::string flags = "--faces 60 --tries 2 --symmetry 0,0,0,1,0,0";
  const Outcome full = uninterrupted(kHemisphere, flags, "sym");
  expectSame(full, stoppedAndResumed(kHemisphere, flags, "sym", 15));
  const nlohmann::json ck = readJson(tmp("sym.ckpt"));
  int chainEnds = 0;
  for (const auto& t : ck["tries"])
    for (const auto& step : t["steps"]) chainEnds += step[0].get<int>() == 1 ? 1 : 0;
  EXPECT_GT(chainEnds, 0);
}

TEST(ResumeCli, RepairsBeforeAndAfterTheStopAreReproduced) {
  // A narrow search with no distance or rim rule deadlocks and repairs; the run is stopped between
  // its first and its last repair, so the log replays one and the resumed growth makes the others.
  const std::string flags = kSmall + " --set maxNodeDistance=100,rimOverhang=100,maxDepth=5,maxBranching=1";
  const Outcome full = uninterrupted(kHemisphere, flags, "repair");
  const nlohmann::json& reps = full.report["repairs"];
  ASSERT_GE(reps.size(), 2u) << "this setting no longer repairs twice: choose another";
  const long first = reps.front()["step"].get<long>(), last = reps.back()["step"].get<long>();
  ASSERT_LT(first + 1, last);
  const long stop = (first + last) / 2;
  expectSame(full, stoppedAndResumed(kHemisphere, flags, "repair", stop));
  const nlohmann::json ck = readJson(tmp("repair.ckpt"));
  EXPECT_GE(ck["tries"][0]["steps"].size(), (size_t)stop);
}

TEST(ResumeCli, AStopInTheSecondGrowthOfAFacesCorrectionIsResumedThere) {
  // A tolerance of 2 %: most first growths miss it and are grown again at another b0. A step
  // limit (it holds per growth) between the first growth's steps and the second's stops the
  // second one: its checkpoint is FILE.growth1. The first case among a few whose second growth
  // takes more steps than the first (the report's growths give them; the build's floating point
  // decides which case; release: Nefertiti at 220 faces, 144 and 182 steps).
  const std::pair<const char*, int> cases[] = {{"nefertiti_disk.off", 220}, {"nefertiti_disk.off", 280},
                                               {"nefertiti_disk.off", 320}, {"hemisphere_disk.obj", 320},
                                               {"nefertiti_disk.off", 350}, {"hemisphere_disk.obj", 300}};
  for (const auto& [surface, n] : cases) {
    const std::string faces = "--faces " + std::to_string(n) + " --tries 1 --faces-tolerance 0.02";
    const Outcome full = uninterrupted(surface, faces, "second");
    if (!full.report.contains("facesCorrection")) continue;
    const nlohmann::json& growths = full.report["facesCorrection"]["growths"];
    ASSERT_GE(growths.size(), 2u);
    const long firstSteps = growths[0]["steps"].get<long>(), secondSteps = growths[1]["steps"].get<long>();
    if (secondSteps <= firstSteps + 1) continue;
    expectSame(full, stoppedInGrowthAndResumed(surface, faces, "second", (firstSteps + secondSteps) / 2, 1));
    return;
  }
  FAIL() << "no case grew a second growth longer than the first: choose others";
}

TEST(ResumeCli, AStopInTheThirdGrowthIsResumedThere) {
  // A tolerance of 1 %: most first two growths miss it, so there is a third (kMaxFacesGrowths).
  // A step limit (it holds per growth) above the first two growths' steps and below the third's
  // stops the third one only: its checkpoint is FILE.growth2. The first face count among a few
  // where the third growth is the longest (the build's floating point decides which).
  const std::string kNefertiti = "nefertiti_disk.off";
  for (const int n : {55, 60, 65, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160, 170, 180, 230}) {
    const std::string faces = "--faces " + std::to_string(n) + " --tries 1 --faces-tolerance 0.01";
    const Outcome full = uninterrupted(kNefertiti, faces, "third");
    if (!full.report.contains("facesCorrection")) continue;  // the first growth landed within 1 %
    const nlohmann::json& growths = full.report["facesCorrection"]["growths"];
    if (growths.size() != 3) continue;
    std::vector<long> steps;
    for (const auto& g : growths) steps.push_back(g["steps"].get<long>());
    const long before = std::max(steps[0], steps[1]);
    if (steps[2] <= before + 1) continue;
    expectSame(full, stoppedInGrowthAndResumed(kNefertiti, faces, "third", (before + steps[2]) / 2, 2));
    return;
  }
  FAIL() << "no face count grew a third growth longer than the first two: choose others";
}

TEST(ResumeCli, ResumingTwiceAndATimeLimitStopAlsoEqualUninterrupted) {
  const Outcome full = uninterrupted(kHemisphere, kSmall, "twice");
  const std::string ck = tmp("twice.ckpt"), m = tmp("twice.zome.json");
  std::remove(ck.c_str());
  // A time limit stops at a step that depends on the machine: the checkpoint is written at the stop.
  const CliRun a = zome("rationalize " + shared(kHemisphere) + " -o " + q(m) + " --quiet --time-limit 0.3 " +
                        "--checkpoint " + q(ck) + " " + kSmall);
  ASSERT_TRUE(a.exitCode == 5 || a.exitCode == 0) << a.out << a.err;
  // The resumed run stops again at a step limit, saving to the same file, and is resumed again.
  const CliRun b = zome("rationalize " + shared(kHemisphere) + " -o " + q(m) + " --quiet --max-steps 30 --resume " +
                        q(ck) + " " + kSmall);
  ASSERT_TRUE(b.exitCode == 5 || b.exitCode == 0) << b.out << b.err;
  const CliRun c = zome("rationalize " + shared(kHemisphere) + " -o " + q(m) + " --quiet --resume " + q(ck) + " " +
                        kSmall + " --checkpoint-interval 0.01");
  ASSERT_EQ(c.exitCode, 0) << c.out << c.err;
  EXPECT_TRUE(slurpFile(m) == full.model);
}

TEST(ResumeCli, ACheckpointOfAnotherRunOrADamagedOneIsRefusedInOneLine) {
  const std::string ck = tmp("refuse.ckpt"), m = tmp("refuse.zome.json");
  std::remove(ck.c_str());
  const CliRun a = zome("rationalize " + shared(kHemisphere) + " -o " + q(m) + " --quiet --max-steps 5 --checkpoint " +
                        q(ck) + " " + kSmall);
  ASSERT_EQ(a.exitCode, 5) << a.out << a.err;
  auto refused = [&](const std::string& input, const std::string& flags, const std::string& resume,
                     const std::string& expected) {
    const CliRun r = zome("rationalize " + shared(input) + " -o " + q(tmp("refused.zome.json")) + " --quiet --resume " +
                          q(resume) + " " + flags);
    EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  };
  refused("nefertiti_disk.off", kSmall, ck, "was written for another input file");
  refused(kHemisphere, "--faces 50 --tries 1", ck, "was written with other options: faces 40 there, 50 now");
  refused(kHemisphere, "--faces 40 --tries 2", ck, "was written with other options: tries 1 there, 2 now");
  refused(kHemisphere, kSmall + " --set maxDepth=4", ck, "grow.maxDepth 5 there, 4 now");
  // The same input after other repairs (a cut): the file is the same, the surface is not.
  refused(kHemisphere, kSmall + " --cut-plane 0,0.2,0,0,1,0", ck, "was written for another surface");

  const std::string text = slurpFile(ck);
  const std::string damaged = tmp("damaged.ckpt"), truncated = tmp("truncated.ckpt");
  {
    std::string t = text;
    const size_t at = t.find("\"steps\":[[") + 10;  // the first step's kind
    t[at] = t[at] == '1' ? '2' : '1';
    std::ofstream(damaged, std::ios::binary) << t;
    std::ofstream(truncated, std::ios::binary) << text.substr(0, text.size() / 2);
  }
  refused(kHemisphere, kSmall, damaged, "is damaged (checksum mismatch");
  refused(kHemisphere, kSmall, truncated, "is damaged (not JSON");
  refused(kHemisphere, kSmall, tmp("missing.ckpt"), "cannot");

  const CliRun t = zome("rationalize " + shared(kHemisphere) + " -o " + q(m) + " --resume " + q(ck) + " --trace " +
                        q(tmp("t.jsonl")) + " " + kSmall);
  EXPECT_EQ(t.exitCode, 2) << t.err;
  EXPECT_NE(t.err.find("--trace and --resume exclude each other"), std::string::npos) << t.err;
}
