#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/run_zome.hpp"

namespace {

using clitest::CliRun;

// stdout, and stderr appended after it when asked.
CliRun zome(const std::string& args, bool withStderr = false) {
  CliRun r = clitest::runZome(args);
  if (withStderr) r.out += r.err;
  return r;
}

std::string data(const std::string& name) { return std::string(ZOME_TEST_DATA) + "/check/" + name + ".zome.json"; }

CliRun check(const std::string& name, const std::string& flags = "") { return zome("check \"" + data(name) + "\" " + flags); }

bool hasLine(const std::string& out, const std::string& prefix) {
  return out.find("\n" + prefix) != std::string::npos || out.rfind(prefix, 0) == 0;
}

}  // namespace

TEST(CheckCli, ValidModelsExitZeroAndPrintFigures) {
  for (const char* name : {"valid_triangle", "valid_quad", "valid_disk"}) {
    const CliRun r = check(name);
    EXPECT_EQ(r.exitCode, 0) << name << "\n" << r.out;
    EXPECT_TRUE(hasLine(r.out, "valid")) << r.out;
    EXPECT_EQ(r.out.find("violation:"), std::string::npos) << r.out;
  }
  const CliRun r = check("valid_disk");
  EXPECT_NE(r.out.find("faces 2 (triangles 1, quads 1), quad:tri 1.00"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("struts 6: B0 4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Y0 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("%r/%b/%y 0.0/66.7/33.3"), std::string::npos) << r.out;
}

TEST(CheckCli, EachInvalidModelNamesItsViolation) {
  const std::pair<const char*, const char*> cases[] = {
      {"non_strut_edge", "violation: non-strut-edge: edge 1-2"},
      {"non_planar_quad", "violation: non-planar: panel 0"},
      {"non_convex_quad", "violation: non-convex: panel 0"},
      {"flipped_orientation", "violation: orientation: panels 0 and 1"},
      {"duplicate_node", "violation: duplicate-node: nodes 1 and 6"},
      {"crossing_panels", "violation: intersection: panels 0 and 1 intersect (no shared node)"},
      {"node_in_strut", "violation: node-in-strut: node 4 lies inside strut 0-1"},
      {"node_in_strut", "violation: slot-conflict: node 0 has two struts in slot"},
      {"annulus", "violation: boundary-loops: the boundary has 2 loops"},
      {"annulus", "violation: euler: V - E + F = 16 - 24 + 8 = 0"},
  };
  for (const auto& [name, line] : cases) {
    const CliRun r = check(name);
    EXPECT_EQ(r.exitCode, 1) << name << "\n" << r.out;
    EXPECT_TRUE(hasLine(r.out, line)) << name << ": expected \"" << line << "\" in\n" << r.out;
    EXPECT_TRUE(hasLine(r.out, "invalid: ")) << r.out;
  }
}

TEST(CheckCli, JsonReport) {
  const CliRun ok = check("valid_quad", "--json");
  ASSERT_EQ(ok.exitCode, 0);
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["statistics"]["quads"], 1);
  EXPECT_EQ(j["statistics"]["struts_by_kind"]["B0"], 4);
  const CliRun bad = check("flipped_orientation", "--json");
  ASSERT_EQ(bad.exitCode, 1);
  const auto k = nlohmann::json::parse(bad.out);
  EXPECT_FALSE(k["valid"].get<bool>());
  EXPECT_EQ(k["counts"]["orientation"], 1);
  ASSERT_EQ(k["violations"].size(), 1u);
  EXPECT_EQ(k["violations"][0]["panels"], nlohmann::json::parse("[0, 1]"));
}

TEST(CheckCli, CapOnListedViolations) {
  const CliRun r = check("non_strut_edge", "--max-violations 1");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(hasLine(r.out, "violation: non-strut-edge: ... and 1 more not listed")) << r.out;
  EXPECT_EQ(zome("check \"" + data("valid_quad") + "\" --max-violations 0").exitCode, 2);
  EXPECT_EQ(zome("check \"" + data("valid_quad") + "\" --max-violations x").exitCode, 2);
}

TEST(CheckCli, UnreadableInputExitsThreeWithOneLine) {
  for (const char* name : {"malformed", "bad_index", "does_not_exist"}) {
    const CliRun r = zome("check \"" + data(name) + "\"", true);
    EXPECT_EQ(r.exitCode, 3) << name << "\n" << r.out;
    EXPECT_EQ(r.out.rfind("zome: error: ", 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  EXPECT_EQ(zome("check").exitCode, 2);  // missing MODEL
}

TEST(CheckCli, SurfaceErrorFigures) {
  // The B0 square of valid_quad in world units (scale 0.05): [0, 0.2618]² at z = 0. A flat surface
  // covering exactly that square: distance 0, normals aligned, full coverage.
  const std::string obj = std::string(::testing::TempDir()) + "check_cli_square.obj";
  {
    std::ofstream f(obj);
    const double b = 0.05 * 2 * (1 + 1.6180339887498949);
    f << "v 0 0 0\nv " << b << " 0 0\nv " << b << " " << b << " 0\nv 0 " << b << " 0\nf 1 2 3\nf 1 3 4\n";
  }
  const CliRun r = check("valid_quad", "--surface \"" + obj + "\"");
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("distance mean/rms/max 0.000/0.000/0.000 b0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("coverage 100.0%"), std::string::npos) << r.out;
  const CliRun j = check("valid_quad", "--json --surface \"" + obj + "\"");
  ASSERT_EQ(j.exitCode, 0);
  EXPECT_NEAR(nlohmann::json::parse(j.out)["surface"]["coverage"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(check("valid_quad", "--surface /nonexistent/surface.obj").exitCode, 3);
}

TEST(CheckCli, WarnsWhenTheModelLiesOverTheSurfaceTwice) {
  // Grown on the shared hemisphere by the engine before its single-sheet rule: a valid Zome disk
  // that covers the hemisphere 1.6 times (it grew over itself without intersecting).
  const std::string hemisphere = std::string("\"") + ZOME_MESHES + "/hemisphere_disk.obj\"";
  const CliRun r = check("grown_over_itself", "--surface " + hemisphere);
  EXPECT_EQ(r.exitCode, 0) << r.out;  // a measured figure, not an exact violation
  EXPECT_TRUE(hasLine(r.out, "valid")) << r.out;
  EXPECT_TRUE(hasLine(r.out, "warning: sheets 1.6")) << r.out;
  const CliRun j = check("grown_over_itself", "--json --surface " + hemisphere);
  ASSERT_EQ(j.exitCode, 0);
  EXPECT_NEAR(nlohmann::json::parse(j.out)["surface"]["sheets"].get<double>(), 1.61, 0.02);
  // A model grown now is one sheet: no warning.
  const CliRun ok = check("valid_quad");
  EXPECT_EQ(ok.out.find("warning"), std::string::npos);
}
