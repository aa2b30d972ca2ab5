// `zome rationalize` on inputs that are not disks: the repairs are named, the models pass
// `zome check`, and what cannot be repaired is one line and exit 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/run_zome.hpp"

namespace {

using clitest::CliRun;

CliRun zome(const std::string& args) { return clitest::runZome(args); }
std::string shared(const std::string& name) { return "'" + std::string(ZOME_MESHES) + "/" + name + "'"; }
std::string tmp(const std::string& name) { return ::testing::TempDir() + "/repair_cli_" + name; }

// Grows a small model and checks it; returns the report.
nlohmann::json growAndCheck(const std::string& input, const std::string& flags, const std::string& name) {
  const std::string model = tmp(name + ".zome.json"), report = tmp(name + ".report.json");
  const CliRun r = zome("rationalize " + shared(input) + " -o '" + model + "' --faces 40 --tries 1 --report '" + report +
                        "' " + flags);
  EXPECT_EQ(r.exitCode, 0) << input << " " << flags << "\n" << r.out << r.err;
  EXPECT_NE(r.out.find("input: "), std::string::npos) << r.out;  // the repairs are named
  const CliRun c = zome("check '" + model + "' --surface " + shared(input));
  EXPECT_EQ(c.exitCode, 0) << c.out << c.err;
  std::ifstream in(report);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(RepairCli, HeadWithThreeLoopsGrowsWithItsEyesFilled) {
  const nlohmann::json rep = growAndCheck("head_3loops.off", "", "head");
  EXPECT_EQ(rep["input"]["holes_filled"].size(), 2u);
  EXPECT_TRUE(rep["input"]["holes_filled"][0].contains("larger_than_a_panel"));
}

TEST(RepairCli, SuzanneWithTwoLoopsGrowsWithAHoleFilled) {
  const nlohmann::json rep = growAndCheck("suzanne_head_2loops.obj", "", "suzanne");
  EXPECT_EQ(rep["input"]["holes_filled"].size(), 1u);
}

TEST(RepairCli, ClosedBunnyGrowsAfterTheAutomaticCut) {
  const nlohmann::json rep = growAndCheck("bunny_closed.obj", "--cut auto", "bunny");
  ASSERT_EQ(rep["input"]["steps"].size(), 1u);
  EXPECT_NE(rep["input"]["steps"][0].get<std::string>().find("cut off the bottom"), std::string::npos);
  EXPECT_GT(rep["input"]["removed_area"].get<double>(), 0);
}

TEST(RepairCli, ClosedSurfaceWithoutACutIsOneLineAndExitThree) {
  const CliRun r = zome("rationalize " + shared("bunny_closed.obj") + " -o '" + tmp("closed.zome.json") + "' --faces 40");
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("closed surface"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--cut auto"), std::string::npos) << r.err;
}

TEST(RepairCli, BadRepairFlagsAreUsageErrors) {
  const std::string base = "rationalize " + shared("bunny_closed.obj") + " -o '" + tmp("bad.zome.json") + "' --faces 40 ";
  for (const char* flags : {"--cut yes", "--cut-plane 1,2,3", "--cut-plane 0,0,0,0,0,0", "--cut-plane 0,0,0,1,x,0",
                            "--cut-vertex -1", "--cut-vertex 99999", "--cut auto --cut-vertex 3", "--component -2",
                            "--component 5"}) {
    const CliRun r = zome(base + flags);
    EXPECT_EQ(r.exitCode, 2) << flags << ": " << r.err;
    EXPECT_EQ(r.err.rfind("zome: error: ", 0), 0u) << flags << ": " << r.err;
  }
}

TEST(RepairCli, AHoleLargerThanAPanelIsLeftOpenWhereTheModelStaysValid) {
  // annulus.off: a 3 × 3 square with a 1 × 1 hole (area 1). At b0 = 0.4 (b0² = 0.16) panels lie
  // entirely over the filled hole: they are removed and the model has two boundary loops.
  const std::string annulus = "'" + std::string(ZOME_TEST_DATA) + "/broken/annulus.off'";
  const std::string model = tmp("annulus.zome.json"), report = tmp("annulus.report.json");
  const CliRun r = zome("rationalize " + annulus + " -o '" + model + "' --scale 0.4 --tries 1 --report '" + report + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("is larger than a panel (b0^2): left open: the "), std::string::npos) << r.out;
  const CliRun c = zome("check '" + model + "' --surface " + annulus);
  EXPECT_EQ(c.exitCode, 0) << c.out << c.err;
  std::ifstream in(report);
  const nlohmann::json rep = nlohmann::json::parse(in);
  EXPECT_EQ(rep["holes"]["opened"], 1);
  EXPECT_TRUE(rep["input"]["holes_filled"][0]["opened"].get<bool>());
  EXPECT_GT(rep["holes"]["holes"][0]["panels_removed"].get<int>(), 0);
  EXPECT_GE(rep["error"]["coverage"].get<double>(), 0.95);  // measured without the opened patch
  std::ifstream mf(model);
  EXPECT_EQ(nlohmann::json::parse(mf)["openHoles"], 1);
  // The growth merged the triangle over the hole with a neighbour; the quad was split back so that
  // the opening is the one grown without the merge: the same panel area is left.
  EXPECT_GE(rep["holes"]["quads_split"].get<int>(), 1);
  const std::string unmergedReport = tmp("annulus.unmerged.json");
  const CliRun u = zome("rationalize " + annulus + " -o '" + tmp("annulus.unmerged.zome.json") +
                        "' --scale 0.4 --tries 1 --set mergeTriangles=0 --report '" + unmergedReport + "'");
  ASSERT_EQ(u.exitCode, 0) << u.out << u.err;
  std::ifstream ui(unmergedReport);
  const nlohmann::json unmerged = nlohmann::json::parse(ui);
  EXPECT_EQ(unmerged["holes"]["opened"], 1);
  EXPECT_EQ(unmerged["holes"]["quads_split"], 0);
  EXPECT_NEAR(rep["error"]["modelArea"].get<double>(), unmerged["error"]["modelArea"].get<double>(), 1e-9);
  EXPECT_LT(rep["faces"].get<int>(), unmerged["faces"].get<int>());

  // Coarser (b0 = 0.84): no panel lies entirely over the hole, so it stays covered, and says so.
  const CliRun coarse = zome("rationalize " + annulus + " -o '" + model + "' --faces 20 --tries 1 --report '" + report +
                             "'");
  ASSERT_EQ(coarse.exitCode, 0) << coarse.out << coarse.err;
  EXPECT_NE(coarse.out.find("no panel lies entirely over it: covered"), std::string::npos) << coarse.out;
  EXPECT_EQ(zome("check '" + model + "'").exitCode, 0);
}
