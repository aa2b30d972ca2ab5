// `zome inspect`: runs the built binary and checks its output and exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli/run_zome.hpp"

namespace {

using clitest::CliRun;

CliRun zome(const std::string& args) { return clitest::runZome(args); }

std::string shared(const std::string& name) { return std::string(ZOME_MESHES) + "/" + name; }
std::string broken(const std::string& name) { return std::string(ZOME_TEST_DATA) + "/broken/" + name; }

}  // namespace

TEST(InspectCli, TextReportOfADisk) {
  const CliRun r = zome("inspect '" + shared("nefertiti_disk.off") + "'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("vertices             299"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("faces                562"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("usable disk: yes"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(InspectCli, JsonReportOfARepairableNonDisk) {
  const CliRun r = zome("inspect --json '" + shared("head_3loops.off") + "'");
  EXPECT_EQ(r.exitCode, 0) << r.err;  // rationalize fills the eye holes
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 1487);
  EXPECT_EQ(j["faces"], 2918);
  EXPECT_EQ(j["boundary_loops"], 3);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["disk"], false);
  EXPECT_NE(j["disk_problem"].get<std::string>().find("3 boundary loops"), std::string::npos);
  EXPECT_EQ(j["usable"], true);
  EXPECT_EQ(j["preparation"]["holes_filled"].size(), 2u);

  const CliRun t = zome("inspect '" + broken("non_manifold_edge.off") + "'");
  EXPECT_EQ(t.exitCode, 0) << t.err;
  EXPECT_NE(t.out.find("usable disk: no: 1 edge is non-manifold"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("usable for rationalize: yes, after 2 repairs"), std::string::npos) << t.out;
}

TEST(InspectCli, UnusableSurfaceExitsThreeAfterItsReport) {
  for (const std::string& path : {shared("bunny_closed.obj"), broken("nan_coordinate.obj")}) {
    const CliRun r = zome("inspect '" + path + "'");
    EXPECT_EQ(r.exitCode, 3) << path;
    EXPECT_NE(r.out.find("usable for rationalize: no: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("vertices"), std::string::npos) << r.out;  // the report came first
  }
  const CliRun j = zome("inspect --json '" + shared("bunny_closed.obj") + "'");
  EXPECT_EQ(j.exitCode, 3);
  const nlohmann::json report = nlohmann::json::parse(j.out);
  EXPECT_EQ(report["usable"], false);
  EXPECT_NE(report["preparation"]["problem"].get<std::string>().find("--cut auto"), std::string::npos);
  // The same repair flags as rationalize: with a cut the closed bunny is usable.
  EXPECT_EQ(zome("inspect '" + shared("bunny_closed.obj") + "' --cut auto").exitCode, 0);
}

TEST(InspectCli, UnreadableFileIsExitThreeWithOneLine) {
  for (const char* name : {"garbage.obj", "truncated.off", "index_out_of_range.off", "empty.off", "missing.obj"}) {
    const std::string path = broken(name);
    const CliRun r = zome("inspect '" + path + "'");
    EXPECT_EQ(r.exitCode, 3) << name;
    EXPECT_EQ(r.err.rfind("zome: error: " + path + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(InspectCli, UsageAndHelp) {
  EXPECT_EQ(zome("inspect").exitCode, 2);
  EXPECT_EQ(zome("inspect a.obj b.obj").exitCode, 2);
  EXPECT_EQ(zome("inspect --bogus a.obj").exitCode, 2);
  const CliRun h = zome("inspect --help");
  EXPECT_EQ(h.exitCode, 0);
  EXPECT_NE(h.out.find("--json"), std::string::npos);
}
