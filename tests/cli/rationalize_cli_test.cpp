// `zome rationalize`: exit codes, outputs, partial models.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "strip_mesh.hpp"

namespace {

struct CliRun {
  int exitCode = -1;
  std::string out;
};

CliRun zome(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string("\"") + ZOME_CLI + "\" " + args + " 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), f)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(f);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string mesh(const std::string& name) { return "\"" + std::string(ZOME_MESHES) + "/" + name + "\""; }

std::string tmp(const std::string& name) {
  return ::testing::TempDir() + "/rationalize_cli_" + name;
}

}  // namespace

TEST(RationalizeCli, WritesAModelThatPassesCheckAndAReport) {
  const std::string model = tmp("hemi.zome.json"), report = tmp("hemi.report.json");
  const CliRun r = zome("rationalize " + mesh("hemisphere_disk.obj") + " -o \"" + model + "\" --faces 80 --report \"" +
                        report + "\" --quiet");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("faces"), std::string::npos);
  EXPECT_NE(r.out.find("coverage"), std::string::npos);
  std::ifstream in(report);
  const nlohmann::json rep = nlohmann::json::parse(in);
  EXPECT_GT(rep["faces"].get<int>(), 20);
  EXPECT_TRUE(rep.contains("error"));
  EXPECT_TRUE(rep["check"].is_object());
  const CliRun c = zome("check \"" + model + "\"");
  EXPECT_EQ(c.exitCode, 0) << c.out;
}

TEST(RationalizeCli, TheSummaryLineGivesTheFixesAndTheHoleNodesOfTheReport) {
  // A narrow search that repairs and leaves holes (docs/studio.md, "The Inspector on real
  // repairs"): the line says what the report's engine figures say.
  const std::string model = tmp("narrow.zome.json"), report = tmp("narrow.report.json");
  const CliRun r = zome("rationalize " + mesh("hemisphere_disk.obj") + " -o \"" + model + "\" --faces 60 --tries 1 " +
                        "--set maxDepth=4,maxBranching=1,maxNodeDistance=100,rimOverhang=100 --report \"" + report +
                        "\" --quiet");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::ifstream in(report);
  const nlohmann::json rep = nlohmann::json::parse(in);
  const int fixes = rep["fixes"].get<int>(), holes = rep["engine"]["openHoles"].get<int>();
  EXPECT_GT(fixes, 0);
  EXPECT_NE(r.out.find(", " + std::to_string(fixes) + " fixes, " + std::to_string(holes) + " hole nodes, coverage"),
            std::string::npos)
      << r.out;
}

TEST(RationalizeCli, BadOptionsExitWithUsageError) {
  const std::string out = " -o \"" + tmp("bad.zome.json") + "\"";
  const std::string in = mesh("hemisphere_disk.obj");
  for (const std::string& flags :
       {std::string("--faces 0"), std::string("--faces -3"), std::string("--alpha 2"), std::string("--faces 100 --scale 1"),
        std::string("--scale nan"), std::string("--max-depth 0"), std::string("--threads 0"),
        std::string("--seed 1,2"), std::string("--seed-vertex 1 --seed 0,0,0"), std::string("--time-limit -1"),
        std::string("--set nosuch=1"), std::string("--set maxBranching=2.5"), std::string("--set maxNodeDistance=-1"),
        std::string("--set maxDepth"), std::string("--set alpha=x"), std::string("--tries 0"), std::string("--tries 17"),
        std::string("--set tries=1") /* a run parameter with a flag of its own: --tries */,
        std::string("--set facesScale=0"), std::string("--set facesSmoothness=2"),
        std::string("--scale 0.0001") /* billions of panels: refused up front, not grown for hours */}) {
    const CliRun r = zome("rationalize " + in + out + " " + flags);
    EXPECT_EQ(r.exitCode, 2) << flags << ": " << r.out;
    EXPECT_NE(r.out.find("zome: error:"), std::string::npos) << flags;
  }
  EXPECT_EQ(zome("rationalize " + in).exitCode, 2);  // no -o
}

