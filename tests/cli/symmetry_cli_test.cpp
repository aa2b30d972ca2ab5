// `zome rationalize --symmetry`: a symmetric model that `zome check` accepts, and one-line errors
// (exit codes of docs: 2 bad options, 3 unusable input) for an asymmetric surface, a plane that
// misses the surface, plane types 2 and 3 and malformed planes.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_zome.hpp"

using clitest::runZome;

namespace {

std::string mesh(const std::string& name) { return "'" + std::string(ZOME_MESHES) + "/" + name + "'"; }
std::string tmp(const std::string& name) { return ::testing::TempDir() + "/symmetry_cli_" + name; }

}  // namespace

TEST(SymmetryCli, GivenPlaneGivesAValidExactlySymmetricModel) {
  const std::string model = tmp("hemi.zome.json"), report = tmp("hemi.report.json");
  // hemisphere_disk is symmetric about x = 0.
  const auto r = runZome("rationalize " + mesh("hemisphere_disk.obj") + " -o '" + model + "' --faces 80 --tries 1 " +
                         "--quiet --symmetry 0,0,0,1,0,0 --report '" + report + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("symmetry: given plane"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mirror-symmetric: exactly"), std::string::npos) << r.out;
  const auto check = runZome("check '" + model + "'");
  EXPECT_EQ(check.exitCode, 0) << check.out << check.err;
  std::ifstream in(report);
  const nlohmann::json rep = nlohmann::json::parse(in);
  EXPECT_TRUE(rep["check"]["valid"].get<bool>());
  const auto& s = rep["symmetry"];
  EXPECT_EQ(s["planeType"].get<int>(), 1);
  EXPECT_FALSE(s["fitted"].get<bool>());
  EXPECT_LT(s["residual"].get<double>(), 0.001);
  EXPECT_GE(s["chainNodes"].get<int>(), 3);
  EXPECT_TRUE(s["exactlySymmetric"].get<bool>());
}

TEST(SymmetryCli, AutoOnTheSymmetricBustsGivesValidSymmetricModels) {
  for (const char* surface : {"suzanne_face_disk.obj", "nefertiti_disk.off"}) {
    const std::string model = tmp(std::string(surface) + ".zome.json");
    const auto r = runZome("rationalize " + mesh(surface) + " -o '" + model +
                           "' --faces 80 --tries 1 --quiet --symmetry auto");
    ASSERT_EQ(r.exitCode, 0) << surface << ": " << r.err << r.out;
    EXPECT_NE(r.out.find("symmetry: fitted plane"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("mirror-symmetric: exactly"), std::string::npos) << r.out;
    EXPECT_EQ(runZome("check '" + model + "'").exitCode, 0) << surface;
  }
}

TEST(SymmetryCli, RefusalsAreOneLineErrors) {
  const std::string model = tmp("refused.zome.json");
  auto run = [&](const std::string& surface, const std::string& flags) {
    return runZome("rationalize " + mesh(surface) + " -o '" + model + "' --faces 60 --tries 1 --quiet " + flags);
  };
  auto oneLine = [](const std::string& err) { return err.find('\n') + 1 == err.size(); };
  // An asymmetric surface: the residual is named.
  auto r = run("bunny_head_disk.obj", "--symmetry auto");
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_NE(r.err.find("not mirror symmetric enough"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("residual"), std::string::npos) << r.err;
  EXPECT_TRUE(oneLine(r.err)) << r.err;
  // A plane that misses the surface.
  r = run("hemisphere_disk.obj", "--symmetry 50,0,0,1,0,0");
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_NE(r.err.find("misses the surface"), std::string::npos) << r.err;
  EXPECT_TRUE(oneLine(r.err)) << r.err;
  // Plane types 2 and 3: their mirror is no symmetry of the Zome system.
  for (const char* t : {"2", "3"}) {
    r = run("hemisphere_disk.obj", std::string("--symmetry 0,0,0,1,0,0 --symmetry-plane-type ") + t);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("no symmetry of the Zome system"), std::string::npos) << r.err;
    EXPECT_TRUE(oneLine(r.err)) << r.err;
  }
  // Malformed planes and options.
  for (const char* flags : {"--symmetry 0,0,0,1,0", "--symmetry 0,0,0,0,0,0", "--symmetry 0,0,0,1,x,0",
                            "--symmetry-plane-type 1", "--symmetry auto --symmetry-plane-type 4",
                            "--symmetry auto --symmetry-max-residual 0"}) {
    r = run("hemisphere_disk.obj", flags);
    EXPECT_EQ(r.exitCode, 2) << flags << ": " << r.err;
    EXPECT_TRUE(oneLine(r.err)) << flags << ": " << r.err;
  }
  std::ifstream written(model);
  EXPECT_FALSE(written.good()) << "a refused run must not write a model";
}
