// `zome export` end to end: the built binary on a small model file.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/run_zome.hpp"

namespace fs = std::filesystem;

namespace {

using clitest::CliRun;

CliRun zome(const std::string& args) { return clitest::runZome("export " + args); }

std::string slurp(const fs::path& p) { return clitest::slurpFile(p); }

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class ExportCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("zome_export_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string q(const std::string& name) const { return "\"" + (dir / name).string() + "\""; }
  fs::path dir;
  const std::string model = std::string("\"") + ZOME_TEST_DATA + "/export/grid3x2.zome.json\"";
  const std::string bad = std::string("\"") + ZOME_TEST_DATA + "/export/bad_edge.zome.json\"";
};

}  // namespace

TEST_F(ExportCli, HelpAndUsage) {
  const CliRun help = zome("--help");
  EXPECT_EQ(help.exitCode, 0);
  for (const char* flag : {"--vzome", "--obj", "--ply", "--off", "--struts-obj", "--bom", "--build-sheet"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  const CliRun none = zome(model);
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.err.find("at least one"), std::string::npos) << none.err;
  EXPECT_EQ(count(none.err, "\n"), 1u) << none.err;
  EXPECT_EQ(zome("").exitCode, 2);
  EXPECT_EQ(zome(model + " --vzome").exitCode, 2);
  EXPECT_EQ(zome(model + " --bogus x").exitCode, 2);
  EXPECT_EQ(zome(model + " --obj " + q("m.obj") + " --color-by rainbow").exitCode, 2);
  EXPECT_EQ(zome(model + " --build-sheet " + q("s.html") + " --steps 0").exitCode, 2);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(ExportCli, WritesEveryOutput) {
  const CliRun r = zome(model + " --vzome " + q("m.vZome") + " --obj " + q("m.obj") + " --ply " + q("m.ply") + " --off " + q("m.off") +
                     " --struts-obj " + q("s.obj") + " --solid-units mm --bom " + q("parts.csv") + " --bom-json " + q("parts.json") +
                     " --build-sheet " + q("sheet.html") + " --steps 4");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"m.vZome", "m.obj", "m.mtl", "m.ply", "m.off", "s.obj", "s.mtl", "parts.csv", "parts.json", "sheet.html"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  size_t files = 0;
  for (auto& e : fs::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 10u) << "no temporary files left";
  const std::string vz = slurp(dir / "m.vZome");
  EXPECT_EQ(count(vz, "<ShowPoint "), 12u);
  EXPECT_EQ(count(vz, "<JoinPointPair "), 17u);
  EXPECT_EQ(count(vz, "<Polygon>"), 6u);
  const auto parts = nlohmann::json::parse(slurp(dir / "parts.json"));
  EXPECT_EQ(parts["totals"]["balls"], 12);
  EXPECT_EQ(parts["totals"]["struts"], 17);
  EXPECT_EQ(parts["totals"]["panels"], 6);
  EXPECT_NE(slurp(dir / "parts.csv").find("strut,B0,PST-B0-BLU,blue short,17,46.27"), std::string::npos);
  const std::string sheet = slurp(dir / "sheet.html");
  EXPECT_NE(sheet.find("grid3x2.zome.json"), std::string::npos);
  EXPECT_NE(sheet.find("<h3>Step 1</h3>"), std::string::npos);
  EXPECT_NE(r.out.find("real size: 139 mm wide x 92.5 mm high"), std::string::npos) << r.out;
}

TEST_F(ExportCli, InvalidModelWritesNothing) {
  const CliRun r = zome(bad + " --vzome " + q("m.vZome") + " --bom " + q("p.csv"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("not exportable"), std::string::npos) << r.err;
  EXPECT_EQ(count(r.err, "\n"), 1u) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  const CliRun missing = zome(std::string("\"") + ZOME_TEST_DATA + "/export/no_such.zome.json\" --vzome " + q("m.vZome"));
  EXPECT_EQ(missing.exitCode, 3);
  EXPECT_TRUE(fs::is_empty(dir));
}