TEST(RationalizeCli, SetChangesEngineParametersByName) {
  const std::string model = tmp("set.zome.json"), report = tmp("set.report.json");
  const CliRun r = zome("rationalize " + mesh("hemisphere_disk.obj") + " -o \"" + model +
                        "\" --faces 40 --set maxBranching=2,maxNodeDistance=0.5 --report \"" + report + "\" --quiet");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::ifstream in(report);
  const nlohmann::json rep = nlohmann::json::parse(in);
  EXPECT_EQ(rep["parameters"]["maxBranching"].get<int>(), 2);
  EXPECT_EQ(rep["parameters"]["maxNodeDistance"].get<double>(), 0.5);

  // The run's parameters without a flag of their own: the panel count law's.
  const CliRun law = zome("rationalize " + mesh("hemisphere_disk.obj") + " -o \"" + model +
                          "\" --faces 300 --tries 1 --set facesSmoothness=0,facesScale=2.5,mergeTriangles=0 --report \"" +
                          report + "\" --quiet");
  ASSERT_EQ(law.exitCode, 0) << law.out;
  std::ifstream lin(report);
  const nlohmann::json lrep = nlohmann::json::parse(lin);
  EXPECT_EQ(lrep["parameters"]["facesSmoothness"].get<double>(), 0.0);
  EXPECT_EQ(lrep["parameters"]["facesScale"].get<double>(), 2.5);
  EXPECT_EQ(lrep["parameters"]["mergeTriangles"], false);
  EXPECT_EQ(lrep["facesLawShare"].get<double>(), 1.0);  // 0.825 on the hemisphere at 300 faces by default
  const CliRun flagged = zome("rationalize " + mesh("hemisphere_disk.obj") + " -o \"" + model + "\" --set tries=1");
  EXPECT_EQ(flagged.exitCode, 2);
  EXPECT_NE(flagged.out.find("--set tries: give it as --tries"), std::string::npos) << flagged.out;
}

TEST(RationalizeCli, UnrepairableInputIsAnInputError) {
  // A closed surface without --cut (head_3loops.off, once refused, now grows with its eyes filled).
  const CliRun r = zome("rationalize " + mesh("bunny_closed.obj") + " -o \"" + tmp("nd.zome.json") + "\" --faces 50");
  EXPECT_EQ(r.exitCode, 3) << r.out;
  EXPECT_NE(r.out.find("zome: error:"), std::string::npos);
  EXPECT_EQ(zome("rationalize /nonexistent.obj -o \"" + tmp("x.zome.json") + "\"").exitCode, 3);
}

TEST(RationalizeCli, TimeLimitStillWritesAValidPartialModel) {
  const std::string model = tmp("partial.zome.json");
  const CliRun r = zome("rationalize " + mesh("cow_head_disk.obj") + " -o \"" + model +
                        "\" --faces 600 --time-limit 0.5 --quiet");
  ASSERT_EQ(r.exitCode, 5) << r.out;  // stopped early: its own code, not 0
  EXPECT_NE(r.out.find("time limit"), std::string::npos) << r.out;
  EXPECT_EQ(zome("check \"" + model + "\"").exitCode, 0);
}

// --height / --width set b0 from a real size: the built model's ball centres span about that much.
TEST(RationalizeCli, HeightAndWidthSetTheRealSize) {
  const std::string model = tmp("height.zome.json"), report = tmp("height.report.json");
  const CliRun r = zome("rationalize " + mesh("hemisphere_disk.obj") + " -o \"" + model + "\" --height 20cm --report \"" +
                        report + "\" --quiet");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto at = r.out.find("real size:");
  ASSERT_NE(at, std::string::npos) << r.out;
  // "... wide x H high x ..." in mm or m: the height within 25 % of 200 mm (the nodes sit near S).
  const auto x = r.out.find(" wide x ", at);
  ASSERT_NE(x, std::string::npos) << r.out;
  const double h = std::stod(r.out.substr(x + 8));
  const bool metres = r.out.compare(r.out.find(' ', x + 8), 3, " m ") == 0;
  const double mm = metres ? 1000 * h : h;
  EXPECT_GT(mm, 0.75 * 200) << r.out;
  EXPECT_LT(mm, 1.25 * 200) << r.out;
  EXPECT_EQ(zome("check \"" + model + "\"").exitCode, 0);
  std::ifstream in(report);
  const nlohmann::json rep = nlohmann::json::parse(in);
  EXPECT_GT(rep["faces"].get<int>(), 10);

  const CliRun w = zome("rationalize " + mesh("hemisphere_disk.obj") + " -o \"" + tmp("width.zome.json") +
                        "\" --width 8in --quiet");
  ASSERT_EQ(w.exitCode, 0) << w.out;
  EXPECT_NE(w.out.find("real size:"), std::string::npos) << w.out;
}

TEST(RationalizeCli, RealSizeOptionsAreExclusiveAndNeedAUnit) {
  const std::string out = " -o \"" + tmp("badsize.zome.json") + "\"";
  const std::string in = mesh("hemisphere_disk.obj");
  for (const std::string& flags :
       {std::string("--height 1.4m --faces 100"), std::string("--width 1m --scale 0.1"),
        std::string("--height 1m --width 1m"), std::string("--height 1.4"), std::string("--height 3furlongs"),
        std::string("--width -1m"), std::string("--height 0cm")}) {
    const CliRun r = zome("rationalize " + in + out + " " + flags);
    EXPECT_EQ(r.exitCode, 2) << flags << ": " << r.out;
    EXPECT_NE(r.out.find("zome: error:"), std::string::npos) << flags;
  }
}

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

// --trace is opt-in and changes nothing: byte-identical models with and without it (the chosen
// try's trace is the one written, and it adds up to that model's panels).
TEST(RationalizeCli, TraceLeavesTheModelByteIdentical) {
  for (const std::string& args : {mesh("nefertiti_disk.off") + " --faces 100", mesh("hemisphere_disk.obj") + " --faces 60"}) {
    const std::string plain = tmp("plain.zome.json"), traced = tmp("traced.zome.json"), trace = tmp("t.jsonl");
    std::remove(trace.c_str());
    ASSERT_EQ(zome("rationalize " + args + " --quiet -o \"" + plain + "\"").exitCode, 0);
    const CliRun r = zome("rationalize " + args + " --quiet -o \"" + traced + "\" --trace \"" + trace + "\"");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(slurp(plain), slurp(traced)) << args;
    // One line per record: the initial panel first, then the fills (and repairs).
    std::ifstream in(trace);
    std::string line;
    long fills = 0, initial = 0;
    while (std::getline(in, line)) {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j["type"] == "initial") ++initial;
      if (j["type"] == "fill") {
        EXPECT_EQ(j["index"].get<long>(), fills++);
      }
    }
    EXPECT_EQ(initial, 1);
    EXPECT_GT(fills, 10);
    // No part files are left behind.
    EXPECT_FALSE(std::ifstream(trace + ".try0.part").good());
    EXPECT_FALSE(std::ifstream(trace + ".try1.part").good());
  }
  EXPECT_NE(zome("rationalize " + mesh("hemisphere_disk.obj") + " --faces 20 --quiet -o \"" + tmp("x.zome.json") +
                 "\" --trace /nonexistent-dir/t.jsonl")
                .exitCode,
            0);
}

// A faces correction grows twice: the trace written is the kept growth's (its fills are that
// growth's steps), and neither growth's part files are left behind.
TEST(RationalizeCli, TheTraceOfAFacesCorrectionIsTheKeptGrowths) {
  const std::string m = tmp("corrected.zome.json"), rp = tmp("corrected.json"), trace = tmp("corrected.jsonl");
  std::remove(trace.c_str());
  // --faces 300 gives about 230 faces on the hemisphere: grown again; 2 % keeps any count but 300 out.
  const CliRun r = zome("rationalize " + mesh("hemisphere_disk.obj") + " --faces 300 --faces-tolerance 0.02 --quiet -o \"" +
                        m + "\" --report \"" + rp + "\" --trace \"" + trace + "\"");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::ifstream reportFile(rp);
  const nlohmann::json report = nlohmann::json::parse(reportFile);
  ASSERT_TRUE(report.contains("facesCorrection")) << "300 faces hit: choose another N";
  std::ifstream in(trace);
  std::string line;
  long fills = 0;
  while (std::getline(in, line))
    if (nlohmann::json::parse(line)["type"] == "fill") ++fills;
  EXPECT_EQ(fills, report["engine"]["steps"].get<long>());
  for (const char* part : {".try0.part", ".try1.part", ".growth1.part", ".growth2.part"})
    EXPECT_FALSE(std::ifstream(trace + part).good()) << part;
}

// A narrow strip (1 × 4, flat): a count above N asks for a larger b0, at which no panel fits at
// the start any more. That later growth cannot grow; the whole model before it is kept and
// written, the record says why, and the run succeeds (nothing was stopped, the count is what the
// strip allows).
TEST(RationalizeCli, ALaterGrowthThatCannotStartKeepsTheWholeModelBeforeIt) {
  const std::string strip = tmp("strip_1x4.obj");
  testdata::writeStripObj(strip, 4, 1);
  int failedGrowths = 0;
  for (const int n : {3, 4, 5, 6}) {
    const std::string m = tmp("strip.zome.json"), rp = tmp("strip.json");
    std::remove(m.c_str());
    const CliRun r = zome("rationalize \"" + strip + "\" --faces " + std::to_string(n) + " --tries 1 -o \"" + m +
                          "\" --report \"" + rp + "\"");
    ASSERT_EQ(r.exitCode, 0) << "N = " << n << "\n" << r.out;
    std::ifstream reportFile(rp);
    const nlohmann::json report = nlohmann::json::parse(reportFile);
    EXPECT_TRUE(report["check"]["valid"].get<bool>());
    if (!report.contains("facesCorrection")) continue;
    const nlohmann::json& growths = report["facesCorrection"]["growths"];
    for (size_t k = 1; k < growths.size(); ++k) {
      if (!growths[k].contains("error")) continue;
      ++failedGrowths;
      EXPECT_NE(growths[k]["error"].get<std::string>().find("no Zome panel fits"), std::string::npos);
      EXPECT_EQ(k, growths.size() - 1) << "no growth after one that could not grow";
      EXPECT_NE(r.out.find("could not grow"), std::string::npos) << r.out;
      std::ifstream modelFile(m);
      const nlohmann::json model = nlohmann::json::parse(modelFile);
      EXPECT_EQ(model["facesCorrection"]["growths"][k]["error"], growths[k]["error"]);
    }
  }
  EXPECT_GT(failedGrowths, 0) << "no later growth failed to start on the strip: choose other N";
}
